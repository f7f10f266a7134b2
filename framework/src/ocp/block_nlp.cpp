#include "kitewake/ocp/block_nlp.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <chrono>
#include <exception>
#include <cmath>
#include <map>
#include <random>
#include <unordered_map>
#include <unordered_set>

#include "kitewake/core/error.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace kitewake {

NlpBlock::~NlpBlock() = default;

namespace {
constexpr int K = kDualDirections;

std::uint64_t key(int r, int c) { return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(r)) << 32) | static_cast<std::uint32_t>(c); }
}  // namespace

namespace {
// One forward-over-reverse sweep (Adjoint1) of a block's Lagrangian Hessian:
// direction k seeds every nonlinear input of colour 16 s + k. The colours
// are a distance-2 colouring of the block's Hessian sparsity (no row has two
// nonzero columns of one colour), so the sweep's (H S)_{i, k} is the single
// entry H_ij of the column j of that colour.
struct HessianSweep {
  struct Entry {
    int i, j;  // local inputs: row i, column j (an unordered pair of the pattern)
    int k;     // the direction that carries column j
  };
  std::vector<std::vector<int>> seeds;  // per direction: the inputs it seeds
  std::vector<Entry> entries;
};
}  // namespace

// The sparsity of one block object, in its local input numbering.
struct BlockNlp::BlockShape {
  struct JacEntry {
    int out, in, slot;  // slot: the input's place in its chunk
  };
  std::vector<std::vector<int>> jac_chunks;       // active inputs, 16 per chunk
  std::vector<std::vector<JacEntry>> jac_entries;  // per chunk, in chunk order
  std::vector<int> nonlinear;  // inputs with a nonzero Hessian entry (the rest enter as constants)
  std::vector<HessianSweep> hes_sweeps;
  int n_in = 0, n_out = 0;
};

BlockNlp::BlockNlp() = default;
BlockNlp::~BlockNlp() = default;

int BlockNlp::add_variable(NlpVariable v) {
  if (finalized_) throw RunError("BlockNlp: add_variable after finalize");
  if (!(v.scale > 0)) throw RunError("BlockNlp: variable " + v.name + " needs a positive scale");
  vars_.push_back(std::move(v));
  return static_cast<int>(vars_.size()) - 1;
}

int BlockNlp::add_constraint(NlpConstraint c) {
  if (finalized_) throw RunError("BlockNlp: add_constraint after finalize");
  cons_.push_back(std::move(c));
  return static_cast<int>(cons_.size()) - 1;
}

void BlockNlp::add_block(std::shared_ptr<const NlpBlock> block, std::vector<int> inputs, std::vector<int> rows) {
  if (finalized_) throw RunError("BlockNlp: add_block after finalize");
  if (static_cast<int>(inputs.size()) != block->num_inputs() || static_cast<int>(rows.size()) != block->num_outputs())
    throw RunError("BlockNlp: block arity does not match its inputs or rows");
  std::vector<int> sorted = inputs;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    throw RunError("BlockNlp: a block's inputs must be distinct variables");
  for (int v : inputs)
    if (v < 0 || v >= num_variables()) throw RunError("BlockNlp: block input out of range");
  for (int r : rows)
    if (r != kObjective && (r < 0 || r >= num_constraints())) throw RunError("BlockNlp: block row out of range");
  Instance in;
  in.block = std::move(block);
  in.inputs = std::move(inputs);
  in.rows = std::move(rows);
  instances_.push_back(std::move(in));
}

void BlockNlp::gather(const Instance& in, std::span<const double> x, std::vector<double>& local) const {
  local.resize(in.inputs.size());
  for (std::size_t i = 0; i < in.inputs.size(); ++i) local[i] = x[in.inputs[i]];
}

