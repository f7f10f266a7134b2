#include "ipopt_backend.hpp"

#include <coin/IpIpoptData.hpp>
#include <coin/IpTimingStatistics.hpp>

#include <fmt/format.h>

#include <dlfcn.h>

#include <algorithm>
#include <ctime>
#include <mutex>

#include <coin/IpIpoptData.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTimingStatistics.hpp>

#include "kitewake/core/error.hpp"
#include "tnlp_adapter.hpp"

namespace kitewake::solvers {

namespace {

NlpStatus map_status(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return NlpStatus::solved;
    case Ipopt::Solved_To_Acceptable_Level: return NlpStatus::solved_acceptable;
    case Ipopt::Infeasible_Problem_Detected: return NlpStatus::infeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded: return NlpStatus::iteration_limit;
    case Ipopt::User_Requested_Stop: return NlpStatus::stopped;
    case Ipopt::Invalid_Number_Detected: return NlpStatus::evaluation_error;
    default: return NlpStatus::failed;
  }
}

const char* status_text(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "unknown Ipopt status";
}

// Sets one option with the type Ipopt registered for it.
bool set_option(Ipopt::OptionsList& o, const std::string& name, const OptionValue& v) {
  return std::visit(
      [&](const auto& x) -> bool {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) return o.SetStringValue(name, x ? "yes" : "no");
        else if constexpr (std::is_same_v<T, std::int64_t>)
          return o.SetIntegerValue(name, static_cast<Ipopt::Index>(x)) ||
                 o.SetNumericValue(name, static_cast<double>(x));
        else if constexpr (std::is_same_v<T, double>) return o.SetNumericValue(name, x);
        else return o.SetStringValue(name, x);
      },
      v);
}

// Sets the thread count of the BLAS that MUMPS calls, when it is OpenBLAS
// (Debian's libblas.so.3 alternative); a reference BLAS has no threads.
void set_blas_threads(int n) {
  if (n <= 0) return;
  using SetThreads = void (*)(int);
  for (const char* lib : {"libblas.so.3", "libopenblas.so.0"}) {
    void* h = ::dlopen(lib, RTLD_LAZY | RTLD_NOLOAD);
    if (!h) continue;
    auto f = reinterpret_cast<SetThreads>(::dlsym(h, "openblas_set_num_threads"));
    ::dlclose(h);
    if (f) return f(n);
  }
}

}  // namespace

ParameterSpec IpoptBackend::parameters() {
  ParameterSpec s("Ipopt interior-point solver. Named parameters cover the usual settings; "
                  "`options` passes any other Ipopt option through verbatim.");
  s.real("tol", 1e-8, "1", "Convergence tolerance (Ipopt 'tol').").above(0);
  s.integer("max_iter", 3000, "Maximum number of iterations (Ipopt 'max_iter').").at_least(0);
  s.integer("print_level", 5, "Verbosity of Ipopt's iteration log, 0 (silent) to 12.").at_least(0).at_most(12);
  s.enumeration("hessian", {"exact", "limited_memory"}, "exact",
                "Exact Lagrangian Hessian, or Ipopt's L-BFGS approximation. Problems that provide "
                "no Hessian always use L-BFGS.");
  s.enumeration("mu_strategy", {"adaptive", "monotone"}, "adaptive",
                "Barrier update (Ipopt 'mu_strategy'). `adaptive` (Nocedal, Waechter and Waltz) chooses mu each "
                "iteration from the complementarity; on paper B's OCPs it needs about half the iterations of "
                "`monotone` (Fiacco-McCormick, Ipopt's own default): NI 98 against 217, the hybrid reference 321 "
                "against 554 (docs/performance.md).");
  s.enumeration("linear_solver", {"mumps", "ma27", "ma57", "ma77", "ma86", "ma97", "pardiso"}, "mumps",
                "Sparse symmetric indefinite solver of the KKT systems. MUMPS is the one Debian ships. The HSL "
                "solvers (ma27, ma57, ...; free for academic use, not redistributable) and Pardiso are loaded by "
                "Ipopt at run time from libhsl.so or libpardiso.so on the library path (HSL's `coinhsl` build, "
                "installed under that name); kitewake refuses them when the library cannot be loaded.");
  s.integer("mumps_permuting_scaling", 7,
            "MUMPS' permutation and scaling before the ordering (ICNTL(6), Ipopt 'mumps_permuting_scaling'). "
            "7, MUMPS' automatic choice, as Ipopt: without it (0) the reference's wake KKT factorized 1.8x slower "
            "(docs/performance.md).")
      .at_least(0)
      .at_most(7);
  s.enumeration("mumps_pivot_order", {"pord", "auto", "amd", "amf", "scotch", "qamd", "metis"}, "pord",
                "MUMPS' fill-reducing ordering of the KKT matrix (ICNTL(7), Ipopt 'mumps_pivot_order'). PORD, a "
                "nested dissection with minimum-degree leaves: on the wake OCPs its factors are up to 2.5x smaller "
                "than those of MUMPS' automatic choice (AMF or QAMD there) and Fig. 11's sweep ran 1.3x faster "
                "(docs/performance.md). PORD ends the process when a graph has no vertex separators (a small or "
                "dense KKT matrix), so for KKT systems under 100 rows or with more than 5 % of their entries "
                "nonzero `pord` means MUMPS' automatic choice. `metis` is refused: Debian's MUMPS is built without "
                "METIS and, asked for it, silently uses QAMD.");
  s.integer("mumps_scaling", 0,
            "MUMPS' scaling of the KKT matrix at each factorization (ICNTL(8), Ipopt 'mumps_scaling'; Ipopt's "
            "default 77 chooses one). 0, none: the NLP's variables and rows are scaled already, and on paper B's "
            "OCPs MUMPS' scaling made Ipopt's inertia corrections factorize 1.2-1.8x as often (whole runs 1.2-2.2x "
            "faster without it; docs/performance.md).")
      .at_least(-2)
      .at_most(77);
  s.integer("blas_threads", 1,
            "Threads of the (Open)BLAS under MUMPS. 1 makes results independent of the machine's core count: a "
            "threaded BLAS sums in another order, and on the non-convex wake problems that can change the local "
            "optimum found. 0 leaves the BLAS's default (all cores; about 13 % faster per iteration on the "
            "reference case on 2 cores).")
      .at_least(0);
  s.options("options", "Further Ipopt options, e.g. {mu_init: 1e-2, warm_start_init_point: yes}.");
  return s;
}

