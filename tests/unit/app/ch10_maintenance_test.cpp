// The `ch10-maintenance` validation case (app/validate/ch10_maintenance.cpp) asserted row by row:
// [Alfriend2010] Sec. 10.5.3, digest AC10-12/13; each row carries its own source and tolerance.
#include <gtest/gtest.h>

#include <algorithm>

#include "app/validate/validation.hpp"

namespace ffsim::validation {
namespace {

TEST(Ch10Maintenance, EveryRowWithinTolerance) {
  const auto& cases = registry();
  const auto it =
      std::find_if(cases.begin(), cases.end(), [](const Case& c) { return c.name == "ch10-maintenance"; });
  ASSERT_NE(it, cases.end());
  const auto rows = it->run();
  ASSERT_FALSE(rows.empty());
  for (const auto& r : rows) {
    EXPECT_TRUE(r.pass()) << r.quantity << ": published " << r.published << " computed " << r.computed;
    RecordProperty(r.quantity, std::to_string(r.computed));
  }
}

}  // namespace
}  // namespace ffsim::validation
