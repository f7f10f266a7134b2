// Fuzz target: a CSV file through the strict reader, as each command reads
// one: simulate's trajectory (one wing, numbers only), probe's points and
// elements (a text column), optimize's interval controls of the single kite.
// Every cell of a table that reads is then read back. An error is an
// InputError whose every line starts with the file (fuzz_support.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/io/csv.hpp"

namespace {
struct Layout {
  std::vector<std::string> columns, text;
};
const std::vector<Layout>& layouts() {
  static const std::vector<Layout> l{
      {{"t", "x1", "y1", "z1", "CL1", "psi1"}, {}},
      {{"x", "y", "z"}, {}},
      {{"kind", "x", "y", "z", "gamma", "nx", "ny", "nz", "cx", "cy", "cz", "ds"}, {"kind"}},
      {{"t", "CL", "psi", "dl"}, {}},
  };
  return l;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = kitewake::fuzz::write_scratch("fuzzed.csv", std::string(reinterpret_cast<const char*>(data), size));
  for (const auto& layout : layouts()) {
    try {
      const kitewake::CsvTable t = kitewake::CsvTable::read(file, layout.columns, layout.text);
      for (std::size_t r = 0; r < t.rows(); ++r)
        for (const auto& c : layout.columns) {
          const bool is_text = std::find(layout.text.begin(), layout.text.end(), c) != layout.text.end();
          if (is_text) (void)t.text(r, c);
          else if (!std::isfinite(t.number(r, c))) std::abort();  // the reader promises finite numbers
        }
    } catch (const kitewake::InputError& e) {
      kitewake::fuzz::require_located(e.what());
    }
  }
  return 0;
}
