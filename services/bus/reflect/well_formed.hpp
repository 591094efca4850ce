#pragma once
// Whether a sample as it came off the wire is one a node may act on (issue 15 item 6): every floating-point
// field finite, every bounded sequence and string within its IDL bound (the generated CDR decoder does not
// enforce the bounds). The first offending field is named; nothing when the sample is well formed.
#include <cmath>
#include <optional>
#include <string>
#include <type_traits>

#include "ffsim_reflect.hpp"
#include "services/bus/reflect/traits.hpp"

namespace ffsim::reflect {

namespace detail {
struct WellFormedVisitor {
  std::optional<std::string>& fault;
  std::string prefix;

  template <class X>
  void field(const FieldInfo& info, const X& value) {
    if (fault) return;
    const std::string path = prefix.empty() ? std::string(info.name) : prefix + "." + info.name;
    using T = std::remove_cvref_t<X>;
    if constexpr (is_std_vector_v<T> || is_string_v<T>) {
      if (info.bound > 0 && value.size() > info.bound) {
        fault = path + ": length " + std::to_string(value.size()) + " over its bound " +
                std::to_string(info.bound);
        return;
      }
    }
    check(path, value);
  }

  template <class X>
  void check(const std::string& path, const X& value) {
    using T = std::remove_cvref_t<X>;
    if constexpr (is_struct_v<T>) {
      WellFormedVisitor inner{fault, path};
      visit(inner, value);
    } else if constexpr (is_std_array_v<T> || is_std_vector_v<T>) {
      for (std::size_t i = 0; i < value.size() && !fault; ++i)
        check(path + "[" + std::to_string(i) + "]", value[i]);
    } else if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(value)) fault = path + ": not finite";
    }
  }
};
}  // namespace detail

template <class T>
std::optional<std::string> ill_formed(const T& sample) {
  std::optional<std::string> fault;
  detail::WellFormedVisitor visitor{fault, ""};
  visit(visitor, sample);
  return fault;
}

}  // namespace ffsim::reflect
