#include "ground/console/query_format.hpp"

#include <fmt/core.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string_view>
#include <vector>

namespace ffsim::ground::console {
namespace {

bool is_integer_text(std::string_view s) {
  std::size_t i = (!s.empty() && s[0] == '-') ? 1 : 0;
  if (i == s.size()) return false;
  if (s[i] == '0' && s.size() > i + 1) return false;  // canonical integers only ("007" stays text)
  for (; i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
  }
  return true;
}

// A finite decimal number as SQLite/fmt print them ("1.5", "-2e-05", "6878137"); not "inf", "nan", "0x1p3".
bool is_number_text(std::string_view s, double& value) {
  if (s.empty()) return false;
  for (const char c : s) {
    if (!((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E')) return false;
  }
  const std::string copy(s);
  char* end = nullptr;
  errno = 0;
  value = std::strtod(copy.c_str(), &end);
  return end != copy.c_str() && *end == '\0' && errno == 0 && std::isfinite(value);
}

std::size_t code_points(std::string_view s) {
  std::size_t n = 0;
  for (const char c : s) {
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++n;
  }
  return n;
}

// Escapes control characters, then cuts to max code points (0: no limit) with "...".
std::string display(std::string_view s, std::size_t max) {
  std::string out;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\x{:02x}", c);
    } else {
      out += ch;
    }
  }
  if (max == 0 || code_points(out) <= max) return out;
  const std::size_t keep = max > 3 ? max - 3 : 0;
  std::size_t points = 0;
  std::size_t i = 0;
  for (; i < out.size(); ++i) {
    if ((static_cast<unsigned char>(out[i]) & 0xC0) != 0x80) {
      if (points == keep) break;
      ++points;
    }
  }
  return out.substr(0, i) + "...";
}

}  // namespace

std::string format_table(const QueryResult& result, const TableFormat& format) {
  const std::size_t n = result.columns.size();
  std::vector<std::vector<std::string>> cells;
  cells.reserve(result.rows.size());
  std::vector<std::size_t> width(n, 0);
  std::vector<bool> numeric(n, true);
  std::vector<bool> any_value(n, false);
  std::vector<std::string> header(n);
  for (std::size_t c = 0; c < n; ++c) {
    header[c] = display(result.columns[c], format.max_cell_width);
    width[c] = code_points(header[c]);
  }
  for (const auto& row : result.rows) {
    std::vector<std::string> out(n);
    for (std::size_t c = 0; c < n && c < row.size(); ++c) {
      out[c] = display(row[c], format.max_cell_width);
      width[c] = std::max(width[c], code_points(out[c]));
      double v = 0.0;
      if (row[c] != "NULL") {
        any_value[c] = true;
        if (!is_number_text(row[c], v)) numeric[c] = false;
      }
    }
    cells.push_back(std::move(out));
  }
  const auto pad = [](const std::string& s, std::size_t w, bool right) {
    const std::string fill(w - code_points(s), ' ');
    return right ? fill + s : s + fill;
  };
  std::string text;
  const auto emit = [&](const std::vector<std::string>& row, bool is_header) {
    std::string line;
    for (std::size_t c = 0; c < n; ++c) {
      if (c) line += "  ";
      line += pad(row[c], width[c], !is_header && numeric[c] && any_value[c]);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    text += line + '\n';
  };
  if (n > 0) {
    emit(header, true);
    std::vector<std::string> dashes(n);
    for (std::size_t c = 0; c < n; ++c) dashes[c] = std::string(width[c], '-');
    emit(dashes, true);
    for (const auto& row : cells) emit(row, false);
  }
  if (format.footer) {
    const std::size_t rows = result.rows.size();
    if (result.truncated) {
      text += fmt::format("(first {} row{}; more not shown: raise the limit)\n", rows, rows == 1 ? "" : "s");
    } else {
      text += fmt::format("({} row{})\n", rows, rows == 1 ? "" : "s");
    }
  }
  return text;
}

std::string format_json(const QueryResult& result) {
  nlohmann::ordered_json doc;
  doc["columns"] = result.columns;
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : result.rows) {
    nlohmann::json r = nlohmann::json::array();
    for (const auto& cell : row) {
      double v = 0.0;
      if (cell == "NULL") {
        r.push_back(nullptr);
      } else if (is_integer_text(cell)) {
        errno = 0;
        const long long i = std::strtoll(cell.c_str(), nullptr, 10);
        if (errno == ERANGE) {
          r.push_back(std::strtod(cell.c_str(), nullptr));
        } else {
          r.push_back(static_cast<std::int64_t>(i));
        }
      } else if (is_number_text(cell, v)) {
        r.push_back(v);
      } else {
        r.push_back(cell);
      }
    }
    rows.push_back(std::move(r));
  }
  doc["rows"] = std::move(rows);
  doc["row_count"] = result.rows.size();
  doc["truncated"] = result.truncated;
  return doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + '\n';
}

}  // namespace ffsim::ground::console
