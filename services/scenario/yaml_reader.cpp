#include "services/scenario/yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

namespace ffsim::scenario::yaml {

void Diagnostics::error(const YAML::Mark& mark, const std::string& field, const std::string& problem) {
  messages_.push_back(location(mark, field) + ": " + field + ": " + problem);
}

std::string Diagnostics::location(const YAML::Mark& mark, const std::string& field) const {
  // The override of the field itself or of one of its parents ("nav" covers "nav.filter").
  for (const auto& [path, text] : overridden_) {
    if (field == path || (field.size() > path.size() && field.compare(0, path.size(), path) == 0 &&
                          (field[path.size()] == '.' || field[path.size()] == '['))) {
      return file_ + ": --set " + text;
    }
  }
  if (mark.line < 0) return file_;
  return file_ + ":" + std::to_string(mark.line + 1);
}

std::string Diagnostics::text() const {
  std::string out;
  for (const auto& m : messages_) {
    if (!out.empty()) out += '\n';
    out += m;
  }
  return out;
}

bool Range::contains(double v) const {
  const bool lo_ok = lo_closed ? v >= lo : v > lo;
  const bool hi_ok = hi_closed ? v <= hi : v < hi;
  return lo_ok && hi_ok;
}

std::string Range::text() const {
  const auto bound = [](double v) {
    if (v >= 1e308) return std::string("inf");
    if (v <= -1e308) return std::string("-inf");
    return format_double(v);
  };
  return std::string(lo_closed ? "[" : "(") + bound(lo) + ", " + bound(hi) + (hi_closed ? "]" : ")");
}

std::string join_field(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string index_field(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

std::string format_double(double v) {
  // Shortest of %.15g / %.16g / %.17g that reads back exactly.
  char buf[64];
  for (int prec = 15; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

MapReader::MapReader(Diagnostics& diag, const YAML::Node& node, std::string field,
                     const YAML::Mark& parent_mark)
    : diag_(diag), field_(std::move(field)), mark_(parent_mark) {
  if (!node.IsDefined() || node.IsNull()) {
    valid_ = true;  // an absent or empty section: all defaults
    return;
  }
  mark_ = node.Mark();
  if (!node.IsMap()) {
    diag_.error(mark_, field_.empty() ? std::string("(document)") : field_, "expected a map of keys");
    return;
  }
  valid_ = true;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar()) {
      diag_.error(it->first.Mark(), field_.empty() ? std::string("(document)") : field_,
                  "a key must be a plain scalar");
      continue;
    }
    const std::string key = it->first.Scalar();
    if (key_marks_.count(key) != 0) {
      diag_.error(it->first.Mark(), join_field(field_, key),
                  "duplicate key (first at line " + std::to_string(key_marks_[key].line + 1) + ")");
      continue;
    }
    key_marks_[key] = it->first.Mark();
    entries_.emplace_back(key, it->second);
  }
}

bool MapReader::has(const std::string& key) const { return key_marks_.count(key) != 0; }

YAML::Mark MapReader::mark_of(const std::string& key) const {
  const auto it = key_marks_.find(key);
  return it == key_marks_.end() ? mark_ : it->second;
}

YAML::Node MapReader::node(const std::string& key) {
  asked_.push_back(key);
  for (const auto& [k, v] : entries_) {
    if (k == key) {
      used_.push_back(key);
      return v;
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

const YAML::Node* MapReader::scalar_node(const std::string& key, bool required, const char* what) {
  asked_.push_back(key);
  for (const auto& [k, v] : entries_) {
    if (k != key) continue;
    used_.push_back(key);
    if (v.IsNull()) {
      error(key, std::string("missing value (expected ") + what + ")");
      return nullptr;
    }
    if (!v.IsScalar()) {
      error(key, std::string("wrong type: expected ") + what + ", got a " + (v.IsMap() ? "map" : "sequence"));
      return nullptr;
    }
    scratch_.reset(v);
    return &scratch_;
  }
  if (required) missing(key);
  return nullptr;
}

bool MapReader::number(const std::string& key, double& out, Range range, bool required) {
  const YAML::Node* n = scalar_node(key, required, "a number");
  if (n == nullptr) return false;
  double v = 0.0;
  try {
    v = n->as<double>();
  } catch (const YAML::Exception&) {
    error(key, "wrong type: expected a number, got '" + n->Scalar() + "'");
    return false;
  }
  if (!std::isfinite(v)) {
    error(key, "expected a finite number, got '" + n->Scalar() + "'");
    return false;
  }
  if (!range.contains(v)) {
    error(key, "out of range: " + n->Scalar() + " not in " + range.text());
    return false;
  }
  out = v;
  return true;
}

bool MapReader::angle_deg(const std::string& key, double& out_rad, Range range_deg, bool required) {
  double deg = out_rad * 180.0 / std::numbers::pi;
  if (!number(key, deg, range_deg, required)) return false;
  out_rad = deg * std::numbers::pi / 180.0;
  return true;
}

bool MapReader::integer(const std::string& key, std::int64_t& out, std::int64_t lo, std::int64_t hi,
                        bool required) {
  const YAML::Node* n = scalar_node(key, required, "an integer");
  if (n == nullptr) return false;
  const std::string& s = n->Scalar();
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) {
    error(key, "wrong type: expected an integer, got '" + s + "'");
    return false;
  }
  if (v < lo || v > hi) {
    error(key, "out of range: " + s + " not in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return false;
  }
  out = v;
  return true;
}

bool MapReader::uinteger(const std::string& key, std::uint64_t& out, std::uint64_t lo, std::uint64_t hi,
                         bool required) {
  const YAML::Node* n = scalar_node(key, required, "a non-negative integer");
  if (n == nullptr) return false;
  const std::string& s = n->Scalar();
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (!s.empty() && s[0] == '-') {
    error(key, "out of range: " + s + " is negative");
    return false;
  }
  if (ec == std::errc::result_out_of_range) {
    error(key, "out of range: " + s + " does not fit 64 bits");
    return false;
  }
  if (ec != std::errc() || ptr != s.data() + s.size()) {
    error(key, "wrong type: expected a non-negative integer, got '" + s + "'");
    return false;
  }
  if (v < lo || v > hi) {
    error(key, "out of range: " + s + " not in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return false;
  }
  out = v;
  return true;
}

bool MapReader::uint32(const std::string& key, std::uint32_t& out, std::uint32_t lo, std::uint32_t hi,
                       bool required) {
  std::uint64_t v = out;
  if (!uinteger(key, v, lo, hi, required)) return false;
  out = static_cast<std::uint32_t>(v);
  return true;
}

bool MapReader::boolean(const std::string& key, bool& out, bool required) {
  const YAML::Node* n = scalar_node(key, required, "true|false");
  if (n == nullptr) return false;
  const std::string& s = n->Scalar();
  if (s == "true" || s == "True" || s == "TRUE") {
    out = true;
  } else if (s == "false" || s == "False" || s == "FALSE") {
    out = false;
  } else {
    error(key, "wrong type: expected true|false, got '" + s + "'");
    return false;
  }
  return true;
}

bool MapReader::string(const std::string& key, std::string& out, bool required) {
  const YAML::Node* n = scalar_node(key, required, "a string");
  if (n == nullptr) return false;
  out = n->Scalar();
  return true;
}

bool MapReader::one_of(const std::string& key, std::string& out, const std::vector<std::string>& allowed,
                       bool required) {
  std::string text;
  if (!string(key, text, required)) return false;
  if (std::find(allowed.begin(), allowed.end(), text) != allowed.end()) {
    out = text;
    return true;
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : "|") + a;
  error(key, "bad value '" + text + "' (expected " + list + ")");
  return false;
}

bool MapReader::vec3(const std::string& key, double (&out)[3], bool required) {
  const YAML::Node n = node(key);
  if (!n.IsDefined()) {
    if (required) missing(key);
    return false;
  }
  if (!n.IsSequence() || n.size() != 3) {
    error(key, "wrong type: expected a list of 3 numbers [x, y, z]");
    return false;
  }
  double v[3];
  for (std::size_t k = 0; k < 3; ++k) {
    const YAML::Node e = n[k];
    const std::string f = index_field(field(key), k);
    if (!e.IsScalar()) {
      diag_.error(e.Mark(), f, "wrong type: expected a number");
      return false;
    }
    try {
      v[k] = e.as<double>();
    } catch (const YAML::Exception&) {
      diag_.error(e.Mark(), f, "wrong type: expected a number, got '" + e.Scalar() + "'");
      return false;
    }
    if (!std::isfinite(v[k])) {
      diag_.error(e.Mark(), f, "expected a finite number, got '" + e.Scalar() + "'");
      return false;
    }
  }
  for (int k = 0; k < 3; ++k) out[k] = v[k];
  return true;
}

void MapReader::finish() {
  if (!valid_) return;
  for (const auto& [key, value] : entries_) {
    if (std::find(used_.begin(), used_.end(), key) != used_.end()) continue;
    std::vector<std::string> known = asked_;
    std::sort(known.begin(), known.end());
    known.erase(std::unique(known.begin(), known.end()), known.end());
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    diag_.error(mark_of(key), field(key),
                "unknown key" + (list.empty() ? "" : " (expected one of: " + list + ")"));
  }
}

}  // namespace ffsim::scenario::yaml
