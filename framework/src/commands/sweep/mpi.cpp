#include "mpi.hpp"

#include <cstdlib>

#include "kitewake/core/error.hpp"

#if KITEWAKE_WITH_MPI
#include <mpi.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <chrono>
#include <cstdint>
#include <algorithm>
#include <deque>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "kitewake/core/atomic_file.hpp"
#endif

namespace fs = std::filesystem;

namespace kitewake {

bool started_by_mpi_launcher() {
  // Open MPI's mpirun, and PMI/PMIx (Slurm's srun, MPICH's hydra).
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

#if !KITEWAKE_WITH_MPI

MpiSession::MpiSession() {
  throw RunError(
      "sweep: started by an MPI launcher, but this kitewake was built without MPI (install libopenmpi-dev and "
      "rebuild, or run `kitewake sweep` without mpirun: it then uses local worker processes)");
}
MpiSession::~MpiSession() = default;
void schedule_mpi_cases(MpiSession&, const SweepContext&, double) {}
void release_mpi_workers(MpiSession&) {}
void serve_mpi_cases(MpiSession&, const fs::path&) {}

#else

namespace {

enum Tag : int { kReady = 1, kAssign = 2, kStop = 3, kResult = 4, kHeartbeat = 5 };
constexpr auto kPoll = std::chrono::milliseconds(20);  // waiting without spinning a core
constexpr double kHeartbeatSeconds = 2.0;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void send(int to, int tag, const std::vector<std::uint8_t>& bytes = {}) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

// A message from `from` (or any rank) with any tag, if one is there.
bool poll(int from, MPI_Status& st) {
  int flag = 0;
  MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
  return flag != 0;
}

std::vector<std::uint8_t> receive(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_BYTE, &n);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(n));
  MPI_Recv(bytes.data(), n, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

std::vector<std::uint8_t> file_bytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every file of a case's run (its outputs and log), by path relative to its directory.
nlohmann::json run_files(const fs::path& dir) {
  nlohmann::json files = nlohmann::json::object();
  if (fs::exists(dir / "log.txt")) files["log.txt"] = nlohmann::json::binary(file_bytes(dir / "log.txt"));
  if (fs::exists(dir / "out"))
    for (const auto& e : fs::recursive_directory_iterator(dir / "out"))
      if (e.is_regular_file())
        files[fs::relative(e.path(), dir).string()] = nlohmann::json::binary(file_bytes(e.path()));
  return files;
}

// Rank 0's side of a worker's result: its files in the case's directory.
void write_run_files(const fs::path& dir, const nlohmann::json& files) {
  fs::remove_all(dir / "out");
  for (const auto& [name, bytes] : files.items()) {
    const fs::path f = dir / name;
    fs::create_directories(f.parent_path());
    const auto& b = bytes.get_binary();
    write_file_atomically(f, std::string(b.begin(), b.end()));
  }
}

}  // namespace

MpiSession::MpiSession() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  // The ranks on this host, from MPI: the cores are shared among its workers.
  MPI_Comm host;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &host);
  int host_size = 1, has_rank0 = rank_ == 0 ? 1 : 0, rank0_here = 0;
  MPI_Comm_size(host, &host_size);
  MPI_Allreduce(&has_rank0, &rank0_here, 1, MPI_INT, MPI_MAX, host);
  MPI_Comm_free(&host);
  host_workers_ = std::max(1, host_size - (size_ > 1 ? rank0_here : 0));
}

MpiSession::~MpiSession() {
  if (!abandoned_) MPI_Finalize();
}

void release_mpi_workers(MpiSession& mpi) {
  for (int r = 1; r < mpi.size(); ++r) send(r, kStop);
}

namespace {
// Rank 0's side of an MPI sweep: the ready cases in a queue, the worker ranks
// idle, busy (with their case, its start and their last heartbeat) or lost.
class MpiScheduler {
 public:
  MpiScheduler(MpiSession& mpi, const SweepContext& ctx, double rank_timeout)
      : mpi_(mpi), ctx_(ctx), cases_(*ctx.cases), timeout_(rank_timeout), done_(count_finished(ctx.out, cases_)) {}
  void run();

