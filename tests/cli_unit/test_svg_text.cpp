// svg::escape (tools/rotkit/svg.hpp): every string written into a picture becomes valid UTF-8
// XML 1.0 text, whatever its bytes. The CLI around it is tested end to end, with two XML
// parsers, by tests/cli/test_draw_cli.py (titles, column names and file names of `plot`).
#include <gtest/gtest.h>

#include <string>

#include "svg.hpp"

namespace rotkit::cli::svg {
namespace {

const std::string fffd = "\xEF\xBF\xBD";  // U+FFFD, the replacement character

TEST(SvgEscape, MarkupCharactersBecomeEntities) {
  EXPECT_EQ(escape("a<b & \"c\" 'd' >"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos; &gt;");
  EXPECT_EQ(escape("tab\tline\ncr\r"), "tab\tline\ncr&#13;");  // a literal CR would be read as LF
}

TEST(SvgEscape, WellFormedUtf8IsKept) {
  const std::string s = "\xC2\xB0 \xCE\xB1\xCE\xB2 \xE2\x80\xB2 \xF0\x9F\x98\x80 \xEE\x80\x80 \xF4\x8F\xBF\xBF";
  EXPECT_EQ(escape(s), s);  // °, αβ, ′, an emoji, U+E000, U+10FFFF
}

TEST(SvgEscape, IllFormedBytesBecomeOneReplacementPerMaximalSubpart) {
  EXPECT_EQ(escape("caf\xE9"), "caf" + fffd);                          // Latin-1
  EXPECT_EQ(escape("\xE2\x82"), fffd);                                 // cut at the end
  EXPECT_EQ(escape("\xE2\x82" "A"), fffd + "A");                       // cut before a letter
  EXPECT_EQ(escape("\xC0\xAF"), fffd + fffd);                          // overlong (C0 never starts one)
  EXPECT_EQ(escape("\xE0\x80\xAF"), fffd + fffd + fffd);               // overlong 3-byte form
  EXPECT_EQ(escape("\xED\xA0\x80"), fffd + fffd + fffd);               // a surrogate
  EXPECT_EQ(escape("\xF4\x90\x80\x80"), fffd + fffd + fffd + fffd);    // above U+10FFFF
  EXPECT_EQ(escape("\xF5\xFF\x80"), fffd + fffd + fffd);               // never in UTF-8
  EXPECT_EQ(escape("\xF0\x9F\x98"), fffd);                             // a 4-byte form cut short
}

TEST(SvgEscape, CharactersXmlForbidsBecomeReplacements) {
  EXPECT_EQ(escape(std::string("a\x01" "b\x1B" "c\x7F", 6)), "a" + fffd + "b" + fffd + "c\x7F");  // DEL is allowed
  EXPECT_EQ(escape(std::string("\0", 1)), fffd);
  EXPECT_EQ(escape("\xEF\xBF\xBE \xEF\xBF\xBF"), fffd + " " + fffd);  // U+FFFE, U+FFFF
}

TEST(SvgEscape, DocumentsEscapeTheirTitleAndText) {
  Document doc(10, 10, "t\xE9tle");
  doc.text({1, 1}, "x\x01y", TextStyle{}, "c\xFF", "i\xFF");
  const std::string svg = doc.str();
  EXPECT_NE(svg.find("<title>t" + fffd + "tle</title>"), std::string::npos);
  EXPECT_NE(svg.find(">x" + fffd + "y</text>"), std::string::npos);
  EXPECT_NE(svg.find("id=\"i" + fffd + "\" class=\"c" + fffd + "\""), std::string::npos);
  EXPECT_EQ(svg.find('\xE9'), std::string::npos);
  EXPECT_EQ(svg.find('\xFF'), std::string::npos);
}

}  // namespace
}  // namespace rotkit::cli::svg
