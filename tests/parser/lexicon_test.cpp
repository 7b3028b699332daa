// The lexicon loader: the embedded file loads; a broken one (vhuman --data)
// is an InputError naming file:line:column and what was expected.
#include <algorithm>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../parser/src/lexicon.h"
#include "vh/base/diagnostic.h"

namespace vh::parser {
namespace {

nlohmann::json real_lexicon() {
  std::ifstream in(std::string(VH_SOURCE_DIR) + "/data/lexicon.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str());
}

// The InputError from loading `doc`, which must fail.
InputError load_error(const std::string& text) {
  try {
    Lexicon::from_json(text, "lex.json");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "loaded without error";
  return InputError(SourceLoc{}, "");
}

TEST(Lexicon, RejectsBrokenJsonWithItsPosition) {
  const InputError e = load_error("{\n  \"determiners\": [\"the\",\n");
  EXPECT_EQ(e.loc().file, "lex.json");
  EXPECT_GE(e.loc().line, 2);
  EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos);
}

TEST(Lexicon, NamesAMissingSection) {
  nlohmann::json doc = real_lexicon();
  doc.erase("units");
  const InputError e = load_error(doc.dump(1));
  EXPECT_NE(e.message().find("units"), std::string::npos) << e.what();
}

TEST(Lexicon, PlacesWrongTypesAndValuesAtTheirKey) {
  nlohmann::json doc = real_lexicon();
  doc["prepositions"]["toward"] = 5;
  const std::string text = doc.dump(1);
  const InputError e = load_error(text);
  EXPECT_NE(e.message().find("prepositions"), std::string::npos) << e.what();
  EXPECT_EQ(static_cast<std::size_t>(e.loc().line),
            1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find("\"prepositions\"")), '\n'));

  nlohmann::json role = real_lexicon();
  role["prepositions"]["toward"] = "elsewhere";
  EXPECT_NE(load_error(role.dump(1)).message().find("unknown role"), std::string::npos);

  nlohmann::json speed = real_lexicon();
  speed["manner"][0]["speed"] = 0;
  EXPECT_NE(load_error(speed.dump(1)).message().find("speed must be > 0"), std::string::npos);

  nlohmann::json unit = real_lexicon();
  unit["units"]["m"] = nlohmann::json::array({"weight", 1});
  EXPECT_NE(load_error(unit.dump(1)).message().find("distance, duration or angle"), std::string::npos);
}

TEST(Lexicon, EmbeddedCopyLoads) {
  const Lexicon& lex = Lexicon::builtin();
  EXPECT_GE(lex.manner.phrases().size(), 60u);
  EXPECT_TRUE(lex.manner.contains("with a light touch"));
  EXPECT_TRUE(lex.prepositions.contains("next to"));
  EXPECT_EQ(lex.units.at("feet").kind, UnitKind::Distance);
  EXPECT_NEAR(lex.units.at("degrees").scale, 0.0174533f, 1e-6f);
  // Longest phrase wins.
  const std::vector<std::string> words{"at", "a", "leisurely", "pace"};
  auto m = lex.manner.match(words, 0);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->second, 4u);
}

}  // namespace
}  // namespace vh::parser