namespace {
template <class T>
std::vector<std::vector<T>> chunks_of(const std::vector<T>& v) {
  std::vector<std::vector<T>> c;
  for (std::size_t i = 0; i < v.size(); i += K)
    c.emplace_back(v.begin() + i, v.begin() + std::min(v.size(), i + K));
  return c;
}
// The forward-over-reverse sweeps of a block's Hessian (`nz`: its sparsity,
// lower triangle of n x n, over the nonlinear inputs). Symmetry allows a
// colouring with fewer colours than a plain distance-2 one (which needs at
// least the densest row's count: 30 for the dual kite's node): the dense
// columns D (node 0's states, theta, ... in a dynamics block) get a colour
// each, and the others only need distinct colours among the columns of each
// of *their* rows. An entry (i, j) is then read from a row outside D at the
// other end's colour: a D column's colour is unique everywhere, and two
// columns outside D that share a row outside D differ. D is the k densest
// columns for the k that needs the fewest colours (dual kite node: 25
// colours, 2 sweeps, where plain colouring needs 36, 3 sweeps).
std::vector<HessianSweep> hessian_sweeps(const std::vector<int>& nonlinear, const std::vector<char>& nz, int n) {
  auto nonzero = [&](int i, int j) { return nz[static_cast<std::size_t>(std::max(i, j)) * n + std::min(i, j)] != 0; };
  std::vector<int> order = nonlinear;
  std::vector<int> degree(n, 0);
  for (int j : nonlinear)
    for (int i : nonlinear) degree[j] += nonzero(i, j);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return degree[a] > degree[b]; });
  std::vector<char> dense(n, 0);
  // Colours the columns outside D greedily, densest first; returns the count.
  auto colour_rest = [&](std::vector<int>& colour) {
    int colours = 0;
    for (int j : order) {
      if (dense[j]) continue;
      std::vector<char> taken(static_cast<std::size_t>(colours) + 1, 0);
      for (int i : nonlinear) {
        if (dense[i] || !nonzero(i, j)) continue;
        for (int j2 : nonlinear)
          if (!dense[j2] && colour[j2] >= 0 && nonzero(i, j2)) taken[static_cast<std::size_t>(colour[j2])] = 1;
      }
      int c = 0;
      while (taken[static_cast<std::size_t>(c)]) ++c;
      colour[j] = c;
      colours = std::max(colours, c + 1);
    }
    return colours;
  };
  std::size_t best_k = 0;
  int best = -1;
  for (std::size_t k = 0; k <= order.size(); ++k) {
    std::fill(dense.begin(), dense.end(), 0);
    for (std::size_t t = 0; t < k; ++t) dense[order[t]] = 1;
    std::vector<int> colour(n, -1);
    const int total = static_cast<int>(k) + colour_rest(colour);
    if (best < 0 || total < best) best = total, best_k = k;
  }
  std::fill(dense.begin(), dense.end(), 0);
  for (std::size_t t = 0; t < best_k; ++t) dense[order[t]] = 1;
  std::vector<int> colour(n, -1);
  const int rest = colour_rest(colour);
  for (std::size_t t = 0; t < best_k; ++t) colour[order[t]] = rest + static_cast<int>(t);
  const int colours = rest + static_cast<int>(best_k);
  std::vector<HessianSweep> sweeps(static_cast<std::size_t>((colours + K - 1) / K));
  for (auto& sw : sweeps) sw.seeds.resize(K);
  for (int j : nonlinear) sweeps[static_cast<std::size_t>(colour[j] / K)].seeds[static_cast<std::size_t>(colour[j] % K)].push_back(j);
  for (std::size_t a = 0; a < nonlinear.size(); ++a)
    for (std::size_t b = 0; b <= a; ++b) {
      int row = nonlinear[a], col = nonlinear[b];
      if (!nonzero(row, col)) continue;
      if (dense[row]) std::swap(row, col);  // read at a row outside D (or between two D columns)
      sweeps[static_cast<std::size_t>(colour[col] / K)].entries.push_back({row, col, colour[col] % K});
    }
  return sweeps;
}
}  // namespace

