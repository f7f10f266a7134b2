// The subcommands that run a scenario or a sweep file, one per entry of the
// command table: FILE, --out (prepared before the run: a path that cannot be
// a writable directory is bad input), the entry's options, then its engine.

#include <fmt/format.h>

#include <list>
#include <memory>

#include "commands.hpp"
#include "kitewake/commands/command_table.hpp"
#include "kitewake/core/atomic_file.hpp"

namespace fs = std::filesystem;

namespace kitewake::cli {

void add_run_commands(CLI::App& app, const GlobalOptions& global) {
  // One call per subcommand, alive as long as the App (CLI11 writes into it).
  static std::list<CommandCall> calls;
  static std::list<std::map<std::string, std::string>> option_values;
  static std::list<std::string> strings;
  for (const CommandEntry& entry : command_table()) {
    CommandCall& call = calls.emplace_back();
    auto& values = option_values.emplace_back();
    std::string& file = strings.emplace_back();
    std::string& out = strings.emplace_back();
    auto* sub = app.add_subcommand(entry.name, entry.summary);
    sub->add_option("FILE", file, entry.file_help)->required();
    sub->add_option("--out", out, entry.out_help)->required()->type_name(entry.out_is_file ? "FILE" : "DIR");
    for (const auto& o : entry.options) {
      auto* opt = sub->add_option(o.flag, values[o.flag], o.help)->type_name(o.type_name);
      if (o.required) opt->required();
    }
    sub->callback([&entry, &call, &values, &file, &out, &global] {
      call.file = file;
      call.out = out;
      call.options = values;
      call.plugin_dirs.assign(global.plugin_path.begin(), global.plugin_path.end());
      const fs::path out_path(out);
      if (!entry.prepares_its_output)
        prepare_output_directory(entry.out_is_file ? (out_path.has_parent_path() ? out_path.parent_path() : ".")
                                                   : out_path);
      if (entry.run(call)) fmt::print("{}: wrote {}\n", file, out);
    });
  }
}

}  // namespace kitewake::cli
