#include "module_support.hpp"

namespace kitewake::python {

py::array_t<double> matrix(const std::vector<std::vector<double>>& rows) {
  const std::size_t n = rows.size(), m = rows.empty() ? 0 : rows.front().size();
  py::array_t<double> a({n, m});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) v(i, j) = rows[i][j];
  return a;
}

py::array_t<double> vector(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

py::array_t<double> cube(const std::vector<std::vector<std::vector<double>>>& v) {
  const std::size_t a = v.size(), b = a ? v[0].size() : 0, c = b ? v[0][0].size() : 0;
  py::array_t<double> out({a, b, c});
  auto o = out.mutable_unchecked<3>();
  for (std::size_t i = 0; i < a; ++i)
    for (std::size_t j = 0; j < b; ++j)
      for (std::size_t k = 0; k < c; ++k) o(i, j, k) = v[i][j][k];
  return out;
}

py::dict columns_of(const NumberTable& t) {
  py::dict d;
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    std::vector<double> col;
    for (const auto& r : t.rows) col.push_back(r[c]);
    d[py::str(t.columns[c])] = vector(col);
  }
  return d;
}

py::object json_loads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

}  // namespace kitewake::python
