// Agent parameters by name: bad names and values are located errors.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vh/attention/gaze_params.h"
#include "vh/base/diagnostic.h"

namespace vh::attention {
namespace {

world::AgentParam at(double value, int line) {
  world::AgentParam p;
  p.value = value;
  p.loc = {"scene.json", line, 40};
  p.name_loc = {"scene.json", line, 20};
  return p;
}

TEST(GazeParams, UnknownNameIsAnErrorAtTheName) {
  GazeParams p;
  std::map<std::string, world::AgentParam> params = {{"distractability", at(0.5, 7)}};
  try {
    apply_agent_params(p, params);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().str(), "scene.json:7:20");
    EXPECT_NE(e.message().find("distractability"), std::string::npos);
    EXPECT_NE(e.message().find("distractibility"), std::string::npos);  // lists the known ones
  }
}

TEST(GazeParams, OutOfRangeOrFractionalValueIsAnErrorAtTheValue) {
  GazeParams p;
  try {
    apply_agent_params(p, {{"distractibility", at(1.5, 3)}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().str(), "scene.json:3:40");
    EXPECT_NE(e.message().find("from 0 to 1"), std::string::npos);
  }
  EXPECT_THROW(apply_agent_params(p, {{"idle_view_width", at(640.5, 4)}}), InputError);
  EXPECT_THROW(apply_agent_params(p, {{"latency_s", at(std::nan(""), 4)}}), InputError);
  EXPECT_THROW(apply_agent_params(p, {{"idle_fixation_min_s", at(2.0, 4)}}), InputError);  // > max
}

TEST(GazeParams, KnownNamesAreSetAndOtherModulesNamesSkipped) {
  GazeParams p;
  std::vector<std::string> others = {"saccade_gain"};
  apply_agent_params(p, {{"distractibility", at(0.8, 1)}, {"latency_s", at(0.25, 2)},
                         {"idle_view_width", at(640, 3)}, {"saccade_gain", at(1.1, 4)}},
                     others);
  EXPECT_FLOAT_EQ(p.distractibility, 0.8f);
  EXPECT_FLOAT_EQ(p.latency_s, 0.25f);
  EXPECT_EQ(p.idle_view_width, 640);
  EXPECT_THROW(apply_agent_params(p, {{"saccade_gain", at(1.1, 4)}}), InputError);
}

TEST(GazeParams, EveryDefaultIsInsideItsOwnRangeAndRoundTrips) {
  const GazeParams defaults;
  EXPECT_GE(gaze_param_names().size(), 70u);
  for (std::string_view n : gaze_param_names()) {
    std::optional<double> v = gaze_param(defaults, n);
    ASSERT_TRUE(v) << n;
    GazeParams q;
    EXPECT_NO_THROW(EXPECT_TRUE(set_gaze_param(q, n, *v))) << n;
    EXPECT_EQ(gaze_param(q, n), v) << n;
  }
  GazeParams p;
  EXPECT_FALSE(set_gaze_param(p, "no_such_parameter", 1.0));
  EXPECT_FALSE(gaze_param(p, "no_such_parameter"));
  EXPECT_TRUE(set_gaze_param(p, "diffuse_reach", 0.1));
  EXPECT_FLOAT_EQ(p.diffuse_reach, 0.1f);
}

}  // namespace
}  // namespace vh::attention
