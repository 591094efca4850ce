// ground/console/csv: RFC 4180 quoting (DESIGN §6 CSV export).
#include "ground/console/csv.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "base/error.hpp"

namespace ffsim::ground::console {
namespace {

TEST(Csv, QuotesOnlyWhatRfc4180Requires) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field(" spaced "), " spaced ");  // spaces are part of a field (RFC 4180 §2.4)
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");  // §2.7: inner quotes doubled
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");      // §2.6
  EXPECT_EQ(csv_field("cr\r"), "\"cr\r\"");
}

TEST(Csv, WriterUsesCrlfAndRoundTrips) {
  std::ostringstream out;
  CsvWriter w(out);
  w.row({"a", "b,c", "d\"e"});
  w.row({"", "x\r\ny", "z"});
  EXPECT_EQ(out.str(), "a,\"b,c\",\"d\"\"e\"\r\n,\"x\r\ny\",z\r\n");
  EXPECT_EQ(w.rows(), 2u);
  const auto rec = parse_csv(out.str());
  ASSERT_EQ(rec.size(), 2u);
  EXPECT_EQ(rec[0], (std::vector<std::string>{"a", "b,c", "d\"e"}));
  EXPECT_EQ(rec[1], (std::vector<std::string>{"", "x\r\ny", "z"}));
}

TEST(Csv, ParserRejectsBrokenQuoting) {
  EXPECT_THROW(parse_csv("a,\"open\r\n"), InputError);
  EXPECT_THROW(parse_csv("a,b\"c\r\n"), InputError);
  EXPECT_THROW(parse_csv("\"a\"b\r\n"), InputError);
  EXPECT_EQ(parse_csv("a,b\nc,d").size(), 2u);  // LF and a missing final newline are read too
}

}  // namespace
}  // namespace ffsim::ground::console
