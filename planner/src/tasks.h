#pragma once
// The primitive tasks the planner builds plans from.
#include <optional>
#include <string>

#include "vh/attention/gaze_net.h"
#include "vh/planner/task.h"

namespace vh::planner {

// Where a walk or a look is aimed: an object, another agent, or a floor point.
struct Place {
  attention::GazeTarget target;  // Kind::Object, Kind::Body or Kind::Point
  // Current world position of the target (object bounds centre, body head,
  // point), or nullopt if it no longer exists.
  std::optional<glm::vec3> position(const world::World& world) const;
  const std::string& name() const { return target.name; }
};

// The object or agent with this scene name, as a place; nullopt if none.
std::optional<Place> place_named(const std::string& name, const world::World& world);

// Keeps a watched point within what eyes and head reach: a standing agent
// turns its body (at the spot-turn rate, over dt s) once the point lies
// beyond about 100° of its heading, until it is within about 30°; a walk
// owns the heading, and the watcher waits for it to bring the point into
// range. `turning` carries the turn between ticks.
void keep_in_view(AgentBody& a, const glm::vec3& point, float dt, bool& turning);

// A turn on the spot, or a short step while turning, each of root and
// heading on a minimum-jerk course (the body starts and stops at rest; the
// gait steps through the root's travel and the turn).
struct BodyShift {
  glm::vec3 from{0.0f}, to{0.0f};  // floor points
  float heading_from = 0.0f, heading_to = 0.0f;  // radians
  double start = 0.0, seconds = 0.0;
  double end() const { return start + seconds; }
  bool moves() const;
  // Sets the agent's root and heading for time now.
  void apply(AgentBody& agent, double now) const;
};

// Seconds a neutral turn of `angle` radians with a step of `step` metres
// takes: 0.25 s + 0.4 s/rad, and 0.45 s + 0.35 s/m, whichever is longer.
float shift_seconds(float angle, float step);

// Walks to a place, stopping short of it by the object's footprint plus a
// stand-off, and looks towards it on the way. A walk of under kShortWalk
// straight over walkable floor is a step instead (BodyShift), facing the place
// only if it lies beyond 30° of the facing: no turning away to walk and back.
class WalkTask : public Task {
 public:
  // effort: the walk's manner, which shapes the gait.
  // follow: keep walking after the place as it moves, until interrupted.
  WalkTask(Place place, float speed_factor, bool run, par::Effort effort, bool follow = false);
  // Walks `distance` metres along `direction` (radians, relative to heading).
  WalkTask(float direction, float distance, float speed_factor, par::Effort effort);
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext& ctx, TaskStatus how) override;
  // A walk that could only get near says how near when it is done.
  bool announce() const override { return partial_; }

 private:
  std::optional<glm::vec3> goal(const TaskContext& ctx) const;
  // Sends the legs along a path to goal; false (with reason_ set) if there is none.
  bool route(TaskContext& ctx, const glm::vec3& goal);
  // The walk has made no headway for kStuckTime: others stand in the way.
  bool stuck(const TaskContext& ctx);

  std::optional<Place> place_;
  std::optional<BodyShift> step_;  // the short walk taken as a step
  float direction_ = 0.0f;
  float distance_ = 0.0f;
  glm::vec3 destination_{0.0f};  // a distance walk's goal, fixed when it starts
  float speed_factor_;
  par::Effort effort_;
  bool follow_ = false;
  glm::vec3 planned_{0.0f};
  int gaze_request_ = 0;
  bool blocked_ = false;  // no path: fails on the next step
  bool partial_ = false;  // the path ends short of the goal (said when done)
  std::string near_;      // "I can only get within 0.62 m of the table."
  float closest_ = 0.0f;  // m of path left at the nearest it has come
  double progress_at_ = 0.0;  // s, when it last came kHeadway nearer
};

// Looks at a place until the gaze has rested on it for hold_s seconds
// (forever for watching, until interrupted); a look whose target cannot hold
// the gaze that long (newer requests win it) gives up after kLookPatience
// more seconds. When the place is behind the
// agent, beyond what eyes and head reach, and the agent is not walking, the
// body turns towards it.
class LookTask : public Task {
 public:
  LookTask(std::string name, Place place, double hold_s, attention::Behavior behavior, int priority);
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext& ctx, TaskStatus how) override;

 private:
  Place place_;
  double hold_s_;
  attention::Behavior behavior_;
  int priority_;
  int request_ = 0;
  double started_ = 0.0;
  bool turning_ = false;  // turning the body towards a target behind
};