namespace {
// Structurally nonzero entries of a block's Jacobian [o * n + i] and of its
// Lagrangian Hessian's lower triangle [max(i, j) * n + min(i, j)]: exact
// derivatives at three random points near the guess; an entry is nonzero if
// it is nonzero (or not finite) at any of them. Inputs that are parameters
// (`fixed`) get no derivative structure.
struct BlockSparsity {
  std::vector<char> jacobian, hessian;
};

BlockSparsity probe_sparsity(const NlpBlock& b, const std::vector<double>& x0, const std::vector<double>& scale,
                             const std::vector<bool>& fixed, std::mt19937& rng,
                             std::uniform_real_distribution<double>& u) {
  const int n = b.num_inputs(), m = b.num_outputs();
  BlockSparsity sp{std::vector<char>(static_cast<std::size_t>(n) * m, 0),
                   std::vector<char>(static_cast<std::size_t>(n) * n, 0)};
  std::vector<Dual1> in1(n), out1(m);
  std::vector<Dual2> in2(n), out2(m);
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i) x[i] = x0[i] + (0.2 * std::abs(x0[i]) + 0.2 * scale[i]) * u(rng);
    for (int c0 = 0; c0 < n; c0 += K) {
      for (int i = 0; i < n; ++i) {
        in1[i] = Dual1(x[i]);
        if (i >= c0 && i < c0 + K && !fixed[i]) in1[i].d[i - c0] = 1.0;
      }
      b.evaluate(std::span<const Dual1>(in1), std::span<Dual1>(out1));
      for (int o = 0; o < m; ++o)
        for (int i = c0; i < std::min(n, c0 + K); ++i)
          if (out1[o].d[i - c0] != 0.0 || !std::isfinite(out1[o].d[i - c0])) sp.jacobian[o * n + i] = 1;
    }
    std::vector<double> w(m);
    for (auto& wi : w) wi = 1.0 + 0.5 * u(rng);
    for (int ca = 0; ca < n; ca += K)
      for (int cb = ca; cb < n; cb += K) {
        for (int i = 0; i < n; ++i) {
          in2[i] = Dual2(Dual1(x[i]));
          if (fixed[i]) continue;
          if (i >= ca && i < ca + K) in2[i].v.d[i - ca] = 1.0;
          if (i >= cb && i < cb + K) in2[i].d[i - cb] = Dual1(1.0);
        }
        b.evaluate(std::span<const Dual2>(in2), std::span<Dual2>(out2));
        for (int i = ca; i < std::min(n, ca + K); ++i)
          for (int j = cb; j < std::min(n, cb + K); ++j) {
            double h = 0;
            for (int o = 0; o < m; ++o) h += w[o] * out2[o].d[j - cb].d[i - ca];
            if (h != 0.0 || !std::isfinite(h)) sp.hessian[std::max(i, j) * n + std::min(i, j)] = 1;
          }
      }
  }
  return sp;
}
}  // namespace

void BlockNlp::finalize(unsigned seed) {
  if (finalized_) return;
  probe_shapes(seed);
  build_patterns();
  finalized_ = true;
}

// One shape per block object and set of parameter inputs (which get no
// derivative structure: the problem is the one with them as constants).
void BlockNlp::probe_shapes(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::map<std::pair<const NlpBlock*, std::vector<bool>>, BlockShape*> by_block;
  for (auto& inst : instances_) {
    std::vector<bool> fixed(inst.inputs.size());
    for (std::size_t i = 0; i < inst.inputs.size(); ++i) fixed[i] = vars_[inst.inputs[i]].parameter;
    auto it = by_block.find({inst.block.get(), fixed});
    if (it != by_block.end()) {
      inst.shape = it->second;
      continue;
    }
    const NlpBlock& b = *inst.block;
    const int n = b.num_inputs();
    std::vector<double> x0(n), scale(n);
    for (int i = 0; i < n; ++i) x0[i] = vars_[inst.inputs[i]].initial, scale[i] = vars_[inst.inputs[i]].scale;
    const BlockSparsity sp = probe_sparsity(b, x0, scale, fixed, rng, u);
    auto shape = shape_of(sp.jacobian, sp.hessian, n, b.num_outputs());
    inst.shape = shape.get();
    by_block.emplace(std::pair{inst.block.get(), fixed}, shape.get());
    shapes_.push_back(std::move(shape));
  }
}

// The shape from the nonzeros: the active inputs in chunks of K with their
// Jacobian entries, and the nonlinear inputs with their Hessian sweeps.
std::unique_ptr<BlockNlp::BlockShape> BlockNlp::shape_of(const std::vector<char>& jacobian_nonzeros,
                                                         const std::vector<char>& hessian_nonzeros, int n, int m) {
  auto shape = std::make_unique<BlockShape>();
  shape->n_in = n, shape->n_out = m;
  std::vector<int> active, nonlinear;
  for (int i = 0; i < n; ++i) {
    bool a = false, nl = false;
    for (int o = 0; o < m; ++o) a = a || jacobian_nonzeros[o * n + i];
    for (int j = 0; j < n; ++j) nl = nl || hessian_nonzeros[std::max(i, j) * n + std::min(i, j)];
    if (a) active.push_back(i);
    if (nl) nonlinear.push_back(i);
  }
  shape->jac_chunks = chunks_of(active);
  for (const auto& ch : shape->jac_chunks) {
    std::vector<BlockShape::JacEntry> e;
    for (std::size_t k = 0; k < ch.size(); ++k)
      for (int o = 0; o < m; ++o)
        if (jacobian_nonzeros[o * n + ch[k]]) e.push_back({o, ch[k], static_cast<int>(k)});
    shape->jac_entries.push_back(std::move(e));
  }
  shape->nonlinear = nonlinear;
  shape->hes_sweeps = hessian_sweeps(nonlinear, hessian_nonzeros, n);
  return shape;
}

