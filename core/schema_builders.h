#pragma once
// Small builders for key declarations, so that each declaration in
// core/case_schema.cc and core/case_<analysis>.cc reads as one line of the
// case-file reference: required(unit(above(key(path, kind, help), 0), "kPa")).
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/case_schema.h"

namespace slopelab::core::schema {

using K = ValueKind;

inline KeySpec key(std::string path, ValueKind kind, std::string help) {
  KeySpec spec;
  spec.path = std::move(path);
  spec.kind = kind;
  spec.help = std::move(help);
  return spec;
}
inline KeySpec required(KeySpec spec) {
  spec.required = true;
  return spec;
}
// A string list whose empty value [] is meaningful (sph.walls = []: no wall).
inline KeySpec may_be_empty(KeySpec spec) {
  spec.may_be_empty = true;
  return spec;
}
inline KeySpec unit(KeySpec spec, std::string text) {
  spec.unit = std::move(text);
  return spec;
}
// A number as the case-file reference and the error messages print it
// (shortest of fixed or scientific, 6 significant digits: 0.01, 1e+06).
inline std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// A numeric (or boolean: 0/1) default, shown as `text` (default: the number).
inline KeySpec fallback(KeySpec spec, double value, std::string text = "") {
  spec.default_number = value;
  if (text.empty()) text = format_number(value);
  spec.default_text = std::move(text);
  return spec;
}
// A default shown in the docs only (strings, lists): the reader applies it.
inline KeySpec fallback_text(KeySpec spec, std::string text) {
  spec.default_text = std::move(text);
  return spec;
}
inline KeySpec range(KeySpec spec, std::optional<double> min, bool min_inclusive,
                     std::optional<double> max, bool max_inclusive) {
  spec.range = {min, min_inclusive, max, max_inclusive};
  return spec;
}
inline KeySpec at_least(KeySpec spec, double min) { return range(std::move(spec), min, true, {}, true); }
inline KeySpec above(KeySpec spec, double min) { return range(std::move(spec), min, false, {}, true); }
inline KeySpec choices(KeySpec spec, std::vector<std::string> allowed) {
  spec.choices = std::move(allowed);
  return spec;
}

}  // namespace slopelab::core::schema
