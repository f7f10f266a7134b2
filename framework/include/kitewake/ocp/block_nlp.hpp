#pragma once
// An NLP assembled from small templated blocks (Ceres' pattern): each block is
// a function  out = b(in)  of a few NLP variables, written once as a template
// over the closed scalar set. The assembler gathers a block's inputs, adds its
// outputs into constraint rows (or the objective), and gets exact derivatives
// per block: the Jacobian by Dual1 passes over the block's active inputs in
// chunks of 16, the Hessian of the Lagrangian by Dual2 passes over the chunk
// pairs of its nonlinear inputs. Sparsity is found once per block type by
// evaluating the exact derivatives at random points near the initial guess,
// so a block never declares its own pattern and cannot get it wrong.
//
// Variables and constraint rows carry a scale: the solver sees x / scale and
// g / scale; blocks always see SI values.

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "kitewake/core/scalar.hpp"
#include "kitewake/interfaces/nlp_backend.hpp"

namespace kitewake {

class KITEWAKE_API NlpBlock {
 public:
  virtual ~NlpBlock();
  virtual int num_inputs() const = 0;
  virtual int num_outputs() const = 0;
#define KITEWAKE_BLOCK_VIRTUAL(S) virtual void evaluate(std::span<const S> in, std::span<S> out) const = 0;
  KITEWAKE_FOR_EACH_SCALAR(KITEWAKE_BLOCK_VIRTUAL)
#undef KITEWAKE_BLOCK_VIRTUAL
};

// Derive and write  template <class S> void eval(std::span<const S>, std::span<S>) const.
template <class Derived>
class NlpBlockT : public NlpBlock {
 public:
#define KITEWAKE_BLOCK_OVERRIDE(S)                                           \
  void evaluate(std::span<const S> in, std::span<S> out) const override {  \
    static_cast<const Derived&>(*this).template eval<S>(in, out);           \
  }
  KITEWAKE_FOR_EACH_SCALAR(KITEWAKE_BLOCK_OVERRIDE)
#undef KITEWAKE_BLOCK_OVERRIDE
};

struct NlpVariable {
  std::string name;
  double lower = -1e20, upper = 1e20;  // SI; +-1e20 is "none" for the backends
  double scale = 1;
  double initial = 0;  // SI
  // A parameter: a constant of the problem (keep lower = upper = initial).
  // It has no Jacobian or Hessian column, so the solver's problem is the one
  // without it; parameter_columns() gives its columns for the sensitivities.
  bool parameter = false;
};

struct NlpConstraint {
  std::string name;
  double lower = 0, upper = 0;  // SI, before scaling
  double scale = 1;
};

// Wall time the solver spent in each kind of evaluation, and how often it
// asked (a profile of a solve without a profiler).
struct EvaluationTiming {
  struct Entry {
    double seconds = 0;
    int calls = 0;
  };
  Entry objective, gradient, constraints, jacobian, hessian;
  double total() const {
    return objective.seconds + gradient.seconds + constraints.seconds + jacobian.seconds + hessian.seconds;
  }
};

class KITEWAKE_API BlockNlp final : public NlpProblem {
 public:
  static constexpr int kObjective = -1;
  BlockNlp();
  ~BlockNlp() override;
  BlockNlp(const BlockNlp&) = delete;
  BlockNlp& operator=(const BlockNlp&) = delete;

  int add_variable(NlpVariable v);
  int add_constraint(NlpConstraint c);
  // rows[o]: the constraint each output adds into, or kObjective. Inputs must be distinct.
  void add_block(std::shared_ptr<const NlpBlock> block, std::vector<int> inputs, std::vector<int> rows);
  // Finds the sparsity and builds the patterns; call after the last add_*.
  // `seed` fixes the random probe points.
  void finalize(unsigned seed = 12345);

  std::vector<NlpVariable>& variables() { return vars_; }
  const std::vector<NlpVariable>& variables() const { return vars_; }
  std::vector<NlpConstraint>& constraints_info() { return cons_; }
  const std::vector<NlpConstraint>& constraints_info() const { return cons_; }
  void set_use_hessian(bool on) { use_hessian_ = on; }
  std::size_t num_blocks() const { return instances_.size(); }

  // Solver-space (scaled) <-> SI.
  std::vector<double> to_si(std::span<const double> y) const;
  std::vector<double> to_scaled(std::span<const double> x) const;
  // Unscaled constraint values at SI point x (objective returned separately).
  double evaluate_si(std::span<const double> x, std::vector<double>& g) const;
  // Row scaling: each constraint's scale becomes the largest magnitude of its
  // row of the Jacobian (in scaled variables) at SI point x, so every row's
  // largest entry is 1 there (Ipopt's gradient-based scaling, done once, also
  // for rows it would leave alone). Rows without entries keep their scale.
  void autoscale_rows(std::span<const double> x);
  // Largest violation of the constraint and variable bounds at SI point x,
  // in the solver's scaled units (the row's or variable's value over its
  // scale), and the row or variable it is in.
  struct Violation {
    double scaled = 0;  // the largest violation over all rows and bounds
    double si = 0;      // the same, in the row's or variable's SI unit
    std::string where;  // its name ("" if nothing is violated)
  };
  Violation max_violation(std::span<const double> x) const;

