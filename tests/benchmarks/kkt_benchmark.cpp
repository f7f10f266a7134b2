// What one factorization of the OCP's KKT system costs, and what sets it:
// MUMPS as Ipopt calls it (symmetric indefinite, PORD ordering, no scaling,
// pivot threshold 1e-6) against LAPACK's dense Bunch-Kaufman factorization
// (dsytrf) and a banded LU (dgbtrf) of the same matrix after a reverse
// Cuthill-McKee ordering. The matrix is the one Ipopt assembles from our NLP
// at the circular guess: [W + 1e-4 I, J^T; J, -1e-8 I] with the fixed
// variables removed (Ipopt's make_parameter), W the Lagrangian Hessian at
// fixed random multipliers. Counters: MUMPS' own flop count (RINFOG(3)) and
// factor entries (INFOG(29)); the dense and banded flop counts in closed form.
// Figures in docs/performance.md. Run with OPENBLAS_NUM_THREADS=1 (MUMPS runs
// on one BLAS thread under Ipopt: ipopt.blas_threads).
#include <benchmark/benchmark.h>
#include <dmumps_c.h>

#include <algorithm>
#include <deque>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "ocp_cases.hpp"

extern "C" {
void dsytrf_(const char* uplo, const int* n, double* a, const int* lda, int* ipiv, double* work, const int* lwork,
             int* info);
void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab, int* ipiv,
             int* info);
}

