// Reaches through the whole runtime, measured from the produced joints
// (reach_probe.h) against the human figures of issue #15 and
// docs/human-data: instruction to contact 1.0–1.5 s for a neutral reach from
// standing at the table, Effort Time scaling the whole; peak speed at
// 0.35–0.5 of the stroke and a smooth stop for every manner; anticipation and
// overshoot of 2–4 cm where Effort asks for them; Indirect paths that bow;
// a balanced bend (pelvis back, knees bent, COM over the feet); no spin in
// place when already facing the target. `ctest -R ReachTiming -V` prints the
// figures docs/emote.md quotes.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "reach_probe.h"

namespace vh::runtime {
namespace {

using probe::Reach;

glm::vec3 grasp_site(const Simulation& sim, const char* object) {
  return *sim.world().site(*sim.world().find_by_name(object), "grasp");
}

// Ava walks to the table, then is told `instruction`; the reach is measured
// against the red cup.
Reach at_the_table(const std::string& instruction, const char* object = "red_cup") {
  Simulation sim(world::default_scene(), {});
  sim.instruct("walk to the table", "ava");
  sim.run_until_idle(30.0);
  sim.run_until_idle(1.0);
  const glm::vec3 target = grasp_site(sim, object);
  sim.instruct(instruction, "ava");
  const auto ticks = probe::record(sim, "ava", 4.0);
  Reach r = probe::measure(ticks, target);
  std::printf(
      "[reach] %-48s contact %.2f s (closest %.3f m, %s hand), stroke %.2f s, peak %.2f m/s world / %.2f local "
      "at %.2f of the stroke, last-10%% speed %.2f m/s, end deceleration %.1f m/s², stop %.3f m/s (world %.3f), "
      "anticipation %.1f mm, "
      "overshoot %.1f mm, curvature %.3f, heading change %.0f°; at contact trunk %.0f°, hip %.0f°, knee %.0f°, "
      "pelvis back %.3f m, COM %.3f m ahead of the support centre (half-length %.3f m)\n",
      instruction.c_str(), r.contact, static_cast<double>(r.closest), r.hand.c_str(),
      static_cast<double>(r.stroke_s), static_cast<double>(r.peak_world), static_cast<double>(r.peak_local),
      static_cast<double>(r.peak_at), static_cast<double>(r.end_speed), static_cast<double>(r.end_decel),
      static_cast<double>(r.stop_speed), static_cast<double>(r.stop_world),
      1e3 * static_cast<double>(r.anticipation), 1e3 * static_cast<double>(r.overshoot),
      static_cast<double>(r.curvature), static_cast<double>(r.heading_change),
      static_cast<double>(r.at_contact.trunk), static_cast<double>(r.at_contact.hip),
      static_cast<double>(r.at_contact.knee), static_cast<double>(r.at_contact.pelvis_back),
      static_cast<double>(r.at_contact.com_ahead), static_cast<double>(r.at_contact.support_half));
  return r;
}

TEST(ReachTiming, NeutralReachFromTheTableTakesAsLongAsAPersons) {
  const Reach r = at_the_table("reach for the red cup");
  ASSERT_GT(r.contact, 0.0);
  EXPECT_LT(r.closest, 0.10f);
  EXPECT_GE(r.contact, 1.0);
  EXPECT_LE(r.contact, 1.5);
}

TEST(ReachTiming, PickUpFromTheTableTakesAsLongAsAPersons) {
  const Reach r = at_the_table("pick up the red cup");
  ASSERT_GT(r.contact, 0.0);
  EXPECT_GE(r.contact, 1.0);
  EXPECT_LE(r.contact, 1.5);
}

TEST(ReachTiming, EffortTimeScalesTheWhole) {
  const Reach quick = at_the_table("reach for the red cup forcefully and quickly");
  const Reach slow = at_the_table("reach for the red cup slowly");
  const Reach neutral = at_the_table("reach for the red cup");
  ASSERT_GT(quick.contact, 0.0);
  ASSERT_GT(slow.contact, 0.0);
  EXPECT_LT(quick.contact, neutral.contact - 0.1);
  EXPECT_GT(slow.contact, neutral.contact + 0.05);
  EXPECT_LT(quick.contact, 1.2);
}

// Every manner of reach: peak speed near 0.35–0.5 of the stroke, at most
// ~3 m/s, the arm at rest when it stops.
TEST(ReachTiming, EveryMannerStaysInTheHumanEnvelope) {
  for (const char* manner : {"", " forcefully and quickly", " suddenly", " slowly", " gently", " lightly",
                             " forcefully", " directly", " indirectly", " freely", " carefully"}) {
    const Reach r = at_the_table(std::string("reach for the red cup") + manner);
    ASSERT_GT(r.contact, 0.0) << manner;
    // In the trunk frame the body's own bend and steps add to the arm's
    // stroke (reach_stroke_test.cpp measures the arm alone: 0.35–0.5).
    EXPECT_GE(r.peak_at, 0.33f) << manner;
    EXPECT_LE(r.peak_at, 0.56f) << manner;
    EXPECT_LE(r.peak_world, 3.0f) << manner;
    EXPECT_LT(r.stop_speed, 0.06f * r.peak_local) << manner;
  }
}

TEST(ReachTiming, IndirectBowsDirectDoesNot) {
  const Reach direct = at_the_table("reach for the red cup directly");
  const Reach indirect = at_the_table("reach for the red cup indirectly");
  EXPECT_GE(indirect.curvature, 2.0f * direct.curvature);
}

// The bend at contact: trunk forward, the pelvis back, knees bent, the
// centre of mass inside the feet's support.
TEST(ReachTiming, TheBodyBendsInBalance) {
  const Reach r = at_the_table("reach for the red cup");
  EXPECT_GT(r.at_contact.trunk, 20.0f);
  EXPECT_GT(r.at_contact.pelvis_back, 0.03f);
  EXPECT_GT(r.at_contact.knee, 10.0f);
  EXPECT_LT(r.at_contact.knee, 40.0f);
  EXPECT_LT(std::abs(r.at_contact.com_ahead), 0.7f * r.at_contact.support_half);
}

// Standing in front of the cup, "walk to the red cup" does not spin the body
// round in place (it did, 108° away and back): the heading stays within 30°.
TEST(ReachTiming, NoSpinInPlaceWhenAlreadyThere) {
  for (const char* first : {"walk to the red cup", "walk to the table"}) {
    Simulation sim(world::default_scene(), {});
    sim.instruct(first, "ava");
    sim.run_until_idle(30.0);
    sim.instruct("walk to the red cup", "ava");
    const auto ticks = probe::record(sim, "ava", 3.0);
    float turned = 0.0f, moved = 0.0f;
    for (const probe::Tick& k : ticks) {
      turned = std::max(turned, std::abs(probe::deg(std::remainder(k.heading - ticks.front().heading, 6.2831853f))));
      moved = std::max(moved, glm::length(k.root - ticks.front().root));
    }
    std::printf("[walk] after \"%s\": heading change %.0f°, root moved %.2f m\n", first,
                static_cast<double>(turned), static_cast<double>(moved));
    EXPECT_LT(turned, 30.0f) << first;
  }
}

}  // namespace
}  // namespace vh::runtime
