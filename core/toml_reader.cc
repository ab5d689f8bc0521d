#include "core/toml_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace slopelab::core {

namespace {

// A TOML number as a double. toml++'s value<double>() refuses an integer
// that a double does not hold exactly (2^53 + 1 and beyond) and would leave
// nothing to read; the nearest double is what such an input means.
double number_of(const toml::node& node) {
  if (const auto* integer = node.as_integer()) return static_cast<double>(integer->get());
  return node.as_floating_point()->get();
}

std::string join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

const char* toml_type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time: return "a date/time";
    default: return "nothing";
  }
}

std::string format_value(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

void Diagnostics::error(const toml::source_region& where,
                        const std::string& key_path, const std::string& what) {
  std::ostringstream out;
  out << file_ << ":" << std::max<unsigned>(1, where.begin.line) << ":"
      << std::max<unsigned>(1, where.begin.column) << ": " << key_path << ": "
      << what;
  messages_.push_back(out.str());
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1,
                         diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

TableReader::TableReader(const toml::table& table, std::string display_path,
                         std::string schema_path, Diagnostics& diagnostics)
    : table_(&table),
      display_path_(std::move(display_path)),
      schema_path_(std::move(schema_path)),
      diagnostics_(&diagnostics) {}

std::string TableReader::key_path(const std::string& key) const {
  return join(display_path_, key);
}

toml::source_region TableReader::region(const std::string& key) const {
  if (const toml::node* node = table_->get(key)) return node->source();
  return table_->source();
}

void TableReader::error(const std::string& key, const std::string& what) const {
  diagnostics_->error(region(key), key_path(key), what);
}

const KeySpec& TableReader::spec(const std::string& key) const {
  const KeySpec* found = find_key_spec(join(schema_path_, key));
  // A key read by the code but not declared is a programming error: the
  // schema (and so the docs) must know every key.
  if (!found) throw std::logic_error("undeclared case key " + join(schema_path_, key));
  return *found;
}

void TableReader::reject_unknown_keys() {
  const auto declared = child_key_specs(schema_path_);
  for (auto&& [key, node] : *table_) {
    const std::string name(key.str());
    const bool known = std::any_of(declared.begin(), declared.end(), [&](const KeySpec* s) {
      return s->path == join(schema_path_, name);
    });
    if (known) continue;
    std::string best;
    std::size_t best_distance = 3;
    std::string allowed;
    for (const KeySpec* s : declared) {
      const std::string candidate = s->path.substr(s->path.rfind('.') + 1);
      allowed += (allowed.empty() ? "" : ", ") + candidate;
      const std::size_t distance = edit_distance(name, candidate);
      if (distance < best_distance && distance <= std::max<std::size_t>(1, candidate.size() / 2)) {
        best_distance = distance;
        best = candidate;
      }
    }
    std::string what = "unknown key";
    if (!best.empty()) what += " (did you mean '" + best + "'?)";
    what += " (expected one of: " + allowed + ")";
    diagnostics_->error(key.source(), join(display_path_, name), what);
  }
}

const toml::node* TableReader::find(const std::string& key) const {
  const KeySpec& declared = spec(key);
  const toml::node* node = table_->get(key);
  if (!node && declared.required)
    diagnostics_->error(table_->source(), key_path(key),
                        std::string("missing required key (expected ") +
                            describe_allowed(declared) + ")");
  return node;
}

void TableReader::type_error(const std::string& key, const toml::node& node) const {
  diagnostics_->error(node.source(), key_path(key),
                      std::string("wrong type: got ") + toml_type_name(node) +
                          " (expected " + kind_name(spec(key).kind) + ")");
}

bool TableReader::check_number(const std::string& key, const toml::node& node,
                               double value) const {
  if (!std::isfinite(value)) {
    diagnostics_->error(node.source(), key_path(key),
                        "not a finite number (expected " + describe_allowed(spec(key)) + ")");
    return false;
  }
  const Range& r = spec(key).range;
  const bool below = r.min && (r.min_inclusive ? value < *r.min : value <= *r.min);
  const bool beyond = r.max && (r.max_inclusive ? value > *r.max : value >= *r.max);
  if (below || beyond) {
    diagnostics_->error(node.source(), key_path(key),
                        format_value(value) + " is out of range (expected " +
                            describe_allowed(spec(key)) + ")");
    return false;
  }
  return true;
}

std::optional<double> TableReader::element_number(const std::string& key,
                                                  const toml::node& node) const {
  if (!node.is_number()) {
    diagnostics_->error(node.source(), key_path(key),
                        std::string("wrong type: an element is ") + toml_type_name(node) +
                            " (expected " + kind_name(spec(key).kind) + ")");
    return std::nullopt;
  }
  const double value = number_of(node);
  if (!std::isfinite(value)) {
    diagnostics_->error(node.source(), key_path(key), "an element is not a finite number");
    return std::nullopt;
  }
  return value;
}

std::optional<double> TableReader::number(const std::string& key) const {
  const toml::node* node = find(key);
  if (!node) return spec(key).default_number;
  if (!node->is_number()) {
    type_error(key, *node);
    return std::nullopt;
  }
  const double value = number_of(*node);
  if (!check_number(key, *node, value)) return std::nullopt;
  return value;
}

std::optional<long> TableReader::integer(const std::string& key) const {
  const toml::node* node = find(key);
  if (!node) {
    const auto fallback = spec(key).default_number;
    return fallback ? std::optional<long>(static_cast<long>(*fallback)) : std::nullopt;
  }
  if (!node->is_integer()) {
    type_error(key, *node);
    return std::nullopt;
  }
  const auto value = node->value<int64_t>().value();
  if (!check_number(key, *node, static_cast<double>(value))) return std::nullopt;
  return static_cast<long>(value);
}

std::optional<std::string> TableReader::string(const std::string& key) const {
  const toml::node* node = find(key);
  if (!node) {
    const std::string& text = spec(key).default_text;
    if (text.size() >= 2 && text.front() == '"') return text.substr(1, text.size() - 2);
    return std::nullopt;
  }
  if (!node->is_string()) {
    type_error(key, *node);
    return std::nullopt;
  }
  std::string value = node->value<std::string>().value();
  const auto& allowed = spec(key).choices;
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    diagnostics_->error(node->source(), key_path(key),
                        "'" + value + "' is not allowed (expected " +
                            describe_allowed(spec(key)) + ")");
    return std::nullopt;
  }
  return value;
}

std::optional<bool> TableReader::boolean(const std::string& key) const {
  const toml::node* node = find(key);
  if (!node) {
    const auto fallback = spec(key).default_number;
    return fallback ? std::optional<bool>(*fallback != 0.0) : std::nullopt;
  }
  if (!node->is_boolean()) {
    type_error(key, *node);
    return std::nullopt;
  }
  return node->value<bool>().value();
}

std::optional<std::vector<std::string>> TableReader::string_list(const std::string& key) const {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  const toml::array* array = node->as_array();
  if (!array) {
    type_error(key, *node);
    return std::nullopt;
  }
  const auto& allowed = spec(key).choices;
  std::vector<std::string> values;
  bool ok = true;
  for (const toml::node& element : *array) {
    if (!element.is_string()) {
      diagnostics_->error(element.source(), key_path(key),
                          std::string("wrong type: an element is ") +
                              toml_type_name(element) + " (expected a string)");
      ok = false;
      continue;
    }
    std::string value = element.value<std::string>().value();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
      diagnostics_->error(element.source(), key_path(key),
                          "'" + value + "' is not allowed (expected " +
                              describe_allowed(spec(key)) + ")");
      ok = false;
      continue;
    }
    values.push_back(std::move(value));
  }
  if (ok && values.empty() && !spec(key).may_be_empty) {
    diagnostics_->error(node->source(), key_path(key),
                        "empty list (expected at least one of " +
                            describe_allowed(spec(key)).substr(7) + ")");
    ok = false;
  }
  return ok ? std::optional(values) : std::nullopt;
}