namespace {

// MUMPS' number for an ordering (ICNTL(7) in its user guide).
std::int64_t mumps_ordering_code(const std::string& name) {
  if (name == "amd") return 0;
  if (name == "amf") return 2;
  if (name == "scotch") return 3;
  if (name == "pord") return 4;
  if (name == "metis") return 5;
  if (name == "qamd") return 6;
  return 7;  // auto
}

// PORD (MUMPS 5.5) calls exit() instead of returning an error when its
// multisector has more stages than the graph has vertices, which happens on
// graphs without vertex separators: a tiny or dense KKT matrix (Ipopt's
// augmented system: variables and constraints, the Jacobian, the Hessian's
// lower triangle and the diagonal). Those get MUMPS' automatic choice.
bool pord_can_order(const NlpProblem& problem, bool exact_hessian) {
  const double n = problem.num_variables() + problem.num_constraints();
  const double entries = n + static_cast<double>(problem.jacobian_pattern().nnz()) +
                         (exact_hessian ? static_cast<double>(problem.hessian_pattern().nnz()) : 0.0);
  return n >= 100 && entries <= 0.05 * n * (n + 1) / 2;
}

// Ipopt loads the HSL solvers and Pardiso with dlopen when a solve starts
// and fails there with a bare message; asked for one, check it loads now.
void require_loadable_solver(const std::string& solver) {
  const char* library = solver == "pardiso" ? "libpardiso.so" : "libhsl.so";
  void* h = ::dlopen(library, RTLD_NOW | RTLD_LOCAL);
  if (h) {
    ::dlclose(h);
    return;
  }
  const char* why = ::dlerror();
  throw InputError(fmt::format(
      "linear_solver: {} needs {}, which cannot be loaded ({}). {} Debian's Ipopt ships MUMPS only: "
      "linear_solver: mumps (the default).",
      solver, library, why ? why : "not found",
      solver == "pardiso" ? "Install Pardiso's library under that name on the library path."
                          : "HSL's solvers (free for academic use) come from https://www.hsl.rl.ac.uk/ipopt/: build "
                            "coinhsl and install libcoinhsl.so as libhsl.so on the library path."));
}

}  // namespace

