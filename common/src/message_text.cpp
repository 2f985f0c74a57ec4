#include "dqanim/common/message_text.hpp"

#include <algorithm>
#include <cstdio>

namespace dqanim {
namespace {

// Length of the valid UTF-8 sequence starting at text[i], or 0 when it is not valid (overlong
// forms, surrogates and code points above U+10FFFF are invalid, as in RFC 3629).
std::size_t utf8SequenceLength(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  std::size_t length = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    length = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    length = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    length = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return length;
}

// The code point of the valid sequence of `length` bytes at text[i].
char32_t codePoint(std::string_view text, std::size_t i, std::size_t length) {
  static constexpr unsigned char kLeadMask[] = {0, 0x7F, 0x1F, 0x0F, 0x07};
  char32_t cp = static_cast<unsigned char>(text[i]) & kLeadMask[length];
  for (std::size_t k = 1; k < length; ++k) {
    cp = (cp << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3F);
  }
  return cp;
}

// C1 controls, line and paragraph separators, bidirectional embeddings, overrides and isolates.
bool isInvisibleControl(char32_t cp) {
  return (cp >= 0x80 && cp <= 0x9F) || cp == 0x2028 || cp == 0x2029 ||
         (cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069);
}

void appendHex(std::string& out, const char* format, unsigned value) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, format, value);
  out += buffer;
}

// Appends text[i] (one byte, or one valid UTF-8 sequence) escaped; returns the bytes it took.
std::size_t appendEscaped(std::string& out, std::string_view text, std::size_t i, char quote) {
  const unsigned char c = static_cast<unsigned char>(text[i]);
  if (c < 0x80) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7F) {
      appendHex(out, "\\x%02X", c);
    } else if (quote != '\0' && (c == static_cast<unsigned char>(quote) || c == '\\')) {
      out += '\\';
      out += static_cast<char>(c);
    } else {
      out += static_cast<char>(c);
    }
    return 1;
  }
  const std::size_t length = utf8SequenceLength(text, i);
  if (length == 0) {
    appendHex(out, "\\x%02X", c);
    return 1;
  }
  const char32_t cp = codePoint(text, i, length);
  if (isInvisibleControl(cp)) {
    appendHex(out, "\\u%04X", static_cast<unsigned>(cp));
  } else {
    out.append(text.substr(i, length));
  }
  return length;
}

// The bytes of `text` a cut at `max_bytes` keeps: whole characters (an invalid byte is one).
std::size_t cutLength(std::string_view text, std::size_t max_bytes) {
  std::size_t end = 0;
  while (end < text.size()) {
    const std::size_t length = std::max<std::size_t>(1, utf8SequenceLength(text, end));
    if (end + length > max_bytes) break;
    end += length;
  }
  return end;
}

std::string escapedCut(std::string_view text, std::size_t max_bytes, char quote) {
  const std::size_t keep = text.size() <= max_bytes ? text.size() : cutLength(text, max_bytes);
  std::string out;
  out.reserve(keep + 8);
  for (std::size_t i = 0; i < keep;) i += appendEscaped(out, text, i, quote);
  if (keep < text.size()) out += "…";
  return out;
}

}  // namespace

std::string sanitizeForMessage(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) i += appendEscaped(out, text, i, '\0');
  return out;
}

std::string nameForMessage(std::string_view name, std::size_t max_bytes) {
  return escapedCut(name, max_bytes, '\0');
}

std::string quotedName(std::string_view name, char quote, std::size_t max_bytes) {
  std::string out(1, quote);
  out += escapedCut(name, max_bytes, quote);
  out += quote;
  return out;
}

}  // namespace dqanim
