#include "sim/io/toml_text.h"

#include <gtest/gtest.h>

#include <string>

namespace rubble::sim {
namespace {

std::string ascii(std::string_view text) {
  auto r = asciiToml(text, "t.toml");
  EXPECT_TRUE(r) << r.error().message;
  return r ? *r : std::string();
}

std::string refusal(std::string_view text) {
  auto r = asciiToml(text, "t.toml");
  EXPECT_FALSE(r) << text;
  return r ? std::string() : r.error().message;
}

TEST(AsciiToml, AsciiTextIsLeftAsItIs) {
  const std::string text =
      "# a scene\nname = \"ref\" # x\n[contact]\nmu = 0.8\n'q' = 'C:\\dir'\n"
      "s = \"\"\"a\\\n   b\"\"\"\nl = '''x\n\"y\"'''\narr = [1, \"two\", {a = 'b'}]\r\n";
  EXPECT_EQ(ascii(text), text);
}

// Escapes written by hand from the code points (U+00EF, U+2603, U+1F600), not by the code.
TEST(AsciiToml, CharactersOutsideAsciiBecomeEscapesOfTheSameCodePoints) {
  EXPECT_EQ(ascii("name = \"na\xc3\xafve \xe2\x98\x83\"\n"), "name = \"na\\u00EFve \\u2603\"\n");
  EXPECT_EQ(ascii("k = \"\xf0\x9f\x98\x80\"\n"), "k = \"\\U0001F600\"\n");
  EXPECT_EQ(ascii("\"cl\xc3\xa9\" = 1\n"), "\"cl\\u00E9\" = 1\n");
}

TEST(AsciiToml, ALiteralStringOutsideAsciiBecomesTheEqualBasicString) {
  EXPECT_EQ(ascii("p = 'C:\\x \"\xc3\xa9\"'\n"), "p = \"C:\\\\x \\\"\\u00E9\\\"\"\n");
  EXPECT_EQ(ascii("m = '''\n\xc3\xa9\\n'''\n"), "m = \"\"\"\n\\u00E9\\\\n\"\"\"\n");
}

TEST(AsciiToml, CommentsKeepTheirPlaceInAscii) {
  EXPECT_EQ(ascii("a = 1 # caf\xc3\xa9 \xe2\x98\x83\n# \xc3\xbc\n"), "a = 1 # caf? ?\n# ?\n");
}

TEST(AsciiToml, AByteOrderMarkAtTheStartIsDropped) {
  EXPECT_EQ(ascii("\xef\xbb\xbf" "a = 1\n"), "a = 1\n");
  EXPECT_NE(refusal("a = 1\n\xef\xbb\xbf"), "");
}

TEST(AsciiToml, RefusalsNameTheirLine) {
  struct Case {
    const char* text;
    const char* message;
  };
  for (const Case& c : {
           Case{"a = 1\nb = \"\xc3\x28\"\n", "t.toml:2: not valid TOML: bytes that are not UTF-8"},
           Case{"a = \"\xed\xa0\x80\"\n", "t.toml:1: not valid TOML: bytes that are not UTF-8"},
           Case{"a = \"\xc0\xaf\"\n", "t.toml:1: not valid TOML: bytes that are not UTF-8"},
           Case{"# \xff\n", "t.toml:1: not valid TOML: bytes that are not UTF-8"},
           Case{"\n\na = \xc3\xa9\n", "t.toml:3: not valid TOML: a character outside ASCII"},
           Case{"a = 1\"\xc3\xa9\"\n", "t.toml:1: not valid TOML: a string right after '1'"},
           Case{"a = \"x\\q\"\n", "t.toml:1: not valid TOML: an unknown escape"},
           Case{"a = 'x\nb = 1\n", "t.toml:1: not valid TOML: a literal string not closed"},
           Case{"a = '''x\n", "t.toml:2: not valid TOML: a string not closed"},
           Case{"a = 1\n[.b]\n", "t.toml:2: not valid TOML: a table header"},
           Case{"a = \"\x01\"\n", "t.toml:1: not valid TOML: a control character (byte 0x01)"},
       }) {
    const std::string m = refusal(c.text);
    EXPECT_NE(m.find(c.message), std::string::npos) << c.text << "\n" << m;
  }
}

}  // namespace
}  // namespace rubble::sim
