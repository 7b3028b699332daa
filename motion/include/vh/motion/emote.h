#pragma once
// EMOTE: Laban Effort → expressive arm motion (Chi, Costa, Zhao and Badler,
// "The EMOTE model for Effort and Shape", SIGGRAPH 2000; D. Chi, PhD thesis,
// University of Pennsylvania 1999; the seed paper, section 2). A movement is a
// list of wrist keypoints in the shoulder frame plus an Effort; ArmMotion turns
// them into joint rotations at any time t. See docs/emote.md.
//
// Effort → low-level parameters. Where the sources disagree, this is the
// version used (ind/dir/lgt/str/sus/sud/fre/bnd are the Effort elements in [0, 1]):
//   tension T  paper/thesis:  -ind + min(ind, fre) + dir
//   ti         0.5 + 0.4 max(str, sud) - 0.4 max(lgt, sus) + 0.8 min(bnd, lgt)
//   texp       thesis (the paper's misbehaves for Indirect+Free):
//              1 + 2 sud + 0.2 min(str, sud) - 0.6 min(fre, sud)
//                - 0.2 max(str, 0.5 min(dir, sus)) - 0.4 fre - 0.1 min(ind, fre)
//   v0         0.1 str - max(0.06 min(sus, str), 0.1 min(fre, str))
//   v1         max(0.03 max(lgt, sus), 0.2 fre - 0.1 min(ind, fre))
//   t0         0.2 str + 0.01;   t1  0.99
//   wb         paper:  max(0.6 ind, 0.5 lgt, 0.4 fre)
//   wx         paper:  -0.3 lgt + 0.3 fre - 0.9 min(str, fre)
//   d, et, wt  0.4 ind;   ef, wf  2 ind
//   squash     max(0.2 lgt, 0.15 fre)
//   speed      2 + max(sud, 0.5 str) - max(sus, 0.2 lgt, 0.2 bnd)   (neutral 2)
// Interpolation space (seed paper): end-effector position by default; joint
// angles when Free dominates (fre >= 0.5 and fre > ind); elbow position when
// Indirect dominates (ind >= 0.5 and ind >= fre).
//
// Flourishes, tn = normalised time between goal keypoints, radians:
//   wrist bend    wb (sin(2π(tn + 0.75)) + 1 - wx)   flexion (+) toward the palm
//   wrist twist   wt sin(wf π tn)                    roll of the hand joint
//   elbow twist   et sin(ef π tn)                    forearm pronation
//   elbow displ.  d sin(2π tn)                       added to the swivel angle
//   torso squash  1 + squash sin(π tn^1.6)           chest scale (breath)
// Mirrored for the right arm. Every joint is clamped to its limits.
//
// Two strokes (ArmMotionDef::stroke). Expressive is EMOTE's interpolant as
// above: strikes and gestures (a Sudden punch ends near 5 m/s). Reaching keeps
// a reach, grasp, place or hand-over within the human envelope (Jeannerod
// 1984, Marteniuk et al. 1987: bell-shaped speed, peak at 35–50 % of the
// movement, a smooth stop) and makes Effort's signatures visible there:
//   s(tp) = -a B₀.₅(tp / 0.2)                       back (Strong), then
//           -a + (1 + a + o) B((tp - t₀) / (t₁ - t₀)) the stroke, out to 1 + o,
//           1 + o (1 - B₀.₅((tp - 0.75) / 0.25))      and home (Light, Free);
//           t₀ = 0.2 with anticipation (else 0), t₁ = 0.75 with overshoot
//           (else 1): each leg starts and ends at rest
//   B          speed ∝ tp² (1 - tp)^b, b = 2 (1 - pk) / pk: minimum jerk at
//              pk = 0.5 (B₀.₅), the peak at pk, zero speed and acceleration at
//              both ends
//   pk         0.46 + 0.04 max(str, sud) - 0.08 max(lgt, sus), in [0.38, 0.5]
//   a, o       anticipation 0.03 m × str, overshoot 0.03 m × max(lgt, fre),
//              as fractions of the segment's path (both shrink for paths
//              under 0.25 m); below 0 the wrist backs straight away from
//              where the path sets off, above 1 it runs straight on the way
//              the path arrives
//   bow        the wrist path bows out and up from the chord by
//              0.16 × ind × chord length × sin²(π s)
// The path keeps tension 0 (chord-length parameterised: the timing curve
// alone sets the speed). The wrist follows it in end-effector space (the bow, not the
// interpolation space, curves it; ArmMotionDef::space still overrides), and a
// segment with no duration of its own takes default_reach_duration.
// Effort's speed scales durations as for Expressive, but no segment is so
// short that the wrist's peak would pass 2.8 m/s.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "vh/motion/ik.h"
#include "vh/motion/kb_spline.h"
#include "vh/motion/skeleton.h"
#include "vh/par/effort.h"

