#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "bgrid/bgrid.h"

// The library that is linked must be the one the header describes.
TEST(Version, LinkedLibraryMatchesHeader) {
  EXPECT_EQ(bgrid_version_number(), BGRID_VERSION_NUMBER);
  EXPECT_EQ(std::string(bgrid_version_string()), BGRID_VERSION_STRING);
}

TEST(Version, StringAndNumberAgree) {
  const std::string s = bgrid_version_string();
  int major = -1, minor = -1, patch = -1;
  ASSERT_EQ(std::sscanf(s.c_str(), "%d.%d.%d", &major, &minor, &patch), 3) << s;
  EXPECT_EQ(10000 * major + 100 * minor + patch, bgrid_version_number());
}