// The global Jacobian and Hessian patterns, merging entries that several
// blocks share, and each instance's places in them.
void BlockNlp::build_patterns() {
  std::unordered_map<std::uint64_t, int> jmap, hmap;
  for (auto& inst : instances_) {
    const BlockShape& s = *inst.shape;
    inst.jac_index.clear(), inst.grad_index.clear(), inst.hes_index.clear();
    inst.to_objective = std::find(inst.rows.begin(), inst.rows.end(), kObjective) != inst.rows.end();
    inst.to_constraints = std::any_of(inst.rows.begin(), inst.rows.end(), [](int r) { return r != kObjective; });
    for (const auto& ch : s.jac_entries)
      for (const auto& e : ch) {
        const int row = inst.rows[e.out], col = inst.inputs[e.in];
        if (row == kObjective) {
          inst.jac_index.push_back(-1);
          inst.grad_index.push_back(col);
          continue;
        }
        auto [it, fresh] = jmap.emplace(key(row, col), static_cast<int>(jac_.rows.size()));
        if (fresh) jac_.rows.push_back(row), jac_.cols.push_back(col);
        inst.jac_index.push_back(it->second);
        inst.grad_index.push_back(-1);
      }
    for (const auto& sw : s.hes_sweeps)
      for (const auto& e : sw.entries) {
        const int vi = inst.inputs[e.i], vj = inst.inputs[e.j];
        const int r = std::max(vi, vj), c = std::min(vi, vj);
        auto [it, fresh] = hmap.emplace(key(r, c), static_cast<int>(hes_.rows.size()));
        if (fresh) hes_.rows.push_back(r), hes_.cols.push_back(c);
        inst.hes_index.push_back(it->second);
      }
  }
  std::vector<std::vector<int>> jac_slots, hes_slots;
  for (const auto& inst : instances_) jac_slots.push_back(inst.jac_index), hes_slots.push_back(inst.hes_index);
  jac_sum_.build(jac_slots, jac_.rows.size());
  hes_sum_.build(hes_slots, hes_.rows.size());
}

void BlockNlp::SlotSum::build(const std::vector<std::vector<int>>& entry_of_slot, std::size_t entries) {
  offset.assign(entry_of_slot.size() + 1, 0);
  for (std::size_t n = 0; n < entry_of_slot.size(); ++n)
    offset[n + 1] = offset[n] + static_cast<int>(entry_of_slot[n].size());
  start.assign(entries + 1, 0);
  for (const auto& v : entry_of_slot)
    for (int k : v)
      if (k >= 0) ++start[static_cast<std::size_t>(k) + 1];
  for (std::size_t k = 0; k < entries; ++k) start[k + 1] += start[k];
  slots.assign(static_cast<std::size_t>(start[entries]), 0);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t n = 0; n < entry_of_slot.size(); ++n)
    for (std::size_t e = 0; e < entry_of_slot[n].size(); ++e)
      if (const int k = entry_of_slot[n][e]; k >= 0) slots[static_cast<std::size_t>(fill[k]++)] = offset[n] + static_cast<int>(e);
  contrib.assign(static_cast<std::size_t>(offset.back()), 0.0);
}

void BlockNlp::SlotSum::reduce(std::span<double> values) const {
  const long n = static_cast<long>(values.size());
#pragma omp parallel for schedule(static) if (n > 4096)
  for (long k = 0; k < n; ++k) {
    double s = 0;
    for (int j = start[k]; j < start[k + 1]; ++j) s += contrib[static_cast<std::size_t>(slots[j])];
    values[static_cast<std::size_t>(k)] = s;
  }
}

std::vector<double> BlockNlp::to_si(std::span<const double> y) const {
  std::vector<double> x(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) x[i] = y[i] * vars_[i].scale;
  return x;
}

