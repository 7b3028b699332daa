// Arbitrary input never crashes the parser, its work stays bounded (by the
// input cap and the step limits, asserted here; its speed is bench_parser's),
// and every result prints as JSON.
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_scene.h"
#include "vh/parser/parser.h"

namespace vh::parser {
namespace {

class Robustness : public ::testing::Test {
 protected:
  Robustness() : world_(testing::test_scene()) {
    ctx_.world = &world_;
    ctx_.agents = {"ava", "ben"};
    ctx_.addressee = "ava";
  }
  // Parses, checks the invariants, returns the result.
  ParseResult check(const std::string& input) {
    ParseResult r = parser_.parse(input, ctx_);
    for (const Diagnostic& d : r.diagnostics) {
      EXPECT_LE(d.begin, d.end);
      EXPECT_LE(d.end, input.size());
      EXPECT_FALSE(d.message.empty());
    }
    EXPECT_LE(r.diagnostics.size(), kMaxDiagnostics + 1);
    EXPECT_NO_THROW((void)to_json(r, input).dump());
    return r;
  }
  world::World world_;
  Context ctx_;
  Parser parser_;
};

TEST_F(Robustness, EmptyAndBlankInputIsAnError) {
  for (const char* s : {"", " ", "\t\n", "...", "?!", ",,,", "\"", "(", ")"}) {
    ParseResult r = check(s);
    EXPECT_FALSE(r.ok()) << "'" << s << "'";
    EXPECT_TRUE(r.pars.empty());
  }
}

TEST_F(Robustness, HundredKilobytesIsRejectedBeforeParsing) {
  const std::string big(100 * 1024, 'a');
  ParseResult r = check(big);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.diagnostics[0].message.find("too long"), std::string::npos);
  std::string words;
  while (words.size() < 100 * 1024) words += "walk to the table and ";
  EXPECT_FALSE(check(words).ok());
}

TEST_F(Robustness, LongestAcceptedInputIsBounded) {
  std::string s;
  while (s.size() + 22 < kMaxInputBytes) s += "walk to the table and ";
  ParseResult r = check(s);
  // At most 64 steps per instruction.
  EXPECT_LE(r.pars.size(), 64u);
  EXPECT_FALSE(r.ok());
}

TEST_F(Robustness, DeepNestingIsBounded) {
  std::string s = "look at the ball";
  while (s.size() + 20 < kMaxInputBytes) s += " on the table near the shelf";
  check(s);
  std::string parens = "walk to ";
  while (parens.size() + 2 < kMaxInputBytes) parens += "((";
  check(parens);
  std::string thens = "wave";
  while (thens.size() + 12 < kMaxInputBytes) thens += " and then nod";
  ParseResult r = check(thens);
  EXPECT_LE(r.pars.size(), 64u);
}

TEST_F(Robustness, UnknownWordsAreBounded) {
  std::mt19937 rng(7);
  std::string s;
  while (s.size() + 12 < kMaxInputBytes) {
    std::string w;
    const int n = 3 + static_cast<int>(rng() % 8);
    for (int k = 0; k < n; ++k) w += static_cast<char>('a' + rng() % 26);
    s += w + " ";
  }
  ParseResult r = check(s);
  EXPECT_FALSE(r.ok());
}

TEST_F(Robustness, InvalidUtf8IsReportedAtItsByte) {
  const std::string s = "walk to the \xff\xfe table";
  ParseResult r = check(s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].begin, 12u);
  EXPECT_NE(r.diagnostics[0].message.find("UTF-8"), std::string::npos);
  const nlohmann::json j = to_json(r, s);
  EXPECT_NE(j["input"].get<std::string>().find("\xEF\xBF\xBD"), std::string::npos);
  // Overlong, surrogate and truncated sequences.
  for (const char* bad : {"walk \xC0\xAF", "walk \xED\xA0\x80", "walk \xE2\x82", "\xF5\x80\x80\x80 walk"})
    EXPECT_FALSE(check(bad).ok()) << bad;
}

TEST_F(Robustness, RandomBytesNeverCrash) {
  std::mt19937 rng(42);
  for (int n = 0; n < 3000; ++n) {
    std::string s(rng() % 120, '\0');
    for (char& c : s) c = static_cast<char>(rng() % 256);
    check(s);
  }
}

TEST_F(Robustness, RandomWordSaladNeverCrashes) {
  const char* vocab[] = {"walk", "to", "the", "table", "and", "then", "pick", "up", "red", "cup", "it", "other",
                         "one", "ava", "ben", ",", ":", "?", ".", "slowly", "very", "not", "don't", "stop",
                         "where", "is", "what", "are", "you", "doing", "3", "meters", "for", "seconds", "on",
                         "turn", "left", "90", "degrees", "until", "when", "while", "after", "before", "instead",
                         "never", "mind", "both", "of", "everyone", "say", "\"hi\"", "tell", "give", "mug",
                         "nearest", "first", "that", "which", "in", "put", "shelf", "look", "at", "ball"};
  std::mt19937 rng(1234);
  for (int n = 0; n < 4000; ++n) {
    std::string s;
    const int len = static_cast<int>(rng() % 14);
    for (int k = 0; k < len; ++k) s += std::string(vocab[rng() % std::size(vocab)]) + " ";
    check(s);
  }
}

TEST_F(Robustness, PendingQuestionSurvivesGarbage) {
  ParseResult q = check("pick up the cup");
  ASSERT_TRUE(parser_.pending());
  check("\xff\xff");
  check("");
  ParseResult a = check("walk to the door");
  EXPECT_TRUE(a.ok());
  EXPECT_FALSE(parser_.pending());
}

}  // namespace
}  // namespace vh::parser
