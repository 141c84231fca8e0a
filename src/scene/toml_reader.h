// Reading TOML tables with every key checked: type, range, unknown keys rejected with a
// suggestion, every error an InputError naming file, line, field and rule. Used by the scene
// reader and the campaign reader.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "common/error.h"
#include "common/vec3.h"

namespace swarmsim {

// Edit distance, for "did you mean" suggestions.
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1] ? 1u : 0u)});
      diag = up;
    }
  }
  return row[b.size()];
}

inline int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

// Reads the keys of one TOML table, remembering which were asked for, so that the rest can be
// rejected as unknown.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, std::string file)
      : table_(table), path_(std::move(path)), file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  std::string field(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& rule,
                         const toml::node* n = nullptr) const {
    int line = n ? line_of(*n) : line_of(table_);
    throw InputError(file_, field(key), rule, line);
  }

  const toml::node* find(const std::string& key) {
    known_.insert(key);
    return table_.get(key);
  }
  const toml::node& require(const std::string& key) {
    const toml::node* n = find(key);
    if (!n) {
      // A near-miss spelling among the table's keys is the likely cause: name it.
      for (const auto& [k, v] : table_) {
        const std::string other(k.str());
        if (other != key && edit_distance(other, key) <= 2)
          throw InputError(file_, field(other), "unknown key (did you mean '" + field(key) +
                                                    "'?)", line_of(v));
      }
      fail(key, "is missing (required)");
    }
    return *n;
  }

  double number(const std::string& key, const toml::node& n) const {
    double v;
    if (n.is_integer()) {
      v = static_cast<double>(n.as_integer()->get());
    } else if (n.is_floating_point()) {
      v = n.as_floating_point()->get();
    } else {
      fail(key, std::string("must be a number, got ") + type_name(n), &n);
    }
    if (!std::isfinite(v)) fail(key, "must be a finite number", &n);
    if (std::fabs(v) > 1e12) fail(key, "must be at most 1e12 in magnitude", &n);
    return v;
  }
  double number(const std::string& key) { return number(key, require(key)); }
  double number_or(const std::string& key, double fallback) {
    const toml::node* n = find(key);
    return n ? number(key, *n) : fallback;
  }
  long long integer(const std::string& key, const toml::node& n) const {
    if (!n.is_integer()) fail(key, std::string("must be an integer, got ") + type_name(n), &n);
    return n.as_integer()->get();
  }
  long long integer(const std::string& key) { return integer(key, require(key)); }
  long long integer_or(const std::string& key, long long fallback) {
    const toml::node* n = find(key);
    return n ? integer(key, *n) : fallback;
  }
  bool boolean_or(const std::string& key, bool fallback) {
    const toml::node* n = find(key);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(key, std::string("must be true or false, got ") + type_name(*n), n);
    return n->as_boolean()->get();
  }
  std::string string(const std::string& key) {
    const toml::node& n = require(key);
    if (!n.is_string()) fail(key, std::string("must be a string, got ") + type_name(n), &n);
    return n.as_string()->get();
  }
  std::string string_or(const std::string& key, const std::string& fallback) {
    const toml::node* n = find(key);
    if (!n) return fallback;
    if (!n->is_string()) fail(key, std::string("must be a string, got ") + type_name(*n), n);
    return n->as_string()->get();
  }
  Vec3 vec3(const std::string& key) {
    const toml::node& n = require(key);
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3) fail(key, "must be an array of 3 numbers [x, y, z]", &n);
    Vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = number(key + "[" + std::to_string(i) + "]", *a->get(i));
    return v;
  }
  Vec3 vec3_or(const std::string& key, Vec3 fallback) { return find(key) ? vec3(key) : fallback; }
  const toml::table* subtable(const std::string& key, bool required) {
    const toml::node* n = required ? &require(key) : find(key);
    if (!n) return nullptr;
    if (!n->is_table()) fail(key, "must be a table [" + field(key) + "]", n);
    return n->as_table();
  }
  const toml::array* array_of_tables(const std::string& key, bool required) {
    const toml::node* n = required ? &require(key) : find(key);
    if (!n) return nullptr;
    if (!n->is_array_of_tables() && !(n->is_array() && n->as_array()->empty()))
      fail(key, "must be an array of tables [[" + field(key) + "]]", n);
    return n->as_array();
  }

  // Rejects every key that was never asked for, suggesting the nearest known one.
  void reject_unknown() const {
    for (const auto& [k, v] : table_) {
      const std::string key(k.str());
      if (known_.count(key)) continue;
      std::string best;
      std::size_t best_d = std::numeric_limits<std::size_t>::max();
      for (const auto& cand : known_) {
        const std::size_t d = edit_distance(key, cand);
        if (d < best_d) best_d = d, best = cand;
      }
      std::string rule = "unknown key";
      if (!best.empty() && best_d <= std::max<std::size_t>(2, key.size() / 3))
        rule += " (did you mean '" + field(best) + "'?)";
      throw InputError(file_, field(key), rule, line_of(v));
    }
  }

 private:
  static const char* type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a float";
      case toml::node_type::boolean: return "a boolean";
      case toml::node_type::array: return "an array";
      case toml::node_type::table: return "a table";
      default: return "a date/time";
    }
  }
  const toml::table& table_;
  std::string path_, file_;
  std::set<std::string> known_;
};

// Parses TOML text. The TOML library never sees a byte outside ASCII: UTF-8 in comments and
// strings is rewritten first (scene/toml_lexer.cpp), NUL bytes and UTF-8 elsewhere are refused.
// Throws InputError naming `source` and the line.
toml::table parse_toml(const std::string& text, const std::string& source);

struct PlannerSettings;
// Reads the keys of a [planner] table into p, with the scene reader's rules (types, ranges,
// unknown keys). Throws InputError.
void read_planner_settings(TableReader& r, PlannerSettings& p);

}  // namespace swarmsim
