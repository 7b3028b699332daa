#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vh/par/actionary.h"
#include "vh/base/diagnostic.h"
#include "vh/par/effort.h"
#include "vh/par/par.h"

namespace vh::par {
namespace {

TEST(Effort, ClampedLimitsAndNaN) {
  const Effort e = clamped({2.0f, -3.0f, std::numeric_limits<float>::quiet_NaN(), 0.5f});
  EXPECT_EQ(e.space, 1.0f);
  EXPECT_EQ(e.weight, -1.0f);
  EXPECT_EQ(e.time, 0.0f);
  EXPECT_EQ(e.flow, 0.5f);
}

TEST(Effort, ShiftedAddsThenClamps) {
  const Effort base{0.5f, -0.2f, 0.0f, 0.9f};
  const Effort s = shifted(base, {0.7f, 0.1f, -0.4f, 0.3f});
  EXPECT_FLOAT_EQ(s.space, 1.0f);
  EXPECT_FLOAT_EQ(s.weight, -0.1f);
  EXPECT_FLOAT_EQ(s.time, -0.4f);
  EXPECT_FLOAT_EQ(s.flow, 1.0f);
  EXPECT_EQ(shifted(base, {}), base);
}

TEST(Effort, DescribeNamesDominantElements) {
  EXPECT_EQ(describe({}), "neutral");
  EXPECT_EQ(describe({0.8f, 0.8f, 0.8f, 0.0f}), "Direct Strong Sudden");
  EXPECT_EQ(describe({-0.5f, -0.3f, -0.6f, -0.9f}), "Indirect Light Sustained Free");
  EXPECT_EQ(describe({0.1f, 0.0f, 0.0f, 0.3f}), "Bound");
}

TEST(Par, ToStringRoundTrips) {
  for (Role r : {Role::Theme, Role::Destination, Role::Source, Role::Instrument, Role::Path, Role::Recipient})
    EXPECT_EQ(role_from_string(to_string(r)), r);
  EXPECT_FALSE(role_from_string("object"));
  for (Structure s : {Structure::Sequence, Structure::ParallelJoin, Structure::ParallelIndependent,
                      Structure::Select, Structure::RepeatWhile})
    EXPECT_EQ(structure_from_string(to_string(s)), s);
  EXPECT_STREQ(to_string(ConditionKind::Until), "until");
  EXPECT_EQ(resource_names(kLegs | kVoice), (std::vector<std::string>{"legs", "voice"}));
  EXPECT_EQ(resource_from_string("either_arm"), kEitherArm);
  EXPECT_FALSE(resource_from_string("tail"));
}

TEST(Par, ObjectFindsFirstInRole) {
  Par p;
  p.objects.push_back({Role::Theme, {"the cup", "cup", {}, "red_cup", ""}});
  p.objects.push_back({Role::Destination, {"the table", "table", {}, "table", "on"}});
  ASSERT_NE(p.object(Role::Destination), nullptr);
  EXPECT_EQ(p.object(Role::Destination)->resolved, "table");
  EXPECT_EQ(p.object(Role::Recipient), nullptr);
}

TEST(Par, JsonHasSnakeCaseFields) {
  Par p;
  p.action = "walk";
  p.agent = "ava";
  p.objects.push_back({Role::Destination, {"the red table", "table", {"red"}, "table", ""}});
  p.distance_m = 3.0f;
  p.conditions.push_back({ConditionKind::When, "the light turns green", "crossing_light", "green"});
  p.manner.words = {"slowly"};
  p.manner.effort = {0.0f, 0.0f, -0.2f, 0.4f};
  p.manner.speed = 0.6f;
  p.queued = true;
  Par sub;
  sub.action = "look_at";
  p.subactions.push_back(sub);
  const nlohmann::json j = p;
  for (const char* key : {"action", "agent", "objects", "location", "direction", "distance_m", "angle_rad",
                          "duration_s", "conditions", "manner", "purpose", "text", "mapping", "structure",
                          "subactions", "priority", "queued"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["objects"][0]["role"], "destination");
  EXPECT_EQ(j["objects"][0]["adjectives"][0], "red");
  EXPECT_EQ(j["objects"][0]["resolved"], "table");
  EXPECT_TRUE(j["location"].is_null());
  EXPECT_TRUE(j["angle_rad"].is_null());
  EXPECT_FLOAT_EQ(j["distance_m"].get<float>(), 3.0f);
  EXPECT_EQ(j["conditions"][0]["kind"], "when");
  EXPECT_FLOAT_EQ(j["manner"]["effort"]["flow"].get<float>(), 0.4f);
  EXPECT_FLOAT_EQ(j["manner"]["speed"].get<float>(), 0.6f);
  EXPECT_EQ(j["structure"], "sequence");
  EXPECT_EQ(j["subactions"][0]["action"], "look_at");
  EXPECT_TRUE(j["queued"].get<bool>());
}

TEST(Actionary, RejectsBadInputWithLocation) {
  auto expect_error = [](const std::string& text, const std::string& needle, int line) {
    try {
      Actionary::from_json(text, "acts.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_EQ(e.loc().file, "acts.json");
      if (line > 0) {
        EXPECT_EQ(e.loc().line, line) << e.what();
      }
    }
  };
  expect_error("{\"actions\": [", "invalid JSON", 0);
  expect_error("[]", "\"actions\"", 0);
  expect_error("{\"actions\": [\n{\"name\": \"walk\", \"roles\": [\"object\"]}]}", "unknown role", 2);
  expect_error("{\"actions\": [\n{\"name\": \"a\"},\n{\"name\": \"a\"}]}", "duplicate", 3);
  expect_error("{\"actions\": [{\"name\": \"a\", \"resources\": [\"tail\"]}]}", "unknown resource", 1);
  expect_error("{\"actions\": [{\"name\": \"a\", \"preparatory\": [{\"condition\": \"x\", \"action\": \"fly\"}]}]}",
               "not in the Actionary", 1);
  expect_error("{\"actions\": [{\"name\": \"a\", \"roles\": [\"theme\"], \"required_roles\": [\"source\"]}]}",
               "not among", 1);
  expect_error("{\"actions\": [{\"name\": \"a\", \"verbs\": [\"Pick up\"]}]}", "lower case", 1);
  expect_error("{\"actions\": [{\"name\": \"a\", \"verbs\": [\"go\"]}, {\"name\": \"b\", \"verbs\": [\"go\"]}]}",
               "already names", 1);
}

TEST(Actionary, BuiltinHasEveryIssueAction) {
  const Actionary& a = Actionary::builtin();
  for (const char* name : {"walk", "run", "go", "approach", "follow", "turn", "face", "stop", "wait", "look_at",
                           "glance_at", "look_for", "watch", "monitor", "reach_for", "pick_up", "put", "drop",
                           "give", "carry", "push", "open", "close", "turn_on", "turn_off", "point_at", "wave",
                           "nod", "shake_head", "sit_down", "stand_up", "cross", "say", "answer"}) {
    const UPar* u = a.find(name);
    ASSERT_NE(u, nullptr) << name;
    EXPECT_FALSE(u->verbs.empty()) << name;
    EXPECT_FALSE(u->culmination.empty()) << name;
    EXPECT_FALSE(u->parent.empty()) << name;
  }
  EXPECT_EQ(a.find_verb("pick up"), a.find("pick_up"));
  EXPECT_EQ(a.find_verb("grab"), a.find("pick_up"));
  EXPECT_EQ(a.find_verb("keep an eye on"), a.find("monitor"));
  EXPECT_EQ(a.find_verb("come"), a.find("go"));
  EXPECT_EQ(a.find_verb("fly"), nullptr);
  // Resources and attention, as the planner will claim them.
  EXPECT_EQ(a.find("walk")->resources, kLegs);
  EXPECT_EQ(a.find("walk")->attention, "locomotion");
  EXPECT_EQ(a.find("pick_up")->resources, kEitherArm);
  EXPECT_EQ(a.find("pick_up")->attention, "reach");
  EXPECT_EQ(a.find("say")->resources, kVoice);
  EXPECT_EQ(a.find("look_for")->attention, "search");
  EXPECT_EQ(a.find("watch")->attention, "track");
  EXPECT_EQ(a.find("monitor")->attention, "monitor");
  EXPECT_EQ(a.find("carry")->resources, kLegs | kEitherArm);
  EXPECT_EQ(a.find("look_at")->resources, kNoResource);
  // Preparatory specifications: not within reach → approach; hand not free → put.
  const UPar* pick = a.find("pick_up");
  bool approach = false, put = false;
  for (const auto& [cond, act] : pick->preparatory) {
    approach = approach || (cond == "theme_within_reach" && act == "approach");
    put = put || (cond == "hand_free" && act == "put");
  }
  EXPECT_TRUE(approach);
  EXPECT_TRUE(put);
  EXPECT_EQ(pick->culmination, "holding_theme");
  EXPECT_EQ(a.find("carry")->subactions, (std::vector<std::string>{"pick_up", "walk"}));
}

TEST(Actionary, UParJson) {
  const nlohmann::json j = *Actionary::builtin().find("give");
  EXPECT_EQ(j["name"], "give");
  EXPECT_EQ(j["resources"][0], "either_arm");
  EXPECT_EQ(j["roles"][1], "recipient");
  EXPECT_EQ(j["preparatory"][0]["action"], "pick_up");
}

}  // namespace
}  // namespace vh::par
