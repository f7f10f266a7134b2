#include "results.hpp"

#include "kitewake/core/atomic_file.hpp"

namespace kitewake {

void write_simulate_results(const std::filesystem::path& out, const std::string& table_file, NumberTable table,
                            nlohmann::json& summary, std::chrono::steady_clock::time_point started,
                            SimulateResult* result) {
  write_csv(out / table_file, table.columns, table.rows);
  summary["cpu_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const std::string text = summary.dump(2) + "\n";
  write_file_atomically(out / "summary.json", text);
  if (!result) return;
  result->mode = summary.value("mode", std::string());
  result->table_file = table_file;
  result->table = std::move(table);
  result->summary_json = text;
}

}  // namespace kitewake
