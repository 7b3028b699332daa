#pragma once
// Parameterized Action Representation (see ../shared/reference/par.md).
// A UPar is the stored, uninstantiated action in the Actionary; a Par (iPAR) is
// one instruction bound to an agent and to objects in roles.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "vh/par/effort.h"

namespace vh::par {

// Body resources a task claims. Attention is shared through GazeNet, not claimed.
enum Resource : std::uint8_t {
  kNoResource = 0,
  kLegs = 1 << 0,
  kLeftArm = 1 << 1,
  kRightArm = 1 << 2,
  kEitherArm = 1 << 3,  // one arm, whichever is free or better placed
  kVoice = 1 << 4,
};
using Resources = std::uint8_t;

enum class Role { Theme, Destination, Source, Instrument, Path, Recipient };
const char* to_string(Role r);
// The Role named by to_string's spelling ("theme", …), or nullopt.
std::optional<Role> role_from_string(std::string_view s);

// A noun phrase as the parser understood it, and the object it resolved to.
struct ObjectRef {
  std::string text;                     // the words as typed: "the red cup"
  std::string category;                 // head noun mapped to a scene category: "cup"
  std::vector<std::string> adjectives;  // "red"
  std::string resolved;                 // scene object or agent name; empty if unresolved
  // The spatial relation its preposition named, for destinations and sources:
  // "on", "in", "near", "under", "behind", "in_front_of", "left_of",
  // "right_of", "at", "toward", "from", or empty.
  std::string relation;
};

struct RoleBinding {
  Role role = Role::Theme;
  ObjectRef object;
};

// How an action is done: the words, and the Effort and speed they resolve to.
struct Manner {
  std::vector<std::string> words;
  Effort effort;        // absolute Effort after shifting the agent's default
  float speed = 1.0f;   // multiplier on the action's neutral speed, in [0.2, 3] from the parser
};

enum class ConditionKind { After, While, When, Until };
const char* to_string(ConditionKind k);

// A start or end condition in words ("the light turns green"), kept as text until
// the planner evaluates it against the world.
struct Condition {
  ConditionKind kind = ConditionKind::After;
  std::string text;
  // What the parser could pin down, for the planner to test directly: the scene
  // object or agent the condition is about ("the light" → "crossing_light") and
  // the state value it names ("green"); empty when not found.
  std::string subject;
  std::string value;
};

enum class Structure { Sequence, ParallelJoin, ParallelIndependent, Select, RepeatWhile };
const char* to_string(Structure s);
std::optional<Structure> structure_from_string(std::string_view s);

// Body resources by JSON name: "legs", "left_arm", "right_arm", "either_arm", "voice".
std::optional<Resource> resource_from_string(std::string_view s);
// Names of the resources set in r, in the order above.
std::vector<std::string> resource_names(Resources r);

struct Par {
  std::string action;  // Actionary name: "walk", "look_at", …
  std::string agent;   // agent name; empty when not yet known
  std::vector<RoleBinding> objects;

  // Spatial parameters.
  std::optional<std::array<float, 3>> location;  // metres, world frame
  std::string direction;                         // "left", "forward", … or empty
  std::optional<float> distance_m;               // metres
  std::optional<float> angle_rad;                // radians, positive = left (CCW from above)

  // Temporal parameters.
  std::optional<float> duration_s;  // seconds
  std::vector<Condition> conditions;

  Manner manner;
  std::string purpose;
  std::string text;       // the instruction's words this PAR came from
  std::string mapping;    // how the verb reached the action ("lexicon", "wordnet:stroll")
  Structure structure = Structure::Sequence;
  std::vector<Par> subactions;
  int priority = 0;
  bool queued = false;  // "then …": wait for the agent's current tasks instead of interrupting
  bool instead = false; // "… instead": replaces the agent's current or last instruction

  // The first object in role r, or nullptr.
  const ObjectRef* object(Role r) const;
};

// Stored action from the Actionary.
struct UPar {
  std::string name;
  std::string parent;                // place in the action hierarchy
  std::vector<std::string> verbs;    // surface verbs ("pick up", "take", "grab")
  std::vector<Role> roles;           // roles the action takes
  std::vector<Role> required_roles;  // roles that must be filled
  Resources resources = kNoResource;
  std::string attention;             // behaviour it asks of GazeNet ("monitor", "reach", …)
  std::vector<std::string> applicability;  // conditions, by name ("theme_graspable")
  std::vector<std::pair<std::string, std::string>> preparatory;  // ⟨condition, action⟩
  std::string culmination;           // condition name that marks success
  std::vector<std::string> post_assertions;  // what becomes true afterwards ("holding_theme")
  std::string core;                  // core semantics: "motion", "force", "contact", "state_change", "perception", "communication"
  // Sub-actions (Actionary names) and their temporal structure; empty for primitives.
  std::vector<std::string> subactions;
  Structure structure = Structure::Sequence;

  bool takes(Role r) const;
};

// JSON with snake_case fields (see to_json in par.cpp): absent optionals are null.
void to_json(nlohmann::json& j, const Par& p);
void to_json(nlohmann::json& j, const Effort& e);
void to_json(nlohmann::json& j, const UPar& u);

}  // namespace vh::par
