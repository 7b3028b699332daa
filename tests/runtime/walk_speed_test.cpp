// How fast the manner makes a walk go, measured on the root: Sudden faster
// than Sustained, walks kept below the walk-to-run transition (≈ 2 m/s),
// "run" and urgent manners running.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "bare_floor.h"
#include "vh/runtime/simulation.h"

namespace vh::runtime {
namespace {

// The fastest the root moved (m/s, over 0.25 s windows) walking 9 m across a bare floor.
float peak_speed(const std::string& how) {
  world::SceneDesc s = testing::bare_floor(14.0f, {0.0f, 0.0f, -5.0f});
  world::ObjectDesc post = s.objects.front();
  post.name = "post";
  post.category = "post";
  post.shape.size = {0.2f, 1.2f, 0.2f};
  post.position = {0.0f, 0.0f, 5.0f};
  s.objects.push_back(post);
  Simulation sim(s, {});
  sim.instruct(how + " to the post", "ava");
  constexpr int kWindow = 15;
  std::vector<glm::vec3> roots;
  for (int i = 0; i < 60 * 20 && !(i > 10 && sim.idle()); ++i) {
    sim.step();
    roots.push_back(sim.agent("ava")->body.root);
  }
  float peak = 0.0f;
  for (std::size_t i = kWindow; i < roots.size(); ++i)
    peak = std::max(peak, glm::length(roots[i] - roots[i - kWindow]) * 60.0f / kWindow);
  EXPECT_LT(std::abs(sim.agent("ava")->body.root.z - (5.0f - 0.1f - 0.35f)), 0.1f) << how;
  return peak;
}

TEST(WalkSpeed, MannerSetsThePaceWithinHumanRanges) {
  const float sustained = peak_speed("walk slowly"), neutral = peak_speed("walk"),
              sudden = peak_speed("walk suddenly"), quick = peak_speed("walk quickly");
  EXPECT_LT(sustained, neutral);
  EXPECT_GT(sudden, neutral) << "Sudden walks faster than neutral";
  EXPECT_GT(sudden, sustained * 1.5f);
  EXPECT_NEAR(neutral, 1.35f, 0.05f) << "the preferred walking speed (human data: 1.3–1.4 m/s)";
  // A walk, however quick, stays below the walk-to-run transition.
  EXPECT_LT(quick, 1.95f);
  EXPECT_GT(quick, 1.7f);
}

TEST(WalkSpeed, RunAndUrgentMannersRun) {
  const float run = peak_speed("run"), hurried = peak_speed("walk hurriedly"),
              all_out = peak_speed("run as fast as you can");
  EXPECT_NEAR(run, 2.97f, 0.1f) << "running ≈ 3 m/s";
  EXPECT_GT(hurried, 2.3f) << "an urgent walk becomes a jog";
  EXPECT_LT(hurried, run);
  EXPECT_GT(all_out, run);
}

}  // namespace
}  // namespace vh::runtime