// Turns on the spot to face a place, or by a relative angle (radians, + = left).
class TurnTask : public Task {
 public:
  explicit TurnTask(Place place);
  explicit TurnTask(float angle);
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext&, TaskStatus) override {}

 private:
  std::optional<Place> place_;
  float angle_ = 0.0f;
  float goal_heading_ = 0.0f;
};

class WaitTask : public Task {
 public:
  explicit WaitTask(double seconds);
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext&, TaskStatus) override {}

 private:
  double seconds_;
  double until_ = 0.0;
};

// When each word of a line is said, spoken from `start` (s): speech.end is
// when the line is over, speech.pauses the breaks after its phrases. The rate
// is about 170 words a minute within phrases, with breaks after commas and
// sentences (conversational speech runs 150–180 words a minute).
attention::Speech speech_timing(const std::string& text, double start);

// Speaks a line, to another agent when one is named (listener), and holds the
// voice for as long as saying it takes (speech_timing). Spoken to someone,
// the speaker's gaze follows the speech (attention Speak: looks away and back,
// at the listener at pauses and at the end) and the listener's gaze turns to
// the speaker (Listen) until the line is over; in a long line (from
// kLongTalk s) each of the two that is not walking turns its body to face the
// other. Someone named but not in the scene is spoken to as no one.
class SayTask : public Task {
 public:
  explicit SayTask(std::string text, std::optional<Place> listener = std::nullopt);
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext& ctx, TaskStatus how) override;

 private:
  AgentBody* listener(const TaskContext& ctx) const;

  std::string text_;
  std::optional<Place> listener_;
  attention::Speech speech_;
  int speak_request_ = 0;
  int listen_request_ = 0;
};

}  // namespace vh::planner

namespace vh::planner {


// The common shape of an arm task, timed as people's reaches are (Jeannerod
// 1984; Stapley et al. 1999): the eyes go to the target first (eye leads
// hand); as soon as they are there the body turns toward it when it lies
// beyond ~30° of the facing, stepping while it turns if a lean alone does not
// reach, and the arm sets off with it, planned in the posture the body will
// have at contact, while the trunk bends into it on a minimum-jerk course
// timed to be there at contact (and still turns or steps); on the contact
// event the task acts on the world (takes, releases, switches) and the trunk
// starts back up as the arm returns; it ends once the arm has finished and
// the body is upright. The Effort's Time (EMOTE's speed) scales every part.
class ArmTask : public Task {
 public:
  ArmTask(std::string name, par::Effort effort, std::optional<Place> look);
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext& ctx, TaskStatus how) override;

 protected:
  // Where the hand goes, world frame; nullopt (with reason_ set) if it cannot.
  virtual std::optional<glm::vec3> aim(const TaskContext& ctx) = 0;
  // The hand to use; nullopt (with reason_ set) if none can.
  virtual std::optional<Hand> choose_hand(const TaskContext& ctx, const glm::vec3& aim);
  // Starts the arm primitive; at_contact is the body's world pose at contact.
  virtual motion::ArmPlan begin(TaskContext& ctx, motion::ArmController& arm, const glm::vec3& aim,
                                const motion::WorldPose& at_contact) = 0;
  virtual void on_contact(TaskContext&) {}
  // Gestures keep upright and do not turn: their keypoints are about the shoulder.
  virtual bool leans() const { return true; }
  std::string target_words() const;
  // Where the wrist goes for the palm to meet `contact` from a body standing
  // at `root` (gestures: contact).
  glm::vec3 wrist_for(const glm::vec3& root, const glm::vec3& contact) const;

  par::Effort effort_;
  std::optional<Place> look_;
  Hand hand_ = Hand::Right;

 private:
  enum class Phase : std::uint8_t { Prepare, Move, Recover };
  TaskStatus advance(TaskContext& ctx);
  // Chooses the heading, any step and the posture at contact; false (with
  // reason_ set) when the target is out of reach.
  bool plan_body(TaskContext& ctx);

  Phase phase_ = Phase::Prepare;
  int gaze_request_ = 0;
  double started_ = 0.0;
  glm::vec3 contact_{0.0f};  // what the hand goes to, world
  glm::vec3 aim_{0.0f};      // where the wrist goes for it
  float time_scale_ = 1.0f;  // 2 / EMOTE speed of the Effort
  BodyShift shift_;
  AgentBody::Posture posture_;                 // at contact
  std::optional<AgentBody::Posture> bend_;     // what the task asks of the body now
  float bend_seconds_ = 0.0f;
  bool touched_ = false;  // the contact has happened
  bool shifting_ = false; // the turn or step has begun (once the eyes are there)
  bool failed_ = false;
};