 private:
  struct Busy {
    const Case* c;
    Clock::time_point t0, heard;
  };
  bool queued_or_running(int i) const;
  void refill(int first);
  void requeue_or_give_up(const Case& c, const std::string& why);
  void assign_idle_ranks();
  void drop_silent_ranks();
  void on_message(const MPI_Status& st);
  void on_result(int from, const std::vector<std::uint8_t>& bytes);
  void stop_workers();

  MpiSession& mpi_;
  const SweepContext& ctx_;
  const std::vector<Case>& cases_;
  double timeout_;
  std::size_t done_;
  std::map<int, Busy> busy_;  // by rank
  std::set<int> idle_, lost_, requeued_;
  std::deque<int> queue_;  // ready cases
};

bool MpiScheduler::queued_or_running(int i) const {
  if (std::find(queue_.begin(), queue_.end(), i) != queue_.end()) return true;
  for (const auto& [r, b] : busy_)
    if (b.c->index == i) return true;
  return false;
}

// Ready: unfinished, its neighbour finished. `first`: the cases a finished
// one unblocks go to the front.
void MpiScheduler::refill(int first) {
  for (const auto& c : cases_) {
    if (finished(ctx_.out, c) || queued_or_running(c.index)) continue;
    if (c.parent >= 0 && !finished(ctx_.out, cases_[static_cast<std::size_t>(c.parent)])) continue;
    if (c.parent == first) queue_.push_front(c.index);
    else queue_.push_back(c.index);
  }
}

// A case whose process or rank died runs once more; a second death ends it.
void MpiScheduler::requeue_or_give_up(const Case& c, const std::string& why) {
  if (requeued_.insert(c.index).second) {
    fmt::print("case {} ({}): {}; re-queued\n", c.index, c.label, why);
    queue_.push_front(c.index);
  } else {
    fmt::print("case {} ({}): {} again; not re-queued\n", c.index, c.label, why);
    record(ctx_.out, c, -1, 0.0);
    ++done_;
  }
  std::fflush(stdout);
}

void MpiScheduler::assign_idle_ranks() {
  while (!idle_.empty() && !queue_.empty()) {
    const int r = *idle_.begin();
    const Case& c = cases_[static_cast<std::size_t>(queue_.front())];
    queue_.pop_front();
    idle_.erase(r);
    const CaseLaunch launch = prepare_case(ctx_, c);
    nlohmann::json a{{"case", c.index}, {"scenario", launch.scenario_yaml}};
    if (launch.warm_solution) a["warm_solution"] = *launch.warm_solution;
    send(r, kAssign, nlohmann::json::to_cbor(a));
    busy_[r] = {&c, Clock::now(), Clock::now()};
  }
}

// A busy rank silent for the timeout: its host or process is gone; its case
// runs again elsewhere.
void MpiScheduler::drop_silent_ranks() {
  for (auto it = busy_.begin(); it != busy_.end();) {
    if (since(it->second.heard) <= timeout_) {
      ++it;
      continue;
    }
    const int r = it->first;
    const Case& c = *it->second.c;
    lost_.insert(r);
    mpi_.abandon();
    it = busy_.erase(it);
    requeue_or_give_up(c, fmt::format("rank {} silent for {:.0f} s (lost)", r, timeout_));
  }
}

void MpiScheduler::on_message(const MPI_Status& st) {
  const int from = st.MPI_SOURCE;
  const auto bytes = receive(st);
  if (lost_.count(from)) return;  // a rank given up on: its word no longer counts
  if (st.MPI_TAG == kReady) idle_.insert(from);
  else if (st.MPI_TAG == kHeartbeat) {
    if (busy_.count(from)) busy_[from].heard = Clock::now();
  } else if (st.MPI_TAG == kResult) on_result(from, bytes);
}

void MpiScheduler::on_result(int from, const std::vector<std::uint8_t>& bytes) {
  const auto r = nlohmann::json::from_cbor(bytes);
  const Case& c = *busy_.at(from).c;
  const double wall = since(busy_.at(from).t0);
  busy_.erase(from);
  idle_.insert(from);
  const int code = r["exit_code"].get<int>();
  if (code >= 128) {  // its process was killed (a signal), not a failed solve
    requeue_or_give_up(c, fmt::format("its process on rank {} was killed (signal {})", from, code - 128));
    return;
  }
  write_run_files(case_dir(ctx_.out, c), r["files"]);
  record(ctx_.out, c, code, wall);
  report_finished(ctx_.out, c, ++done_, cases_.size(), wall, fmt::format("on rank {} ({})", from, r.value("host", "?")));
  refill(c.index);
}

// With a rank lost, MPI_Finalize would wait for it: every rank skips it
// (the stop message says so).
void MpiScheduler::stop_workers() {
  const std::vector<std::uint8_t> stop{static_cast<std::uint8_t>(lost_.empty() ? 0 : 1)};
  for (int r = 1; r < mpi_.size(); ++r)
    if (!lost_.count(r)) send(r, kStop, stop);
}

void MpiScheduler::run() {
  refill(-1);
  while (done_ < cases_.size()) {
    assign_idle_ranks();
    if (busy_.empty() && queue_.empty() && done_ < cases_.size())
      throw RunError("sweep: cases wait for neighbours that cannot run");
    if (static_cast<int>(lost_.size()) == mpi_.size() - 1)
      throw RunError("sweep: every worker rank is lost; rerun the same command to compute what is missing");
    MPI_Status st;
    if (poll(MPI_ANY_SOURCE, st)) {
      on_message(st);
      continue;
    }
    std::this_thread::sleep_for(kPoll);
    drop_silent_ranks();
  }
  stop_workers();
}
}  // namespace

