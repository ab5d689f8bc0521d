#pragma once
// Every key of the case file (schema v1), declared once with its type, unit,
// default, range and meaning. The case reader accepts exactly these keys
// (anything else is an "unknown key" error), takes defaults and ranges from
// here, and docs/case-file.md is checked against this table by a test.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace slopelab::core {

enum class ValueKind {
  number,        // float or integer
  integer,
  string,
  boolean,
  string_list,   // ["a", "b"]
  point,         // [x, y]
  point_list,    // [[x, y], ...]
  number_list,   // [a, b, c, ...], each in the key's range
  number_pair,   // [a, b]
  number_or_pair,  // q or [q1, q2]
  table,         // [name] or name = { ... }
  table_array,   // [[name]]
};

struct Range {
  std::optional<double> min;
  bool min_inclusive = true;
  std::optional<double> max;
  bool max_inclusive = true;
};

struct KeySpec {
  std::string path;  // dotted, without array indices: "materials.cohesion"
  ValueKind kind = ValueKind::number;
  bool required = false;
  std::string unit;                     // as written in the file ("kPa")
  std::optional<double> default_number;  // numeric / boolean (0/1) default
  std::string default_text;             // shown in docs ("" = none)
  Range range;
  std::vector<std::string> choices;     // allowed strings (string, string_list)
  bool may_be_empty = false;            // a string list that may be [] (else at least one element)
  std::string help;
};

const std::vector<KeySpec>& case_schema();
// The declaration of a dotted path, or nullptr.
const KeySpec* find_key_spec(std::string_view path);
// The declared default of a key, for the initialisers of the settings
// structs (core/*_settings.h, core/case.h): a default is written once, in
// its key's declaration, and a struct built without a case file (tests,
// programs) holds the same values as one read from a file that leaves the
// key out. Throws std::logic_error when the key is not declared or has no
// default of that kind (a programming error, found by any test).
double declared_number(std::string_view path);
int declared_integer(std::string_view path);
bool declared_flag(std::string_view path);
std::string declared_text(std::string_view path);               // a string key, unquoted
std::vector<std::string> declared_list(std::string_view path);  // a string-list key
std::pair<double, double> declared_pair(std::string_view path);  // a number-pair key
// Declared children of a table path ("" = top level).
std::vector<const KeySpec*> child_key_specs(std::string_view table_path);

// "0 <= friction_angle < 70 deg", "one of bishop, spencer", …
std::string describe_allowed(const KeySpec& spec);
const char* kind_name(ValueKind kind);
// The whole schema as Markdown tables, one per table path (for docs).
std::string schema_markdown();

}  // namespace slopelab::core