namespace {

using namespace kitewake;

// The KKT matrix's lower triangle as 0-based triplets (duplicates summed by
// every consumer).
struct Kkt {
  int n = 0;
  std::vector<int> row, col;
  std::vector<double> value;
};

Kkt kkt_of(int which) {
  auto& c = benchmarks::ocp_case(which);
  BlockNlp& nlp = c.ocp->nlp();
  const auto& V = nlp.variables();
  std::vector<int> slot(V.size(), -1);
  int n = 0;
  for (std::size_t i = 0; i < V.size(); ++i)
    if (V[i].lower != V[i].upper) slot[i] = n++;
  Kkt k;
  const int m = nlp.num_constraints();
  k.n = n + m;
  std::vector<double> h(nlp.hessian_pattern().nnz()), jv(nlp.jacobian_pattern().nnz());
  nlp.hessian(c.y, 1.0, c.lambda, h);
  nlp.jacobian(c.y, jv);
  const auto add = [&](int r, int q, double v) {
    k.row.push_back(std::max(r, q)), k.col.push_back(std::min(r, q)), k.value.push_back(v);
  };
  const auto& H = nlp.hessian_pattern();
  for (std::size_t e = 0; e < H.nnz(); ++e)
    if (slot[H.rows[e]] >= 0 && slot[H.cols[e]] >= 0) add(slot[H.rows[e]], slot[H.cols[e]], h[e]);
  for (int i = 0; i < n; ++i) add(i, i, 1e-4);  // Ipopt's first Hessian perturbation
  const auto& J = nlp.jacobian_pattern();
  for (std::size_t e = 0; e < J.nnz(); ++e)
    if (slot[J.cols[e]] >= 0) add(n + J.rows[e], slot[J.cols[e]], jv[e]);
  for (int r = 0; r < m; ++r) add(n + r, n + r, -1e-8);  // its constraint regularization
  return k;
}

const Kkt& kkt(int which) {
  static std::vector<Kkt> cache(5);
  if (cache[which].n == 0) cache[which] = kkt_of(which);
  return cache[which];
}

void BM_KktMumps(benchmark::State& st) {
  const Kkt& k = kkt(static_cast<int>(st.range(0)));
  DMUMPS_STRUC_C id{};
  id.comm_fortran = -987654;  // the sequential library's stand-in for MPI_COMM_WORLD
  id.par = 1, id.sym = 2, id.job = -1;
  dmumps_c(&id);
  std::vector<MUMPS_INT> irn(k.row.size()), jcn(k.col.size());
  for (std::size_t e = 0; e < irn.size(); ++e) irn[e] = k.row[e] + 1, jcn[e] = k.col[e] + 1;
  std::vector<double> a = k.value;
  id.n = k.n;
  id.nnz = static_cast<MUMPS_INT8>(irn.size());
  id.irn = irn.data(), id.jcn = jcn.data(), id.a = a.data();
  id.icntl[0] = id.icntl[1] = id.icntl[2] = -1, id.icntl[3] = 0;  // silent
  id.icntl[5] = 7;    // ICNTL(6): the permutation Ipopt asks for
  id.icntl[6] = 4;    // ICNTL(7): PORD, kitewake's default
  id.icntl[7] = 0;    // ICNTL(8): no scaling (ipopt.mumps_scaling: 0)
  id.icntl[9] = 0;    // ICNTL(10): no iterative refinement
  id.icntl[13] = 1000;  // ICNTL(14): Ipopt's mumps_mem_percent
  id.cntl[0] = 1e-6;  // CNTL(1): Ipopt's mumps_pivtol
  id.job = 1;
  dmumps_c(&id);
  if (id.infog[0] < 0) throw std::runtime_error("MUMPS analysis failed");
  for (auto _ : st) {
    id.job = 2;
    dmumps_c(&id);
    if (id.infog[0] < 0) st.SkipWithError("MUMPS factorization failed");
  }
  st.counters["rows"] = k.n;
  st.counters["Mflop"] = id.rinfog[2] / 1e6;
  st.counters["factor_entries"] = static_cast<double>(id.infog[28]);
  st.counters["delayed_pivots"] = id.infog[12];
  st.counters["negative_pivots"] = id.infog[11];
  st.SetLabel(benchmarks::kOcpCaseNames[st.range(0)]);
  id.job = -2;
  dmumps_c(&id);
}

void BM_KktDenseBunchKaufman(benchmark::State& st) {
  const Kkt& k = kkt(static_cast<int>(st.range(0)));
  const int n = k.n;
  std::vector<double> dense(static_cast<std::size_t>(n) * n, 0.0), a;
  for (std::size_t e = 0; e < k.row.size(); ++e)
    dense[static_cast<std::size_t>(k.col[e]) * n + k.row[e]] += k.value[e];  // lower triangle, column major
  std::vector<int> ipiv(n);
  int lwork = -1, info = 0;
  double query = 0;
  dsytrf_("L", &n, dense.data(), &n, ipiv.data(), &query, &lwork, &info);
  lwork = static_cast<int>(query);
  std::vector<double> work(lwork);
  for (auto _ : st) {
    st.PauseTiming();
    a = dense;
    st.ResumeTiming();
    dsytrf_("L", &n, a.data(), &n, ipiv.data(), work.data(), &lwork, &info);
    benchmark::DoNotOptimize(a.data());
  }
  st.counters["rows"] = n;
  st.counters["Mflop"] = static_cast<double>(n) * n * n / 3.0 / 1e6;
  st.SetLabel(benchmarks::kOcpCaseNames[st.range(0)]);
}

// Reverse Cuthill-McKee: breadth first from a vertex of least degree, each
// level in order of degree, reversed; new position of every vertex.
std::vector<int> reverse_cuthill_mckee(const Kkt& k) {
  std::vector<std::vector<int>> adj(k.n);
  for (std::size_t e = 0; e < k.row.size(); ++e)
    if (k.row[e] != k.col[e]) adj[k.row[e]].push_back(k.col[e]), adj[k.col[e]].push_back(k.row[e]);
  for (auto& a : adj) std::sort(a.begin(), a.end()), a.erase(std::unique(a.begin(), a.end()), a.end());
  std::vector<int> order, position(k.n, -1);
  std::vector<bool> seen(k.n, false);
  const auto degree_less = [&](int a, int b) { return adj[a].size() < adj[b].size(); };
  std::vector<int> by_degree(k.n);
  std::iota(by_degree.begin(), by_degree.end(), 0);
  std::stable_sort(by_degree.begin(), by_degree.end(), degree_less);
  for (int start : by_degree) {
    if (seen[start]) continue;
    std::deque<int> queue{start};
    seen[start] = true;
    while (!queue.empty()) {
      const int v = queue.front();
      queue.pop_front();
      order.push_back(v);
      std::vector<int> next;
      for (int w : adj[v])
        if (!seen[w]) seen[w] = true, next.push_back(w);
      std::stable_sort(next.begin(), next.end(), degree_less);
      queue.insert(queue.end(), next.begin(), next.end());
    }
  }
  std::reverse(order.begin(), order.end());
  for (int p = 0; p < k.n; ++p) position[order[p]] = p;
  return position;
}

void BM_KktBandedLu(benchmark::State& st) {
  const Kkt& k = kkt(static_cast<int>(st.range(0)));
  const int n = k.n;
  const std::vector<int> p = reverse_cuthill_mckee(k);
  int kl = 0;
  for (std::size_t e = 0; e < k.row.size(); ++e) kl = std::max(kl, std::abs(p[k.row[e]] - p[k.col[e]]));
  const int ku = kl, ldab = 2 * kl + ku + 1;  // room for the LU's fill above the band
  std::vector<double> band(static_cast<std::size_t>(ldab) * n, 0.0), ab;
  const auto put = [&](int i, int j, double v) {
    band[static_cast<std::size_t>(j) * ldab + (kl + ku + i - j)] += v;
  };
  for (std::size_t e = 0; e < k.row.size(); ++e) {
    const int i = p[k.row[e]], j = p[k.col[e]];
    put(i, j, k.value[e]);
    if (i != j) put(j, i, k.value[e]);
  }
  std::vector<int> ipiv(n);
  int info = 0;
  for (auto _ : st) {
    st.PauseTiming();
    ab = band;
    st.ResumeTiming();
    dgbtrf_(&n, &n, &kl, &ku, ab.data(), &ldab, ipiv.data(), &info);
    benchmark::DoNotOptimize(ab.data());
  }
  st.counters["rows"] = n;
  st.counters["half_bandwidth"] = kl;
  st.counters["Mflop"] = 2.0 * n * kl * (kl + ku) / 1e6;
  st.SetLabel(benchmarks::kOcpCaseNames[st.range(0)]);
}

BENCHMARK(BM_KktMumps)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KktBandedLu)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KktDenseBunchKaufman)->DenseRange(0, 0)->Unit(benchmark::kMillisecond);

}  // namespace
