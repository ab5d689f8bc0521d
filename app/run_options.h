#pragma once
// Options every analysis subcommand shares.
#include <string>

namespace slopelab::app {

struct RunOptions {
  std::string case_path;
  std::string output_dir;  // "" = results/<case stem>/
  bool json = false;       // print the summary on stdout
  bool quiet = false;      // no progress or notes on the terminal
  bool resume = false;     // runout: continue from the last checkpoint
};

// The folder results go to: the -o value, else results/<case file stem>.
std::string output_folder(const RunOptions& options);

}  // namespace slopelab::app