namespace vh::motion {

// The eight Effort elements, each in [0, 1]. Factors outside [-1, 1] are
// clamped and NaN counts as neutral.
struct EffortElements {
  float ind = 0, dir = 0, lgt = 0, str = 0, sus = 0, sud = 0, fre = 0, bnd = 0;
};
EffortElements effort_elements(const par::Effort& e);

enum class InterpolationSpace : std::uint8_t {
  EndEffector,    // the wrist follows the TCB path; IK each frame
  JointAngles,    // shoulder Euler angles and elbow flexion follow TCB splines
  ElbowPosition,  // the wrist follows its path and the elbow its own TCB path
};
const char* interpolation_space_name(InterpolationSpace s);

// The low-level movement parameters (see the table above).
struct EmoteParams {
  float tension = 0.0f;  // [-1, 1]
  float ti = 0.5f;       // inflection time, (t0, t1)
  float texp = 1.0f;     // time exponent, > 0
  float v0 = 0.0f;       // anticipation velocity depth (normalised)
  float v1 = 0.0f;       // overshoot velocity depth (normalised)
  float t0 = 0.01f;      // anticipation end, [0, ti)
  float t1 = 0.99f;      // overshoot start, (ti, 1]
  float wb = 0.0f;       // wrist bend magnitude, radians
  float wx = 0.0f;       // wrist extension bias (in units of wb)
  float d = 0.0f;        // elbow displacement (swivel) magnitude, radians
  float et = 0.0f;       // elbow (forearm) twist magnitude, radians
  float wt = 0.0f;       // wrist twist magnitude, radians
  float ef = 0.0f;       // elbow twist frequency, half-cycles per segment
  float wf = 0.0f;       // wrist twist frequency, half-cycles per segment
  float squash = 0.0f;   // torso squash magnitude (fraction)
  float speed = 2.0f;    // playback rate; durations scale by 2 / speed
  InterpolationSpace space = InterpolationSpace::EndEffector;
};
EmoteParams emote_params(const par::Effort& effort);

// The kinetic interpolant: normalised time tp in [0, 1] → path parameter s.
// Velocity is piecewise linear through (0, 0), (t0, -v0), (ti, vi), (t1, -v1),
// (1, 0) in warped time tp' = tp^texp, vi = (2 + v0 ti + v1 (1 - ti)) / (t1 - t0)
// so that s(1) = 1. s < 0 is anticipation, s > 1 overshoot.
struct TimingCurve {
  float t0 = 0.0f, ti = 0.5f, t1 = 1.0f, texp = 1.0f, v0 = 0.0f, v1 = 0.0f;
  static TimingCurve from(const EmoteParams& p);
  // 0 <= t0 < ti < t1 <= 1, texp > 0, v0, v1 >= 0, all finite.
  bool Validate() const;
  float peak_velocity() const;     // vi
  float velocity(float warped) const;  // ds/dtp' at tp' in [0, 1]
  float s(float tp) const;         // closed-form integral; tp clamped to [0, 1]
};

// Laban Shape for the arm, each in [-1, 1]: horizontal (-1 enclosing … +1
// spreading), vertical (-1 sinking … +1 rising), sagittal (-1 retreating … +1
// advancing). A keypoint modifier: in each plane the keypoint is moved along
// an ellipse about the shoulder by shape · π/6 at most, clamped to its
// half-plane; the three displacements add. Planes (reference axis u → the
// direction v a positive value moves toward): horizontal forward → outward,
// vertical outward → up, sagittal down → forward. The ellipse's long axis
// (ratio 2.5) lies along v, so Shape mostly moves the hand the way it names.
// A moved keypoint may leave the arm's reach; IK then reports it.
struct Shape {
  float horizontal = 0.0f;
  float vertical = 0.0f;
  float sagittal = 0.0f;
};
glm::vec3 apply_shape(const Shape& shape, Side side, const glm::vec3& keypoint);

// Torso Shape as joint rotations to add (add_pose, pose_layers.h) onto a pose:
// Vertical extends (rising) or curls (sinking) Spine1, Spine2 and Neck by up
// to 0.08, 0.08 and 0.06 rad; Horizontal retracts and lifts (spreading) or
// protracts and drops (enclosing) both clavicles by up to 0.15 and 0.05 rad
// (the reference's "a little pelvis" has no joint to act on here); Sagittal
// leans the trunk forward (advancing) or back (retreating) at Spine by up to
// 0.12 rad and the neck by 0.03 rad. Values outside [-1, 1] are clamped.
Pose torso_shape(const Shape& shape);

constexpr float kDefaultSwivel = 0.4f;  // radians: elbow a little out from its lowest

// See "Two strokes" above.
enum class Stroke : std::uint8_t { Expressive, Reaching };

// The Reaching stroke's time course within one goal-to-goal segment, from
// the Effort and the segment's path length (m): normalised time tp in [0, 1]
// → path parameter s (s(0) = 0, s(1) = 1; below 0 anticipation, above 1
// overshoot).
struct ReachCurve {
  float peak = 0.46f;         // pk, fraction of the segment at peak speed
  float anticipation = 0.0f;  // a, fraction of the path
  float overshoot = 0.0f;     // o, fraction of the path past the goal
  static ReachCurve from(const par::Effort& effort, float path_m);
  float base(float tp) const;  // B: 0 → 1, monotone
  float peak_ratio() const;    // B's peak speed over its mean (1.875 at pk = 0.5)
  float s(float tp) const;
};

struct Keypoint {
  glm::vec3 position{0.0f};  // wrist, metres, shoulder frame (+X left, +Y up, +Z forward)
  bool goal = true;          // goal keypoints end timed segments; via points shape the path
  float duration = 0.0f;     // neutral seconds from the previous goal; 0 = from distance
  float swivel = kDefaultSwivel;  // elbow swivel at this key, radians (see solve_arm_local)
};

// Neutral duration of a point-to-point movement over a path of length_m metres
// when a keypoint gives none: 0.25 s + 1.1 s/m (a linear Fitts-style fit to
// unhurried reaches: 0.4 m ≈ 0.7 s).
float default_segment_duration(float length_m);
// The same for the Reaching stroke: 0.35 s + 0.75 s/m, people's transport of
// 0.3–0.5 m in 0.6–0.75 s unhurried (Jeannerod 1984; Marteniuk et al. 1987:
// 0.6–1.2 s over the range of accuracy), 0.75 m in 0.9 s.
float default_reach_duration(float length_m);

// What to animate: ozz-style parameters with defaults, checked by Validate().
struct ArmMotionDef {
  Side side = Side::Left;
  std::vector<Keypoint> keypoints;  // >= 2; the first and last must be goals
  par::Effort effort{};
  std::optional<Shape> shape;       // keypoint modifier, off by default
  std::optional<InterpolationSpace> space;  // overrides the Effort's choice
  float tempo = 1.0f;               // extra duration scale, > 0
  Stroke stroke = Stroke::Expressive;
  // On failure and when why is given, says what is wrong.
  bool Validate(std::string* why = nullptr) const;
};

// One evaluated frame.
struct ArmSample {
  glm::vec3 wrist{0.0f};   // shoulder frame, metres
  glm::vec3 elbow{0.0f};   // shoulder frame, metres
  LimbRotations arm;       // shoulder and elbow joint rotations (Pose-local)
  glm::quat wrist_rotation{1.0f, 0.0f, 0.0f, 0.0f};  // hand joint, Pose-local
  float torso_squash = 1.0f;   // chest scale from breath, 1 = rest
  float s = 0.0f;              // path parameter in the current segment
  int segment = 0;             // goal-to-goal segment index
  float tn = 0.0f;             // normalised time in that segment
  bool done = false;           // t >= duration()
  IkStatus ik = IkStatus::Reached;
};

class ArmMotion {
 public:
  // Throws std::invalid_argument when !def.Validate() (loaders validate user
  // data first and report it with a location).
  ArmMotion(const Skeleton& skeleton, const ArmMotionDef& def);