IpoptBackend::IpoptBackend(const Parameters& p)
    : exact_hessian_(p.get_string("hessian") == "exact"), blas_threads_(static_cast<int>(p.get_int("blas_threads"))) {
  options_ = {{"tol", p.get_real("tol")},
              {"max_iter", p.get_int("max_iter")},
              {"print_level", p.get_int("print_level")},
              {"linear_solver", p.get_string("linear_solver")},
              {"mu_strategy", p.get_string("mu_strategy")},
              {"sb", std::string("yes")}};  // no banner
  const std::string solver = p.get_string("linear_solver");
  pord_ = solver == "mumps" && p.get_string("mumps_pivot_order") == "pord";
  if (solver == "mumps") {
    if (p.get_string("mumps_pivot_order") == "metis")
      throw InputError("mumps_pivot_order: metis: Debian's MUMPS is built without METIS (asked for it, MUMPS "
                       "silently orders with QAMD instead); use pord (the default), scotch, amf, amd, qamd or auto");
    options_.emplace_back("mumps_permuting_scaling", p.get_int("mumps_permuting_scaling"));
    options_.emplace_back("mumps_scaling", p.get_int("mumps_scaling"));
    options_.emplace_back("mumps_pivot_order", mumps_ordering_code(p.get_string("mumps_pivot_order")));
  } else {
    require_loadable_solver(solver);
  }
  for (const auto& option : p.get_options("options")) {
    // Not a structured binding: clang before 16 lets no lambda capture one.
    const std::string& name = option.first;
    const auto& value = option.second;
    const bool named = std::any_of(options_.begin(), options_.end(), [&](auto& o) { return o.first == name; });
    if (named && name != "sb")
      throw InputError(fmt::format("options.{}: set it as the parameter '{}' instead", name, name));
    if (name == "hessian_approximation")
      throw InputError("options.hessian_approximation: use the parameter 'hessian'");
    options_.emplace_back(name, value);
  }
  application(exact_hessian_, false);  // reject bad options now, before any solve
}

Ipopt::SmartPtr<Ipopt::IpoptApplication> IpoptBackend::application(bool exact_hessian, bool warm) const {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto& o = *app->Options();
  for (const auto& [name, value] : options_)
    if (!set_option(o, name, value))
      throw InputError(fmt::format("ipopt: option '{}' = {} is rejected by Ipopt (unknown name, "
                                   "wrong type or out of range)", name, to_string(value)));
  o.SetStringValue("hessian_approximation", exact_hessian ? "exact" : "limited-memory");
  if (warm) o.SetStringValue("warm_start_init_point", "yes");
  return app;
}

NlpResult IpoptBackend::solve(NlpProblem& problem, const NlpWarmStart* warm) const {
  const bool exact = exact_hessian_ && problem.has_hessian();
  auto app = application(exact, warm != nullptr);
  if (pord_ && !pord_can_order(problem, exact)) app->Options()->SetIntegerValue("mumps_pivot_order", 7);
  if (warm && warm->barrier > 0) {
    auto& o = *app->Options();
    o.SetNumericValue("mu_init", warm->barrier);
    if (warm->bound_push > 0) {
      o.SetNumericValue("warm_start_bound_push", warm->bound_push);
      o.SetNumericValue("warm_start_slack_bound_push", warm->bound_push);
      o.SetNumericValue("warm_start_mult_bound_push", warm->bound_push);
    }
  }
  // Debian's sequential MUMPS keeps state per process (its load balancing):
  // two solves at once in one process corrupt each other (seen from two
  // Python threads: "PB allocation in DMUMPS_LOAD_INIT", then a crash). So
  // the solves of one process take turns; what runs around them (building
  // the NLP, the outputs, another backend's solves) still runs in parallel.
  static std::mutex one_solve_at_a_time;
  const std::lock_guard<std::mutex> turn(one_solve_at_a_time);
  set_blas_threads(blas_threads_);
  const std::clock_t c0 = std::clock();
  Ipopt::ApplicationReturnStatus init = app->Initialize();
  if (init != Ipopt::Solve_Succeeded)
    throw InputError(fmt::format("ipopt: initialization failed ({})", status_text(init)));
  Ipopt::SmartPtr<TnlpAdapter> tnlp = new TnlpAdapter(problem, warm, exact);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
  if (tnlp->error()) std::rethrow_exception(tnlp->error());  // after Ipopt has returned

  NlpResult r = std::move(tnlp->result());
  r.cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  r.status = map_status(status);
  if (tnlp->evaluation_failed() && !converged(r.status)) r.status = NlpStatus::evaluation_error;
  r.solver_status = status_text(status);
  // Ipopt 3.11 has no statistics when it stopped before iterating (e.g. -12).
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> st = app->Statistics(); IsValid(st)) {
    r.iterations = st->IterationCount();
    r.cpu_seconds = st->TotalCPUTime();
  }
  // The primal-dual system solver's timer covers MUMPS' factorizations
  // (which Ipopt does not time separately for MUMPS) and back-solves.
  if (Ipopt::SmartPtr<Ipopt::IpoptData> data = app->IpoptDataObject(); IsValid(data))
    r.linear_solver_seconds = data->TimingStats().PDSystemSolverTotal().TotalWallclockTime();
  if (!tnlp->finalized()) {
    double f = 0;
    if (problem.objective(r.x, f)) r.objective = f;
  }
  return r;
}

}  // namespace kitewake::solvers
