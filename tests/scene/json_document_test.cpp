#include "dqanim/scene/json_document.hpp"

#include <gtest/gtest.h>

#include <string>

namespace dqanim::scene {
namespace {

std::string errorOf(std::string_view text) {
  const Result<nlohmann::ordered_json> result = parseJsonDocument(text, "a.json");
  EXPECT_FALSE(result.ok()) << text << " was accepted";
  return result.ok() ? "" : result.error().message;
}

TEST(TextPosition, CountsLinesAndCharacters) {
  const std::string text = "ab\ncd\n\xC3\xA9x";  // "é" is two bytes, one character
  EXPECT_EQ(textPosition(text, 0).line, 1u);
  EXPECT_EQ(textPosition(text, 0).column, 1u);
  EXPECT_EQ(textPosition(text, 1).column, 2u);
  EXPECT_EQ(textPosition(text, 3).line, 2u);
  EXPECT_EQ(textPosition(text, 3).column, 1u);
  EXPECT_EQ(textPosition(text, 8).line, 3u);
  EXPECT_EQ(textPosition(text, 8).column, 2u);     // the 'x' after "é"
  EXPECT_EQ(textPosition(text, 1000).column, 3u);  // past the end: after the last character
}

TEST(EscapeJsonPointerToken, FollowsRfc6901) {
  EXPECT_EQ(escapeJsonPointerToken("color"), "color");
  EXPECT_EQ(escapeJsonPointerToken("a/b~c"), "a~1b~0c");
}

TEST(ParseJsonDocument, AcceptsBothCommentStyles) {
  const Result<nlohmann::ordered_json> result = parseJsonDocument(
      "// leading\n{\"a\": 1, /* inline */ \"b\": [true, null] // trailing\n}\n", "a.json");
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ((*result)["a"], 1);
  EXPECT_EQ((*result)["b"][0], true);
  EXPECT_TRUE((*result)["b"][1].is_null());
}

TEST(ParseJsonDocument, KeepsKeysInFileOrder) {
  const Result<nlohmann::ordered_json> result = parseJsonDocument("{\"z\": 1, \"a\": 2}", "a.json");
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result->begin().key(), "z");
}

TEST(ParseJsonDocument, SyntaxErrorsNameLineColumnAndPlace) {
  EXPECT_EQ(errorOf("{\n  \"a\": [1, 2,\n  ]\n}"),
            "a.json:3:3: syntax error: unexpected ']'; expected '[', '{', or a literal (in /a/2)");
  EXPECT_EQ(errorOf("{\"a\" 1}"),
            "a.json:1:6: syntax error: unexpected number literal; "
            "expected ':' (in /a)");
  // nlohmann's "last read" for a bad literal starts at the last string or number it read.
  EXPECT_EQ(errorOf("{} x"),
            "a.json:1:4: syntax error: invalid literal; last read: '{} x'; expected end of input");
  EXPECT_EQ(errorOf("{\"a\": tru}"),
            "a.json:1:10: syntax error: invalid literal; last read: '\"a\": tru}' (in /a)");
}

TEST(ParseJsonDocument, InputWithoutValue) {
  const std::string message =
      "syntax error: no JSON value (the file is empty or holds only whitespace and comments)";
  EXPECT_EQ(errorOf(""), "a.json:1:1: " + message);
  EXPECT_EQ(errorOf("  \n  "), "a.json:2:3: " + message);
  EXPECT_EQ(errorOf("/* nothing */"), "a.json:1:14: " + message);
}

TEST(ParseJsonDocument, NumbersBeyondDoubleAreSyntaxErrors) {
  EXPECT_EQ(errorOf("{\"a\": [1e999]}"),
            "a.json:1:8: syntax error: number '1e999' is out of range (not a finite double) "
            "(in /a/0)");
  EXPECT_EQ(errorOf("[\n  -2e400]"),
            "a.json:2:3: syntax error: number '-2e400' is out of range (not a finite double) "
            "(in /0)");
  // Underflow is not an error: the number becomes 0 (or a subnormal).
  const Result<nlohmann::ordered_json> tiny = parseJsonDocument("[1e-400]", "a.json");
  ASSERT_TRUE(tiny.ok());
  EXPECT_EQ((*tiny)[0].get<double>(), 0.0);
}

TEST(ParseJsonDocument, DuplicateKeysAreErrors) {
  EXPECT_EQ(errorOf("{\"a\": 1, \"a\": 2}"), "a.json: /a: duplicate key 'a'");
  EXPECT_EQ(errorOf("{\"x\": [{}, {\"b/c\": 1, \"b/c\": 2}]}"),
            "a.json: /x/1/b~1c: duplicate key 'b/c'");
}

TEST(ParseJsonDocument, NestingIsLimited) {
  const auto nested = [](std::size_t depth) {
    return std::string(depth, '[') + std::string(depth, ']');
  };
  EXPECT_TRUE(parseJsonDocument(nested(kMaxJsonDepth), "a.json").ok());
  std::string pointer;
  for (std::size_t i = 0; i < kMaxJsonDepth; ++i) pointer += "/0";
  EXPECT_EQ(errorOf(nested(kMaxJsonDepth + 1)),
            "a.json: " + pointer + ": nesting deeper than 64 levels");
  // Far deeper input is refused just as quickly, without recursion.
  EXPECT_FALSE(parseJsonDocument(nested(1'000'000), "a.json").ok());
}

TEST(ParseJsonDocument, MessagesStayPrintable) {
  const std::string message = errorOf("{\"a\": \"\xFF\"}");
  EXPECT_EQ(message,
            "a.json:1:8: syntax error: invalid string: ill-formed UTF-8 byte; last read: "
            "'\"\\xFF' (in /a)");
}

}  // namespace
}  // namespace dqanim::scene
