#pragma once
// Procedural walking layered on root locomotion. The gait reads where the root
// (a floor point) is and which way it heads, tick by tick, and produces the
// legs, pelvis (Hips), a little torso counter-rotation and the arm swing.
// docs/gait.md describes the model and the Effort mapping; in short:
//
//   * The stride phase advances with the distance the root travels, one
//     stride (two steps) per 2 × step length. Step length follows the walk
//     ratio (Sekiya and Nagasaki 1998): L = sqrt(60 · W · v), W = walk ratio
//     in m·min/step scaled with body height, v in m/s; so cadence = 60 v / L.
//     At 1.35 m/s a 1.75 m adult steps ≈ 0.74 m at ≈ 110 steps/min.
//   * Each foot is planted (stance) or swinging. A planted foot's ball
//     (the ToeBase joint) stays where it landed: the heel lifts about it as
//     the hip's extension and the ankle's dorsiflexion limits (and, past the
//     ball, the leg's reach) need, and the foot may pivot about it in turns.
//     A rear foot that cannot stay even on tiptoe toes off early, so at long
//     steps stance is ≈ 0.56 of the stride rather than the human ≈ 0.6.
//     A walking foot lands heel first, toes up ≈ 18°, and rolls flat about
//     the heel before the ball takes over. Swing feet travel on a
//     minimum-jerk path to where the foot will land, predicted from the
//     root's motion; mid-swing a walking leg follows the hip, knee and ankle
//     angles of normal walking (Winter 1991), blended into that path.
//   * The pelvis rotates and lists with the stride, bobs (highest between
//     footfalls, as low at each footfall as the landing leg needs: ≈ 5 cm
//     peak to peak at 1.35 m/s) and is lowered further wherever a leg must
//     reach a planted foot; legs are posed by leg IK (ik.h, solve_leg).
//   * When the root stops moving, the gait finishes the step in progress and
//     takes closing steps until both feet stand square under the hips; spot
//     turns are stepped through the same way.
//   * Running: above run_speed (≈ 2 m/s, the human walk-to-run transition)
//     the gait runs, and walks again below walk_speed (hysteresis), blending
//     the two over 1.5 steps of travel. A run has a flight phase (stance
//     ≈ 0.33 of the stride at 3 m/s), ≈ 170 steps/min (cadence, not the walk
//     ratio, sets the step), the pelvis lowest at mid-stance and highest in
//     flight, a bent stance knee, a folded swing knee, a tilted pelvis and
//     more trunk lean, and elbows bent ≈ 90°.
//   * Effort: Sudden → shorter, quicker steps; Sustained → longer, slower;
//     Strong → longer stance, lower and more dropped pelvis, low foot
//     clearance; Light → the reverse; Bound → less arm swing and a stiffer
//     torso; Free → more. Space is not used by the gait.
//
// Units: metres, seconds, radians; Y up, the body faces +Z at heading 0.
// Deterministic: the same sequence of updates gives the same poses.
#include <array>
#include <cstdint>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "vh/motion/ik.h"
#include "vh/motion/skeleton.h"
#include "vh/par/effort.h"

namespace vh::motion {

// Neutral-Effort gait constants. Lengths marked (× H) are fractions of body height.
struct GaitParams {
  float preferred_speed = 1.35f;  // m/s, the speed the amplitudes below are quoted at
  float walk_ratio = 0.0065f;     // m·min/step for a body of reference_height
  float reference_height = 1.70f; // m; W scales linearly with height
  float duty_factor = 0.60f;      // stance fraction of a stride at the preferred speed, [0.5, 0.75]
  float landing_reach = 0.42f;    // ankle lands this fraction of a step ahead of the root
  float step_width = 0.035f;      // (× H) foot centreline to body midline, walking
  float stance_width = 0.05f;     // (× H) the same, standing (under the hip joints)
  float foot_clearance = 0.045f;  // (× H) peak lift of the ball in a full swing
  float heel_rise = 0.6f;         // rad, least heel lift at toe-off (limits may lift it more)
  float heel_strike = 0.31f;      // rad, foot toes-up to the floor as the heel strikes (Perry: 15–25°)
  float heel_rocker = 0.2f;       // fraction of stance over which the foot rolls flat about the heel
  float crouch = 0.012f;          // (× H) pelvis lowered while walking
  float vertical_bob = 0.007f;    // (× H) least pelvis bob amplitude; more when the landing leg needs it
  float lateral_sway = 0.01f;     // (× H) pelvis sway toward the stance foot
  float pelvis_rotation = 0.07f;  // rad, amplitude about the vertical
  float pelvis_list = 0.06f;      // rad, swing side drops (pelvic obliquity)
  float thorax_counter = 0.7f;    // thorax turns against the pelvis by this fraction of its rotation
  float trunk_lean = 0.05f;       // rad, forward lean at the preferred speed
  float arm_swing = 0.28f;        // rad, shoulder flexion amplitude
  float elbow_flexion = 0.25f;    // rad, mean elbow bend while walking
  float elbow_swing = 0.15f;      // rad, extra elbow bend at the front of the arm swing
  float settle_step_time = 0.45f; // s, duration of a closing or turning step
  float effort_smoothing = 0.3f;  // s, time constant for following Effort changes

