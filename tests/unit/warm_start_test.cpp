// The warm-start criterion (src/commands/optimize/warm_start.hpp): a solution
// is a restart of the problem it is handed to only if that problem has the
// same variables, rows and bounds and its rows compute the same values at the
// solution; then the start keeps Ipopt's tiny distance from the bounds, else
// (a neighbour's solution) it gets the solver's own.
#include "commands/optimize/warm_start.hpp"

#include <gtest/gtest.h>

using namespace kitewake;

namespace {

// g = x1 x2 - load: the load is a constant of the function, not of the bounds.
class Product final : public NlpBlockT<Product> {
 public:
  explicit Product(double load) : load_(load) {}
  int num_inputs() const override { return 2; }
  int num_outputs() const override { return 1; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    out[0] = in[0] * in[1] - load_;
  }

 private:
  double load_;
};

struct Problem {
  BlockNlp nlp;
  Problem(double load, double x1_upper) {
    const int x1 = nlp.add_variable({"x1", 0, x1_upper, 1, 1});
    const int x2 = nlp.add_variable({"x2", 0, 1e20, 1, 1});
    const int row = nlp.add_constraint({"product", 0, 0, 2});
    nlp.add_block(std::make_shared<Product>(load), {x1, x2}, {row});
    nlp.finalize();
  }
};

// The solution (x1, x2) = (2, 1.5) of the problem with load 3, written as
// solution.json writes it: the rows' values and the problem's digest.
OcpSolution solution_of(const BlockNlp& nlp) {
  OcpSolution s;
  s.names = {"x1", "x2"};
  s.values = {2.0, 1.5};
  s.constraint_names = {"product"};
  s.lambda = {0.5};
  s.z_lower = {0, 0};
  s.z_upper = {0.25, 0};
  s.problem_digest = problem_digest(nlp);
  nlp.evaluate_si(s.values, s.constraint_values);
  return s;
}

}  // namespace

TEST(WarmStart, OwnSolutionIsARestartAtTheTinyBoundDistance) {
  Problem p(3, 2);
  const WarmStartPoint w = read_warm_start({"test", solution_of(p.nlp)}, p.nlp);
  EXPECT_TRUE(w.has_multipliers);
  EXPECT_TRUE(w.same_problem);
  EXPECT_EQ(w.warm.bound_push, 1e-9);
}

TEST(WarmStart, NeighbourOfAnotherLoadGetsTheSolversDistance) {
  Problem written(3, 2), other(3.1, 2);
  EXPECT_EQ(problem_digest(written.nlp), problem_digest(other.nlp));  // same names and bounds
  const WarmStartPoint w = read_warm_start({"test", solution_of(written.nlp)}, other.nlp);
  EXPECT_TRUE(w.has_multipliers);
  EXPECT_FALSE(w.same_problem);  // its row computes -0.1 where it computed 0
  EXPECT_EQ(w.warm.bound_push, 0);
}

TEST(WarmStart, NeighbourOfAnotherBoundGetsTheSolversDistance) {
  Problem written(3, 2), other(3, 2.5);
  EXPECT_NE(problem_digest(written.nlp), problem_digest(other.nlp));
  const WarmStartPoint w = read_warm_start({"test", solution_of(written.nlp)}, other.nlp);
  EXPECT_FALSE(w.same_problem);
  EXPECT_EQ(w.warm.bound_push, 0);
}

TEST(WarmStart, SolutionWithoutItsProblemIsANeighbour) {
  // A solution.json of before the criterion (no digest, no row values).
  Problem p(3, 2);
  OcpSolution s = solution_of(p.nlp);
  s.problem_digest.clear();
  s.constraint_values.clear();
  const WarmStartPoint w = read_warm_start({"test", s}, p.nlp);
  EXPECT_TRUE(w.has_multipliers);
  EXPECT_FALSE(w.same_problem);
}
