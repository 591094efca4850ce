#pragma once
// The one strict, located YAML reader of ffsim's input files: the scenario, the flight-software file of a
// spacecraft (services/scenario), the `ffsim astro compare` case files (app/astro_case_yaml) and the
// scenario recorded in an archive (ground/console/archive_data). Every key must be asked for (else "unknown
// key"), every value has a type and a range, and every problem is recorded as "FILE:LINE: FIELD: problem"
// (LINE 1-based from yaml-cpp's Mark; a value that came from `--set K=V` is located as "FILE: --set K=V").
// Problems are collected, not thrown; the caller reports them all at once.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ffsim::scenario::yaml {

class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}

  // field is a display path ("nav.filter", "spacecraft[2].fuel_kg"); mark from yaml-cpp (line < 0: none).
  void error(const YAML::Mark& mark, const std::string& field, const std::string& problem);
  void note_override(const std::string& field, const std::string& set_text) { overridden_[field] = set_text; }
  // The location prefix of a field: "FILE: --set K=V" when the field (or a parent) was overridden.
  std::string location(const YAML::Mark& mark, const std::string& field) const;

  bool ok() const { return messages_.empty(); }
  std::string text() const;  // one problem per line
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::map<std::string, std::string> overridden_;
  std::vector<std::string> messages_;
};

// A closed/open numeric interval for range checks; text() as "(0, inf)" etc.
struct Range {
  double lo = -1e308;
  double hi = 1e308;
  bool lo_closed = true;
  bool hi_closed = true;
  bool contains(double v) const;
  std::string text() const;
  static Range positive() { return {0.0, 1e308, false, true}; }
  static Range non_negative() { return {0.0, 1e308, true, true}; }
  static Range closed(double a, double b) { return {a, b, true, true}; }
  static Range half_open(double a, double b) { return {a, b, true, false}; }  // [a, b)
  static Range open(double a, double b) { return {a, b, false, false}; }
  static Range any() { return {}; }
};

std::string join_field(const std::string& parent, const std::string& key);  // "a" + "b" → "a.b"
std::string index_field(const std::string& parent, std::size_t index);      // "a" + 2 → "a[2]"
std::string format_double(double v);                                        // shortest exact-enough text

class MapReader {
 public:
  // node may be null/undefined (an absent section: every key is absent); anything but a map is an error.
  MapReader(Diagnostics& diag, const YAML::Node& node, std::string field, const YAML::Mark& parent_mark = {});

  bool has(const std::string& key) const;
  std::string field(const std::string& key) const { return join_field(field_, key); }
  const std::string& path() const { return field_; }  // this map's own display path
  YAML::Mark mark() const { return mark_; }
  YAML::Mark mark_of(const std::string& key) const;  // the key's mark (the map's when absent)
  YAML::Node node(const std::string& key);           // marks the key as known; undefined when absent
  MapReader child(const std::string& key) { return MapReader(diag_, node(key), field(key), mark_of(key)); }
  Diagnostics& diagnostics() { return diag_; }
  void error(const std::string& key, const std::string& problem) {
    diag_.error(mark_of(key), field(key), problem);
  }
  void missing(const std::string& key) { diag_.error(mark_, field(key), "missing required field"); }

  // Each reads `key` into `out` when present and valid (out keeps its default otherwise); returns whether the
  // key was present and valid. required: a missing key is an error.
  bool number(const std::string& key, double& out, Range range = Range::any(), bool required = false);
  // Degrees in the file, radians in out.
  bool angle_deg(const std::string& key, double& out_rad, Range range_deg = Range::any(),
                 bool required = false);
  bool integer(const std::string& key, std::int64_t& out, std::int64_t lo, std::int64_t hi,
               bool required = false);
  bool uinteger(const std::string& key, std::uint64_t& out, std::uint64_t lo, std::uint64_t hi,
                bool required = false);
  bool uint32(const std::string& key, std::uint32_t& out, std::uint32_t lo, std::uint32_t hi,
              bool required = false);
  bool boolean(const std::string& key, bool& out, bool required = false);
  bool string(const std::string& key, std::string& out, bool required = false);
  // A string that must be one of `allowed`: else "bad value 'X' (expected a|b|c)".
  bool one_of(const std::string& key, std::string& out, const std::vector<std::string>& allowed,
              bool required = false);
  // A sequence of exactly 3 numbers [x, y, z] (out[0..2]).
  bool vec3(const std::string& key, double (&out)[3], bool required = false);
  template <class E>
  bool enumeration(const std::string& key, E& out, const std::vector<std::pair<std::string, E>>& names,
                   bool required = false) {
    std::string text;
    if (!string(key, text, required)) return false;
    for (const auto& [name, value] : names) {
      if (name == text) {
        out = value;
        return true;
      }
    }
    std::string list;
    for (const auto& [name, value] : names) list += (list.empty() ? "" : "|") + name;
    error(key, "bad value '" + text + "' (expected " + list + ")");
    return false;
  }

  // Reports every key present in the file but never asked for.
  void finish();

 private:
  const YAML::Node* scalar_node(const std::string& key, bool required, const char* what);

  Diagnostics& diag_;
  std::string field_;
  YAML::Mark mark_;
  bool valid_ = false;
  std::vector<std::pair<std::string, YAML::Node>> entries_;  // in file order
  std::map<std::string, YAML::Mark> key_marks_;
  std::vector<std::string> asked_;
  std::vector<std::string> used_;
  YAML::Node scratch_;
};

}  // namespace ffsim::scenario::yaml