  // Running (docs/gait.md). Amplitudes are quoted at run_reference_speed.
  float run_speed = 2.0f;            // m/s: the gait starts to run above this root speed
  float walk_speed = 1.85f;          // m/s: and walks again below this (< run_speed)
  float run_blend_steps = 1.5f;      // steps of travel over which walk and run blend, > 0
  float run_reference_speed = 3.0f;  // m/s
  float run_cadence = 175.0f;        // steps/min at the reference speed for a body of reference_height
  float run_cadence_slope = 0.05f;   // fractional cadence rise per m/s above the reference speed
  float run_duty_factor = 0.35f;     // stance fraction of a stride at the reference speed, [0.25, 0.45]
  float run_duty_slope = 0.03f;      // stance fraction lost per m/s faster
  float run_landing_reach = 0.19f;   // ankle lands this fraction of a step ahead of the root
  float run_step_width = 0.02f;      // (× H) foot centreline to body midline
  float run_knee_landing = 0.3f;     // rad, knee bend of the landing leg (sets the pelvis height)
  float run_heel_rise = 1.0f;        // rad, least heel lift at a running toe-off
  float run_knee_push = 0.35f;       // rad, least knee bend of a running stance leg past the ball
  float run_bob = 0.037f;            // (× H) pelvis peak to peak, lowest at mid-stance
  float run_clearance = 0.15f;       // (× H) peak lift of the ball in a running swing
  float run_tuck = 1.2f;             // rad, toes pointed down at the height of the swing
  float run_pelvis_tilt = 0.25f;     // rad, anterior pelvic tilt (the spine turns it back)
  float run_trunk_lean = 0.14f;      // rad, forward lean of the trunk
  float run_lateral_sway = 0.004f;   // (× H) pelvis sway toward the stance foot
  float run_arm_swing = 0.36f;       // rad, shoulder flexion amplitude
  float run_arm_bias = 0.1f;         // rad, forward offset of the swing's centre
  float run_elbow_flexion = 1.45f;   // rad, elbow bend at the back of the swing
  float run_elbow_swing = 0.25f;     // rad, extra bend at the front
};

// Effort mapped onto multipliers of GaitParams (1 = neutral). See docs/gait.md.
struct GaitStyle {
  float walk_ratio = 1.0f;  // × W: shorter (< 1) or longer steps at a given speed
  float duty_shift = 0.0f;  // added to the duty factor
  float clearance = 1.0f;   // × foot_clearance
  float heel_rise = 1.0f;   // × heel_rise
  float crouch = 1.0f;      // × crouch
  float bob = 1.0f;         // × vertical_bob
  float list = 1.0f;        // × pelvis_list
  float pelvis = 1.0f;      // × pelvis_rotation
  float torso = 1.0f;       // × thorax_counter and trunk_lean
  float arms = 1.0f;        // × arm_swing and elbow_swing
  float step_time = 1.0f;   // × settle_step_time
};
GaitStyle gait_style(const par::Effort& effort);

// One foot as the gait drives it (world frame).
struct FootState {
  bool planted = true;
  glm::vec3 ball{0.0f};   // ToeBase joint; fixed while planted
  glm::vec3 ankle{0.0f};  // Foot joint, the IK target
  float yaw = 0.0f;       // rad about +Y, the foot's heading
  float pitch = 0.0f;     // rad, heel rise (+: heel up, about the ball)
  float swing = 0.0f;     // swing progress [0, 1] (0 while planted)
};

class Gait {
 public:
  explicit Gait(const Skeleton& skeleton, GaitParams params = {});

  // Stands the body square at root (floor point) facing heading, feet
  // planted, with the style of effort taken at once (no smoothing).
  void reset(const glm::vec3& root, float heading, const par::Effort& effort = {});

  // Advances by dt seconds to the root's new floor point and heading (dt <= 0
  // changes nothing).
  // The root's travel since the last call drives the stride; a jump of more
  // than 1 m in one tick is taken as a teleport and resets the stance. The
  // first update without a reset() resets at root.
  void update(float dt, const glm::vec3& root, float heading, const par::Effort& effort);

