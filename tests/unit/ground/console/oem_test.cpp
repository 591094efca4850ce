// ground/console/oem: CCSDS OEM 2.0 KVN writer and checking parser (CCSDS 502.0-B-2 Sec. 5, 7).
#include "ground/console/oem.hpp"

#include <gtest/gtest.h>

#include <string>

#include "base/error.hpp"

namespace ffsim::ground::console {
namespace {

OemMessage sample() {
  OemMessage m;
  m.comments = {"a test"};
  m.header = {{"CREATION_DATE", "2025-01-02T03:04:05.000000"}, {"ORIGINATOR", "FFSIM"}};
  OemSegment s;
  s.comments = {"source = truth"};
  s.meta = {{"OBJECT_NAME", "chief"},
            {"OBJECT_ID", "FFSIM-1"},
            {"CENTER_NAME", "EARTH"},
            {"REF_FRAME", "EME2000"},
            {"TIME_SYSTEM", "UTC"},
            {"START_TIME", "2025-01-01T00:00:00.000000"},
            {"STOP_TIME", "2025-01-01T00:00:10.000000"}};
  s.data.push_back({"2025-01-01T00:00:00.000000", {6878.137, 0.1, -0.2, 0.001, 7.6, 0.3}, {}});
  s.data.push_back({"2025-01-01T00:00:10.000000", {6878.1, 76.1, 3.0, -0.0076, 7.59, 0.31}, {}});
  OemCovariance c;
  c.epoch = "2025-01-01T00:00:00.000000";
  c.ref_frame = "EME2000";
  for (std::size_t i = 0; i < 21; ++i) c.lower[i] = 1e-6 * static_cast<double>(i + 1);
  s.covariance.push_back(c);
  m.segments.push_back(s);
  return m;
}

TEST(Oem, WriterLayoutFollows502) {
  const std::string text = write_oem(sample());
  EXPECT_EQ(text.rfind("CCSDS_OEM_VERS = 2.0\n", 0), 0u);
  EXPECT_NE(text.find("\nCOMMENT a test\nCREATION_DATE = 2025-01-02T03:04:05.000000\nORIGINATOR = FFSIM\n"),
            std::string::npos);
  EXPECT_NE(text.find("\nMETA_START\nCOMMENT source = truth\nOBJECT_NAME = chief\n"), std::string::npos);
  EXPECT_NE(text.find("META_STOP\n\n2025-01-01T00:00:00.000000 6878.137 0.1 -0.2 0.001 7.6 0.3\n"),
            std::string::npos);
  EXPECT_NE(
      text.find("COVARIANCE_START\nEPOCH = 2025-01-01T00:00:00.000000\nCOV_REF_FRAME = EME2000\n1e-06\n"),
      std::string::npos);
  EXPECT_NE(text.find("COVARIANCE_STOP\n"), std::string::npos);
}

TEST(Oem, ParseReadsBackExactly) {
  const OemMessage m = sample();
  const OemMessage p = parse_oem(write_oem(m), "sample.oem");
  EXPECT_EQ(p.version, "2.0");
  EXPECT_EQ(p.comments, m.comments);
  EXPECT_EQ(p.header, m.header);
  ASSERT_EQ(p.segments.size(), 1u);
  EXPECT_EQ(p.segments[0].meta, m.segments[0].meta);
  EXPECT_EQ(p.segments[0].comments, m.segments[0].comments);
  ASSERT_EQ(p.segments[0].data.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(p.segments[0].data[k].epoch, m.segments[0].data[k].epoch);
    EXPECT_EQ(p.segments[0].data[k].state,
              m.segments[0].data[k].state);  // shortest round-trip text: bit exact
  }
  ASSERT_EQ(p.segments[0].covariance.size(), 1u);
  EXPECT_EQ(p.segments[0].covariance[0].lower, m.segments[0].covariance[0].lower);
  EXPECT_EQ(*p.segments[0].find("REF_FRAME"), "EME2000");
}

void expect_rejected(const std::string& text, const std::string& why) {
  try {
    parse_oem(text, "bad.oem");
    ADD_FAILURE() << "accepted: " << why;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.oem:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

TEST(Oem, ParserNamesEachViolation) {
  const std::string good = write_oem(sample());
  expect_rejected("", "no CCSDS_OEM_VERS");
  expect_rejected(replace(good, "CCSDS_OEM_VERS = 2.0\n", ""), "CCSDS_OEM_VERS");
  expect_rejected(replace(good, "CCSDS_OEM_VERS = 2.0", "CCSDS_OEM_VERS = 1.0"), "expected 2.0");
  expect_rejected(replace(good, "ORIGINATOR = FFSIM\n", ""), "ORIGINATOR missing");
  expect_rejected(replace(good, "CENTER_NAME = EARTH\n", ""), "CENTER_NAME missing");
  expect_rejected(replace(good, "META_STOP\n", ""), "expected KEY = VALUE in the metadata");
  expect_rejected(replace(good, " 0.3\n", "\n"), "got 6 fields");
  expect_rejected(replace(good, "6878.137 ", "abc "), "bad number 'abc'");
  expect_rejected(replace(good, "2025-01-01T00:00:10.000000 6878.1", "2025-01-01T00:00:00.000000 6878.1"),
                  "not after the previous one");
  expect_rejected(
      replace(good, "STOP_TIME = 2025-01-01T00:00:10.000000", "STOP_TIME = 2025-01-01T00:00:05.000000"),
      "outside [START_TIME, STOP_TIME]");
  expect_rejected(replace(good, "COVARIANCE_STOP\n", ""), "COVARIANCE_START without COVARIANCE_STOP");
  expect_rejected(replace(good, "\n1e-06\n", "\n1e-06 2e-06\n"), "covariance row 1 must hold 1 numbers");
}

TEST(Oem, EpochText) {
  EXPECT_EQ(oem_epoch_seconds("2000-01-01T00:00:00"), 0.0);
  EXPECT_EQ(oem_epoch_seconds("2000-01-02T00:00:01.5Z"), 86401.5);
  EXPECT_FALSE(oem_epoch_seconds("2000-01-01 00:00:00"));
  EXPECT_FALSE(oem_epoch_seconds(""));
}

}  // namespace
}  // namespace ffsim::ground::console
