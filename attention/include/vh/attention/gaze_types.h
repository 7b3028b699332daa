#pragma once
// GazeNet's vocabulary, shared by the façade (gaze_net.h) and its parts: what
// a task asks the gaze for, what the agent senses, and what the trace reports.
// Angles are in the body frame: yaw positive to the agent's left, pitch positive up.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/base/random.h"
#include "vh/world/ray_scene.h"
#include "vh/world/world.h"

namespace vh::attention {

enum class Level : std::uint8_t { Deliberate, Exogenous, Idle };
const char* to_string(Level l);

// What to look at: an object (followed as it moves), another agent's head, or a
// fixed world point.
struct GazeTarget {
  enum class Kind : std::uint8_t { Point, Object, Body };
  Kind kind = Kind::Point;
  world::ObjectId object;
  int body = -1;
  glm::vec3 point{0.0f};  // world frame, metres (for Kind::Point)
  std::string name;       // for the trace and narration; empty for a bare point
};

// The behaviour behind a gaze: what a deliberate request asks for, and what
// each gaze shift was for. A request's behaviour selects what runs it:
//   Look        fixate the target and follow it;
//   Search      visual search: intermediate saccades toward the target if it
//               is visible, else a sweep of the field; status() says found /
//               not found;
//   Track       follow with pursuit and catch-up saccades; predict where a
//               hidden target reappears and look there first;
//   Monitor     glance whenever the item's uncertainty crosses the threshold;
//               on an object with a signal state (green/yellow/red…) this is
//               limit monitoring (Limit asks for it explicitly);
//   Locomotion  the destination, with glances at the ground ahead;
//   Reach       the object's "grasp" site (eye leads hand).
//   Speak       speaking to the target (another agent): looks away at the
//               start of a long utterance, at the listener about 40 % of the
//               time, back at it at pauses and towards the end (Kendon 1967;
//               Argyle and Cook 1976);
//   Listen      listening to the target (the speaker): at it about 70–75 % of
//               the time in long glances, with short looks away.
// The rest are GazeNet's own: Rest (ahead, with nothing to do), Spontaneous
// (idle looking), Collision and Peripheral (exogenous capture), Avert (a
// speaker's or listener's look away from the other).
enum class Behavior : std::uint8_t {
  Look, Search, Track, Monitor, Limit, Locomotion, Reach, Speak, Listen,
  Rest, Spontaneous, Collision, Peripheral, Avert
};
// The trace's name of it ("look", "search", …).
const char* to_string(Behavior b);

// When an utterance is spoken (Speak and Listen requests): simulation
// seconds. Speech runs from start to end; pauses are the moments between its
// phrases (after a comma or a sentence), where a speaker looks up.
struct Speech {
  double start = 0.0, end = 0.0;
  std::vector<double> pauses;
};

// A deliberate request from a task: the IntentionList's entries.
struct AttentionRequest {
  Behavior behavior = Behavior::Look;
  GazeTarget target;
  int priority = 0;  // higher wins
  Speech speech = {};  // Speak and Listen: the utterance's timing
};

enum class RequestStatus : std::uint8_t {
  Unknown,    // no such request (withdrawn or never posted)
  Pending,    // waiting for the gaze (a monitor below threshold, or outranked)
  Fixating,   // the gaze is on the request's target
  Searching,  // search under way
  Found,      // search found the target: known_position() says where
  NotFound,   // search swept the whole field without seeing it
  Hidden,     // tracking a target that is occluded: looking where it should reappear
};
const char* to_string(RequestStatus s);

// One gaze shift, as the trace reports it.
struct GazeShift {
  double t = 0.0;  // seconds, when the eyes started moving
  Level level = Level::Deliberate;
  Behavior behavior = Behavior::Look;
  std::string target;  // empty: a point with no name
  glm::vec3 point{0.0f};
  float amplitude_deg = 0.0f;       // gaze amplitude
  float duration_s = 0.0f;          // eye saccade duration
  float peak_velocity_dps = 0.0f;   // eye peak velocity
  float latency_s = 0.0f;           // from request to movement
  float head_amplitude_deg = 0.0f;  // head's share of the shift
  float load = 0.0f;                // cognitive load when it was issued
  std::string averted_from = {};    // Avert: whom the gaze turns away from
};

// One blink (trace "blink"): the lid closes, stays shut a moment and opens,
// the opening slower than the closing (Bentivoglio et al. 1997).
struct Blink {
  double t = 0.0;          // s, when the lid starts to close
  float close_s = 0.0f;    // closing, ≈ 50–100 ms
  float closed_s = 0.0f;   // fully shut
  float open_s = 0.0f;     // opening, ≈ 2–3 × the closing
  bool gaze_evoked = false;  // it came with a large gaze shift (Evinger et al. 1994)
};

// A peripheral event and whether it captured attention (trace "capture").
struct CaptureEvent {
  double t = 0.0;
  std::string object;        // object or agent name
  bool person = false;       // another agent's body
  bool noticed = false;
  bool collision = false;    // a new collision threat (always noticed)
  // Of capture within the exposure's window at the hazard it ended with
  // (capture_window_s; person_onset_s for an arrival).
  float probability = 0.0f;
  float exposure_s = 0.0f;   // from the exposure's start to the capture (or the miss), s
};

// Something on a collision course, for locomotion to slow down or step aside.
struct CollisionThreat {
  std::string object;
  world::ObjectId id;        // invalid for a body
  int body = -1;
  glm::vec3 position{0.0f};  // where it is now, world frame
  glm::vec3 velocity{0.0f};  // m/s, relative to the ground
  float time_to_closest_s = 0.0f;
  float closest_m = 0.0f;    // predicted closest horizontal distance
};

// Where the eyes are and which way the body faces, for one tick.
struct BodyFrame {
  glm::vec3 eye{0.0f};  // midpoint between the eyes, world frame
  float heading = 0.0f; // body heading, radians (0 faces +Z)
};

// What the agent can sense this tick. With rays null nothing is sensed from
// the scene: every target counts as visible, there is no peripheral capture
// and no spontaneous looking (the gaze rests ahead when idle).
struct Perception {
  const world::World& world;
  const world::RayScene* rays = nullptr;  // what can be seen (null: everything is)
  int self_body = -1;                     // the agent's own body (its eyes sit inside it)
  std::uint64_t tick = 0;                 // World's tick, for Object::moved_tick
  Random* rng = nullptr;                  // null: the GazeNet's own stream (GazeParams::seed)
};

struct GazeState {
  float gaze_yaw = 0.0f, gaze_pitch = 0.0f;  // radians, body frame
  float head_yaw = 0.0f, head_pitch = 0.0f;  // head relative to the body
  float eye_yaw = 0.0f, eye_pitch = 0.0f;    // eye in head
  glm::vec3 direction{0.0f, 0.0f, 1.0f};     // unit gaze direction, world frame
  std::string target;                        // name of what is fixated, or empty
  int target_body = -1;                      // the body fixated (World::bodies() index), or -1
  bool saccade = false;                      // eyes in flight
  float load = 0.0f;                         // cognitive load (see GazeParams)
  float eyelid = 0.0f;                       // 0 open … 1 shut (blinks), for the body's lids
};

}  // namespace vh::attention
