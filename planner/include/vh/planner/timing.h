#pragma once
// Timing the planner gives its tasks, exposed for callers that must predict
// it before the tasks run (the BML scheduler, docs/bml.md "Scheduling").
#include "vh/motion/locomotion.h"

namespace vh::planner {

// Gaze holds, seconds: how long "look at" and "glance at" rest on the target
// when no duration is given.
inline constexpr double kLookHold = 2.0;
inline constexpr double kGlanceHold = 0.3;
// The preferred walking speed a walk's pace multiplies, m/s (the locomotion
// default; human data 1.3–1.4).
inline constexpr float kPreferredWalkSpeed = motion::LocomotionParams{}.speed;
// A run's speed as a multiple of the preferred walking speed (≈ 3 m/s).
inline constexpr float kRunFactor = 2.2f;

}  // namespace vh::planner
