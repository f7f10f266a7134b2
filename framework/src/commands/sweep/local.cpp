#include "local.hpp"

#include <sys/wait.h>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <set>

#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"

namespace fs = std::filesystem;

namespace kitewake {

void run_local_cases(const SweepContext& ctx, int workers, int cores, const fs::path& exe) {
  const auto& cases = *ctx.cases;
  const fs::path& out = ctx.out;
  std::size_t done = count_finished(out, cases);
  struct Running {
    const Case* c;
    std::chrono::steady_clock::time_point t0;
    int threads;
  };
  std::map<pid_t, Running> running;
  std::set<int> started;
  auto start = [&](const Case& c, int threads) {
    const fs::path d = case_dir(out, c);
    write_launch(d, prepare_case(ctx, c));
    running[start_case_process(exe, d, threads)] = {&c, std::chrono::steady_clock::now(), threads};
    started.insert(c.index);
  };
  auto wait_one = [&] {
    int st = 0;
    const pid_t pid = ::waitpid(-1, &st, 0);
    if (pid <= 0) return;
    const auto it = running.find(pid);
    if (it == running.end()) return;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.t0).count();
    record(out, *it->second.c, exit_code_of(st), wall);
    report_finished(out, *it->second.c, ++done, cases.size(), wall);
    running.erase(it);
  };
  // A case can start once its neighbour has finished.
  auto ready = [&](const Case& c) {
    return !finished(out, c) && !started.count(c.index) &&
           (c.parent < 0 || finished(out, cases[static_cast<std::size_t>(c.parent)]));
  };
  while (true) {
    bool waiting = false;
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const Case& c = cases[k];
      if (finished(out, c) || started.count(c.index)) continue;
      if (!ready(c)) {
        waiting = true;
        continue;
      }
      while (static_cast<int>(running.size()) >= workers) wait_one();
      // The cores not in use, shared among the cases that can start now.
      int used = 0, can_start = 0;
      for (const auto& [pid, r] : running) used += r.threads;
      for (std::size_t j = k; j < cases.size(); ++j) can_start += ready(cases[j]);
      can_start = std::min(std::max(1, can_start), workers - static_cast<int>(running.size()));
      start(c, std::max(1, (cores - used) / std::max(1, can_start)));
    }
    if (running.empty()) {
      if (waiting) throw RunError("sweep: cases wait for neighbours that cannot run");
      break;
    }
    wait_one();
  }
}

}  // namespace kitewake
