#pragma once
/// \file
/// Text that came from a file, as a message or a text output shows it: the one copy every module
/// uses for names, keys, columns and fields read from a user's file (glTF node and animation
/// names, trajectory columns, golden manifest entries, diff frame names, PLY element names, scene
/// keys and values) and for paths.
///
/// Such text is data, not part of the message: a newline in a glTF node name would forge a line
/// of output, an ESC would drive the terminal, a megabyte name would fill the screen. So every
/// character that is not printable is escaped, bytes that are not UTF-8 are shown by their value,
/// and names are cut at 40 bytes. JSON outputs do not use this: nlohmann escapes them exactly.

#include <cstddef>
#include <string>
#include <string_view>

namespace dqanim {

/// The most bytes of a name from a file a message shows (docs/scene-format.md, "Messages").
inline constexpr std::size_t kMaxShownNameBytes = 40;

/// `text` with every character that could act on a terminal or forge a line escaped, the rest
/// kept as it is:
/// - newline, carriage return and tab: `\n`, `\r`, `\t`;
/// - the other C0 controls and DEL: `\xNN` (ESC is `\x1B`);
/// - the C1 controls U+0080–U+009F (CSI is U+009B), the line and paragraph separators
///   U+2028–U+2029 and the bidirectional embeddings, overrides and isolates U+202A–U+202E,
///   U+2066–U+2069 (they reorder the text shown around them): `\uNNNN`;
/// - each byte that is not part of valid UTF-8 (RFC 3629: no overlong forms, surrogates or code
///   points above U+10FFFF): `\xNN`.
/// A backslash is kept, so the escaping is for reading, not reversible. No length limit: paths
/// are shown whole (the standard error stream cuts a line at 8 KiB).
std::string sanitizeForMessage(std::string_view text);

/// A name from a file as a message shows it: its first `max_bytes` bytes (cut before a character
/// that would cross the limit, never inside one), escaped by sanitizeForMessage(), with "…"
/// appended when it was cut. "a\n\x1b[2Jb" shows as `a\n\x1B[2Jb`.
std::string nameForMessage(std::string_view name, std::size_t max_bytes = kMaxShownNameBytes);

/// nameForMessage() between two `quote` characters, a `quote` and a backslash inside it escaped
/// with a backslash, so that the name cannot end the quotation early: `"say \"hi\""`. With '"'
/// an ordinary string reads as its JSON form.
std::string quotedName(std::string_view name, char quote = '"',
                       std::size_t max_bytes = kMaxShownNameBytes);

}  // namespace dqanim