  float duration() const { return segment_start_.back(); }     // seconds
  int segment_count() const { return static_cast<int>(segment_start_.size()) - 1; }
  float segment_start(int i) const { return segment_start_[static_cast<std::size_t>(i)]; }
  const EmoteParams& params() const { return params_; }
  const TimingCurve& timing() const { return timing_; }
  InterpolationSpace space() const { return space_; }
  Stroke stroke() const { return stroke_; }
  Side side() const { return side_; }
  // The keypoints after the Shape modifier.
  const std::vector<Keypoint>& keypoints() const { return keys_; }

  // The arm at time t seconds from the start (clamped to [0, duration()]).
  ArmSample evaluate(float t) const;

  // Writes the sample's shoulder, elbow and wrist rotations into pose and,
  // if torso is set, the breath as a small Spine1/Spine2 extension
  // (0.25 rad per unit of squash above 1).
  void apply(const ArmSample& sample, Pose& pose, bool torso = false) const;

 private:
  struct Section {
    std::size_t first_key = 0, last_key = 0;  // spline keys bounding this goal segment
    std::vector<float> cumulative;           // spacing fractions at each interval start
  };
  glm::vec3 path_point(const KbSpline<glm::vec3>& spline, const Section& sec, float s) const;
  // The wrist's path point with the section's bow added (Reaching).
  glm::vec3 wrist_point(std::size_t section, float s) const;
  glm::vec4 angle_point(const Section& sec, float s) const;
  float swivel_at(const Section& sec, float s) const;

  Skeleton skeleton_;
  Side side_;
  EmoteParams params_;
  TimingCurve timing_;
  InterpolationSpace space_;
  std::vector<Keypoint> keys_;
  std::vector<Section> sections_;
  std::vector<ReachCurve> reach_curves_;  // Reaching: one per section
  std::vector<glm::vec3> bows_;           // Reaching: each section's bow, m (0 unless Indirect)
  Stroke stroke_ = Stroke::Expressive;
  std::vector<float> segment_start_;  // seconds; size = sections + 1
  KbSpline<glm::vec3> wrist_path_;
  KbSpline<glm::vec3> elbow_path_;   // ElbowPosition space
  KbSpline<glm::vec4> angle_path_;   // JointAngles space: shoulder (x, y, z), elbow flexion
  std::vector<float> spacing_;
};

}  // namespace vh::motion
