#pragma once
// The swing of normal walking, as the gait's walking swing follows it
// mid-swing (gait.cpp, swing_pose): sagittal hip, knee and ankle angles
// from toe-off (60 % of the gait cycle) to heel strike (100 %), rounded
// ensemble means of Winter D.A. (1991) *The Biomechanics and Motor Control
// of Human Gait*, 2nd ed., normal cadence.

namespace vh::motion {

// Radians. thigh and shank: forward of the downward vertical (+: the lower
// end ahead); ankle: dorsiflexion (+), 0 with the foot square to the shank.
struct SwingAngles {
  float thigh = 0.0f;
  float shank = 0.0f;
  float ankle = 0.0f;
};

// The angles at swing progress t in [0, 1] (clamped), starting from the
// leg's own thigh and shank angles at lift-off (rad): the difference from
// the normal swing fades out over the first 35 % of the swing.
SwingAngles normal_swing(float t, float from_thigh, float from_shank);

}  // namespace vh::motion
