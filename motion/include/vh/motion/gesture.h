#pragma once
// Gestures as data: named keypoint sequences (data/gestures.json, embedded)
// that become EMOTE arm motions for either arm under any Effort.
//
// File format (JSON):
//   { "format": "vhuman-gestures", "version": 1,
//     "gestures": [ { "name": "wave", "arm": "right" | "left" | "both",
//                     "description": "...", "needs_target": false,
//                     "keypoints": [ { "p": [x, y, z], "goal": true,
//                                      "duration": 0.4, "swivel": 0.4,
//                                      "frame": "shoulder" | "target",
//                                      "at_target": false }, ... ] }, ... ] }
// Keypoints are wrist positions in metres relative to the shoulder joint with
// x OUTWARD (toward the arm's own side), y up, z forward, so one list serves
// both arms. "frame": "target" measures them in a frame whose +z points from
// the shoulder to the gesture's target (y as near up as possible, x outward);
// "at_target" puts the keypoint on the target itself. duration (neutral
// seconds from the previous goal, 0 = from distance) and swivel (radians,
// see solve_arm_local) are optional.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/motion/emote.h"
#include "vh/motion/ik.h"

namespace vh::motion {

enum class GestureFrame : std::uint8_t { Shoulder, Target };

struct GestureKey {
  glm::vec3 p{0.0f};         // metres, x outward, y up, z forward (or toward the target)
  bool goal = true;
  float duration = 0.0f;     // neutral seconds from the previous goal; 0 = from distance
  float swivel = kDefaultSwivel;  // radians
  GestureFrame frame = GestureFrame::Shoulder;
  bool at_target = false;    // the keypoint is the target itself
};

struct Gesture {
  std::string name;
  std::string description;
  Side arm = Side::Right;    // the arm used when the caller does not choose
  bool both_arms = false;    // mirrored on both arms (shrug)
  bool needs_target = false; // has target-frame or at-target keypoints
  std::vector<GestureKey> keys;
};

class GestureLibrary {
 public:
  // Parses the JSON text; file names it in errors. Throws vh::InputError at
  // file:line:column: of the syntax error for malformed JSON, of the offending
  // value for a bad field, of the enclosing object for a missing one.
  static GestureLibrary parse(std::string_view json, const std::string& file);
  // The embedded data/gestures.json, parsed once.
  static const GestureLibrary& builtin();

  const Gesture* find(std::string_view name) const;  // nullptr when unknown
  std::vector<std::string> names() const;
  const std::vector<Gesture>& gestures() const { return gestures_; }

 private:
  std::vector<Gesture> gestures_;
};

// The data's keypoints are for a body of this height; gesture_motion scales
// them by skeleton.height / kGestureReferenceHeight.
constexpr float kGestureReferenceHeight = 1.75f;  // metres

// The arm motion for one arm: keys scaled to the body, mirrored to the side,
// target-frame keys placed about the shoulder→target direction, and the first
// keypoint replaced by start when given (the hand's current place). target and
// start are in that arm's shoulder frame (+X left, as in Keypoint). Throws
// std::invalid_argument if the gesture needs a target and none is given.
ArmMotionDef gesture_motion(const Gesture& g, const Skeleton& skeleton, Side side,
                            const par::Effort& effort,
                            std::optional<glm::vec3> target = std::nullopt,
                            std::optional<glm::vec3> start = std::nullopt);

// Where the wrist rests with the arm hanging relaxed (slightly forward, 96% of
// full reach), in the shoulder frame, metres.
glm::vec3 rest_wrist(const Skeleton& skeleton, Side side);

}  // namespace vh::motion
