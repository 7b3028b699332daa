#pragma once
// The scene description: what a scene file (docs/scene-format.md) holds once
// loaded and validated. Units: metres and radians; Y up; heading 0 faces +Z.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/base/diagnostic.h"
#include "vh/par/effort.h"

namespace vh::world {

// How far from the origin any point of a scene may be, metres, on each axis: a
// scene's positions and sites, and every point a story moves an object to or
// puts its camera at. Far below where float positions lose centimetres (about
// 130 km) and where Embree refuses a ray (about 1.8e18).
constexpr double kMaxCoordinate = 10000.0;

enum class ShapeKind { Box, Sphere, Cylinder, Capsule, Mesh };
const char* to_string(ShapeKind k);

// size is the object's full extent in its own frame, metres:
//   box: x, y, z; sphere: diameter (x = y = z); cylinder and capsule: x = z =
//   diameter, y = height (the capsule's height includes its caps); mesh: the
//   OBJ is scaled to fit this box.
struct Shape {
  ShapeKind kind = ShapeKind::Box;
  glm::vec3 size{1.0f};
  std::string mesh;  // OBJ file path, for ShapeKind::Mesh
};

enum ObjectFlag : std::uint32_t {
  kStatic = 1 << 0,     // part of the navigation mesh; never moves
  kMovable = 1 << 1,    // scripts or agents may move it
  kGraspable = 1 << 2,  // a hand can pick it up
  kSupport = 1 << 3,    // things can be put on its top surface
  kContainer = 1 << 4,  // things can be put in it
};

// A named point in the object's frame (metres, relative to its base centre).
struct Site {
  std::string name;  // "grasp", "top", …
  glm::vec3 offset{0.0f};
};

// A discrete state: a lamp's power {off, on}, a crossing light {green, yellow, red}.
struct ObjectState {
  std::string name;
  std::vector<std::string> values;
  std::string value;  // one of values
};

struct ObjectDesc {
  std::string name;  // unique in the scene
  std::string category;
  std::vector<std::string> synonyms;
  std::vector<std::string> adjectives;  // colour, size, material: "red", "small", "wooden"
  Shape shape;
  glm::vec3 position{0.0f};  // base centre (bottom of the bounding box), world frame
  float yaw = 0.0f;          // radians about +Y
  std::uint32_t flags = kStatic;
  std::vector<Site> sites;
  std::optional<ObjectState> state;
  glm::vec3 color{0.7f};  // linear RGB in [0, 1]
  SourceLoc loc;          // where it was declared
};

// A number the scene sets for an agent by name (attention, gait, …); the module
// that owns the parameter validates the name and value.
struct AgentParam {
  double value = 0.0;
  SourceLoc loc;       // where the value is (for "out of range")
  SourceLoc name_loc;  // where its name is (for "unknown parameter")
};

struct AgentDesc {
  std::string name;
  glm::vec3 position{0.0f};  // on the floor
  float heading = 0.0f;      // radians about +Y; 0 faces +Z
  float height = 1.75f;      // metres
  par::Effort effort;        // default Effort (personality)
  glm::vec3 color{0.3f, 0.4f, 0.7f};
  std::map<std::string, AgentParam> params;
  SourceLoc loc;
};

struct SceneDesc {
  std::string name;
  std::string file;  // where it came from ("<default>" for the embedded one)
  std::vector<ObjectDesc> objects;
  std::vector<AgentDesc> agents;
};

// Parses and validates a scene. Throws InputError at the first problem, naming
// file:line:column and what was expected. OBJ mesh paths are relative to the
// scene file's folder. Limits: a scene file of at most 16 MiB (load_scene_file
// reads no further), names of at most 256 bytes.
SceneDesc parse_scene(std::string_view json_text, const std::string& filename);
SceneDesc load_scene_file(const std::string& path);
// The embedded data/default_scene.json.
SceneDesc default_scene();

}  // namespace vh::world
