#pragma once
// `kitewake sweep FILE.yaml --out DIR`: many runs of `kitewake optimize` on
// variations of one scenario file (paper B Sect. 6.2, Fig. 11; power curves).
//
// The sweep file names a base scenario and the keys to vary, as lists or
// ranges, one at a time from the base, as a cartesian product or paired. Every
// case gets DIR/cases/<n>/ with its scenario, the optimizer's log and outputs,
// and a result.json written atomically when the case ends. A case with a
// result is finished and never run again, so the same command resumes an
// interrupted sweep (with any number of workers or ranks).
//
// One process owns DIR. Alone, it runs the cases as local worker processes
// (default: one per core; src/commands/sweep/local.cpp). Under an MPI
// launcher (`mpirun -np N` or `srun -n N`), rank 0 owns DIR and hands the
// cases to ranks 1 .. N-1, which run them in a local scratch directory and
// send back every file of the run (src/commands/sweep/mpi.cpp): no shared
// filesystem, and a case whose process is killed, or whose rank goes silent
// (`rank_timeout`), is reported and re-queued once.
//
// With `warm_start: neighbour` (the default) each case starts from the
// solution of one neighbouring case, chosen before anything runs (the nearest
// value towards the base case, one at a time; one step back along the first
// key, cartesian), and waits for it: the table then does not depend on which
// worker finished first. The optimizer falls back to its homotopy when the
// neighbour's solution does not cover the case's variables (another wake
// discretization) or its warm-started solve fails; the table's warm_start
// column says which happened. When every case is finished the owner writes
// DIR/results.csv and DIR/results.json (rows in case order, the same table
// for any scheduler) and, with a base case, DIR/tradeoff.png: E of paper B
// Eq. 61 against the base case beside the CPU time per iteration (Fig. 11).

#include <filesystem>

#include "kitewake/core/export.hpp"
#include "kitewake/params/parameter_spec.hpp"

namespace kitewake {

struct SweepOptions {
  int workers = 0;  // local worker processes; 0: the number of cores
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

// Runs the sweep; false on an MPI worker rank, which wrote nothing (rank 0
// or a process alone prepares out_dir and writes everything there).
KITEWAKE_API bool run_sweep(const std::filesystem::path& file, const std::filesystem::path& out_dir,
                            const SweepOptions& options);

}  // namespace kitewake
