#include "vh/base/spelling.h"

#include <string>

#include <gtest/gtest.h>

namespace vh {
namespace {

TEST(EditDistance, CountsASwapOfNeighboursAsOneEdit) {
  EXPECT_EQ(edit_distance("tabel", "table"), 1);
  EXPECT_EQ(edit_distance("", "cup"), 3);
  EXPECT_EQ(edit_distance("cup", "cup"), 0);
  EXPECT_EQ(edit_distance("lamp", "lump"), 1);
}

TEST(EditDistance, OverlongWordsCompareAsFarApart) {
  EXPECT_GE(edit_distance(std::string(65, 'a'), "a"), 1000);
}

TEST(NearestWord, BoundGrowsWithLengthAndSkipsTheWordItself) {
  EXPECT_EQ(nearest_word("tabel", {"table", "lamp"}), "table");
  EXPECT_EQ(nearest_word("cup", {"cup"}), "");
  EXPECT_EQ(nearest_word("xyz", {"cup"}), "");   // 3 edits: past the 1 a short word may have
  EXPECT_EQ(nearest_word("shelff", {"shelf", "self"}), "shelf");
}

}  // namespace
}  // namespace vh
