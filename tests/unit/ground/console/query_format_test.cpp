// ground/console/query_format: `archive query` output as an aligned table or JSON (STYLE §8 --json).
#include "ground/console/query_format.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

namespace ffsim::ground::console {
namespace {

QueryResult sample() {
  QueryResult r;
  r.columns = {"sc_id", "name", "fuel_kg"};
  r.rows = {{"1", "chief", "4.9950000000000001"}, {"12", "a\nb", "NULL"}, {"3", "NULL", "-1e-05"}};
  return r;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(QueryFormat, TableIsAlignedWithNumbersRight) {
  const auto lines = lines_of(format_table(sample()));
  ASSERT_EQ(lines.size(), 6u);                   // header, dashes, 3 rows, footer
  EXPECT_EQ(lines[0], "sc_id  name   fuel_kg");  // headers left-aligned, trailing blanks trimmed
  EXPECT_EQ(lines[1], "-----  -----  ------------------");
  EXPECT_EQ(lines[2], "    1  chief  4.9950000000000001");  // "chief" is wider than "name": column grows
  EXPECT_EQ(lines[5], "(3 rows)");
}

TEST(QueryFormat, TableColumnsLineUp) {
  const auto lines = lines_of(format_table(sample()));
  // Every row starts the second column at the same offset (width of sc_id + 2).
  EXPECT_EQ(lines[1].substr(0, 7), "-----  ");
  EXPECT_EQ(lines[3].substr(0, 7), "   12  ");
  EXPECT_EQ(lines[3].substr(7, 4), "a\\nb");  // control characters escaped, the table stays one line a row
  EXPECT_EQ(lines[2].find("chief"), lines[3].find("a\\nb"));
  EXPECT_EQ(lines[2].size(), lines[3].size());  // right-aligned last column ends at the same place
}

TEST(QueryFormat, TruncatedFooterAndLongCells) {
  QueryResult r;
  r.columns = {"v"};
  r.rows = {{std::string(100, 'x')}};
  r.truncated = true;
  const auto lines = lines_of(format_table(r, {10, true}));
  EXPECT_EQ(lines[2], "xxxxxxx...");
  EXPECT_EQ(lines[3], "(first 1 row; more not shown: raise the limit)");
  EXPECT_EQ(format_table(r, {0, false}).find("first"), std::string::npos);
}

TEST(QueryFormat, JsonKeepsNumbersNullsAndText) {
  const auto j = nlohmann::json::parse(format_json(sample()));
  EXPECT_EQ(j["columns"], nlohmann::json({"sc_id", "name", "fuel_kg"}));
  ASSERT_EQ(j["rows"].size(), 3u);
  EXPECT_TRUE(j["rows"][0][0].is_number_integer());
  EXPECT_EQ(j["rows"][0][0], 1);
  EXPECT_EQ(j["rows"][0][1], "chief");
  EXPECT_DOUBLE_EQ(j["rows"][0][2].get<double>(), 4.995);
  EXPECT_EQ(j["rows"][1][1], "a\nb");
  EXPECT_TRUE(j["rows"][1][2].is_null());
  EXPECT_DOUBLE_EQ(j["rows"][2][2].get<double>(), -1e-5);
  EXPECT_EQ(j["row_count"], 3);
  EXPECT_EQ(j["truncated"], false);
}

}  // namespace
}  // namespace ffsim::ground::console
