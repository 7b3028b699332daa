#include "bml_tasks.h"

#include <algorithm>
#include <cmath>

#include "vh/motion/arm_controller.h"
#include "vh/motion/emote.h"

namespace vh::runtime {
namespace {

// The motion module's head gesture: neutral seconds for its two cycles, and
// the amplitude (radians) BML's default amount of 0.5 gives.
constexpr float kHeadNeutralS = 0.9f;
constexpr float kHeadAmplitudePerAmount = 0.4f;
// A gazeShift that has not reached its target in this long ends anyway, s.
constexpr double kShiftPatience = 2.0;
// A gazeShift's standing request ranks below every look (5) and reach (6).
constexpr int kStandingPriority = 1;

std::size_t slot(planner::Hand h) { return static_cast<std::size_t>(h); }

}  // namespace

BmlProbeTask::BmlProbeTask(std::unique_ptr<planner::Task> inner, std::shared_ptr<BmlProgress> progress, bool first,
                           bool last, const void* block)
    : Task(inner->name(), inner->resources()),
      inner_(std::move(inner)),
      progress_(std::move(progress)),
      first_(first),
      last_(last),
      block_(block) {
  object_ = inner_->object();
}

void BmlProbeTask::start(planner::TaskContext& ctx) {
  if (first_) {
    progress_->started = ctx.now;
    if (progress_->head_gain || progress_->head_threshold_deg) {
      saved_ = ctx.agent.gaze.params();
      attention::GazeParams p = *saved_;
      if (progress_->head_gain) p.head_gain = *progress_->head_gain;
      if (progress_->head_threshold_deg) p.head_threshold_deg = *progress_->head_threshold_deg;
      ctx.agent.gaze.set_params(p);
    }
  }
  inner_->start(ctx);
}

planner::TaskStatus BmlProbeTask::step(planner::TaskContext& ctx) {
  planner::TaskStatus st = inner_->step(ctx);
  reason_ = inner_->reason();
  if (!progress_->gaze_target.empty() && progress_->ready < 0.0 &&
      ctx.agent.gaze.state().target == progress_->gaze_target && !ctx.agent.gaze.state().saccade)
    progress_->ready = ctx.now;
  if (st == planner::TaskStatus::Running && last_ && ctx.now + 1e-9 >= progress_->end_at) return planner::TaskStatus::Done;
  return st;
}

void BmlProbeTask::finish(planner::TaskContext& ctx, planner::TaskStatus how) {
  inner_->finish(ctx, how);
  if (saved_) {
    ctx.agent.gaze.set_params(*saved_);
    saved_.reset();
  }
  if (last_ || how != planner::TaskStatus::Done) {
    progress_->ended = ctx.now;
    progress_->how = how;
    progress_->reason = inner_->reason();
  }
}

BmlGestureTask::BmlGestureTask(const motion::Gesture& gesture, std::array<bool, 2> arms, par::Effort effort,
                               std::optional<glm::vec3> target, std::string object)
    : Task(gesture.name == "point_at" ? "point_at" : "gesture",
           static_cast<par::Resources>((arms[0] ? par::kLeftArm : 0) | (arms[1] ? par::kRightArm : 0))),
      gesture_(gesture),
      arms_(arms),
      effort_(effort),
      target_(target) {
  object_ = std::move(object);
}

void BmlGestureTask::start(planner::TaskContext& ctx) {
  for (planner::Hand h : {planner::Hand::Left, planner::Hand::Right}) {
    if (!arms_[slot(h)]) continue;
    motion::ArmPlan plan = ctx.agent.arms[slot(h)].gesture(ctx.agent.world_pose, gesture_, effort_, target_);
    if (!plan.started) {
      failed_ = true;
      reason_ = "I can't make that gesture from here.";
    }
  }
}

planner::TaskStatus BmlGestureTask::step(planner::TaskContext& ctx) {
  if (failed_) return planner::TaskStatus::Failed;
  for (planner::Hand h : {planner::Hand::Left, planner::Hand::Right})
    if (arms_[slot(h)] && !ctx.agent.arms[slot(h)].finished()) return planner::TaskStatus::Running;
  return planner::TaskStatus::Done;
}

void BmlGestureTask::finish(planner::TaskContext& ctx, planner::TaskStatus how) {
  if (how == planner::TaskStatus::Done) return;
  for (planner::Hand h : {planner::Hand::Left, planner::Hand::Right})
    if (arms_[slot(h)] && ctx.agent.arms[slot(h)].active() && !ctx.world.get(ctx.agent.held[slot(h)]))
      ctx.agent.arms[slot(h)].release();
}

BmlHeadTask::BmlHeadTask(motion::HeadGesture::Kind kind, par::Effort effort, float amplitude, int repetition,
                         int* owner, int serial)
    : Task(kind == motion::HeadGesture::Kind::Nod ? "nod" : "shake_head", par::kNoResource),
      kind_(kind),
      effort_(effort),
      amplitude_(amplitude),
      left_(repetition),
      owner_(owner),
      serial_(serial) {}

void BmlHeadTask::start(planner::TaskContext& ctx) {
  *owner_ = serial_;
  ctx.agent.head_gesture.emplace(kind_, effort_, amplitude_, kHeadNeutralS);
  --left_;
}

planner::TaskStatus BmlHeadTask::step(planner::TaskContext& ctx) {
  if (*owner_ != serial_) {
    reason_ = "a newer head movement took the head over";
    return planner::TaskStatus::Failed;
  }
  if (ctx.agent.head_gesture && !ctx.agent.head_gesture->done()) return planner::TaskStatus::Running;
  if (left_ <= 0) return planner::TaskStatus::Done;
  // The next repetition starts where the last one ended (both at rest).
  ctx.agent.head_gesture.emplace(kind_, effort_, amplitude_, kHeadNeutralS);
  --left_;
  return planner::TaskStatus::Running;
}

void BmlHeadTask::finish(planner::TaskContext& ctx, planner::TaskStatus) {
  if (*owner_ != serial_) return;
  ctx.agent.head_gesture.reset();
  *owner_ = 0;
}

BmlGazeShiftTask::BmlGazeShiftTask(attention::GazeTarget target, int* standing)
    : Task("gaze_shift", par::kNoResource), target_(std::move(target)), standing_(standing) {
  object_ = target_.name;
}

void BmlGazeShiftTask::start(planner::TaskContext& ctx) {
  if (*standing_) ctx.agent.gaze.withdraw(*standing_);
  attention::AttentionRequest r;
  r.behavior = attention::Behavior::Look;
  r.target = target_;
  r.priority = kStandingPriority;
  *standing_ = ctx.agent.gaze.post(r, ctx.now);
  started_ = ctx.now;
}

planner::TaskStatus BmlGazeShiftTask::step(planner::TaskContext& ctx) {
  if (ctx.agent.gaze.fixating(*standing_) || ctx.now - started_ >= kShiftPatience) return planner::TaskStatus::Done;
  return planner::TaskStatus::Running;
}

BmlFaceTask::BmlFaceTask(float jaw, float* face_jaw, std::shared_ptr<const BmlProgress> progress, float attack,
                         float decay, bool lasting)
    : Task("face", par::kNoResource),
      jaw_(jaw),
      face_jaw_(face_jaw),
      progress_(std::move(progress)),
      attack_(attack),
      decay_(decay),
      lasting_(lasting) {}

void BmlFaceTask::start(planner::TaskContext& ctx) {
  started_ = ctx.now;
  from_ = *face_jaw_;
}

planner::TaskStatus BmlFaceTask::step(planner::TaskContext& ctx) {
  const double rise = std::clamp((ctx.now - started_) / attack_, 0.0, 1.0);
  if (lasting_) {
    if (jaw_ > 0.0f) *face_jaw_ = static_cast<float>(from_ + (jaw_ - from_) * rise);
    return rise >= 1.0 ? planner::TaskStatus::Done : planner::TaskStatus::Running;
  }
  const double fall = std::clamp((progress_->end_at - ctx.now) / decay_, 0.0, 1.0);
  if (jaw_ > 0.0f) *face_jaw_ = static_cast<float>(jaw_ * std::min(rise, fall));
  // The probe ends it at end_at.
  return planner::TaskStatus::Running;
}

void BmlFaceTask::finish(planner::TaskContext&, planner::TaskStatus) {
  if (!lasting_ && jaw_ > 0.0f) *face_jaw_ = 0.0f;
}

BmlSpeechTask::BmlSpeechTask(std::string text, SpeechAudio audio, BmlVoice voice)
    : Task("say", par::kVoice), text_(std::move(text)), audio_(std::move(audio)), voice_(voice) {}

void BmlSpeechTask::start(planner::TaskContext& ctx) {
  // The synthesised length: the speaker's and listeners' gaze follow it.
  ctx.says.push_back({text_, {}, audio_.duration});
  until_ = ctx.now + audio_.duration;
  from_ = place_audio(*voice_.track, audio_, ctx.now);
  voice_.jaw->place(audio_.visemes, ctx.now);
  *voice_.placed_at = ctx.now;
}

planner::TaskStatus BmlSpeechTask::step(planner::TaskContext& ctx) {
  return ctx.now + 1e-9 >= until_ ? planner::TaskStatus::Done : planner::TaskStatus::Running;
}

void BmlSpeechTask::finish(planner::TaskContext& ctx, planner::TaskStatus how) {
  if (how == planner::TaskStatus::Done) return;
  // Cut off: what was not yet said is silence, and the jaw closes.
  const auto cut = std::max(from_, static_cast<std::size_t>(std::llround(ctx.now * audio_.rate)));
  std::vector<std::int16_t>& track = *voice_.track;
  const std::size_t end = std::min(track.size(), from_ + audio_.samples.size());
  if (cut < end) std::fill(track.begin() + static_cast<std::ptrdiff_t>(cut), track.begin() + static_cast<std::ptrdiff_t>(end), 0);
  voice_.jaw->cut(ctx.now);
}

std::vector<std::pair<std::string, double>> gesture_syncs(const motion::Gesture& g, const motion::Skeleton& skeleton,
                                                          const par::Effort& effort, bool pointing) {
  // Durations do not depend on where a target is: any point ahead will do.
  std::optional<glm::vec3> target;
  if (g.needs_target) target = glm::vec3(0.0f, 0.0f, 1.0f);
  motion::ArmMotion m(skeleton, motion::gesture_motion(g, skeleton, motion::Side::Right, effort, target));
  const int n = m.segment_count();
  // Preparation is the first segment, retraction the last; the stroke is the
  // end of the first movement after the preparation (pointing: the arm out).
  const double ready = m.segment_start(std::min(1, n));
  const double stroke = pointing || n < 3 ? ready : m.segment_start(2);
  const double relax = m.segment_start(std::max(n - 1, std::min(1, n)));
  return {{"start", 0.0},       {"ready", ready},   {"strokeStart", ready}, {"stroke", stroke},
          {"strokeEnd", relax}, {"relax", relax},   {"end", m.duration()}};
}

std::vector<std::pair<std::string, double>> head_syncs(const par::Effort& effort, int repetition) {
  const double d = motion::HeadGesture(motion::HeadGesture::Kind::Nod, effort, 0.2f, kHeadNeutralS).duration();
  // Each repetition is two sine cycles: the first extreme at an eighth of
  // it, the last at seven eighths of the last one.
  const double end = d * repetition;
  return {{"start", 0.0},
          {"ready", 0.0},
          {"strokeStart", 0.0},
          {"stroke", d / 8.0},
          {"strokeEnd", end - d / 8.0},
          {"relax", end - d / 8.0},
          {"end", end}};
}

float head_amplitude(double amount) { return static_cast<float>(amount) * kHeadAmplitudePerAmount; }

const motion::Gesture& beat_gesture() {
  static const motion::Gesture beat = [] {
    motion::Gesture g;
    g.name = "beat";
    g.description = "raise the hand in front of the chest, flick it down once, and lower it";
    g.arm = motion::Side::Right;
    // Wrist keypoints about the shoulder of a 1.75 m body (x outward, y up,
    // z forward), as data/gestures.json's: rest, raised, the beat, back.
    auto key = [](float x, float y, float z, float duration) {
      motion::GestureKey k;
      k.p = {x, y, z};
      k.duration = duration;
      return k;
    };
    g.keys = {key(0.03f, -0.55f, 0.08f, 0.0f), key(0.12f, -0.25f, 0.32f, 0.45f),
              key(0.12f, -0.34f, 0.34f, 0.15f), key(0.12f, -0.27f, 0.32f, 0.2f),
              key(0.03f, -0.55f, 0.08f, 0.5f)};
    return g;
  }();
  return beat;
}

}  // namespace vh::runtime
