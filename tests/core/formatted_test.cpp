#include "lightlab/formatted.hpp"

#include <gtest/gtest.h>

#include <string>

namespace lightlab {
namespace {

TEST(Formatted, FillsTheConversionsInOrder) {
  EXPECT_EQ(formatted("%d of %d cases pass", 3, 5), "3 of 5 cases pass");
  EXPECT_EQ(formatted("Not exported to %s (nothing was written):%s", "a.html", "\n  why"),
            "Not exported to a.html (nothing was written):\n  why");
  EXPECT_EQ(formatted("%.2f%%", 12.345), "12.35%");
}

TEST(Formatted, KeepsTextLongerThanAnyFixedBuffer) {
  const std::string path(5000, 'x');
  const std::string text = formatted("Scene saved: %s", path.c_str());
  EXPECT_EQ(text.size(), 13 + path.size());
  EXPECT_EQ(text.substr(13), path);
}

TEST(Formatted, AnEmptyResultIsAnEmptyString) {
  EXPECT_EQ(formatted("%s", ""), "");
}

}  // namespace
}  // namespace lightlab
