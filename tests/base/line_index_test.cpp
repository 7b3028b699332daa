#include "vh/base/line_index.h"

#include <string>

#include <gtest/gtest.h>

namespace vh {
namespace {

// LineIndex answers exactly as vh::locate, which counts from the start.
TEST(LineIndex, AgreesWithLocateAtEveryOffset) {
  for (std::string_view text : {std::string_view(""), std::string_view("\n"), std::string_view("ab"),
                                std::string_view("{\n  \"a\": 1,\n  \"b\": [2, 3]\n}\n"),
                                std::string_view("\n\n\nx\r\ny\n")}) {
    LineIndex index(text);
    for (std::size_t offset = 0; offset <= text.size() + 2; ++offset)
      EXPECT_EQ(index.locate("f", offset).str(), locate("f", text, offset).str()) << "offset " << offset;
  }
}

TEST(LineIndex, OffsetPastTheEndNamesTheEnd) {
  LineIndex index("ab\ncd");
  EXPECT_EQ(index.locate("f.json", 99).str(), "f.json:2:3");
}

TEST(LineIndex, ManyLines) {
  std::string text;
  for (int i = 0; i < 10000; ++i) text += "line\n";
  LineIndex index(text);
  EXPECT_EQ(index.locate("f", 5 * 9999 + 2).str(), "f:10000:3");
  EXPECT_EQ(index.locate("f", text.size()).str(), "f:10001:1");
}

}  // namespace
}  // namespace vh