// Takes an object in a free hand and holds it in front of the body.
class PickUpTask : public ArmTask {
 public:
  PickUpTask(Place object, par::Effort effort);

 protected:
  std::optional<glm::vec3> aim(const TaskContext& ctx) override;
  motion::ArmPlan begin(TaskContext& ctx, motion::ArmController& arm, const glm::vec3& aim,
                        const motion::WorldPose& at_contact) override;
  void on_contact(TaskContext& ctx) override;
};

// Sets a held object down on a support's top surface (or the floor).
// What puts and gives share: the object must be in one of the agent's hands,
// which is the hand that moves, and leaves it at contact.
class HandOverTask : public ArmTask {
 protected:
  HandOverTask(std::string name, world::ObjectId object, std::string object_name, Place to, par::Effort effort);
  std::optional<Hand> choose_hand(const TaskContext& ctx, const glm::vec3& aim) override;
  // The hand lets go: the object is in neither of the agent's hands now.
  void let_go(TaskContext& ctx) const;

  world::ObjectId object_id_;
};

class PutTask : public HandOverTask {
 public:
  // destination: an object with kSupport, or a floor point.
  PutTask(world::ObjectId object, std::string object_name, Place destination, par::Effort effort);

 protected:
  std::optional<glm::vec3> aim(const TaskContext& ctx) override;
  motion::ArmPlan begin(TaskContext& ctx, motion::ArmController& arm, const glm::vec3& aim,
                        const motion::WorldPose& at_contact) override;
  void on_contact(TaskContext& ctx) override;

 private:
  Place destination_;
  glm::vec3 spot_{0.0f};  // where the object's base goes
};

// Hands a held object to another agent, into their free hand.
class GiveTask : public HandOverTask {
 public:
  GiveTask(world::ObjectId object, std::string object_name, Place recipient, par::Effort effort);

 protected:
  std::optional<glm::vec3> aim(const TaskContext& ctx) override;
  motion::ArmPlan begin(TaskContext& ctx, motion::ArmController& arm, const glm::vec3& aim,
                        const motion::WorldPose& at_contact) override;
  void on_contact(TaskContext& ctx) override;

 private:
  Place recipient_;
};

// A gesture from data/gestures.json (wave, point_at, beckon, shrug, …),
// aimed at a place for those that need one.
class GestureTask : public ArmTask {
 public:
  GestureTask(std::string action, std::string gesture, std::optional<Place> target, par::Effort effort);

 protected:
  std::optional<glm::vec3> aim(const TaskContext& ctx) override;
  motion::ArmPlan begin(TaskContext& ctx, motion::ArmController& arm, const glm::vec3& aim,
                        const motion::WorldPose& at_contact) override;
  bool leans() const override { return false; }

 private:
  std::string gesture_;
};

// Touches an object (its switch or handle, if it has one) and, when value is
// not empty, sets its state: turn the lamp on, open the door, reach for the cup.
class TouchTask : public ArmTask {
 public:
  TouchTask(std::string action, Place object, std::string value, par::Effort effort);
  bool announce() const override { return !value_.empty(); }

 protected:
  std::optional<glm::vec3> aim(const TaskContext& ctx) override;
  motion::ArmPlan begin(TaskContext& ctx, motion::ArmController& arm, const glm::vec3& aim,
                        const motion::WorldPose& at_contact) override;
  void on_contact(TaskContext& ctx) override;

 private:
  std::string value_;
};

// Nods or shakes the head.
class HeadGestureTask : public Task {
 public:
  HeadGestureTask(motion::HeadGesture::Kind kind, par::Effort effort);
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext& ctx, TaskStatus how) override;

 private:
  motion::HeadGesture::Kind kind_;
  par::Effort effort_;
};

// Visual search: looks for a place until GazeNet finds it. When a sweep of the
// field of view does not, the agent turns around (if it is not walking) and
// sweeps once more before giving up; it gives up anyway after
// kSearchPatience seconds.
class SearchTask : public Task {
 public:
  explicit SearchTask(Place place);
  bool announce() const override { return true; }
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext& ctx, TaskStatus how) override;

 private:
  void post(TaskContext& ctx);
  // Turns a standing body toward where the head points (kHeadLeadsBody).
  static void turn_with_head(AgentBody& a, float dt);

  Place place_;
  int request_ = 0;
  double started_ = 0.0;
  bool turned_ = false;
  float sweep_heading_ = 0.0f;  // the body's heading when the sweep began, radians
  std::optional<float> turn_to_;  // heading being turned to, radians
};

}  // namespace vh::planner
