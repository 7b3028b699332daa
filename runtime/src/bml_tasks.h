#pragma once
// The tasks BML behaviours run as, beside the planner's own: a probe that
// wraps any task and records when it really started and ended (feedback is
// measured, not assumed), and the few behaviours whose BML timing or options
// the planner's tasks do not expose (gesture mode and lexeme, head
// repetition and amount, the lasting gaze of gazeShift).
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bml_speech.h"
#include "vh/attention/gaze_params.h"
#include "vh/motion/gesture.h"
#include "vh/planner/task.h"

namespace vh::runtime {

// What a probe saw, shared with the realizer. Times are simulated seconds;
// negative: not yet.
struct BmlProgress {
  double started = -1.0;
  double ended = -1.0;
  double ready = -1.0;  // gaze: the eyes reached the target
  planner::TaskStatus how = planner::TaskStatus::Queued;
  std::string reason;
  // The probe ends its task at this time (gaze and wait end when the
  // schedule says); infinity: when the task ends itself.
  double end_at = std::numeric_limits<double>::infinity();
  std::string gaze_target;  // non-empty: `ready` is when the gaze is on it
  // EYES/HEAD/…: the gaze's head share for as long as it runs (GazeNet
  // parameters), restored after; nullopt: the agent's own.
  std::optional<float> head_gain;
  std::optional<float> head_threshold_deg;
};

// Wraps one step of a behaviour's plan. first: its start is the behaviour's;
// last: its end is.
class BmlProbeTask : public planner::Task {
 public:
  BmlProbeTask(std::unique_ptr<planner::Task> inner, std::shared_ptr<BmlProgress> progress, bool first, bool last,
               const void* block);
  void start(planner::TaskContext& ctx) override;
  planner::TaskStatus step(planner::TaskContext& ctx) override;
  void finish(planner::TaskContext& ctx, planner::TaskStatus how) override;
  // As the wrapped task's: a BML stand_up on a seated body is not preceded
  // by the task manager's own.
  bool needs_standing() const override { return inner_->needs_standing(); }
  // The block it belongs to (an identity only), so a block's tasks can be stopped.
  const void* block() const { return block_; }

 private:
  std::unique_ptr<planner::Task> inner_;
  std::shared_ptr<BmlProgress> progress_;
  bool first_, last_;
  const void* block_;
  std::optional<attention::GazeParams> saved_;
};

// A gesture on the arm(s) the mode names, its motion starting with the task.
class BmlGestureTask : public planner::Task {
 public:
  // arms: which of the two (by planner::Hand) move; target: a world point for
  // gestures that need one.
  BmlGestureTask(const motion::Gesture& gesture, std::array<bool, 2> arms, par::Effort effort,
                 std::optional<glm::vec3> target, std::string object);
  void start(planner::TaskContext& ctx) override;
  planner::TaskStatus step(planner::TaskContext& ctx) override;
  void finish(planner::TaskContext& ctx, planner::TaskStatus how) override;

 private:
  motion::Gesture gesture_;
  std::array<bool, 2> arms_;
  par::Effort effort_;
  std::optional<glm::vec3> target_;
  bool failed_ = false;
};

// Nods or shakes `repetition` times (each the motion module's two-cycle head
// gesture) with amplitude from `amount`. The head does one at a time: *owner
// names the head task moving it (`serial`, unique per agent); a newer one
// takes the head over and the older one fails, "replaced".
class BmlHeadTask : public planner::Task {
 public:
  BmlHeadTask(motion::HeadGesture::Kind kind, par::Effort effort, float amplitude, int repetition, int* owner,
              int serial);
  void start(planner::TaskContext& ctx) override;
  planner::TaskStatus step(planner::TaskContext& ctx) override;
  void finish(planner::TaskContext& ctx, planner::TaskStatus how) override;

 private:
  motion::HeadGesture::Kind kind_;
  par::Effort effort_;
  float amplitude_;
  int left_;
  int* owner_;
  int serial_;
};

// gazeShift: the gaze moves to the target and stays there after the
// behaviour ends, as a low-priority standing request (any look outranks it
// and, once done, gives the gaze back to it). *standing holds the agent's
// current standing request, replaced here.
class BmlGazeShiftTask : public planner::Task {
 public:
  BmlGazeShiftTask(attention::GazeTarget target, int* standing);
  void start(planner::TaskContext& ctx) override;
  planner::TaskStatus step(planner::TaskContext& ctx) override;
  void finish(planner::TaskContext&, planner::TaskStatus) override {}

 private:
  attention::GazeTarget target_;
  int* standing_;
  double started_ = 0.0;
};

// A face behaviour: for its jaw-related lexemes, the jaw's opening `jaw`
// rises over `attack` s from its start and (unless lasting, a faceShift,
// which keeps it) falls over `decay` s to the probe's end (progress->end_at);
// *face_jaw is the agent's face jaw (BmlRealizer::jaw_open). Other lexemes
// (jaw 0) only keep its time; a faceShift of them leaves the jaw as it is.
class BmlFaceTask : public planner::Task {
 public:
  BmlFaceTask(float jaw, float* face_jaw, std::shared_ptr<const BmlProgress> progress, float attack, float decay,
              bool lasting);
  void start(planner::TaskContext& ctx) override;
  planner::TaskStatus step(planner::TaskContext& ctx) override;
  void finish(planner::TaskContext& ctx, planner::TaskStatus how) override;

 private:
  float jaw_;
  float* face_jaw_;
  std::shared_ptr<const BmlProgress> progress_;
  float attack_, decay_;
  bool lasting_;
  double started_ = 0.0;
  float from_ = 0.0f;  // the face jaw when it started
};

// Where a speech puts its voice: the agent's audio track, its jaw, and when
// it last placed a line (so the say plumbing does not voice it again).
struct BmlVoice {
  std::vector<std::int16_t>* track = nullptr;
  JawTrack* jaw = nullptr;
  double* placed_at = nullptr;
};

// Speaks a line for as long as its synthesised audio lasts, holding the
// voice; when it starts, the audio is written into the agent's track at that
// time and its visemes into the jaw; an interrupted line is cut off there.
class BmlSpeechTask : public planner::Task {
 public:
  BmlSpeechTask(std::string text, SpeechAudio audio, BmlVoice voice);
  void start(planner::TaskContext& ctx) override;
  planner::TaskStatus step(planner::TaskContext& ctx) override;
  void finish(planner::TaskContext& ctx, planner::TaskStatus how) override;

 private:
  std::string text_;
  SpeechAudio audio_;
  BmlVoice voice_;
  std::size_t from_ = 0;  // the first sample in the track
  double until_ = 0.0;
};

// Timing models, seconds from the behaviour's start.
// A gesture's sync points from its EMOTE motion under the Effort.
std::vector<std::pair<std::string, double>> gesture_syncs(const motion::Gesture& g, const motion::Skeleton& skeleton,
                                                          const par::Effort& effort, bool pointing);
std::vector<std::pair<std::string, double>> head_syncs(const par::Effort& effort, int repetition);
// Radians of head rotation for a BML amount in [0, 1].
float head_amplitude(double amount);
// BML's BEAT: a short downward flick of the hand in front of the chest (not
// in data/gestures.json, whose gestures are the instructions' verbs).
const motion::Gesture& beat_gesture();

}  // namespace vh::runtime