std::vector<double> BlockNlp::to_scaled(std::span<const double> x) const {
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = x[i] / vars_[i].scale;
  return y;
}

bool BlockNlp::guarded(const char* what, EvaluationTiming::Entry& entry, const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  bool ok = true;
  try {
    f();
  } catch (const std::exception& e) {
    last_error = std::string(what) + ": " + e.what();
    ok = false;
  }
  entry.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++entry.calls;
  return ok;
}

void BlockNlp::bounds(std::span<double> xl, std::span<double> xu, std::span<double> gl, std::span<double> gu) const {
  auto sc = [](double v, double s) { return std::abs(v) >= 1e20 ? v : v / s; };
  for (std::size_t i = 0; i < vars_.size(); ++i)
    xl[i] = sc(vars_[i].lower, vars_[i].scale), xu[i] = sc(vars_[i].upper, vars_[i].scale);
  for (std::size_t r = 0; r < cons_.size(); ++r)
    gl[r] = sc(cons_[r].lower, cons_[r].scale), gu[r] = sc(cons_[r].upper, cons_[r].scale);
}

void BlockNlp::initial_point(std::span<double> y) const {
  for (std::size_t i = 0; i < vars_.size(); ++i) y[i] = vars_[i].initial / vars_[i].scale;
}

double BlockNlp::evaluate_si(std::span<const double> x, std::vector<double>& g) const {
  g.assign(cons_.size(), 0.0);
  double f = 0;
  std::vector<double> local, out;
  for (const auto& inst : instances_) {
    gather(inst, x, local);
    out.resize(inst.rows.size());
    inst.block->evaluate(std::span<const double>(local), std::span<double>(out));
    for (std::size_t o = 0; o < out.size(); ++o) {
      if (inst.rows[o] == kObjective) f += out[o];
      else g[inst.rows[o]] += out[o];
    }
  }
  return f;
}

BlockNlp::Violation BlockNlp::max_violation(std::span<const double> x) const {
  std::vector<double> g;
  evaluate_si(x, g);
  Violation v;
  auto consider = [&](double si, double scale, const std::string& name) {
    if (si / scale > v.scaled) v = {si / scale, si, name};
  };
  for (std::size_t r = 0; r < g.size(); ++r) {
    consider(cons_[r].lower - g[r], cons_[r].scale, cons_[r].name);
    consider(g[r] - cons_[r].upper, cons_[r].scale, cons_[r].name);
  }
  for (std::size_t i = 0; i < vars_.size(); ++i) {
    consider(vars_[i].lower - x[i], vars_[i].scale, vars_[i].name + " (bound)");
    consider(x[i] - vars_[i].upper, vars_[i].scale, vars_[i].name + " (bound)");
  }
  return v;
}

void BlockNlp::autoscale_rows(std::span<const double> x) {
  for (auto& c : cons_) c.scale = 1.0;
  std::vector<double> v(jac_.nnz());
  if (!jacobian(to_scaled(x), v)) throw RunError("row scaling: " + last_error);
  std::vector<double> big(cons_.size(), 0.0);
  for (std::size_t k = 0; k < v.size(); ++k) big[jac_.rows[k]] = std::max(big[jac_.rows[k]], std::abs(v[k]));
  for (std::size_t r = 0; r < cons_.size(); ++r)
    if (big[r] > 0) cons_[r].scale = std::max(big[r], 1e-8);
}

bool BlockNlp::objective(std::span<const double> y, double& f) {
  return guarded("objective", timing_.objective, [&] {
    const auto x = to_si(y);
    f = 0;
    std::vector<double> local, out;
    for (const auto& inst : instances_) {
      if (!inst.to_objective) continue;
      gather(inst, x, local);
      out.resize(inst.rows.size());
      inst.block->evaluate(std::span<const double>(local), std::span<double>(out));
      for (std::size_t o = 0; o < out.size(); ++o)
        if (inst.rows[o] == kObjective) f += out[o];
    }
    if (!std::isfinite(f)) throw RunError("the objective is not finite");
  });
}

bool BlockNlp::constraints(std::span<const double> y, std::span<double> g) {
  return guarded("constraints", timing_.constraints, [&] {
    const auto x = to_si(y);
    std::vector<double> gs;
    evaluate_si(x, gs);
    for (std::size_t r = 0; r < gs.size(); ++r) {
      if (!std::isfinite(gs[r])) throw RunError("constraint " + cons_[r].name + " is not finite");
      g[r] = gs[r] / cons_[r].scale;
    }
  });
}