  // The columns of a parameter variable p at SI point x, in the solver's
  // scaled units (d/d y_p, y = x / scale): the constraints' (`jacobian`, one
  // per row), the objective's (`gradient`), and the Lagrangian Hessian's
  // (sigma f + lambda^T g, lambda for the scaled rows as the solver returns
  // it; `hessian`, one per variable). Exact: Dual1 and forward-over-reverse
  // passes of the blocks that take p.
  struct ParameterColumns {
    std::vector<double> jacobian, hessian;
    double gradient = 0;
  };
  ParameterColumns parameter_columns(std::span<const double> x, int p, double sigma,
                                     std::span<const double> lambda) const;

  // NlpProblem (scaled space)
  int num_variables() const override { return static_cast<int>(vars_.size()); }
  int num_constraints() const override { return static_cast<int>(cons_.size()); }
  void bounds(std::span<double> xl, std::span<double> xu, std::span<double> gl, std::span<double> gu) const override;
  void initial_point(std::span<double> y) const override;
  bool objective(std::span<const double> y, double& f) override;
  bool gradient(std::span<const double> y, std::span<double> grad) override;
  bool constraints(std::span<const double> y, std::span<double> g) override;
  const SparsityPattern& jacobian_pattern() const override { return jac_; }
  bool jacobian(std::span<const double> y, std::span<double> values) override;
  bool has_hessian() const override { return use_hessian_; }
  const SparsityPattern& hessian_pattern() const override { return hes_; }
  bool hessian(std::span<const double> y, double sigma, std::span<const double> lambda,
               std::span<double> values) override;
  bool on_iteration(const IterationInfo& info) override;

  const EvaluationTiming& timing() const { return timing_; }
  void reset_timing() { timing_ = {}; }

  // Per-iteration observer (e.g. a progress line); return false to stop.
  std::function<bool(const IterationInfo&)> iteration_callback;
  std::string last_error;  // the message of a failed evaluation

 private:
  struct BlockShape;  // sparsity of one block object
  // finalize's pieces: each block object's sparsity, probed once, then the
  // global patterns and each instance's places in them.
  void probe_shapes(unsigned seed);
  static std::unique_ptr<BlockShape> shape_of(const std::vector<char>& jacobian_nonzeros,
                                              const std::vector<char>& hessian_nonzeros, int n, int m);
  void build_patterns();
  struct Instance {
    std::shared_ptr<const NlpBlock> block;
    const BlockShape* shape = nullptr;
    std::vector<int> inputs, rows;
    std::vector<int> jac_index;  // per shape->jac entry: index into the global pattern (-1: objective)
    std::vector<int> grad_index; // per shape->jac entry: variable for objective rows, else -1
    std::vector<int> hes_index;  // per shape->hes entry
    bool to_constraints = false, to_objective = false;  // where its outputs go
  };
  // The Dual1 passes of one instance at SI point x: sink(entry number,
  // shape entry, derivative) for every structurally nonzero entry.
  template <class Sink>
  void dual1_passes(const Instance& inst, std::span<const double> x, Sink&& sink) const;
  // The blocks' contributions to a pattern's entries, one slot each, summed
  // per entry in instance order: the same floating-point sums for any number
  // of threads (with a per-thread split the optimizer's path, and on the
  // non-convex wake problems its local optimum, depended on the core count).
  struct SlotSum {
    std::vector<int> offset;         // per instance: its first slot
    std::vector<int> start, slots;   // per entry: its slots, start[k] .. start[k + 1]
    std::vector<double> contrib;     // one value per slot, written by the blocks
    void build(const std::vector<std::vector<int>>& entry_of_slot, std::size_t entries);
    void reduce(std::span<double> values) const;
  };
  SlotSum jac_sum_, hes_sum_;
  template <class Body>
  void parallel_over_instances(Body&& body);
  // Runs f, timed into `entry`; an exception becomes last_error and false.
  bool guarded(const char* what, EvaluationTiming::Entry& entry, const std::function<void()>& f);
  void gather(const Instance& in, std::span<const double> x, std::vector<double>& local) const;

  std::vector<NlpVariable> vars_;
  std::vector<NlpConstraint> cons_;
  std::vector<Instance> instances_;
  std::vector<std::unique_ptr<BlockShape>> shapes_;
  SparsityPattern jac_, hes_;
  bool use_hessian_ = true;
  bool finalized_ = false;
  EvaluationTiming timing_;
};

}  // namespace kitewake
