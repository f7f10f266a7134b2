#pragma once
// One case of a sweep, as both schedulers run it (local.cpp: local
// worker processes; mpi.cpp: MPI ranks): its directory and result,
// what it is started with (its scenario and the warm start from its
// neighbour), and the `kitewake optimize` process that computes it. Private
// to the commands.

#include <sys/types.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "kitewake/config/scenario.hpp"
#include "plan.hpp"

namespace kitewake {

std::filesystem::path case_dir(const std::filesystem::path& out, const Case& c);
// A case with a result.json is finished (solved or not) and never run again.
bool finished(const std::filesystem::path& out, const Case& c);
// A JSON file, or null if it is missing or not JSON.
nlohmann::json read_json(const std::filesystem::path& f);

// The base scenario with the case's changes, relative paths made absolute,
// the warm start `warm` (relative to the case's scenario file) if given, and
// the settings whose tangents the case's neighbours start from.
std::string case_yaml(const Scenario& base, const Case& c, const std::string& warm = {},
                      const std::vector<std::string>& tangents = {});

// What every case is prepared from.
struct SweepContext {
  const Scenario* base = nullptr;
  const std::vector<Case>* cases = nullptr;
  std::filesystem::path out;              // the output directory (the scheduler's)
  std::vector<std::string> tangent_keys;  // varied settings carried as parameters
};

// What a case is started with: its scenario and, if its neighbour solved,
// that solution (plus the tangent step where it applies) as
// warm_solution.json beside the scenario.
struct CaseLaunch {
  std::string scenario_yaml;
  std::optional<std::string> warm_solution;
  std::string predictor;  // says how the tangent predictor was used; empty if not
};
inline constexpr const char* kWarmSolutionFile = "warm_solution.json";
// Prepares the launch on the owner of the output directory, and keeps its
// predictor note in the case's directory (for result.json).
CaseLaunch prepare_case(const SweepContext& ctx, const Case& c);
std::size_t count_finished(const std::filesystem::path& out, const std::vector<Case>& cases);
// The console line of a finished case: "[k/n] case i (label): status in t s" and `where`.
void report_finished(const std::filesystem::path& out, const Case& c, std::size_t done, std::size_t total, double wall,
                     const std::string& where = {});
// Writes the launch into `dir` (scenario.yaml, warm_solution.json).
void write_launch(const std::filesystem::path& dir, const CaseLaunch& launch);

// Starts `EXE optimize dir/scenario.yaml --out dir/out` with `threads`
// OpenMP threads and its output in dir/log.txt; the child dies with its
// parent. Returns its pid.
pid_t start_case_process(const std::filesystem::path& exe, const std::filesystem::path& dir, int threads);
// The exit code of a waited child (128 + the signal if it was killed).
int exit_code_of(int wait_status);
// The cores this process may run on (its affinity mask: a launcher that
// binds a rank to cores, or a batch system's cgroup, gives fewer than the
// host has), which its cases share.
int usable_cores();

// Writes result.json of a finished case in `out` (its exit code, status,
// warm start and predictor), from the files of its run already there.
void record(const std::filesystem::path& out, const Case& c, int code, double wall);

}  // namespace kitewake
