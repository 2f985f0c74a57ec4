#pragma once
/// \file
/// Reading JSON text (with // and /* */ comments) into an nlohmann::ordered_json value (keys in
/// file order), with errors that name the file, line and column, and with the checks plain nlohmann
/// parsing leaves out: duplicate keys and nesting depth.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "dqanim/common/message_text.hpp"  // sanitizeForMessage(), for the messages built here
#include "dqanim/common/result.hpp"

namespace dqanim::scene {

/// Deepest nesting of arrays and objects accepted (a scene file needs 6).
inline constexpr std::size_t kMaxJsonDepth = 64;

/// A 1-based line and column in a text.
struct TextPosition {
  std::size_t line = 1;
  std::size_t column = 1;  ///< counted in characters (UTF-8 code points), not bytes
};

/// The line and column of the byte at `offset` (0-based) in `text`; an offset at or past the end
/// gives the position just after the last character.
TextPosition textPosition(std::string_view text, std::size_t offset);

/// The offset of the first '[' or '{' that opens a level deeper than `max_depth`, or
/// std::string_view::npos when the text nests no deeper.
///
/// A byte scan that skips strings (with their escapes) and counts brackets, nothing more: it
/// neither recurses nor allocates and takes one pass (about a millisecond per MB), so that it can
/// run before a parser that does recurse (tinygltf converts JSON values recursively: 10^5 nested
/// arrays overflowed the stack). Malformed text is counted as it stands; the parser refuses it.
std::size_t findJsonNestingBeyond(std::string_view text, std::size_t max_depth);

/// An RFC 6901 token: '~' becomes "~0" and '/' becomes "~1".
std::string escapeJsonPointerToken(std::string_view token);

/// Parses `text` as JSON with comments (nlohmann's ignore_comments) into a value.
///
/// Errors: "NAME:LINE:COL: syntax error: DETAIL" for malformed text, where DETAIL is
/// nlohmann's explanation (e.g. "unexpected ','; expected ':'", "invalid literal; last read:
/// 'tru,'") followed by " (in POINTER)" when the error is inside a value; numbers that overflow a
/// double ("1e999") are syntax errors too: "number '1e999' is out of range (not a finite
/// double)". "NAME: POINTER: duplicate key 'K'" for an object with a key twice (POINTER is the
/// second occurrence's), and "NAME: POINTER: nesting deeper than 64 levels" past kMaxJsonDepth
/// (POINTER is the array or object that is too deep). Never throws (out of memory included: that
/// becomes an error too).
Result<nlohmann::ordered_json> parseJsonDocument(std::string_view text,
                                                 std::string_view display_name);

}  // namespace dqanim::scene
