#pragma once
// The input of the sample-handler fuzz targets (fuzz_world_intake, fuzz_spacecraft_intake,
// fuzz_ground_intake): a sequence of records, each
//   [selector: 1 byte][origin: 1 byte][length: 2 bytes, little endian][payload: length bytes]
// selector % topics picks what the record is (a topic the node reads, or a step of its loop); selector bit 7
// picks how the payload becomes a sample:
//   clear: the payload is CDR (encapsulation header included), decoded by fastddsgen's PubSubType, as the
//          middleware does before a reader's callback runs;
//   set:   structure-aware: the payload bytes pick field values directly (NaN, ±inf, huge, ids out of range,
//          sequences at and past their IDL bound), over a plausible sample of that topic, so coverage is not
//          spent on CDR framing.
// origin < 224: the participant entitled to the sample speaks; otherwise (kind, id) come from its bits.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <type_traits>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "ffsim_reflect.hpp"
#include "services/bus/endpoint.hpp"
#include "services/bus/reflect/json.hpp"
#include "services/bus/reflect/traits.hpp"

namespace ffsim::fuzz {

struct Record {
  std::uint8_t selector = 0;
  std::uint8_t origin = 0;
  std::span<const std::uint8_t> payload;
  bool structured() const { return (selector & 0x80) != 0; }
};

class Records {
 public:
  Records(const std::uint8_t* data, std::size_t size) : data_(data, size) {}
  std::optional<Record> next() {
    if (data_.size() < 4) return std::nullopt;
    Record r;
    r.selector = data_[0];
    r.origin = data_[1];
    const std::size_t n = std::min<std::size_t>(data_[2] | (std::size_t{data_[3]} << 8), data_.size() - 4);
    r.payload = data_.subspan(4, n);
    data_ = data_.subspan(4 + n);
    return r;
  }

 private:
  std::span<const std::uint8_t> data_;
};

// Who wrote the record's sample: `entitled` unless the origin byte says otherwise.
inline bus::SampleOrigin origin_of(const Record& r, bus::PeerIdentity entitled) {
  bus::SampleOrigin o;
  if (r.origin < 224) {
    o.identity = entitled;
  } else if (r.origin < 248) {
    o.identity = bus::PeerIdentity{static_cast<bus::ParticipantKind>(1 + r.origin % 6), r.origin % 8u};
  }  // else: a participant that announced no identity
  return o;
}

// CDR bytes → sample with the type support every reader registers (bus::CheckedPubSubType over fastddsgen's:
// the real decoder). Nothing when it refuses them.
template <class T>
std::optional<T> decode_cdr(std::span<const std::uint8_t> bytes) {
  bus::CheckedPubSubType<T> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  if (!bytes.empty()) std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  T x;
  if (!type.deserialize(&payload, &x)) return std::nullopt;
  return x;
}

// Sample → CDR bytes (the seed generator).
template <class T>
std::string encode_cdr(const T& x) {
  typename reflect::type_traits<T>::pubsub_type type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(const_cast<T*>(&x))());
  if (!type.serialize(const_cast<T*>(&x), &payload)) return {};
  return std::string(reinterpret_cast<const char*>(payload.data), payload.length);
}

// Structure-aware: a visitor over a sample's fields (ffsim_reflect.hpp) that, per field, keeps the template's
// value or sets one picked by the bytes. `ids` are plausible ids (the scenario's), `steps` the run's length.
class FieldFiller {
 public:
  FieldFiller(std::span<const std::uint8_t> bytes, std::uint32_t max_id, std::uint64_t steps)
      : bytes_(bytes), max_id_(max_id), steps_(steps) {}

  template <class X>
  void field(const reflect::FieldInfo& info, X& value) {
    fill(info.bound, value);
  }

 private:
  std::uint8_t byte() {
    if (bytes_.empty()) return 0;
    const std::uint8_t b = bytes_[0];
    bytes_ = bytes_.subspan(1);
    return b;
  }
  template <class U>
  U raw() {
    U u{};
    unsigned char buf[sizeof(U)] = {};
    for (auto& c : buf) c = byte();
    std::memcpy(&u, buf, sizeof(U));
    return u;
  }