  // Writes the gait into pose: root (Hips position) and the Hips, leg, foot
  // and toe rotations are set; the spine's lean and counter-rotation and the
  // arm swing (shoulder flexion, elbow bend, scaled by arm_weight in [0, 1]:
  // 0 leaves the arms alone, for arms busy with a task) are multiplied onto
  // what pose already holds, in each joint's parent frame.
  void apply(Pose& pose, float arm_weight = 1.0f) const;

  // Stride phase in [0, 1): 0 = left foot lands, 0.5 = right foot lands.
  float phase() const { return phase_; }
  // Walking speed the gait follows, m/s (smoothed over ~0.1 s).
  float speed() const { return speed_; }
  // Step length for the current speed and style, m.
  float step_length() const;
  // Steps per minute this tick; 0 when the root is not moving.
  float cadence() const { return cadence_; }
  // Stance fraction of the stride for the current speed and style (below
  // 0.5 when running: a flight phase).
  float duty_factor() const;
  // True from when the root's speed rises above params().run_speed until it
  // falls below params().walk_speed.
  bool running() const { return running_; }
  // How far the gait has blended into running, [0, 1]: it follows running()
  // over params().run_blend_steps steps of travel (eased at both ends).
  float run_weight() const;
  // True when both feet are planted square under the hips and the root is still.
  bool standing() const;
  const FootState& foot(Side side) const { return feet_[side == Side::Left ? 0 : 1].state; }
  // Footfalls since construction.
  std::uint64_t steps() const { return steps_; }
  // Largest leg-IK miss of the last update, m (0 when both ankles were reached).
  float ik_error() const { return ik_error_; }
  const GaitStyle& style() const { return style_; }
  const GaitParams& params() const { return params_; }

 private:
  struct Foot {
    FootState state;
    // Swing bookkeeping.
    glm::vec3 from{0.0f};    // ball at lift-off
    float from_ahead = 0.0f; // m, and relative to its standing spot (ahead, to the left)
    float from_side = 0.0f;
    float from_yaw = 0.0f;
    float from_pitch = 0.0f;
    glm::vec3 target{0.0f};  // ball where it will land (filtered)
    float target_yaw = 0.0f;
    float lift_duty = 0.6f;  // duty factor when it lifted
    float lift = 0.0f;       // m, peak lift of this swing
    float rate = 0.0f;       // swing progress per second, last tick
    float tuck = 0.0f;       // rad, toes-down pitch at the height of this swing
    float run = 0.0f;        // run_weight() at lift-off: the swing's shape
    float toe = 0.0f;        // rad, toe bend of a swinging foot (its heel rise unwinding)
    float full = 0.0f;       // how much of a walking stride this swing is, [0, 1] (0: a closing step)
    float strike = 0.0f;     // rad, toes-up pitch this swing lands with (its stance rolls it flat)
    float from_thigh = 0.0f; // rad, thigh and shank forward of the vertical at lift-off
    float from_shank = 0.0f;
    bool still = false;      // set down by a closing step (the root not moving)
  };

  void lift_off(int side, const glm::vec3& target, float target_yaw);
  void land(int side, bool still);
  glm::vec3 standing_ball(int side, const glm::vec3& root, float heading) const;
  glm::vec3 walking_ball(int side, float phase_of_foot) const;
  void swing_pose(int side);
  void solve_pose();

  Skeleton skeleton_;
  GaitParams params_;
  GaitStyle style_;
  bool started_ = false;
  glm::vec3 root_{0.0f};
  glm::vec3 travel_{0.0f};  // the root's move this tick, m
  float heading_ = 0.0f;
  float speed_ = 0.0f;
  float phase_ = 0.0f;
  float cadence_ = 0.0f;
  bool moving_ = false;
  bool running_ = false;
  float run_blend_ = 0.0f;  // linear blend toward running, [0, 1]
  std::array<Foot, 2> feet_{};
  std::uint64_t steps_ = 0;
  float ik_error_ = 0.0f;

  // The solved pose.
  glm::vec3 hips_position_{0.0f};
  glm::quat hips_rotation_{1.0f, 0.0f, 0.0f, 0.0f};
  std::array<glm::quat, 8> legs_{};  // UpLeg, Leg, Foot, ToeBase; left then right
  glm::quat spine_{1.0f, 0.0f, 0.0f, 0.0f};  // per spine joint (Spine, Spine1, Spine2)
  std::array<float, 2> arm_swing_{};    // rad, + forward; left, right
  std::array<float, 2> elbow_bend_{};   // rad, + flexion; left, right
};

}  // namespace vh::motion
