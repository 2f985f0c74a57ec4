#include "cli/sheet_option.hpp"

#include <gtest/gtest.h>

namespace dqanim::cli {
namespace {

TEST(ParseSheetGrid, ParsesCxR) {
  const Result<preview::SheetGrid> grid = parseSheetGrid("4x3");
  ASSERT_TRUE(grid.ok());
  EXPECT_EQ(grid->columns, 4);
  EXPECT_EQ(grid->rows, 3);
  EXPECT_EQ(parseSheetGrid("1X100")->rows, 100);
  EXPECT_EQ(parseSheetGrid("100x1")->columns, 100);
}

TEST(ParseSheetGrid, ErrorMessagesNameTheOption) {
  for (const char* text : {"", "4", "4x", "x3", "0x3", "4x0", "101x1", "1x101", "1000000x1", "-4x3",
                           "4x3x2", "4 x 3", "4.0x3", "99999999999999999999x1"}) {
    const Result<preview::SheetGrid> grid = parseSheetGrid(text);
    ASSERT_FALSE(grid.ok()) << text;
    EXPECT_EQ(grid.error().message,
              "--sheet '" + std::string(text) +
                  "': expected CxR, columns and rows from 1 to 100, e.g. 4x3");
    EXPECT_EQ(grid.error().kind, ErrorKind::kBadInput);
  }
}

}  // namespace
}  // namespace dqanim::cli
