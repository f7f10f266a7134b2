// Fuzz target: a solution file (solution.json) given as optimize.warm_start,
// parsed and matched by name onto a small NLP (two variables, one row, as the
// warm start matches the OCP's). For any text: a warm start, or an
// InputError that names optimize.warm_start and the file (optimize puts the
// key's place in the scenario in front).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "commands/optimize/warm_start.hpp"
#include "fuzz_support.hpp"
#include "kitewake/core/error.hpp"

namespace {
class Product final : public kitewake::NlpBlockT<Product> {
 public:
  int num_inputs() const override { return 2; }
  int num_outputs() const override { return 1; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    out[0] = in[0] * in[1] - 3.0;
  }
};

const kitewake::BlockNlp& nlp() {
  static const std::unique_ptr<kitewake::BlockNlp> n = [] {
    auto p = std::make_unique<kitewake::BlockNlp>();
    const int x1 = p->add_variable({"x1", 0, 2, 1, 1});
    const int x2 = p->add_variable({"x2", 0, 1e20, 1, 1});
    const int row = p->add_constraint({"product", 0, 0, 2});
    p->add_block(std::make_shared<Product>(), {x1, x2}, {row});
    p->finalize();
    return p;
  }();
  return *n;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = kitewake::fuzz::write_scratch("solution.json", std::string(reinterpret_cast<const char*>(data), size));
  try {
    const kitewake::WarmStartSource source = kitewake::warm_start_file(file);
    (void)kitewake::read_warm_start(source, nlp());
  } catch (const kitewake::InputError& e) {
    const std::string message = e.what();
    if (message.rfind("optimize.warm_start: " + file.string(), 0) != 0) {
      std::fprintf(stderr, "A warm-start error that does not name its key and file:\n%s\n", message.c_str());
      std::abort();
    }
  }
  return 0;
}
