#include "vh/base/diagnostic.h"

#include <gtest/gtest.h>

namespace vh {
namespace {

TEST(Locate, OffsetPastTheEndNamesTheEndOfInput) {
  SourceLoc loc = locate("f.json", "ab\ncd", 99);
  EXPECT_EQ(loc.line, 2);
  EXPECT_EQ(loc.column, 3);  // just after "cd"
}

TEST(Locate, EmptyTextIsLineOneColumnOne) {
  SourceLoc loc = locate("f.json", "", 0);
  EXPECT_EQ(loc.line, 1);
  EXPECT_EQ(loc.column, 1);
}

TEST(Locate, CountsLinesAndBytesFromOne) {
  std::string_view text = "{\n  \"a\": 1,\n  \"b\": [2, 3]\n}\n";
  EXPECT_EQ(locate("f", text, 0).str(), "f:1:1");   // '{'
  EXPECT_EQ(locate("f", text, 1).str(), "f:1:2");   // the newline ends line 1
  EXPECT_EQ(locate("f", text, 4).str(), "f:2:3");   // '"a"'
  EXPECT_EQ(locate("f", text, 9).str(), "f:2:8");   // '1'
  EXPECT_EQ(locate("f", text, text.find('3')).str(), "f:3:12");
  EXPECT_EQ(locate("f", text, text.size() - 2).str(), "f:4:1");  // '}'
  EXPECT_EQ(locate("f", text, text.size()).str(), "f:5:1");
}

TEST(Locate, CarriageReturnIsAColumnNotALine) {
  std::string_view text = "a\r\nb";
  EXPECT_EQ(locate("f", text, 1).str(), "f:1:2");
  EXPECT_EQ(locate("f", text, 3).str(), "f:2:1");
}

TEST(Locate, ColumnsCountBytesNotCharacters) {
  std::string_view text = "\"\xC3\xA9t\xC3\xA9\" x";  // "été" x, é is two bytes
  EXPECT_EQ(locate("f", text, text.find('x')).column, 9);
}

TEST(SourceLoc, DropsUnknownParts) {
  EXPECT_EQ((SourceLoc{"s.json", 12, 17}).str(), "s.json:12:17");
  EXPECT_EQ((SourceLoc{"s.json", 12, 0}).str(), "s.json:12");
  EXPECT_EQ((SourceLoc{"s.json", 0, 0}).str(), "s.json");
  EXPECT_EQ((SourceLoc{"", 3, 4}).str(), "3:4");
  EXPECT_EQ((SourceLoc{}).str(), "");
}

TEST(InputError, WhatIsLocationThenErrorThenMessage) {
  InputError e(SourceLoc{"scenes/bad.json", 12, 17}, "expected a positive number for \"size\"[1], got -0.5");
  EXPECT_STREQ(e.what(), "scenes/bad.json:12:17: error: expected a positive number for \"size\"[1], got -0.5");
  EXPECT_EQ(e.loc().line, 12);
  EXPECT_EQ(e.loc().column, 17);
  EXPECT_EQ(e.message(), "expected a positive number for \"size\"[1], got -0.5");
}

TEST(InputError, WithoutALocationStartsWithError) {
  InputError e(SourceLoc{}, "no scene given");
  EXPECT_STREQ(e.what(), "error: no scene given");
}

}  // namespace
}  // namespace vh
