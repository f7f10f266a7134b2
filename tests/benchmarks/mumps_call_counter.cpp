// Counts and times the calls Ipopt makes into MUMPS, by job (analysis,
// factorization, solve), for tests/benchmarks/whole_runs.sh: preloaded, it
// stands in for MUMPS' C entry point and forwards to the real one. How many
// factorizations an iteration takes (Ipopt's inertia corrections) and what
// each costs are the figures the linear-solver settings are judged by
// (docs/performance.md). Written at exit to $MUMPS_CALLS_OUT (default stderr);
// with $MUMPS_CALLS_TRACE, one line per factorization there as it happens
// (order, seconds, flops, factor entries, delayed pivots, negative pivots,
// the pivot threshold Ipopt asked for).
#include <dlfcn.h>
#include <dmumps_c.h>
#include <link.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

using Entry = void (*)(DMUMPS_STRUC_C*);

// Ipopt's plugin loads MUMPS into a local scope, out of RTLD_NEXT's reach:
// find the loaded library whose name says it is MUMPS' double precision.
int find_dmumps(dl_phdr_info* info, size_t, void* out) {
  if (info->dlpi_name && std::strstr(info->dlpi_name, "libdmumps")) {
    *static_cast<std::string*>(out) = info->dlpi_name;
    return 1;
  }
  return 0;
}

Entry real_entry() {
  static Entry real = nullptr;
  if (real) return real;
  std::string path;
  dl_iterate_phdr(find_dmumps, &path);
  void* h = path.empty() ? nullptr : dlopen(path.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (h) real = reinterpret_cast<Entry>(dlsym(h, "dmumps_c"));
  if (!real) {
    std::fprintf(stderr, "mumps_call_counter: MUMPS' dmumps_c not found among the loaded libraries\n");
    std::abort();
  }
  return real;
}

struct Tally {
  long calls[4] = {};
  double seconds[4] = {};
  // Of the last factorization (MUMPS' INFOG/RINFOG, 1-based in its manual):
  // the matrix's order and entries, the ordering it used (INFOG(7)), the
  // entries of its factors (INFOG(29)) and its floating-point operations
  // (RINFOG(3)), summed over all factorizations too.
  long order = 0, entries = 0, ordering = -1, factor_entries = 0;
  double flops = 0.0, flops_sum = 0.0;
  ~Tally() {
    // The preload reaches every process of the run (the timer, the plotting
    // interpreter); only the one that called MUMPS writes.
    if (calls[0] + calls[1] + calls[2] + calls[3] == 0) return;
    const char* file = std::getenv("MUMPS_CALLS_OUT");
    std::FILE* f = file ? std::fopen(file, "w") : stderr;
    if (!f) return;
    const char* names[4] = {"other", "analysis", "factorization", "solve"};
    for (int k = 0; k < 4; ++k) std::fprintf(f, "%s %ld %.6f\n", names[k], calls[k], seconds[k]);
    std::fprintf(f, "last_factorization order %ld entries %ld ordering %ld factor_entries %ld flops %.4g\n", order,
                 entries, ordering, factor_entries, flops);
    std::fprintf(f, "flops_all_factorizations %.4g\n", flops_sum);
    if (f != stderr) std::fclose(f);
  }
} tally;

}  // namespace

// Exported whatever the build's default visibility: it must interpose.
extern "C" __attribute__((visibility("default"))) void dmumps_c(DMUMPS_STRUC_C* id) {
  const int job = id->job;
  const int k = job >= 1 && job <= 3 ? job : 0;
  const auto t0 = std::chrono::steady_clock::now();
  real_entry()(id);
  tally.seconds[k] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++tally.calls[k];
  if (k == 2) {
    tally.order = id->n;
    tally.entries = id->nnz > 0 ? static_cast<long>(id->nnz) : id->nz;
    tally.ordering = id->infog[6];
    tally.factor_entries = id->infog[28];
    tally.flops = id->rinfog[2];
    tally.flops_sum += id->rinfog[2];
    static std::FILE* trace = std::getenv("MUMPS_CALLS_TRACE") ? std::fopen(std::getenv("MUMPS_CALLS_TRACE"), "w") : nullptr;
    if (trace) {
      std::fprintf(trace, "%d %.6f %.4g %ld %d %d %.3g\n", static_cast<int>(id->n),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), id->rinfog[2],
                   static_cast<long>(id->infog[28]), static_cast<int>(id->infog[12]), static_cast<int>(id->infog[11]),
                   id->cntl[0]);
      std::fflush(trace);
    }
  }
}
