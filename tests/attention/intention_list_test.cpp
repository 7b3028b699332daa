// The IntentionList on its own: requests' status transitions, monitoring's
// uncertainty, search's outcome, and the load of distinct items. Driven with a
// hand-made update (Tick): what the gaze serves and since when is set by the test.
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "../../attention/src/perception.h"
#include "vh/attention/intention_list.h"

namespace vh::attention {
namespace {

struct ListRig {
  world::World world;
  GazeParams params;
  GazeState state;
  ServedBid served;
  double on_target_since = -1.0;
  Random rng{1};
  BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
  IntentionList list;
  std::vector<Bid> bids;

  // One update without scene sensing: every target in the field is visible.
  void step(double now) {
    Perception p{world};
    Tick k{now, body, p, rng, glm::vec3(0.0f), params, state, served, on_target_since};
    list.perceive(k);
    bids.clear();
    list.bid(k, bids);
  }
  // The gaze serves `b` and has been on it since `since`.
  void serve(const Bid& b, double since) {
    served.key = b.key;
    served.is_target = b.is_target;
    on_target_since = since;
  }
  int post(Behavior behavior, glm::vec3 point, double now = 0.0) {
    AttentionRequest r;
    r.behavior = behavior;
    r.target.point = point;
    r.priority = 5;
    return list.post(r, now);
  }
};

TEST(IntentionList, StatusOfLookAndSearchRequests) {
  ListRig rig;
  int look = rig.post(Behavior::Look, {0.0f, 1.6f, 3.0f});
  int search = rig.post(Behavior::Search, {0.0f, 1.6f, 3.0f});
  EXPECT_GT(search, look);
  EXPECT_EQ(rig.list.status(look, false), RequestStatus::Pending);
  EXPECT_EQ(rig.list.status(look, true), RequestStatus::Fixating);
  EXPECT_EQ(rig.list.status(search, false), RequestStatus::Searching);
  rig.list.withdraw(look);
  EXPECT_EQ(rig.list.status(look, true), RequestStatus::Unknown);
  EXPECT_EQ(rig.list.status(12345, false), RequestStatus::Unknown);
}

TEST(IntentionList, GazeNetsOwnBehavioursAskedByATaskMeanLook) {
  ListRig rig;
  int id = rig.post(Behavior::Spontaneous, {1.0f, 1.6f, 3.0f});
  rig.step(0.0);
  ASSERT_EQ(rig.bids.size(), 1u);
  EXPECT_EQ(rig.bids[0].behavior, Behavior::Look);
  EXPECT_EQ(rig.bids[0].key, (BidKey{Level::Deliberate, id, 0}));
  EXPECT_TRUE(rig.bids[0].is_target);
}

TEST(IntentionList, MonitorBidsWhenDueAndRestsAfterAGlance) {
  ListRig rig;
  rig.post(Behavior::Monitor, {0.5f, 1.6f, 3.0f});
  rig.step(0.0);  // a new monitor starts due
  ASSERT_EQ(rig.bids.size(), 1u);
  EXPECT_EQ(rig.bids[0].behavior, Behavior::Monitor);
  Bid first = rig.bids[0];
  rig.serve(first, 0.0);
  double glanced = rig.params.monitor_dwell_s + 0.01;
  rig.step(glanced);  // dwelt: its uncertainty resets
  EXPECT_TRUE(rig.bids.empty());
  double interval = rig.params.monitor_threshold / rig.params.monitor_rate_per_s;
  rig.step(glanced + 0.5 * interval);
  EXPECT_TRUE(rig.bids.empty());
  rig.step(glanced + 1.01 * interval);  // uncertainty crossed the threshold again
  ASSERT_EQ(rig.bids.size(), 1u);
  EXPECT_EQ(rig.bids[0].key.sub, first.key.sub + 1);  // a new glance is a new shift
}

TEST(IntentionList, SearchForATargetInSightIsFoundOnceFixated) {
  ListRig rig;
  glm::vec3 keys{0.2f, 1.5f, 3.0f};
  int id = rig.post(Behavior::Search, keys);
  rig.step(0.0);
  ASSERT_EQ(rig.bids.size(), 1u);
  EXPECT_TRUE(rig.bids[0].is_target);  // a few degrees away: one saccade to it
  EXPECT_FALSE(rig.list.known_position(id));
  rig.serve(rig.bids[0], 0.2);
  rig.step(0.2 + 0.5 * rig.params.search_fixation_s);
  EXPECT_EQ(rig.list.status(id, true), RequestStatus::Searching);
  rig.step(0.2 + rig.params.search_fixation_s + 0.01);
  EXPECT_EQ(rig.list.status(id, true), RequestStatus::Found);
  ASSERT_TRUE(rig.list.known_position(id));
  EXPECT_FLOAT_EQ(rig.list.known_position(id)->z, keys.z);
}

TEST(IntentionList, LoadCountsEachItemOnceAtItsLargerWeight) {
  ListRig rig;
  const GazeParams& p = rig.params;
  EXPECT_EQ(rig.list.item_load(p), 0.0f);
  rig.post(Behavior::Monitor, {1.0f, 1.6f, 3.0f});
  EXPECT_FLOAT_EQ(rig.list.item_load(p), p.load_weight_monitor);
  rig.post(Behavior::Look, {1.0f, 1.6f, 3.0f});  // the same point
  EXPECT_FLOAT_EQ(rig.list.item_load(p), p.load_weight_task);
  rig.post(Behavior::Look, {-1.0f, 1.6f, 3.0f});
  EXPECT_FLOAT_EQ(rig.list.item_load(p), 2.0f * p.load_weight_task);
}

TEST(IntentionList, DiffusenessIsTheServedRequests) {
  ListRig rig;
  int search = rig.post(Behavior::Search, {0.0f, 1.6f, 3.0f});
  int reach = rig.post(Behavior::Reach, {0.0f, 1.0f, 0.5f});
  EXPECT_EQ(rig.list.diffuseness(search, rig.params), rig.params.diffuse_search);
  EXPECT_EQ(rig.list.diffuseness(reach, rig.params), rig.params.diffuse_reach);
  EXPECT_EQ(rig.list.diffuseness(-7, rig.params), rig.params.diffuse_track);  // a collision threat
}

}  // namespace
}  // namespace vh::attention
