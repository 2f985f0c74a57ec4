#pragma once
/// \file
/// The command line's `strobe --sheet CxR`: columns and rows of a contact sheet.

#include <string_view>

#include "dqanim/common/result.hpp"
#include "dqanim/preview/contact_sheet.hpp"

namespace dqanim::cli {

/// The most columns and the most rows of a sheet (the scene's frames and the pixel limits bound
/// the sheet further).
inline constexpr int kMaxSheetSide = 100;

/// Parses "CxR" (decimal integers from 1 to kMaxSheetSide, 'x' or 'X', no spaces, no sign).
/// Errors read "--sheet '0x3': expected CxR, columns and rows from 1 to 100, e.g. 4x3".
Result<preview::SheetGrid> parseSheetGrid(std::string_view text);

}  // namespace dqanim::cli