std::optional<std::vector<double>> TableReader::number_list(const std::string& key) const {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  const toml::array* array = node->as_array();
  if (!array) {
    type_error(key, *node);
    return std::nullopt;
  }
  std::vector<double> values;
  bool ok = true;
  for (const toml::node& element : *array) {
    const auto value = element_number(key, element);
    if (!value || !check_number(key, element, *value)) {
      ok = false;
      continue;
    }
    values.push_back(*value);
  }
  if (ok && values.empty() && !spec(key).may_be_empty) {
    diagnostics_->error(node->source(), key_path(key), "empty list (expected at least one number)");
    ok = false;
  }
  return ok ? std::optional(values) : std::nullopt;
}

std::optional<std::vector<Point>> TableReader::point_list(const std::string& key) const {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  const toml::array* array = node->as_array();
  if (!array) {
    type_error(key, *node);
    return std::nullopt;
  }
  std::vector<Point> points;
  for (const toml::node& element : *array) {
    const toml::array* pair = element.as_array();
    if (!pair || pair->size() != 2) {
      diagnostics_->error(element.source(), key_path(key),
                          "point " + std::to_string(points.size()) +
                              " is not a pair [x, y] (expected " +
                              kind_name(ValueKind::point_list) + ")");
      return std::nullopt;
    }
    const auto x = element_number(key, *pair->get(0));
    const auto y = element_number(key, *pair->get(1));
    if (!x || !y) return std::nullopt;
    points.push_back({*x, *y});
  }
  return points;
}