void schedule_mpi_cases(MpiSession& mpi, const SweepContext& ctx, double rank_timeout) {
  MpiScheduler(mpi, ctx, rank_timeout).run();
}

void serve_mpi_cases(MpiSession& mpi, const fs::path& exe) {
  const fs::path scratch = fs::temp_directory_path() / fmt::format("kitewake-sweep-rank{}-{}", mpi.rank(), ::getpid());
  char host_name[256] = {};
  gethostname(host_name, sizeof host_name - 1);
  // A rank the launcher bound to some cores uses those; an unbound one its
  // share of the host's.
  const int host = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int usable = usable_cores();
  const int threads = usable < host ? usable : std::max(1, host / mpi.host_workers());
  send(0, kReady);
  while (true) {
    MPI_Status st;
    while (!poll(0, st)) std::this_thread::sleep_for(kPoll);
    const auto bytes = receive(st);
    if (st.MPI_TAG == kStop) {
      if (!bytes.empty() && bytes[0] == 1) mpi.abandon();
      break;
    }
    const auto a = nlohmann::json::from_cbor(bytes);
    const fs::path dir = scratch / fmt::format("{:03d}", a["case"].get<int>());
    fs::remove_all(dir);
    CaseLaunch launch;
    launch.scenario_yaml = a["scenario"].get<std::string>();
    if (a.contains("warm_solution")) launch.warm_solution = a["warm_solution"].get<std::string>();
    write_launch(dir, launch);
    const pid_t pid = start_case_process(exe, dir, threads);
    int status = 0;
    auto beat = Clock::now();
    while (::waitpid(pid, &status, WNOHANG) == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (since(beat) >= kHeartbeatSeconds) send(0, kHeartbeat), beat = Clock::now();
    }
    const nlohmann::json r{{"exit_code", exit_code_of(status)}, {"host", host_name}, {"files", run_files(dir)}};
    send(0, kResult, nlohmann::json::to_cbor(r));
    fs::remove_all(dir);
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
}

#endif

}  // namespace kitewake
