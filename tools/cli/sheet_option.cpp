#include "cli/sheet_option.hpp"

#include <cstdint>
#include <string>

#include "cli/decimal_digits.hpp"

namespace dqanim::cli {

Result<preview::SheetGrid> parseSheetGrid(std::string_view text) {
  std::string message = "--sheet '";
  message += text;
  message +=
      "': expected CxR, columns and rows from 1 to " + std::to_string(kMaxSheetSide) + ", e.g. 4x3";
  const std::size_t x = text.find_first_of("xX");
  std::int64_t columns = 0, rows = 0;
  if (x == std::string_view::npos || !parseDecimalDigits(text.substr(0, x), columns) ||
      !parseDecimalDigits(text.substr(x + 1), rows) || columns < 1 || columns > kMaxSheetSide ||
      rows < 1 || rows > kMaxSheetSide) {
    return Error{message, ErrorKind::kBadInput};
  }
  return preview::SheetGrid{static_cast<int>(columns), static_cast<int>(rows)};
}

}  // namespace dqanim::cli
