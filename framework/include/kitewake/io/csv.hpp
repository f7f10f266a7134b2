#pragma once
// Strict CSV input: a header naming the columns, one record per line. Every
// problem is an InputError naming file, line and column: a missing or unknown
// column (with the nearest valid name), a short or long row, a cell that is
// not a finite number. Blank lines and lines starting with '#' are skipped.

#include <filesystem>
#include <string>
#include <vector>

#include "kitewake/core/export.hpp"

namespace kitewake {

class KITEWAKE_API CsvTable {
 public:
  // `columns`: every column the file must have (any order, no others).
  // `text_columns`: those of them that hold text; all others must be numbers.
  static CsvTable read(const std::filesystem::path& file, const std::vector<std::string>& columns,
                       const std::vector<std::string>& text_columns = {});

  std::size_t rows() const { return numbers_.size(); }
  double number(std::size_t row, const std::string& column) const;
  const std::string& text(std::size_t row, const std::string& column) const;
  int line(std::size_t row) const { return lines_[row]; }  // 1-based line in the file
  const std::string& file() const { return file_; }
  // "file:line" of a row, for messages about its values.
  std::string where(std::size_t row) const;

 private:
  std::size_t index(const std::string& column) const;
  std::string file_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> numbers_;
  std::vector<std::vector<std::string>> texts_;
  std::vector<int> lines_;
};

// Writes a table of numbers with a header, atomically, full precision.
KITEWAKE_API void write_csv(const std::filesystem::path& file, const std::vector<std::string>& columns,
                            const std::vector<std::vector<double>>& rows);

// A command's table of numbers as it writes it to a CSV file, for callers in
// code (the Python module): the header and the rows.
struct NumberTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

}  // namespace kitewake
