// BML 1.0 realizer tests in the manner of the public BML realizer test
// suites: each block in tests/bml/data is realized on the default scene and
// the feedback times measured from the run are checked against the timing
// the block asks for, within one tick (1/60 s).
#include "bml_harness.h"

namespace vh::runtime {
namespace {

using namespace bml_test;

TEST(BmlRealizer, SpeechWithSyncTimedNods) {
  Realized r;
  r.post("speech_nods.xml");
  r.run();
  // eSpeak NG's word events time tm1 (after two words) and tm2 (after nine);
  // the speech lasts as long as its audio, which starts with it.
  const auto& track = r.sim->bml().audio().at("ava");
  const double rate = r.sim->bml().audio_rate();
  ASSERT_GT(rate, 0.0);
  const double audio_end = static_cast<double>(track.size()) / rate;
  EXPECT_WITHIN_TICK(r.t("bml1:s1:end"), audio_end);
  EXPECT_GT(r.t("bml1:s1:tm1"), r.t("bml1:s1:start") + 0.2);
  EXPECT_GT(r.t("bml1:s1:tm2"), r.t("bml1:s1:tm1") + 0.5);
  EXPECT_GT(r.t("bml1:s1:end"), r.t("bml1:s1:tm2") + 0.5);
  EXPECT_WITHIN_TICK(r.t("bml1:h1:stroke"), r.t("bml1:s1:tm1"));
  EXPECT_WITHIN_TICK(r.t("bml1:h2:stroke"), r.t("bml1:s1:tm2"));
  // repetition="2": two nods, twice as long as one.
  EXPECT_WITHIN_TICK(r.t("bml1:h2:end") - r.t("bml1:h2:start"), 2 * (r.t("bml1:h1:end") - r.t("bml1:h1:start")) - kTick);
  EXPECT_GE(r.t("bml1:end"), r.t("bml1:h2:end"));
  EXPECT_WITHIN_TICK(r.t("bml1:start"), kTick);
  EXPECT_EQ(r.warnings.size(), 0u);
}

TEST(BmlRealizer, SpeechAudioIsTheSameBytesEveryRun) {
  Realized a, b;
  a.post("speech_nods.xml");
  b.post("speech_nods.xml");
  a.run();
  b.run();
  ASSERT_FALSE(a.sim->bml().audio().at("ava").empty());
  EXPECT_EQ(a.sim->bml().audio(), b.sim->bml().audio());
  EXPECT_EQ(a.at, b.at);
}

TEST(BmlRealizer, GesturesAlignedToSpeechSyncPoints) {
  Realized r;
  r.post("gesture_speech.xml");
  r.run();
  // The beat's stroke is on the first word, so it prepares before the
  // speech starts: the block shifts, with a timing warning.
  EXPECT_WITHIN_TICK(r.t("bml1:g1:stroke"), r.t("bml1:s1:w0"));
  EXPECT_WITHIN_TICK(r.t("bml1:p1:stroke"), r.t("bml1:s1:w4"));
  EXPECT_LT(r.t("bml1:g1:start"), r.t("bml1:s1:start"));
  EXPECT_EQ(r.warnings.count("timing"), 1u);
  // mode: the beat on the right hand, the pointing on the left.
  EXPECT_GE(r.t("bml1:end"), r.t("bml1:p1:end"));
}

TEST(BmlRealizer, GazeWithAndWithoutRelax) {
  Realized r;
  r.post("gaze_relax.xml");
  bool on_cup = false;
  while (r.sim->time() < 2.3) {
    r.sim->step();
    if (r.sim->time() > 1.2) on_cup = r.sim->agent("ava")->body.gaze.state().target == "red_cup";
  }
  r.run();
  EXPECT_TRUE(on_cup);
  const double t0 = r.t("bml1:start");
  EXPECT_WITHIN_TICK(r.t("bml1:gz1:start") - t0, 0.5);
  EXPECT_WITHIN_TICK(r.t("bml1:gz1:relax") - t0, 2.5);
  EXPECT_GT(r.t("bml1:gz1:ready"), r.t("bml1:gz1:start"));
  EXPECT_WITHIN_TICK(r.t("bml1:gz2:start"), r.t("bml1:gz1:end") + 0.5);
  // Without relax or end, a gaze holds 2 s after its modelled ready (0.25 s).
  EXPECT_WITHIN_TICK(r.t("bml1:gz2:end") - r.t("bml1:gz2:start"), 2.25);
}

TEST(BmlRealizer, OverlappingGazes) {
  Realized r;
  r.post("gaze_overlap.xml");
  std::string at_half, at_1_8, at_2_8;
  while (r.sim->time() < 2.8 - 1e-9) {
    r.sim->step();
    const std::string& on = r.sim->agent("ava")->body.gaze.state().target;
    if (std::abs(r.sim->time() - 0.9) < 1e-6) at_half = on;
    if (std::abs(r.sim->time() - 1.8) < 1e-6) at_1_8 = on;
    if (std::abs(r.sim->time() - 2.8) < 1e-6) at_2_8 = on;
  }
  r.run();
  EXPECT_EQ(at_half, "lamp");
  EXPECT_EQ(at_1_8, "ben");  // the newer gaze wins the eyes while it lasts
  EXPECT_EQ(at_2_8, "lamp");  // then they go back to the older one
  const double t0 = r.t("bml1:start");
  EXPECT_WITHIN_TICK(r.t("bml1:gz2:start") - t0, 1.0);
  EXPECT_WITHIN_TICK(r.t("bml1:gz2:end") - t0, 2.0);
  EXPECT_WITHIN_TICK(r.t("bml1:gz1:end") - t0, 3.0);
}

TEST(BmlRealizer, AppendWaitsForTheBlockBefore) {
  Realized r;
  r.post("append1.xml");
  r.post("append2.xml");
  r.run();
  EXPECT_WITHIN_TICK(r.t("a1:w1:end") - r.t("a1:start"), 1.0);
  EXPECT_GE(r.t("a2:start"), r.t("a1:end"));
  EXPECT_WITHIN_TICK(r.t("a2:start"), r.t("a1:end"));
}

TEST(BmlRealizer, ReplaceStopsTheBlockBefore) {
  Realized r;
  r.post("gaze_overlap.xml");
  while (r.sim->time() < 1.5 - 1e-9) r.sim->step();
  r.post("replace2.xml");
  r.run();
  EXPECT_WITHIN_TICK(r.t("bml1:end"), 1.5);
  EXPECT_WITHIN_TICK(r.t("r2:start"), 1.5);
  EXPECT_EQ(r.at.count("bml1:gz1:end"), 0u);  // stopped, never reached
  EXPECT_EQ(r.warnings.count("interrupted"), 1u);
  EXPECT_GT(r.t("r2:g1:stroke"), r.t("r2:start"));
}

TEST(BmlRealizer, InterruptStopsANamedBlock) {
  Realized r;
  r.post("gaze_overlap.xml");
  while (r.sim->time() < 0.5 - 1e-9) r.sim->step();
  r.sim->bml().post(parse_bml(R"(<bml id="i1" xmlns:bmla="http://www.asap-project.org/bmla">
      <bmla:interrupt id="x" target="bml1"/></bml>)", "i.xml"));
  r.run();
  EXPECT_WITHIN_TICK(r.t("bml1:end"), 0.5);
  EXPECT_EQ(r.t("bml1:end"), r.t("i1:start"));
  EXPECT_EQ(r.at.count("bml1:gz2:start"), 0u);
}

TEST(BmlRealizer, EmptyBlockStartsAndEndsAtOnce) {
  Realized r;
  r.post("empty.xml");
  r.run();
  EXPECT_EQ(r.t("empty1:start"), r.t("empty1:end"));
}

TEST(BmlRealizer, UnknownBehavioursAndNamespacesAreWarnings) {
  Realized r;
  r.post("unknown.xml");
  r.run();
  EXPECT_EQ(r.warnings.count("unknown_behavior"), 1u);
  EXPECT_EQ(r.warnings.count("unknown_namespace"), 2u);
  EXPECT_GT(r.t("bml1:h1:end"), r.t("bml1:h1:start"));  // the rest runs
}

TEST(BmlRealizer, ConstraintsSynchronizeAndAfter) {
  Realized r;
  r.post("constraint.xml");
  r.run();
  EXPECT_WITHIN_TICK(r.t("bml1:g1:stroke"), r.t("bml1:s1:t1"));
  EXPECT_WITHIN_TICK(r.t("bml1:h1:start"), r.t("bml1:s1:end"));
  EXPECT_GE(r.t("bml1:h1:start"), r.t("bml1:s1:end") - 1e-9);  // after, not a tick before
  // vh:manner="slowly and carefully" makes the wave slower than neutral (0.9 s to its stroke).
  EXPECT_GT(r.t("bml1:g1:stroke") - r.t("bml1:g1:start"), 0.9 + kTick);
}

TEST(BmlRealizer, CycleIsRefusedNamingTheBehaviours) {
  Realized r;
  r.post("cycle.xml");
  r.run();
  ASSERT_EQ(r.warnings.count("constraint"), 1u);
  const std::string& text = r.warnings.find("constraint")->second;
  EXPECT_NE(text.find("h1, h2"), std::string::npos) << text;
  EXPECT_EQ(r.at.count("bml1:start"), 0u);
}

TEST(BmlRealizer, UnknownTargetIsAWarningWithASuggestion) {
  Realized r;
  r.sim->bml().post(parse_bml(R"(<bml id="b"><gaze id="g" target="lmap"/><head id="h" lexeme="NOD"/></bml>)", "x.xml"),
                    "ben");
  r.run();
  ASSERT_EQ(r.warnings.count("cannot_perform"), 1u);
  EXPECT_NE(r.warnings.find("cannot_perform")->second.find("did you mean 'lamp'"), std::string::npos);
  EXPECT_GT(r.t("b:h:end"), 0.0);
}

TEST(BmlRealizer, EnglishInstructionInterruptsABmlWalk) {
  Realized r;
  r.post("locomotion.xml");
  for (int i = 0; i < 30; ++i) r.sim->step();
  r.sim->instruct("walk to the door", "ben");
  r.run();
  EXPECT_EQ(r.warnings.count("interrupted"), 1u);
  EXPECT_EQ(r.at.count("bml1:l1:end"), 0u);
  EXPECT_GT(r.t("bml1:end"), 0.0);
}

TEST(BmlReader, BlockWithoutIdIsAnErrorAtTheBlock) {
  try {
    load_bml_file(kData + "no_id.xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 1);
    EXPECT_EQ(e.loc().column, 2);
    EXPECT_NE(e.message().find("needs an id"), std::string::npos);
  }
}

TEST(BmlReader, MalformedXmlIsLocated) {
  try {
    load_bml_file(kData + "malformed.xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 3);
    EXPECT_EQ(e.loc().column, 3);
    EXPECT_NE(e.message().find("malformed XML"), std::string::npos);
  }
}

TEST(BmlReader, InlineBlockIsLocatedInItsStoryLine) {
  SourceLoc at{"s.story", 4, 12};
  try {
    parse_bml("<bml id=\"b\"><head lexeme=\"NOD\"/></bml>", "s.story", at);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().str(), "s.story:4:25");
  }
}

TEST(BmlReader, BadInputRows) {
  struct Row {
    const char* xml;
    const char* message;
  };
  const Row rows[] = {
      {"", "malformed XML"},
      {"<speech id=\"s\"/>", "expected a <bml> block"},
      {"<bml id=\"b\" composition=\"MIX\"/>", "composition"},
      {"<bml id=\"b\"><head id=\"h\" start=\"x:y:z:w\"/></bml>", "sync reference"},
      {"<bml id=\"b\"><head id=\"h\" start=\"-1\"/></bml>", "0 s or more"},
      {"<bml id=\"b\"><head id=\"h\"/><head id=\"h\"/></bml>", "used by two"},
      {"<bml id=\"b\"><head id=\"h\" repetition=\"99\"/></bml>", "repetition"},
      {"<bml id=\"b\"><speech id=\"s\"/></bml>", "<text>"},
      {"<bml id=\"b\"><constraint><before><sync ref=\"a:end\"/></before></constraint></bml>", "needs a ref"},
      {"<bml id=\"b\"><head id=\"h\" start=\"other:h2:end\"/></bml>", "between blocks"},
  };
  for (const Row& row : rows) {
    try {
      parse_bml(row.xml, "row.xml");
      ADD_FAILURE() << "no error for " << row.xml;
    } catch (const InputError& e) {
      EXPECT_NE(e.message().find(row.message), std::string::npos) << row.xml << ": " << e.what();
      EXPECT_EQ(e.loc().file, "row.xml");
    }
  }
  EXPECT_THROW(parse_bml(std::string(kMaxBmlBytes + 1, ' '), "big.xml"), InputError);
}

TEST(BmlSchedule, InfeasibleBeforeNamesBothBehaviours) {
  BmlBlock b = parse_bml(R"(<bml id="b">
      <head id="h1" lexeme="NOD" start="1"/>
      <head id="h2" lexeme="NOD" start="0.5"/>
      <constraint><before ref="h2:start"><sync ref="h1:start"/></before></constraint></bml>)",
                         "b.xml");
  BmlTiming t;
  t.syncs = {{"start", 0.0}, {"end", 1.0}};
  try {
    schedule_bml(b, {t, t});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("h1:start"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("h2:start"), std::string::npos) << e.message();
  }
}

TEST(BmlSchedule, AfterMovesAFreeBehaviour) {
  BmlBlock b = parse_bml(R"(<bml id="b">
      <wait id="w1" duration="2"/>
      <head id="h1" lexeme="NOD"/>
      <constraint><after ref="w1:end"><sync ref="h1:start"/></after></constraint></bml>)",
                         "b.xml");
  BmlTiming w, h;
  w.syncs = {{"start", 0.0}, {"end", 2.0}};
  h.syncs = {{"start", 0.0}, {"end", 1.0}};
  BmlSchedule s = schedule_bml(b, {w, h});
  EXPECT_DOUBLE_EQ(s.start[1], 2.0);
}

}  // namespace
}  // namespace vh::runtime
