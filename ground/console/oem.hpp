#pragma once
// CCSDS Orbit Ephemeris Message, KVN form, version 2.0 (CCSDS 502.0-B-2, Orbit Data Messages, Sec. 5 and
// 7; the same OEM layout in 502.0-B-3): a header (CCSDS_OEM_VERS, COMMENT*, CREATION_DATE, ORIGINATOR), then
// segments of META_START … META_STOP, ephemeris data lines "epoch x y z x_dot y_dot z_dot" (km, km/s;
// optional x_ddot y_ddot z_ddot in km/s²) and an optional COVARIANCE_START … COVARIANCE_STOP section (per
// epoch: EPOCH, COV_REF_FRAME, the lower triangle of the 6x6 covariance in km², km²/s, km²/s², 21 numbers
// on six lines).
//
// Writer: write_oem prints an OemMessage exactly as held (keys in the order given; numbers with the shortest
// text that reads back as the same double, so a parse returns the same values bit for bit). Parser:
// parse_oem reads KVN back and checks what this project relies on: the version line first, the mandatory
// header keys (CREATION_DATE, ORIGINATOR) and META keys (OBJECT_NAME, OBJECT_ID, CENTER_NAME, REF_FRAME,
// TIME_SYSTEM, START_TIME, STOP_TIME), data lines of 7 (or 10) fields with epochs in increasing order within
// [START_TIME, STOP_TIME], and 21 covariance numbers per covariance epoch. Any violation throws InputError
// naming source:line and the problem.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ffsim::ground::console {

using KeyValues = std::vector<std::pair<std::string, std::string>>;  // in file order

struct OemDataLine {
  std::string epoch;                         // as written, e.g. "2025-01-01T00:00:01.000000"
  std::array<double, 6> state{};             // x y z [km], vx vy vz [km/s]
  std::optional<std::array<double, 3>> acc;  // km/s², when present
};

struct OemCovariance {
  std::string epoch;
  std::string ref_frame;           // COV_REF_FRAME; empty → the segment's REF_FRAME
  std::array<double, 21> lower{};  // row by row: C11; C21 C22; C31 C32 C33; … (km², km²/s, km²/s²)
};

struct OemSegment {
  KeyValues meta;                          // OBJECT_NAME, OBJECT_ID, …, in order
  std::vector<std::string> comments;       // COMMENT lines right after META_START
  std::vector<std::string> data_comments;  // COMMENT lines at the start of the data section
  std::vector<OemDataLine> data;
  std::vector<OemCovariance> covariance;

  const std::string* find(std::string_view key) const;  // a META value, or nullptr
};

struct OemMessage {
  std::string version = "2.0";        // CCSDS_OEM_VERS
  std::vector<std::string> comments;  // header COMMENT lines
  KeyValues header;                   // CREATION_DATE, ORIGINATOR (and optional MESSAGE_ID), in order
  std::vector<OemSegment> segments;

  const std::string* find(std::string_view key) const;  // a header value, or nullptr
};

std::string write_oem(const OemMessage& message);

// source names the text in error messages ("file.oem").
OemMessage parse_oem(std::string_view text, const std::string& source);

// Parses an OEM epoch in calendar form ("YYYY-MM-DDThh:mm:ss[.f…]", optional trailing "Z"; the day-of-year
// form is not read) into seconds since 2000-01-01T00:00:00 UTC, or nullopt.
std::optional<double> oem_epoch_seconds(std::string_view text);

}  // namespace ffsim::ground::console
