#pragma once
// Archive columns from the wire types: one walk over a sample (ffsim::reflect::visit) gives both the column
// list of a table and the values of a row, so a field added to idl/ becomes a column with no edit here
// (DESIGN §6).
//
// Naming, applied to the IDL field names in IDL order:
//   nested struct field      raw_gnss.pos_eci_m  → raw_gnss_pos_eci_…
//   array of 3               pos_eci_m[3]        → pos_eci_x_m, pos_eci_y_m, pos_eci_z_m (axis before the
//   unit) covariance, 21 values    abs_cov[21]         → abs_cov_00, abs_cov_01, …, abs_cov_55 (upper
//   triangle, row-major) any other array          args[6]             → args_0 … args_5 sequence live_ids →
//   one TEXT column holding the JSON array (reflect/json.hpp)
// Types: integers and booleans INTEGER, float/double REAL, strings TEXT.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "ffsim_reflect.hpp"
#include "services/bus/reflect/json.hpp"
#include "services/bus/reflect/traits.hpp"

namespace ffsim::ground::columns {

enum class SqlType { integer, real, text };

struct Column {
  std::string name;
  SqlType type;
};

// One cell of a row: NULL, INTEGER, REAL or TEXT.
using Value = std::variant<std::monostate, std::int64_t, double, std::string>;

std::string join(std::string_view prefix, std::string_view name);
// The column name of element i of an array field `base` of n elements (rules above).
std::string element_name(std::string_view base, std::size_t i, std::size_t n);
std::string_view sql_type_name(SqlType type);

namespace detail {

template <class T>
constexpr SqlType sql_type_of() {
  if constexpr (std::is_floating_point_v<T>) {
    return SqlType::real;
  } else if constexpr (std::is_integral_v<T>) {
    return SqlType::integer;
  } else {
    static_assert(reflect::is_string_v<T>, "archive columns: unsupported leaf type");
    return SqlType::text;
  }
}

template <class T>
Value to_value(const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    return std::int64_t{v ? 1 : 0};
  } else if constexpr (std::is_floating_point_v<T>) {
    return static_cast<double>(v);
  } else if constexpr (std::is_integral_v<T>) {
    return static_cast<std::int64_t>(v);  // uint64 steps stay far below 2^63
  } else {
    return reflect::as_std_string(v);
  }
}

// Walks a sample; Sink gets leaf(name, value) for scalars and strings, json(name, text) for sequences. Names
// are built only when Sink::names is true, so the per-row walk allocates nothing for them.
template <class Sink>
struct Walker {
  Sink& sink;
  std::string prefix;
  std::span<const std::string_view> skip;  // top-level fields left out (e.g. NavState.links)

  template <class X>
  void field(const reflect::FieldInfo& info, const X& value) {
    for (const auto s : skip) {
      if (s == info.name) return;
    }
    add(Sink::names ? join(prefix, info.name) : std::string(), value);
  }

  template <class X>
  void add(const std::string& name, const X& value) {
    using T = std::remove_cvref_t<X>;
    if constexpr (reflect::is_struct_v<T>) {
      Walker<Sink> inner{sink, name, {}};
      reflect::visit(inner, value);
    } else if constexpr (reflect::is_std_array_v<T>) {
      static_assert(!reflect::is_struct_v<typename T::value_type>, "archive columns: arrays of structs");
      for (std::size_t i = 0; i < value.size(); ++i) {
        sink.leaf(Sink::names ? element_name(name, i, value.size()) : std::string(), value[i]);
      }
    } else if constexpr (reflect::is_std_vector_v<T>) {
      sink.json(name, value);
    } else {
      sink.leaf(name, value);
    }
  }
};

struct ColumnSink {
  static constexpr bool names = true;
  std::vector<Column>& out;
  template <class X>
  void leaf(const std::string& name, const X&) {
    out.push_back({name, sql_type_of<std::remove_cvref_t<X>>()});
  }
  template <class X>
  void json(const std::string& name, const X&) {
    out.push_back({name, SqlType::text});
  }
};

struct ValueSink {
  static constexpr bool names = false;
  std::vector<Value>& out;
  template <class X>
  void leaf(const std::string&, const X& v) {
    out.push_back(to_value(v));
  }
  template <class X>
  void json(const std::string&, const X& v) {
    out.push_back(reflect::to_json(v).dump());
  }
};

}  // namespace detail

// The columns of T in IDL order, without the top-level fields named in skip.
template <class T>
std::vector<Column> columns_of(std::span<const std::string_view> skip = {}) {
  std::vector<Column> out;
  detail::ColumnSink sink{out};
  detail::Walker<detail::ColumnSink> walker{sink, "", skip};
  const T sample{};
  reflect::visit(walker, sample);
  return out;
}

// Appends the values of a sample, in the order of columns_of<T>(skip).
template <class T>
void append_values(const T& sample, std::vector<Value>& out, std::span<const std::string_view> skip = {}) {
  detail::ValueSink sink{out};
  detail::Walker<detail::ValueSink> walker{sink, "", skip};
  reflect::visit(walker, sample);
}

// Reads a sample back from values in the order of columns_of<T>() (no sequences; NULL leaves the default).
template <class T>
void assign_values(T& sample, std::span<const Value> values);

namespace detail {
struct LoadVisitor {
  std::span<const Value> values;
  std::size_t index = 0;

  template <class X>
  void field(const reflect::FieldInfo&, X&& value) {
    load(value);
  }
  template <class T>
  void load(T& value) {
    if constexpr (reflect::is_struct_v<T>) {
      reflect::visit(*this, value);
    } else if constexpr (reflect::is_std_array_v<T>) {
      for (auto& e : value) load(e);
    } else if constexpr (reflect::is_std_vector_v<T>) {
      static_assert(!reflect::is_std_vector_v<T>, "archive columns: sequences are not read back");
    } else {
      const Value& v = values[index++];
      if constexpr (std::is_floating_point_v<T>) {
        if (const auto* d = std::get_if<double>(&v)) value = static_cast<T>(*d);
        if (const auto* i = std::get_if<std::int64_t>(&v)) value = static_cast<T>(*i);
      } else if constexpr (std::is_integral_v<T>) {
        if (const auto* i = std::get_if<std::int64_t>(&v)) value = static_cast<T>(*i);
      } else {
        if (const auto* s = std::get_if<std::string>(&v)) value = *s;
      }
    }
  }
};
}  // namespace detail

template <class T>
void assign_values(T& sample, std::span<const Value> values) {
  detail::LoadVisitor visitor{values};
  reflect::visit(visitor, sample);
}

}  // namespace ffsim::ground::columns
