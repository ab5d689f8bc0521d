#include "app/run_options.h"

#include <CLI/CLI.hpp>

#include <filesystem>

namespace slopelab::app {

std::string output_folder(const RunOptions& options) {
  if (!options.output_dir.empty()) return options.output_dir;
  return (std::filesystem::path("results") / std::filesystem::path(options.case_path).stem())
      .string();
}

CLI::App* add_analysis_command(CLI::App& app, const std::string& name, const std::string& help,
                               RunOptions& options, const std::string& case_help) {
  CLI::App* command = app.add_subcommand(name, help);
  command->add_option("case", options.case_path, case_help)->required();
  command->add_option("-o,--output", options.output_dir,
                      "Result folder (default results/<case name>)");
  command->add_flag("--json", options.json, "Print the summary as JSON on stdout");
  command->add_flag("-q,--quiet", options.quiet, "No progress or notes on the terminal");
  // Not in the help: the tests' way to show that a NaN in a solver's state
  // is caught (docs/reliability.md).
  command->add_option("--inject-nan", options.inject_nan_at_step)->group("");
  return command;
}

}  // namespace slopelab::app
