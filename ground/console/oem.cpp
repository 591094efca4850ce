#include "ground/console/oem.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "astro/time/epoch.hpp"
#include "base/error.hpp"
#include "ground/console/archive_data.hpp"

namespace ffsim::ground::console {
namespace {

const std::string* find_key(const KeyValues& kv, std::string_view key) {
  for (const auto& [k, v] : kv) {
    if (k == key) return &v;
  }
  return nullptr;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> tokens(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    const std::size_t start = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

std::optional<double> number(std::string_view token) {
  const std::string copy(token);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(copy.c_str(), &end);
  if (copy.empty() || end != copy.c_str() + copy.size() || errno == ERANGE || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

bool is_comment(std::string_view line) {
  return line.substr(0, 7) == "COMMENT" && (line.size() == 7 || line[7] == ' ' || line[7] == '\t');
}

std::string comment_text(std::string_view line) { return std::string(trim(line.substr(7))); }

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  OemMessage run() {
    enum class State { start, header, meta, data, covariance, after_covariance } state = State::start;
    OemSegment* seg = nullptr;
    OemCovariance* cov = nullptr;
    std::size_t cov_line = 0;  // rows of the current covariance matrix read so far
    double last_epoch = -1e300;
    double start_s = 0.0;
    double stop_s = 0.0;

    for (std::string_view raw; next_line(raw);) {
      const std::string_view line = trim(raw);
      if (line.empty()) continue;
      switch (state) {
        case State::start: {
          const auto kv = key_value(line);
          if (!kv || kv->first != "CCSDS_OEM_VERS") fail("the first line must be CCSDS_OEM_VERS = 2.0");
          msg_.version = kv->second;
          if (msg_.version.substr(0, 2) != "2." && msg_.version.substr(0, 2) != "3.") {
            fail(fmt::format("CCSDS_OEM_VERS {}: expected 2.0 (or 3.0)", msg_.version));
          }
          state = State::header;
          break;
        }
        case State::header:
          if (is_comment(line)) {
            if (!msg_.header.empty()) fail("header COMMENT lines must come before CREATION_DATE");
            msg_.comments.push_back(comment_text(line));
          } else if (line == "META_START") {
            require_header();
            seg = begin_segment();
            state = State::meta;
          } else {
            const auto kv = key_value(line);
            if (!kv) fail(fmt::format("expected KEY = VALUE in the header, got '{}'", line));
            msg_.header.push_back(*kv);
          }
          break;
        case State::meta:
          if (is_comment(line)) {
            if (!seg->meta.empty()) fail("META COMMENT lines must come first in the metadata");
            seg->comments.push_back(comment_text(line));
          } else if (line == "META_STOP") {
            require_meta(*seg, start_s, stop_s);
            last_epoch = -1e300;
            state = State::data;
          } else {
            const auto kv = key_value(line);
            if (!kv) fail(fmt::format("expected KEY = VALUE in the metadata, got '{}'", line));
            if (find_key(seg->meta, kv->first)) fail(fmt::format("META key {} given twice", kv->first));
            seg->meta.push_back(*kv);
          }
          break;
        case State::data:
          if (is_comment(line)) {
            if (!seg->data.empty()) fail("data COMMENT lines must come before the first data line");
            seg->data_comments.push_back(comment_text(line));
          } else if (line == "META_START") {
            end_segment(*seg);
            seg = begin_segment();
            state = State::meta;
          } else if (line == "COVARIANCE_START") {
            end_segment(*seg);
            state = State::covariance;
            cov = nullptr;
          } else {
            seg->data.push_back(data_line(line, last_epoch, start_s, stop_s));
          }
          break;
        case State::covariance:
          if (line == "COVARIANCE_STOP") {
            if (cov) end_covariance(cov_line);
            state = State::after_covariance;
          } else if (is_comment(line)) {
            continue;
          } else if (const auto kv = key_value(line)) {
            if (kv->first == "EPOCH") {
              if (cov) end_covariance(cov_line);
              if (!oem_epoch_seconds(kv->second)) fail(fmt::format("bad covariance EPOCH '{}'", kv->second));
              seg->covariance.emplace_back();
              cov = &seg->covariance.back();
              cov->epoch = kv->second;
              cov_line = 0;
            } else if (kv->first == "COV_REF_FRAME") {
              if (!cov || cov_line != 0) fail("COV_REF_FRAME must follow EPOCH");
              cov->ref_frame = kv->second;
            } else {
              fail(fmt::format("unexpected key {} in a covariance section", kv->first));
            }
          } else {
            if (!cov) fail("covariance numbers before EPOCH");
            const auto t = tokens(line);
            if (cov_line >= 6 || t.size() != cov_line + 1) {
              fail(fmt::format("covariance row {} must hold {} numbers (lower triangle), got {}",
                               cov_line + 1, cov_line + 1, t.size()));
            }
            const std::size_t first = cov_line * (cov_line + 1) / 2;
            for (std::size_t j = 0; j < t.size(); ++j) {
              const auto v = number(t[j]);
              if (!v) fail(fmt::format("bad covariance number '{}'", t[j]));
              cov->lower[first + j] = *v;
            }
            ++cov_line;
          }
          break;
        case State::after_covariance:
          if (line == "META_START") {
            seg = begin_segment();
            state = State::meta;
          } else {
            fail(fmt::format("expected META_START after COVARIANCE_STOP, got '{}'", line));
          }
          break;
      }
    }
    switch (state) {
      case State::start:
        fail("empty message: no CCSDS_OEM_VERS");
      case State::header:
        fail("no META_START: an OEM needs at least one segment");
      case State::meta:
        fail("META_START without META_STOP");
      case State::covariance:
        fail("COVARIANCE_START without COVARIANCE_STOP");
      case State::data:
        end_segment(*seg);
        break;
      case State::after_covariance:
        break;
    }
    return std::move(msg_);
  }

 private:
  bool next_line(std::string_view& out) {
    if (pos_ >= text_.size()) return false;
    const std::size_t eol = text_.find('\n', pos_);
    const std::size_t end = eol == std::string_view::npos ? text_.size() : eol;
    out = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    return true;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("{}:{}: OEM: {}", source_, line_, what));
  }

  static std::optional<std::pair<std::string, std::string>> key_value(std::string_view line) {
    const auto eq = line.find('=');
    if (eq == std::string_view::npos) return std::nullopt;
    const auto key = trim(line.substr(0, eq));
    if (key.empty() || key.find_first_of(" \t") != std::string_view::npos) return std::nullopt;
    return std::make_pair(std::string(key), std::string(trim(line.substr(eq + 1))));
  }

  void require_header() const {
    for (const char* key : {"CREATION_DATE", "ORIGINATOR"}) {
      if (!find_key(msg_.header, key)) fail(fmt::format("header key {} missing", key));
    }
  }

  OemSegment* begin_segment() {
    msg_.segments.emplace_back();
    return &msg_.segments.back();
  }

  void require_meta(const OemSegment& seg, double& start_s, double& stop_s) const {
    for (const char* key :
         {"OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "REF_FRAME", "TIME_SYSTEM", "START_TIME", "STOP_TIME"}) {
      if (!seg.find(key)) fail(fmt::format("META key {} missing", key));
    }
    const auto start = oem_epoch_seconds(*seg.find("START_TIME"));
    const auto stop = oem_epoch_seconds(*seg.find("STOP_TIME"));
    if (!start) fail(fmt::format("bad START_TIME '{}'", *seg.find("START_TIME")));
    if (!stop) fail(fmt::format("bad STOP_TIME '{}'", *seg.find("STOP_TIME")));
    if (*stop < *start) fail("STOP_TIME before START_TIME");
    start_s = *start;
    stop_s = *stop;
  }

  void end_segment(const OemSegment& seg) const {
    if (seg.data.empty()) fail("a segment without ephemeris data lines");
  }

  void end_covariance(std::size_t rows) const {
    if (rows != 6) fail(fmt::format("covariance matrix with {} of 6 rows", rows));
  }

  OemDataLine data_line(std::string_view line, double& last_epoch, double start_s, double stop_s) const {
    const auto t = tokens(line);
    if (t.size() != 7 && t.size() != 10) {
      fail(fmt::format("a data line holds epoch and 6 (or 9) numbers, got {} fields", t.size()));
    }
    OemDataLine d;
    d.epoch = std::string(t[0]);
    const auto epoch = oem_epoch_seconds(d.epoch);
    if (!epoch) fail(fmt::format("bad data epoch '{}'", d.epoch));
    if (*epoch <= last_epoch) fail(fmt::format("data epoch {} not after the previous one", d.epoch));
    constexpr double kSlack_s = 1e-6;  // the epochs are printed to the microsecond
    if (*epoch < start_s - kSlack_s || *epoch > stop_s + kSlack_s) {
      fail(fmt::format("data epoch {} outside [START_TIME, STOP_TIME]", d.epoch));
    }
    last_epoch = *epoch;
    for (std::size_t i = 0; i < 6; ++i) {
      const auto v = number(t[i + 1]);
      if (!v) fail(fmt::format("bad number '{}'", t[i + 1]));
      d.state[i] = *v;
    }
    if (t.size() == 10) {
      std::array<double, 3> a{};
      for (std::size_t i = 0; i < 3; ++i) {
        const auto v = number(t[i + 7]);
        if (!v) fail(fmt::format("bad number '{}'", t[i + 7]));
        a[i] = *v;
      }
      d.acc = a;
    }
    return d;
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
  OemMessage msg_;
};

}  // namespace

const std::string* OemSegment::find(std::string_view key) const { return find_key(meta, key); }
const std::string* OemMessage::find(std::string_view key) const { return find_key(header, key); }

std::optional<double> oem_epoch_seconds(std::string_view text) {
  std::string s(trim(text));
  if (s.empty()) return std::nullopt;
  if (s.back() != 'Z' && s.back() != 'z') s += 'Z';
  const auto ep = astro::time::Epoch::parse_iso8601(s);
  if (!ep) return std::nullopt;
  return ep->seconds_since(astro::time::Epoch{});
}

std::string write_oem(const OemMessage& m) {
  std::string out = fmt::format("CCSDS_OEM_VERS = {}\n", m.version);
  for (const auto& c : m.comments) out += "COMMENT " + c + '\n';
  for (const auto& [k, v] : m.header) out += fmt::format("{} = {}\n", k, v);
  for (const auto& seg : m.segments) {
    out += "\nMETA_START\n";
    for (const auto& c : seg.comments) out += "COMMENT " + c + '\n';
    for (const auto& [k, v] : seg.meta) out += fmt::format("{} = {}\n", k, v);
    out += "META_STOP\n\n";
    for (const auto& c : seg.data_comments) out += "COMMENT " + c + '\n';
    for (const auto& d : seg.data) {
      out += d.epoch;
      for (const double v : d.state) out += ' ' + format_double(v);
      if (d.acc) {
        for (const double v : *d.acc) out += ' ' + format_double(v);
      }
      out += '\n';
    }
    if (!seg.covariance.empty()) {
      out += "\nCOVARIANCE_START\n";
      for (const auto& c : seg.covariance) {
        out += "EPOCH = " + c.epoch + '\n';
        if (!c.ref_frame.empty()) out += "COV_REF_FRAME = " + c.ref_frame + '\n';
        std::size_t k = 0;
        for (std::size_t row = 0; row < 6; ++row) {
          for (std::size_t j = 0; j <= row; ++j) {
            if (j) out += ' ';
            out += format_double(c.lower[k++]);
          }
          out += '\n';
        }
      }
      out += "COVARIANCE_STOP\n";
    }
  }
  return out;
}

OemMessage parse_oem(std::string_view text, const std::string& source) { return Parser(text, source).run(); }

}  // namespace ffsim::ground::console
