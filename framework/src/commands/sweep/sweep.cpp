#include "kitewake/commands/sweep.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <thread>
#include <vector>

#include "kitewake/commands/command_table.hpp"
#include "kitewake/commands/optimize.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/io/input_file.hpp"
#include "kitewake/core/atomic_file.hpp"
#include "../optimize/sensitivities.hpp"
#include "case.hpp"
#include "local.hpp"
#include "mpi.hpp"
#include "plan.hpp"
#include "tables.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {

// Writes each case's scenario to DIR/cases/<n>/scenario.yaml (unless there)
// and loads it and constructs its components; throws one InputError naming
// every invalid case.
void validate_cases(const fs::path& file, const SweepFile& s, const std::vector<Case>& cases, const fs::path& out) {
  fs::create_directories(out / "cases");
  const Scenario base = load_scenario(s.base);
  std::vector<std::string> errors;
  int invalid = 0;
  for (const auto& c : cases) {
    const fs::path d = case_dir(out, c);
    fs::create_directories(d);
    if (!fs::exists(d / "scenario.yaml")) write_file_atomically(d / "scenario.yaml", case_yaml(base, c));
    try {
      check_scenario(load_scenario(d / "scenario.yaml"));
    } catch (const InputError& e) {
      // Each line of the case's errors under the sweep file's name.
      ++invalid;
      const std::string what = e.what();
      for (std::size_t start = 0; start < what.size();) {
        const std::size_t end = std::min(what.find('\n', start), what.size());
        errors.push_back(fmt::format("{}: case {} ({}): {}", file.string(), c.index, c.label,
                                     what.substr(start, end - start)));
        start = end + 1;
      }
    }
  }
  if (!errors.empty()) {
    std::string m = file.string() + ": " + std::to_string(invalid) + " case(s) are not valid scenarios";
    for (const auto& e : errors) m += "\n" + e;
    throw InputError(m);
  }
}

// The varied keys that are settings the components carry as parameters:
// each case computes its optimum's tangents along them, and a neighbour one
// step away along such a key starts from the solution plus the first-order
// step (a tangent predictor).
std::vector<std::string> tangent_keys_of(const Scenario& base, const SweepFile& s) {
  std::vector<std::string> keys;
  if (!s.tangent() || !base.has("dynamics")) return keys;
  const auto model = base.registry->create_as<KiteDynamics>(base.root.get_component("dynamics"),
                                                            ComponentKind::dynamics, "kite dynamics");
  std::shared_ptr<const WakeModel> wake;
  const auto& section = base.root.get_component("optimize");
  if (base.has("wake") && section.parameters && read_optimize_settings(*section.parameters).ocp.induction)
    wake = base.registry->create_as<WakeModel>(base.root.get_component("wake"), ComponentKind::wake, "wake model");
  for (const auto& name : carried_setting_names(*model, wake.get()))
    for (const auto& [k, vals] : s.vary)
      if (k == name) keys.push_back(k);
  return keys;
}

}  // namespace

bool is_sweep_file(const fs::path& file) {
  try {
    const YAML::Node root = YAML::Load(read_input_file(file));
    return root.IsMap() && root["vary"];
  } catch (const std::exception&) {
    return false;  // not readable: the scenario loader reports why
  }
}

int check_sweep(const fs::path& file) {
  const SweepFile s = read_sweep(file);
  std::vector<Case> cases = make_cases(s);
  const fs::path scratch = fs::temp_directory_path() / fmt::format("kitewake_check_{}", ::getpid());
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{scratch};
  validate_cases(file, s, cases, scratch);
  return static_cast<int>(cases.size());
}

bool run_sweep(const fs::path& file, const fs::path& out, const SweepOptions& opt) {
  // Under an MPI launcher the ranks other than 0 only compute: they read
  // nothing but what rank 0 sends (their hosts need not see its files).
  std::unique_ptr<MpiSession> mpi;
  if (started_by_mpi_launcher()) mpi = std::make_unique<MpiSession>();
  if (mpi && mpi->rank() > 0) {
    serve_mpi_cases(*mpi, opt.executable);
    return false;
  }
  const bool ranks = mpi && mpi->size() > 1;
  SweepFile s;
  std::vector<Case> cases;
  std::unique_ptr<Scenario> base;
  try {
    prepare_output_directory(out);
    s = read_sweep(file);
    cases = make_cases(s);
    assign_neighbours(cases, s);
    // Validate every case's scenario before running any (bad keys: exit 2 now).
    validate_cases(file, s, cases, out);
    base = std::make_unique<Scenario>(load_scenario(s.base));
  } catch (...) {
    if (ranks) release_mpi_workers(*mpi);
    throw;
  }
  const SweepContext ctx{base.get(), &cases, out, tangent_keys_of(*base, s)};
  const std::size_t done = count_finished(out, cases);
  const int cores = usable_cores();
  if (ranks) {
    fmt::print("sweep {}: {} cases, {} finished before; {} MPI ranks (rank 0 schedules, {} compute)\n", file.string(),
               cases.size(), done, mpi->size(), mpi->size() - 1);
    std::fflush(stdout);
    schedule_mpi_cases(*mpi, ctx, s.rank_timeout);
  } else {
    const int workers = opt.workers > 0 ? opt.workers : s.workers > 0 ? s.workers : cores;
    fmt::print("sweep {}: {} cases, {} finished before; {} worker(s), {} thread(s) each (more when fewer cases can "
               "run)\n",
               file.string(), cases.size(), done, workers, std::max(1, cores / workers));
    std::fflush(stdout);
    run_local_cases(ctx, workers, cores, opt.executable);
  }
  write_tables(out, s, cases);
  fmt::print("sweep {}: all {} cases finished; wrote {}\n", file.string(), cases.size(), (out / "results.csv").string());
  std::size_t failed = 0;
  for (const auto& c : cases)
    if (read_json(case_dir(out, c) / "result.json").value("status", "") != "solved") ++failed;
  if (failed > 0) throw RunError(fmt::format("sweep: {} of {} cases did not solve (see results.csv)", failed, cases.size()));
  return true;
}

}  // namespace kitewake