  template <class X>
  void fill(std::size_t bound, X& value) {
    using T = std::remove_cvref_t<X>;
    if constexpr (reflect::is_struct_v<T>) {
      reflect::visit(*this, value);
    } else if constexpr (reflect::is_std_array_v<T>) {
      for (auto& e : value) fill(0, e);
    } else if constexpr (reflect::is_std_vector_v<T>) {
      const std::uint8_t c = byte();
      if (c >= 0x80) {  // a new length: 0, 1, the bound, one past it, or small
        const std::size_t cap = bound > 0 ? bound : 16;
        const std::size_t len = c % 5 == 0   ? 0
                                : c % 5 == 1 ? 1
                                : c % 5 == 2 ? cap
                                : c % 5 == 3 ? cap + 1
                                             : c % 7;
        value.resize(len);
      }
      for (auto& e : value) fill(0, e);
    } else if constexpr (reflect::is_string_v<T>) {
      const std::uint8_t c = byte();
      if (c < 0xc0) return;
      std::string s;
      const std::size_t len = c % 2 ? bound : byte() % (bound + 1);
      for (std::size_t i = 0; i < len; ++i) s.push_back(static_cast<char>(byte() | 1));
      value = s;
    } else if constexpr (std::is_same_v<T, bool>) {
      const std::uint8_t c = byte();
      if (c >= 0x80) value = (c & 1) != 0;
    } else if constexpr (std::is_floating_point_v<T>) {
      const std::uint8_t c = byte();
      if (c < 0x80) return;  // keep
      switch (c % 10) {
        case 0:
          value = std::numeric_limits<T>::quiet_NaN();
          break;
        case 1:
          value = std::numeric_limits<T>::infinity();
          break;
        case 2:
          value = -std::numeric_limits<T>::infinity();
          break;
        case 3:
          value = (c & 0x10 ? -1 : 1) * std::numeric_limits<T>::max();
          break;
        case 4:
          value = std::numeric_limits<T>::denorm_min();
          break;
        case 5:
          value = T(0) * (c & 0x10 ? -1 : 1);
          break;
        case 6:
          value = raw<T>();
          break;
        case 7:
          value *= std::pow(T(10), static_cast<int>(byte() % 40) - 20);
          break;
        case 8:
          value = -value;
          break;
        default:
          value = static_cast<T>(raw<std::int16_t>());
          break;
      }
    } else if constexpr (std::is_integral_v<T>) {
      const std::uint8_t c = byte();
      if (c < 0x80) return;
      switch (c % 8) {
        case 0:
          value = 0;
          break;
        case 1:
          value = static_cast<T>(byte() % (max_id_ + 2));
          break;  // an id, maybe one past the last
        case 2:
          value = std::numeric_limits<T>::max();
          break;
        case 3:
          value = static_cast<T>(steps_ + byte());
          break;  // at and past the run's end
        case 4:
          value = static_cast<T>(steps_ - 1 - byte() % 4);
          break;
        case 5:
          value = static_cast<T>(value + 1);
          break;
        case 6:
          value = raw<T>();
          break;
        default:
          value = static_cast<T>(byte());
          break;
      }
    }
  }

  std::span<const std::uint8_t> bytes_;
  std::uint32_t max_id_;
  std::uint64_t steps_;
};

// The record's sample: CDR-decoded, or the template with fields picked by the payload.
// FFSIM_FUZZ_TRACE set: every sample is printed (JSON) to stderr, to read what a crashing input held.
template <class T>
std::optional<T> sample_of(const Record& r, T templ, std::uint32_t max_id, std::uint64_t steps) {
  std::optional<T> out;
  if (!r.structured()) {
    out = decode_cdr<T>(r.payload);
  } else {
    FieldFiller filler(r.payload, max_id, steps);
    reflect::visit(filler, templ);
    out = templ;
  }
  static const bool trace = std::getenv("FFSIM_FUZZ_TRACE") != nullptr;
  if (trace)
    std::fprintf(stderr, "%s %s\n", reflect::type_traits<T>::name.data(),
                 out ? reflect::to_json(*out).dump().c_str() : "(refused by the decoder)");
  return out;
}

// The seed generator's record for a sample (CDR mode).
template <class T>
std::string cdr_record(std::uint8_t selector, const T& x) {
  const std::string cdr = encode_cdr(x);
  std::string out;
  out.push_back(static_cast<char>(selector));
  out.push_back(0);
  out.push_back(static_cast<char>(cdr.size() & 0xff));
  out.push_back(static_cast<char>(cdr.size() >> 8));
  return out + cdr;
}

}  // namespace ffsim::fuzz
