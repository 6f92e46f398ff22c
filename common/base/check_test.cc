#include "common/base/check.h"

#include <gtest/gtest.h>

namespace {

TEST(CheckDeathTest, FailedCheckAbortsWithConditionAndLocation) {
  const int size = 3;
  EXPECT_DEATH(REMPS_CHECK(size == 4),
               "check_test.cc:.*check failed: size == 4");
}

TEST(CheckDeathTest, PassingCheckDoesNothing) {
  const int size = 3;
  REMPS_CHECK(size == 3);
  SUCCEED();
}

}  // namespace
