#pragma once
// How lean and crouch (the bend a task asks of the body: pose_job.h's
// apply_bend) change over time: each moves to its goal on a minimum-jerk
// course (Flash and Hogan 1985) of the duration the task gives, so the trunk
// starts and stops at rest, and a goal changed on the way is taken up from
// the current position, velocity and acceleration (a quintic with those at
// its start and rest at its end): no jump in velocity anywhere.
namespace vh::motion {

// One value on minimum-jerk courses between goals.
class MinJerkTrack {
 public:
  // At rest at `value`.
  explicit MinJerkTrack(float value = 0.0f) : x0_(value), x1_(value), x_(value) {}
  // Heads for goal over `seconds` (> 0) from where it is now; a goal equal to
  // the one under way changes nothing.
  void retarget(float goal, float seconds);
  // Advances by dt seconds (> 0).
  void update(float dt);
  float value() const { return x_; }
  float velocity() const { return v_; }
  float goal() const { return x1_; }
  bool settled() const { return t_ >= duration_; }

 private:
  void evaluate();

  float x0_ = 0.0f, v0_ = 0.0f, a0_ = 0.0f;  // at the course's start
  float x1_ = 0.0f;                          // goal
  float duration_ = 0.0f, t_ = 0.0f;         // seconds
  float c3_ = 0.0f, c4_ = 0.0f, c5_ = 0.0f;  // quintic terms in normalised time
  float x_ = 0.0f, v_ = 0.0f, a_ = 0.0f;     // now
};

// Lean (radians) and crouch (metres) together.
class PostureFollower {
 public:
  // Heads for the goal over `seconds`; 0 picks a duration from the change:
  // 0.5 s + 0.5 s per radian of lean and 1 s per metre of crouch, at most 1.2 s.
  void update(float dt, float lean_goal, float crouch_goal, float seconds = 0.0f);
  float lean() const { return lean_.value(); }
  float crouch() const { return crouch_.value(); }

 private:
  MinJerkTrack lean_, crouch_;
};

// Seconds a neutral change of bend takes when the task names none (see above).
float default_bend_seconds(float lean_change, float crouch_change);

}  // namespace vh::motion
