#include "core/output.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/version.h"

namespace slopelab::core {

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::filesystem::path temporary = path;
  temporary += ".tmp-" + std::to_string(::getpid());
  // A failed write (a full disk, a folder that is not writable) removes its
  // partial temporary file and leaves the earlier `path`, if any, intact.
  const auto fail = [&](const char* what, int code) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error(std::string(what) + " " + path.string() +
                             (code != 0 ? std::string(" (") + std::strerror(code) + ")" : std::string()));
  };
  {
    errno = 0;
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) fail("cannot write", errno);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) fail("error while writing", errno);
    out.close();
    if (!out) fail("error while writing", errno);
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary);
    throw std::runtime_error("cannot move " + temporary.string() + " to " + path.string() +
                             ": " + error.message());
  }
}

std::string html_escape(const std::string& text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (const char ch : text) switch (ch) {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      case '\'': escaped += "&#39;"; break;
      default: escaped += ch;
    }
  return escaped;
}

CsvTable::CsvTable(std::vector<std::string> header) : n_columns_(header.size()) {
  add_row(header);
  n_rows_ = 0;
}

void CsvTable::add_row(const std::vector<std::string>& values) {
  if (values.size() != n_columns_)
    throw std::logic_error("CSV row has " + std::to_string(values.size()) +
                           " values for " + std::to_string(n_columns_) + " columns");
  for (std::size_t i = 0; i < values.size(); ++i) {
    const bool quote = values[i].find_first_of(",\"\n") != std::string::npos;
    if (i) text_ += ',';
    if (quote) {
      text_ += '"';
      for (char ch : values[i]) text_ += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      text_ += '"';
    } else {
      text_ += values[i];
    }
  }
  text_ += '\n';
  ++n_rows_;
}

void CsvTable::add_row(const std::vector<double>& values) {
  std::vector<std::string> cells;
  cells.reserve(values.size());
  for (double value : values) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", value);
    cells.emplace_back(buffer);
  }
  add_row(cells);
}

std::string CsvTable::str() const { return text_; }

nlohmann::json summary_header(const std::string& command, const std::string& case_path,
                              const std::string& title, const std::string& input_json) {
  nlohmann::json header;
  header["program"] = "slopelab";
  header["version"] = slopelab::version_string;
  header["command"] = command;
  // A summary is written when its analysis has finished; a run that stops
  // with an error leaves "failed" instead (app/main.cc).
  header["status"] = "completed";
  header["case"] = case_path;
  header["title"] = title;
  header["input"] = nlohmann::json::parse(input_json, nullptr, false);
  return header;
}

}  // namespace slopelab::core
