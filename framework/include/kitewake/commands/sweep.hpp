#pragma once
// `kitewake sweep FILE.yaml --out DIR`: many runs of `kitewake optimize` on
// variations of one scenario file (paper B Sect. 6.2, Fig. 11; power curves).
//
// The sweep file names a base scenario and the keys to vary, as lists or
// ranges, one at a time from the base or as a cartesian product. Every case
// gets DIR/cases/<n>/ with its scenario, the optimizer's log and outputs, and a
// result.json written atomically when the case ends. A case with a result is
// finished and never run again, so the same command resumes an interrupted
// sweep. Cases are claimed through files created exclusively, so several
// sweep processes can share one directory: local worker processes (default:
// one per core) and, under `mpirun -np N kitewake sweep ...`, N ranks, each
// taking every N-th case (rank and size from the launcher's environment;
// the ranks coordinate through the shared directory, no MPI library calls).
// With `warm_start: neighbour` (the default) each case starts from the
// solution of one neighbouring case, chosen before anything runs (the nearest
// value towards the base case, one at a time; one step back along the first
// key, cartesian), and waits for it: the table then does not depend on which
// process finished first. The optimizer falls back to its homotopy when the
// neighbour's solution does not cover the case's variables (another wake
// discretization) or its warm-started solve fails; the table's warm_start
// column says which happened. A process that died on another host leaves
// its claim file behind (on this host such claims are taken over): remove
// cases/<n>/claim by hand, or a case waiting for that one waits forever.
// The first process to see every case finished writes DIR/results.csv and
// DIR/results.json (rows in case order, the same table as a serial run) and,
// for one-at-a-time sweeps, DIR/tradeoff.csv/png: E of paper B Eq. 61 against
// the base case beside the CPU time per iteration (Fig. 11).

#include <filesystem>

#include "kitewake/core/export.hpp"
#include "kitewake/params/parameter_spec.hpp"

namespace kitewake {

struct SweepOptions {
  int workers = 0;  // 0: the number of cores (divided among MPI ranks)
  std::filesystem::path executable;  // the kitewake binary to run each case with
};

// A YAML file whose top level has `vary:` is a sweep file.
// The keys of a sweep file (`kitewake describe sweep`).
KITEWAKE_API const ParameterSpec& sweep_spec();

KITEWAKE_API bool is_sweep_file(const std::filesystem::path& file);

// Validates a sweep file as `run_sweep` does before it runs anything: the file
// itself, then every case's scenario (written to a scratch directory, loaded
// and its components constructed). Returns the number of cases; throws
// InputError listing each invalid case.
KITEWAKE_API int check_sweep(const std::filesystem::path& file);

KITEWAKE_API void run_sweep(const std::filesystem::path& file, const std::filesystem::path& out_dir,
                            const SweepOptions& options);

}  // namespace kitewake
