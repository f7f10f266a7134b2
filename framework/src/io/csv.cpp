#include "kitewake/io/csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/core/text.hpp"
#include "kitewake/io/input_file.hpp"

namespace kitewake {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Splits a line at commas; `starts` gets each cell's 1-based column.
std::vector<std::string> split(const std::string& line, std::vector<int>& starts) {
  std::vector<std::string> cells;
  starts.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string raw = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto lead = raw.find_first_not_of(" \t");
    starts.push_back(static_cast<int>(start + (lead == std::string::npos ? 0 : lead)) + 1);
    cells.push_back(trim(raw));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& path, const std::vector<std::string>& columns,
                        const std::vector<std::string>& text_columns) {
  CsvTable t;
  t.file_ = path.string();
  std::istringstream in(read_input_file(path));
  std::string line;
  int lineno = 0;
  std::vector<int> starts;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    header = split(s, starts);
    break;
  }
  if (header.empty()) throw InputError(t.file_ + ": empty file; expected the header " + join(columns, ","));
  std::vector<std::string> errors;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (std::find(columns.begin(), columns.end(), header[i]) == columns.end())
      errors.push_back(fmt::format("{}:{}:{}: unknown column '{}'{}; expected {}", t.file_, lineno, starts[i],
                                   header[i], did_you_mean(header[i], columns), join(columns, ",")));
    else if (std::count(header.begin(), header.end(), header[i]) > 1)
      errors.push_back(fmt::format("{}:{}:{}: column '{}' appears twice", t.file_, lineno, starts[i], header[i]));
  }
  for (const auto& c : columns)
    if (std::find(header.begin(), header.end(), c) == header.end())
      errors.push_back(fmt::format("{}:{}: missing column '{}'; expected {}", t.file_, lineno, c, join(columns, ",")));
  if (!errors.empty()) throw InputError(join(errors, "\n"));
  t.columns_ = header;

  while (std::getline(in, line)) {
    ++lineno;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    const auto cells = split(line, starts);
    if (cells.size() != header.size()) {
      errors.push_back(fmt::format("{}:{}: {} values, the header has {}", t.file_, lineno, cells.size(), header.size()));
      continue;
    }
    std::vector<double> nums(header.size(), 0.0);
    std::vector<std::string> texts(header.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (std::find(text_columns.begin(), text_columns.end(), header[i]) != text_columns.end()) {
        texts[i] = cells[i];
        continue;
      }
      char* end = nullptr;
      errno = 0;
      const double x = std::strtod(cells[i].c_str(), &end);
      if (cells[i].empty() || end != cells[i].c_str() + cells[i].size() || !std::isfinite(x) || errno == ERANGE)
        errors.push_back(fmt::format("{}:{}:{}: column '{}': '{}' is not a finite number", t.file_, lineno,
                                     starts[i], header[i], cells[i]));
      nums[i] = x;
    }
    t.numbers_.push_back(std::move(nums));
    t.texts_.push_back(std::move(texts));
    t.lines_.push_back(lineno);
    if (errors.size() >= 20) break;
  }
  if (!errors.empty()) throw InputError(join(errors, "\n"));
  return t;
}

std::size_t CsvTable::index(const std::string& column) const {
  const auto it = std::find(columns_.begin(), columns_.end(), column);
  if (it == columns_.end()) throw InputError(file_ + ": no column '" + column + "'");
  return static_cast<std::size_t>(it - columns_.begin());
}

double CsvTable::number(std::size_t row, const std::string& column) const { return numbers_.at(row)[index(column)]; }

const std::string& CsvTable::text(std::size_t row, const std::string& column) const {
  return texts_.at(row)[index(column)];
}

std::string CsvTable::where(std::size_t row) const { return fmt::format("{}:{}", file_, lines_.at(row)); }

void write_csv(const std::filesystem::path& file, const std::vector<std::string>& columns,
               const std::vector<std::vector<double>>& rows) {
  std::string out = join(columns, ",") + "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (!std::isfinite(r[i]))
        throw RunError(fmt::format("{}: refusing to write a non-finite value in column '{}'", file.string(),
                                   i < columns.size() ? columns[i] : "?"));
      out += fmt::format("{}{:.17g}", i ? "," : "", r[i]);
    }
    out += "\n";
  }
  write_file_atomically(file, out);
}

}  // namespace kitewake
