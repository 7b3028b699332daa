#pragma once
// Sitting down on a seat and standing up from it.
#include "tasks.h"
#include "vh/motion/posture.h"

namespace vh::planner {

// Sits down on a seat (an object with a "seat" site, its top): steps to stand
// with the back to it, the feet where the seated shins come down near
// vertical, turning as it steps (a BodyShift), then lowers the pelvis onto
// the seat once the feet are planted: `sit` goes 0 → 1 on a minimum-jerk course while the trunk leans
// forward to about 30° over the first half and comes back upright over the
// second, as people keep the weight over the feet until the seat takes it.
// Stand-to-sit takes 1.8 s neutral (adults: 1.5–2.5 s; Kralj et al. 1990),
// scaled by the Effort's Time as every arm motion is (2 / EMOTE speed).
// Ends seated; the body stays seated when the task is over.
class SitTask : public Task {
 public:
  SitTask(Place seat, par::Effort effort);
  bool announce() const override { return true; }
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext& ctx, TaskStatus how) override;

 private:
  enum class Phase : std::uint8_t { Step, Lower };
  Place seat_;
  par::Effort effort_;
  Phase phase_ = Phase::Step;
  BodyShift shift_;
  motion::MinJerkTrack sit_;
  float time_scale_ = 1.0f;
  double lower_start_ = 0.0;
  bool failed_ = false;
};

// Stands up from the seat: the trunk flexes forward first (to about 40° in
// 0.5 s, moving the weight over the feet), then, from seat-off, the pelvis
// rises (`sit` 1 → 0 on a minimum-jerk course) as the trunk straightens, in
// 0.9 s: 1.4 s neutral (adults: 1.0–2.0 s, trunk flexion 30–45° at seat-off,
// about a third of the way through; Schenkman et al. 1990), scaled by the
// Effort's Time. Standing already, it is done at once.
class StandTask : public Task {
 public:
  explicit StandTask(par::Effort effort);
  bool needs_standing() const override { return false; }
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext& ctx, TaskStatus how) override;

 private:
  enum class Phase : std::uint8_t { Flex, Rise, Upright };
  par::Effort effort_;
  Phase phase_ = Phase::Flex;
  motion::MinJerkTrack sit_{1.0f};
  float time_scale_ = 1.0f;
  double phase_start_ = 0.0;
};

// Where the feet stand to sit on `seat` (an object with a "seat" site): in
// front of the seat's site along the object's facing by apply_sit's pelvis
// travel, facing the way the seat faces; nullopt if it is not a seat.
struct SeatSpot {
  glm::vec3 feet{0.0f};  // floor point
  float heading = 0.0f;  // radians
  float height = 0.0f;   // the seat's top above the floor, m
};
std::optional<SeatSpot> seat_spot(const world::World& world, world::ObjectId seat, const motion::Skeleton& body);

}  // namespace vh::planner
