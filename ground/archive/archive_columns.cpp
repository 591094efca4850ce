#include "ground/archive/archive_columns.hpp"

#include <array>

#include "astro/packed_covariance.hpp"

namespace ffsim::ground::columns {
namespace {

// Unit suffixes of the contract's field names (STYLE §2); an array's axis letter goes before them.
constexpr std::array<std::string_view, 10> kUnits = {"m", "mps", "mps2",  "kg",  "n",
                                                     "s", "rad", "radps", "deg", "ns"};

bool is_unit(std::string_view s) {
  for (const auto u : kUnits) {
    if (u == s) return true;
  }
  return false;
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

std::string join(std::string_view prefix, std::string_view name) {
  if (prefix.empty()) return std::string(name);
  std::string out(prefix);
  out += '_';
  out += name;
  return out;
}

std::string element_name(std::string_view base, std::size_t i, std::size_t n) {
  if (n == 3) {
    static constexpr std::array<char, 3> kAxis = {'x', 'y', 'z'};
    const auto pos = base.rfind('_');
    if (pos != std::string_view::npos && is_unit(base.substr(pos + 1))) {
      return std::string(base.substr(0, pos)) + '_' + kAxis[i] + std::string(base.substr(pos));
    }
    return std::string(base) + '_' + kAxis[i];
  }
  if (n == astro::kPackedCov6 && ends_with(base, "cov")) {  // astro/packed_covariance.hpp
    for (std::size_t row = 0; row < 6; ++row) {
      for (std::size_t col = row; col < 6; ++col) {
        if (astro::packed_upper_index(row, col) == i)
          return std::string(base) + '_' + std::to_string(row) + std::to_string(col);
      }
    }
  }
  return std::string(base) + '_' + std::to_string(i);
}

std::string_view sql_type_name(SqlType type) {
  switch (type) {
    case SqlType::integer:
      return "INTEGER";
    case SqlType::real:
      return "REAL";
    case SqlType::text:
      return "TEXT";
  }
  return "BLOB";
}

}  // namespace ffsim::ground::columns
