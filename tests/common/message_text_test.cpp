// Names from files in messages (common/src/dqanim/common/message_text.hpp): what is escaped,
// what is kept, and where a long name is cut.
#include "dqanim/common/message_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace dqanim {
namespace {

TEST(SanitizeForMessage, EscapesControlCharactersAndBrokenUtf8) {
  EXPECT_EQ(sanitizeForMessage("plain"), "plain");
  EXPECT_EQ(sanitizeForMessage("a\nb\tc\rd"), "a\\nb\\tc\\rd");
  EXPECT_EQ(sanitizeForMessage(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(sanitizeForMessage("\x1b[2J"), "\\x1B[2J");
  EXPECT_EQ(sanitizeForMessage("\x7F"), "\\x7F");
  EXPECT_EQ(sanitizeForMessage("\xC3\xA9 \xE2\x80\x94 \xF0\x9F\x98\x80"),
            "\xC3\xA9 \xE2\x80\x94 \xF0\x9F\x98\x80");
  EXPECT_EQ(sanitizeForMessage("\xFF"), "\\xFF");
  EXPECT_EQ(sanitizeForMessage("\xC3"), "\\xC3");                             // truncated sequence
  EXPECT_EQ(sanitizeForMessage("\xC0\xAF"), "\\xC0\\xAF");                    // overlong '/'
  EXPECT_EQ(sanitizeForMessage("\xED\xA0\x80"), "\\xED\\xA0\\x80");           // a surrogate
  EXPECT_EQ(sanitizeForMessage("\xF4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // above U+10FFFF
  EXPECT_EQ(sanitizeForMessage("a\\b 'c' \"d\""), "a\\b 'c' \"d\"");          // kept: printable
}

TEST(SanitizeForMessage, EscapesC1ControlsSeparatorsAndBidirectionalOverrides) {
  EXPECT_EQ(sanitizeForMessage("\xC2\x9B"
                               "2J"),
            "\\u009B2J");                                 // CSI, the 8-bit ESC [
  EXPECT_EQ(sanitizeForMessage("\xC2\x85"), "\\u0085");   // NEL, a newline to some
  EXPECT_EQ(sanitizeForMessage("\xC2\xA0"), "\xC2\xA0");  // no-break space: printable
  EXPECT_EQ(sanitizeForMessage("a\xE2\x80\xA8"
                               "b"),
            "a\\u2028b");
  EXPECT_EQ(sanitizeForMessage("\xE2\x80\xAE"
                               "gnp.exe"),
            "\\u202Egnp.exe");  // RIGHT-TO-LEFT
  EXPECT_EQ(sanitizeForMessage("\xE2\x81\xA6x\xE2\x81\xA9"), "\\u2066x\\u2069");
}

TEST(NameForMessage, RegressionANodeNameThatClearsTheScreenIsOneEscapedLine) {
  const std::string shown = nameForMessage("a\n\x1b[2Jb");
  EXPECT_EQ(shown, "a\\n\\x1B[2Jb");
  EXPECT_EQ(shown.find('\n'), std::string::npos);
  EXPECT_EQ(shown.find('\x1b'), std::string::npos);
}

TEST(NameForMessage, CutsAtFortyBytesOnACharacterBoundary) {
  const std::string forty(40, 'n');
  EXPECT_EQ(nameForMessage(forty), forty);  // at the limit: whole, no ellipsis
  EXPECT_EQ(nameForMessage(forty + "x"), forty + "…");
  // "é" is two bytes: 39 + 2 would cross the limit, so the cut comes before it.
  EXPECT_EQ(nameForMessage(std::string(39, 'n') + "\xC3\xA9"), std::string(39, 'n') + "…");
  EXPECT_EQ(nameForMessage(std::string(38, 'n') + "\xC3\xA9"), std::string(38, 'n') + "\xC3\xA9");
  // An invalid byte counts as one character; escapes do not count against the limit.
  EXPECT_EQ(nameForMessage(std::string(40, '\n') + "x"), [] {
    std::string out;
    for (int i = 0; i < 40; ++i) out += "\\n";
    return out + "…";
  }());
  EXPECT_EQ(nameForMessage(std::string(39, 'n') + "\xFF\xFF"), std::string(39, 'n') + "\\xFF…");
  EXPECT_EQ(nameForMessage("abcdef", 3), "abc…");
  EXPECT_EQ(nameForMessage(""), "");
  // A megabyte name is still a short message.
  EXPECT_LT(nameForMessage(std::string(1 << 20, '\x1b')).size(), 4u * 40 + 4);
}

TEST(QuotedName, EscapesItsQuoteAndBackslashes) {
  EXPECT_EQ(quotedName("link"), "\"link\"");
  EXPECT_EQ(quotedName("say \"hi\"\\"), "\"say \\\"hi\\\"\\\\\"");
  EXPECT_EQ(quotedName("it's", '\''), "'it\\'s'");
  EXPECT_EQ(quotedName("a\nb", '\''), "'a\\nb'");
  EXPECT_EQ(quotedName(std::string(41, 'x')), "\"" + std::string(40, 'x') + "…\"");
}

}  // namespace
}  // namespace dqanim