std::optional<std::pair<double, double>> TableReader::pair_of_numbers(const std::string& key,
                                                                      const toml::node& node) const {
  const toml::array* array = node.as_array();
  if (!array || array->size() != 2) {
    type_error(key, node);
    return std::nullopt;
  }
  const auto first = element_number(key, *array->get(0));
  const auto second = element_number(key, *array->get(1));
  if (!first || !second) return std::nullopt;
  // Each element within the key's declared range, as a single number is.
  const bool first_ok = check_number(key, *array->get(0), *first);
  const bool second_ok = check_number(key, *array->get(1), *second);
  if (!first_ok || !second_ok) return std::nullopt;
  return std::pair{*first, *second};
}

std::optional<std::pair<double, double>> TableReader::number_pair(const std::string& key) const {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  const auto pair = pair_of_numbers(key, *node);
  if (pair && !(pair->first < pair->second)) {
    diagnostics_->error(node->source(), key_path(key),
                        "[" + format_value(pair->first) + ", " + format_value(pair->second) +
                            "] is not increasing (expected [a, b] with a < b)");
    return std::nullopt;
  }
  return pair;
}

std::optional<std::pair<double, double>> TableReader::number_or_pair(const std::string& key) const {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_number()) return pair_of_numbers(key, *node);
  const double value = number_of(*node);
  if (!check_number(key, *node, value)) return std::nullopt;
  return std::pair{value, value};
}

std::optional<TableReader> TableReader::table(const std::string& key) const {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  const toml::table* sub = node->as_table();
  if (!sub) {
    type_error(key, *node);
    return std::nullopt;
  }
  TableReader reader(*sub, key_path(key), join(schema_path_, key), *diagnostics_);
  reader.reject_unknown_keys();
  return reader;
}

std::vector<TableReader> TableReader::table_array(const std::string& key) const {
  const toml::node* node = find(key);
  std::vector<TableReader> readers;
  if (!node) return readers;
  const toml::array* array = node->as_array();
  if (!array || !array->is_array_of_tables()) {
    type_error(key, *node);
    return readers;
  }
  for (std::size_t i = 0; i < array->size(); ++i) {
    readers.emplace_back(*array->get(i)->as_table(),
                         key_path(key) + "[" + std::to_string(i) + "]",
                         join(schema_path_, key), *diagnostics_);
    readers.back().reject_unknown_keys();
  }
  return readers;
}

}  // namespace slopelab::core