// Runs body(instance) over all instances on the OpenMP threads (they write
// disjoint slots); an exception in any body is rethrown afterwards.
template <class Body>
void BlockNlp::parallel_over_instances(Body&& body) {
  const long count = static_cast<long>(instances_.size());
  std::exception_ptr error;
#pragma omp parallel for schedule(static) if (count > 64)
  for (long n = 0; n < count; ++n) {
    try {
      body(static_cast<std::size_t>(n));
    } catch (...) {
#pragma omp critical
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
}

template <class Sink>
void BlockNlp::dual1_passes(const Instance& inst, std::span<const double> x, Sink&& sink) const {
  thread_local std::vector<double> local;
  thread_local std::vector<Dual1> in, out;
  const BlockShape& s = *inst.shape;
  gather(inst, x, local);
  in.resize(s.n_in), out.resize(s.n_out);
  int e = 0;
  for (std::size_t c = 0; c < s.jac_chunks.size(); ++c) {
    for (int i = 0; i < s.n_in; ++i) in[i] = Dual1(local[i]);
    for (std::size_t k = 0; k < s.jac_chunks[c].size(); ++k) in[s.jac_chunks[c][k]].d[k] = 1.0;
    inst.block->evaluate(std::span<const Dual1>(in), std::span<Dual1>(out));
    for (const auto& je : s.jac_entries[c]) sink(e++, je, out[je.out].d[je.slot]);
  }
}

bool BlockNlp::jacobian(std::span<const double> y, std::span<double> values) {
  return guarded("jacobian", timing_.jacobian, [&] {
    const auto x = to_si(y);
    parallel_over_instances([&](std::size_t n) {
      const Instance& inst = instances_[n];
      if (!inst.to_constraints) return;  // objective-only blocks: gradient() has them
      double* slot = jac_sum_.contrib.data() + jac_sum_.offset[n];
      dual1_passes(inst, x, [&](int e, const BlockShape::JacEntry& je, double d) {
        if (inst.jac_index[e] >= 0) slot[e] = d * vars_[inst.inputs[je.in]].scale / cons_[inst.rows[je.out]].scale;
      });
    });
    jac_sum_.reduce(values);
    for (std::size_t k = 0; k < values.size(); ++k)
      if (!std::isfinite(values[k]))
        throw RunError("Jacobian entry of " + cons_[jac_.rows[k]].name + " by " + vars_[jac_.cols[k]].name + " is not finite");
  });
}

bool BlockNlp::gradient(std::span<const double> y, std::span<double> grad) {
  return guarded("gradient", timing_.gradient, [&] {
    const auto x = to_si(y);
    std::fill(grad.begin(), grad.end(), 0.0);
    for (const auto& inst : instances_) {
      if (!inst.to_objective) continue;
      dual1_passes(inst, x, [&](int e, const BlockShape::JacEntry&, double d) {
        const int col = inst.grad_index[e];
        if (col >= 0) grad[col] += d * vars_[col].scale;
      });
    }
    for (std::size_t k = 0; k < grad.size(); ++k)
      if (!std::isfinite(grad[k])) throw RunError("objective gradient by " + vars_[k].name + " is not finite");
  });
}

bool BlockNlp::hessian(std::span<const double> y, double sigma, std::span<const double> lambda,
                       std::span<double> values) {
  return guarded("hessian", timing_.hessian, [&] {
    const auto x = to_si(y);
    parallel_over_instances([&](std::size_t n) {
      thread_local std::vector<double> local, w;
      thread_local std::vector<Adjoint1> in, out;
      thread_local std::vector<Dual1> adjoint;
      thread_local std::vector<char> live;
      thread_local AdjointTape<Dual1> tape;
      const Instance& inst = instances_[n];
      const BlockShape& s = *inst.shape;
      if (s.hes_sweeps.empty()) return;
      double* slot = hes_sum_.contrib.data() + hes_sum_.offset[n];
      w.resize(s.n_out);
      bool any = false;
      for (int o = 0; o < s.n_out; ++o) {
        const int r = inst.rows[o];
        w[o] = r == kObjective ? sigma : lambda[r] / cons_[r].scale;
        any = any || w[o] != 0.0;
      }
      if (!any) {
        std::fill(slot, slot + inst.hes_index.size(), 0.0);
        return;
      }
      gather(inst, x, local);
      in.resize(s.n_in), out.resize(s.n_out);
      int e = 0;
      for (const auto& sw : s.hes_sweeps) {
        // Linear inputs enter as constants: nothing to record for them.
        tape.clear();
        for (int i = 0; i < s.n_in; ++i) in[i] = Adjoint1(local[i]);
        for (int i : s.nonlinear) in[i] = Adjoint1(Dual1(local[i]), &tape, tape.variable());
        for (std::size_t k = 0; k < sw.seeds.size(); ++k)
          for (int i : sw.seeds[k]) in[i].v.d[k] = 1.0;
        inst.block->evaluate(std::span<const Adjoint1>(in), std::span<Adjoint1>(out));
        // One reverse sweep from the weighted sum of the outputs (an output
        // that is a constant has no node and no second derivatives).
        adjoint.assign(tape.size(), Dual1(0.0));
        live.assign(tape.size(), 0);
        for (int o = 0; o < s.n_out; ++o)
          if (out[o].recorded() && out[o].tape == &tape) adjoint[out[o].id] += Dual1(w[o]), live[out[o].id] = 1;
        tape.reverse(adjoint, live);
        for (const auto& he : sw.entries) {
          const double h = adjoint[in[he.i].id].d[he.k];
          slot[e++] = h * vars_[inst.inputs[he.i]].scale * vars_[inst.inputs[he.j]].scale;
        }
      }
    });
    hes_sum_.reduce(values);
    for (std::size_t k = 0; k < values.size(); ++k)
      if (!std::isfinite(values[k])) throw RunError("Hessian entry is not finite");
  });
}

BlockNlp::ParameterColumns BlockNlp::parameter_columns(std::span<const double> x, int p, double sigma,
                                                       std::span<const double> lambda) const {
  ParameterColumns c;
  c.jacobian.assign(cons_.size(), 0.0);
  c.hessian.assign(vars_.size(), 0.0);
  std::vector<double> local;
  AdjointTape<Dual1> tape;
  for (const Instance& inst : instances_) {
    const auto at = std::find(inst.inputs.begin(), inst.inputs.end(), p);
    if (at == inst.inputs.end()) continue;
    const int ip = static_cast<int>(at - inst.inputs.begin());
    const int n = static_cast<int>(inst.inputs.size()), m = static_cast<int>(inst.rows.size());
    gather(inst, x, local);
    // First derivatives: one Dual1 pass seeded on p.
    std::vector<Dual1> in1(n), out1(m);
    for (int i = 0; i < n; ++i) in1[i] = Dual1(local[i]);
    in1[ip].d[0] = 1.0;
    inst.block->evaluate(std::span<const Dual1>(in1), std::span<Dual1>(out1));
    for (int o = 0; o < m; ++o) {
      const int r = inst.rows[o];
      const double d = out1[o].d[0] * vars_[p].scale;
      if (r == kObjective) c.gradient += d;
      else c.jacobian[r] += d / cons_[r].scale;
    }
    // Second derivatives: the reverse sweep of sigma f + lambda^T g over every
    // input, in Dual1 along p (the Hessian's column p).
    tape.clear();
    std::vector<Adjoint1> in(n), out(m);
    for (int i = 0; i < n; ++i) in[i] = Adjoint1(Dual1(local[i]), &tape, tape.variable());
    in[ip].v.d[0] = 1.0;
    inst.block->evaluate(std::span<const Adjoint1>(in), std::span<Adjoint1>(out));
    std::vector<Dual1> adjoint(tape.size(), Dual1(0.0));
    std::vector<char> live(tape.size(), 0);
    for (int o = 0; o < m; ++o) {
      const int r = inst.rows[o];
      const double w = r == kObjective ? sigma : lambda[r] / cons_[r].scale;
      if (out[o].recorded() && out[o].tape == &tape) adjoint[out[o].id] += Dual1(w), live[out[o].id] = 1;
    }
    tape.reverse(adjoint, live);
    for (int i = 0; i < n; ++i)
      c.hessian[inst.inputs[i]] += adjoint[in[i].id].d[0] * vars_[inst.inputs[i]].scale * vars_[p].scale;
  }
  return c;
}

bool BlockNlp::on_iteration(const IterationInfo& info) {
  return iteration_callback ? iteration_callback(info) : true;
}

}  // namespace kitewake
