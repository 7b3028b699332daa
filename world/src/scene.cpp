#include "vh/world/scene.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "json_locations.h"
#include "mesh.h"
#include "vh/world/nav_mesh.h"
#include "vh/data/embedded.h"
#include "vh/data/read_file.h"
#include "vh/base/line_index.h"

namespace vh::world {
namespace {

using nlohmann::json;

// Limits that catch typos (a size in millimetres, a swapped sign) long before
// they would break the navigation mesh or the renderer. See docs/scene-format.md.
constexpr double kMaxExtent = 1000.0;       // metres, one side of an object
constexpr double kMaxAngle = 360.0;         // degrees, either sign
constexpr double kMinHeight = 0.5;          // metres, exclusive
constexpr double kMaxHeight = 2.5;          // metres, exclusive
constexpr std::size_t kMaxShown = 40;       // bytes of a bad value quoted in a message
constexpr std::size_t kMaxName = 256;       // bytes of a scene, object or agent name
constexpr std::size_t kMaxSceneBytes = 16 * 1024 * 1024;  // a scene file, bytes
// Objects and agents in one scene (docs/reliability.md, "Limits"): every tick
// visits each object, and the crowd slows with the square of its agents (1000
// agents run at about real time, docs/performance.md).
constexpr std::size_t kMaxObjects = 10000;
constexpr std::size_t kMaxAgents = 1000;

// As JSON writes it, so a control character in a bad value stays visible.
std::string in_quotes(std::string_view s) { return json(std::string(s)).dump(); }

std::string quoted_list(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += i + 1 == words.size() ? " or " : ", ";
    out += in_quotes(words[i]);
  }
  return out;
}

// Optimal-string-alignment distance: Levenshtein plus adjacent transpositions,
// so "szie" is one edit from "size".
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// " (did you mean "color"?)" for the closest candidate within two edits (and
// less than half the word, so short words do not match everything), else "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string* best = nullptr;
  std::size_t best_distance = 0;
  for (const std::string& c : candidates) {
    std::size_t d = edit_distance(word, c);
    if (!best || d < best_distance) {
      best = &c;
      best_distance = d;
    }
  }
  if (!best || best_distance > 2 || 2 * best_distance >= std::max(word.size(), best->size()))
    return "";
  return " (did you mean " + in_quotes(*best) + "?)";
}

constexpr std::array<std::pair<const char*, ShapeKind>, 5> kShapes{{
    {"box", ShapeKind::Box},
    {"sphere", ShapeKind::Sphere},
    {"cylinder", ShapeKind::Cylinder},
    {"capsule", ShapeKind::Capsule},
    {"mesh", ShapeKind::Mesh},
}};

constexpr std::array<std::pair<const char*, ObjectFlag>, 5> kFlags{{
    {"static", kStatic},
    {"movable", kMovable},
    {"graspable", kGraspable},
    {"support", kSupport},
    {"container", kContainer},
}};

// CSS colour names with their sRGB bytes; stored converted to linear RGB.
struct NamedColor {
  const char* name;
  int r, g, b;
};
constexpr std::array<NamedColor, 26> kColors{{
    {"black", 0, 0, 0},         {"white", 255, 255, 255},   {"gray", 128, 128, 128},
    {"grey", 128, 128, 128},    {"lightgray", 211, 211, 211}, {"darkgray", 169, 169, 169},
    {"silver", 192, 192, 192},  {"red", 255, 0, 0},         {"maroon", 128, 0, 0},
    {"orange", 255, 165, 0},    {"gold", 255, 215, 0},      {"yellow", 255, 255, 0},
    {"olive", 128, 128, 0},     {"lime", 0, 255, 0},        {"green", 0, 128, 0},
    {"teal", 0, 128, 128},      {"cyan", 0, 255, 255},      {"blue", 0, 0, 255},
    {"navy", 0, 0, 128},        {"purple", 128, 0, 128},    {"magenta", 255, 0, 255},
    {"pink", 255, 192, 203},    {"brown", 165, 42, 42},     {"tan", 210, 180, 140},
    {"beige", 245, 245, 220},   {"ivory", 255, 255, 240},
}};

float srgb_to_linear(int byte) {
  double c = byte / 255.0;
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

template <typename Table>
std::vector<std::string> names_of(const Table& table) {
  std::vector<std::string> out;
  for (const auto& entry : table) {
    if constexpr (requires { entry.first; })
      out.emplace_back(entry.first);
    else
      out.emplace_back(entry.name);
  }
  return out;
}

float radians(double degrees) { return static_cast<float>(degrees * std::numbers::pi / 180.0); }

// A JSON value and where it is in the file.
struct Node {
  const json* value;
  const JsonLocation* where;
};

// Each returns nullptr when v is acceptable, else what was expected.
using Check = const char* (*)(double v);
const char* any_coordinate(double v) {
  return std::abs(v) <= kMaxCoordinate ? nullptr : "a number between -10000 and 10000 (metres)";
}
const char* positive_extent(double v) {
  if (!(v > 0.0)) return "a positive number";
  return v <= kMaxExtent ? nullptr : "a positive number of at most 1000 (metres)";
}
const char* unit_interval(double v) {
  return v >= 0.0 && v <= 1.0 ? nullptr : "a number in [0, 1]";
}
const char* effort_factor(double v) {
  return v >= -1.0 && v <= 1.0 ? nullptr : "a number in [-1, 1]";
}
const char* angle_degrees(double v) {
  return std::abs(v) <= kMaxAngle ? nullptr : "an angle between -360 and 360 (degrees)";
}
const char* agent_height(double v) {
  return v > kMinHeight && v < kMaxHeight ? nullptr
                                          : "a height in metres strictly between 0.5 and 2.5";
}

class SceneReader;

// The members of one JSON object, checked against the keys its owner allows.
class Fields {
 public:
  Fields(const SceneReader& reader, Node node, std::string owner, std::vector<std::string> allowed);

  std::optional<Node> get(std::string_view key) const;
  // Throws, at the object's '{', when the key is absent.
  Node require(std::string_view key) const;
  const std::string& owner() const { return owner_; }

 private:
  const SceneReader& reader_;
  Node node_;
  std::string owner_;
};

class SceneReader {
 public:
  SceneReader(std::string_view text, const std::string& file) : text_(text), file_(file), lines_(text) {}

  SceneDesc read() {
    json doc;
    JsonLocation where;
    parse_located_json(text_, file_, doc, where);
    Node root{&doc, &where};
    expect_object(root, "the scene file");
    Fields top(*this, root, "the scene", {"name", "objects", "agents"});

    SceneDesc scene;
    scene.file = file_;
    scene.name = std::filesystem::path(file_).stem().string();
    if (auto n = top.get("name")) scene.name = name_text(*n, "\"name\"");
    if (auto objects = top.get("objects")) {
      expect_array(*objects, "\"objects\"");
      if (objects->where->elements.size() > kMaxObjects)
        fail(element(*objects, kMaxObjects), "object " + std::to_string(kMaxObjects + 1) + " of " +
                                                 std::to_string(objects->where->elements.size()) +
                                                 "; expected at most " + std::to_string(kMaxObjects) +
                                                 " objects in a scene");
      for (std::size_t i = 0; i < objects->where->elements.size(); ++i)
        scene.objects.push_back(object(element(*objects, i), "\"objects\"[" + std::to_string(i) + "]"));
    }
    if (auto agents = top.get("agents")) {
      expect_array(*agents, "\"agents\"");
      if (agents->where->elements.size() > kMaxAgents)
        fail(element(*agents, kMaxAgents), "agent " + std::to_string(kMaxAgents + 1) + " of " +
                                               std::to_string(agents->where->elements.size()) +
                                               "; expected at most " + std::to_string(kMaxAgents) +
                                               " agents in a scene");
      for (std::size_t i = 0; i < agents->where->elements.size(); ++i)
        scene.agents.push_back(agent(element(*agents, i), "\"agents\"[" + std::to_string(i) + "]"));
    }
    return scene;
  }

  SourceLoc at(std::size_t offset) const { return lines_.locate(file_, offset); }
  SourceLoc at(Node n) const { return at(n.where->offset); }

  [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
    throw InputError(at(offset), message);
  }
  [[noreturn]] void fail(Node n, const std::string& message) const { fail(n.where->offset, message); }

  // "expected <what> for <label>, got <the value as written>".
  [[noreturn]] void expected(Node n, std::string_view what, std::string_view label) const {
    fail(n, "expected " + std::string(what) + " for " + std::string(label) + ", got " + shown(n));
  }

 private:
  std::string shown(Node n) const {
    if (n.value->is_object()) return "an object";
    if (n.value->is_array()) return "an array";
    std::string_view raw = text_.substr(n.where->offset, n.where->end - n.where->offset);
    if (raw.size() <= kMaxShown) return std::string(raw);
    // Cut before a UTF-8 continuation byte, never inside a character.
    std::size_t cut = kMaxShown;
    while (cut > 0 && (static_cast<unsigned char>(raw[cut]) & 0xC0) == 0x80) --cut;
    return std::string(raw.substr(0, cut)) + "...";
  }

  static Node element(Node array, std::size_t i) {
    return Node{&(*array.value)[i], &array.where->elements[i]};
  }

  void expect_object(Node n, std::string_view label) const {
    if (!n.value->is_object()) expected(n, "an object", label);
  }
  void expect_array(Node n, std::string_view label) const {
    if (!n.value->is_array()) expected(n, "an array", label);
  }

  std::string text(Node n, std::string_view label) const {
    if (!n.value->is_string()) expected(n, "a string", label);
    return n.value->get<std::string>();
  }

  // A name is printed and typed: short.
  std::string name_text(Node n, std::string_view label) const {
    std::string s = text(n, label);
    if (s.size() > kMaxName)
      expected(n, "a name of at most " + std::to_string(kMaxName) + " bytes", label);
    return s;
  }

  std::string word(Node n, std::string_view label) const {
    std::string s = text(n, label);
    if (s.empty()) expected(n, "a non-empty string", label);
    return s;
  }

  // Names are what instructions type ("ava, walk to the red_cup").
  std::string identifier(Node n, std::string_view label) const {
    std::string s = name_text(n, label);
    bool ok = !s.empty() && std::isalpha(static_cast<unsigned char>(s[0])) &&
              std::all_of(s.begin(), s.end(), [](char c) {
                return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
              });
    if (!ok) expected(n, "a name of letters, digits and '_' that starts with a letter", label);
    return s;
  }

  std::vector<std::string> words(Node n, std::string_view label) const {
    expect_array(n, label);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n.where->elements.size(); ++i)
      out.push_back(word(element(n, i), std::string(label) + "[" + std::to_string(i) + "]"));
    return out;
  }

  double number(Node n, std::string_view label, Check check) const {
    if (!n.value->is_number()) expected(n, "a number", label);
    // Always finite: parse_located_json refuses numbers that overflow (1e999).
    double v = n.value->get<double>();
    if (const char* what = check(v)) expected(n, what, label);
    return v;
  }

  glm::vec3 vec3(Node n, std::string_view label, Check check) const {
    if (!n.value->is_array()) expected(n, "an array of 3 numbers [x, y, z]", label);
    if (n.where->elements.size() != 3)
      fail(n, "expected 3 numbers [x, y, z] for " + std::string(label) + ", got " +
                  std::to_string(n.where->elements.size()));
    glm::vec3 out;
    for (int i = 0; i < 3; ++i)
      out[i] = static_cast<float>(number(element(n, static_cast<std::size_t>(i)),
                                         std::string(label) + "[" + std::to_string(i) + "]", check));
    return out;
  }

  glm::vec3 color(Node n, std::string_view label) const {
    if (n.value->is_string()) {
      std::string name = n.value->get<std::string>();
      for (const NamedColor& c : kColors)
        if (name == c.name) return {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)};
      std::string hint = did_you_mean(name, names_of(kColors));
      fail(n, "unknown colour " + in_quotes(name) + " for " + std::string(label) +
                  (hint.empty() ? "; expected [r, g, b] in [0, 1] or one of " + quoted_list(names_of(kColors))
                                : hint));
    }
    if (!n.value->is_array()) expected(n, "[r, g, b] in [0, 1] or a colour name", label);
    return vec3(n, label, unit_interval);
  }

  // Checks names across objects and agents: instructions refer to both alike.
  void claim_name(const std::string& name, Node n) {
    auto [it, added] = names_.try_emplace(name, n.where->offset);
    if (!added)
      fail(n, "duplicate name " + in_quotes(name) + " (already used at " + at(it->second).str() +
                  "); expected a unique name for each object and agent");
  }

  std::string owner_label(Node n, std::string_view kind, const std::string& fallback) const {
    if (n.value->is_object()) {
      auto it = n.value->find("name");
      if (it != n.value->end() && it->is_string()) return std::string(kind) + " " + in_quotes(it->get<std::string>());
    }
    return fallback;
  }

  Shape shape(const Fields& f) const {
    Node kind_node = f.require("shape");
    std::string kind = text(kind_node, "\"shape\"");
    auto it = std::find_if(kShapes.begin(), kShapes.end(), [&](const auto& s) { return kind == s.first; });
    if (it == kShapes.end())
      fail(kind_node, "unknown shape " + in_quotes(kind) + did_you_mean(kind, names_of(kShapes)) +
                          "; expected " + quoted_list(names_of(kShapes)));
    Shape s;
    s.kind = it->second;

    Node size = f.require("size");
    if (s.kind == ShapeKind::Sphere && size.value->is_number()) {
      s.size = glm::vec3(static_cast<float>(number(size, "\"size\"", positive_extent)));
    } else {
      if (!size.value->is_array())
        expected(size,
                 s.kind == ShapeKind::Sphere ? "a diameter or an array of 3 numbers [x, y, z]"
                                             : "an array of 3 numbers [x, y, z]",
                 "\"size\"");
      s.size = vec3(size, "\"size\"", positive_extent);
    }
    check_proportions(s, size);

    std::optional<Node> mesh = f.get("mesh");
    if (s.kind == ShapeKind::Mesh) {
      Node m = f.require("mesh");
      std::string given = word(m, "\"mesh\"");
      std::filesystem::path path(given);
      // Held inside the scene file's folder: a scene may come from someone
      // else (a story's `scene FILE`, a --data folder), and an OBJ's lines are
      // quoted in error messages, so it may not name any file on the machine.
      const bool leaves = path.is_absolute() ||
                          std::any_of(path.begin(), path.end(), [](const auto& part) { return part == ".."; });
      const bool control = std::any_of(given.begin(), given.end(),
                                       [](char c) { return static_cast<unsigned char>(c) < 0x20; });
      if (leaves || control)
        expected(m, "an OBJ file path relative to the scene file's folder, without '..' or control characters",
                 "\"mesh\"");
      path = std::filesystem::path(file_).parent_path() / path;
      s.mesh = path.lexically_normal().string();
      try {
        tessellate(s);
      } catch (const InputError& e) {
        // Reported at the scene's "mesh" value; a bad line of the OBJ is named too.
        const std::string inside = e.loc().line > 0 ? e.loc().str() + ": " : std::string();
        fail(m, "cannot use mesh " + in_quotes(given) + ": " + inside + e.message() +
                    "; expected a readable OBJ file with triangles (relative to the scene file's folder)");
      }
    } else if (mesh) {
      fail(mesh->where->key_offset, "unexpected key \"mesh\" in " + f.owner() + ": shape is " +
                                        in_quotes(kind) + "; only shape \"mesh\" takes an OBJ file");
    }
    return s;
  }

  // The header's size conventions: a sphere is round, a cylinder or capsule has
  // a circular cross-section (x = z), and a capsule is at least as tall as wide.
  void check_proportions(const Shape& s, Node size) const {
    if (!size.value->is_array()) return;
    auto at_axis = [&](std::size_t i) { return element(size, i); };
    if (s.kind == ShapeKind::Sphere) {
      for (std::size_t i = 1; i < 3; ++i)
        if (s.size[static_cast<int>(i)] != s.size.x)
          expected(at_axis(i), "the same diameter as \"size\"[0] for a sphere",
                   "\"size\"[" + std::to_string(i) + "]");
    } else if (s.kind == ShapeKind::Cylinder || s.kind == ShapeKind::Capsule) {
      if (s.size.z != s.size.x)
        expected(at_axis(2), "the diameter \"size\"[0] again (x = z for a round cross-section)",
                 "\"size\"[2]");
      if (s.kind == ShapeKind::Capsule && s.size.y < s.size.x)
        expected(at_axis(1), "a capsule height of at least its diameter \"size\"[0]", "\"size\"[1]");
    }
  }

  std::uint32_t flags(Node n) const {
    expect_array(n, "\"flags\"");
    std::uint32_t out = 0;
    std::vector<std::pair<std::string, std::size_t>> seen;
    for (std::size_t i = 0; i < n.where->elements.size(); ++i) {
      Node e = element(n, i);
      std::string label = "\"flags\"[" + std::to_string(i) + "]";
      std::string name = text(e, label);
      auto it = std::find_if(kFlags.begin(), kFlags.end(), [&](const auto& f) { return name == f.first; });
      if (it == kFlags.end())
        fail(e, "unknown flag " + in_quotes(name) + " for " + label + did_you_mean(name, names_of(kFlags)) +
                    "; expected " + quoted_list(names_of(kFlags)));
      if (out & it->second) fail(e, "duplicate flag " + in_quotes(name) + "; expected each flag once");
      bool is_static = it->second == kStatic;
      bool moves = it->second == kMovable || it->second == kGraspable;
      if ((is_static && (out & (kMovable | kGraspable))) || (moves && (out & kStatic)))
        fail(e, "flag " + in_quotes(name) + " contradicts another flag of this object: a \"static\" "
                "object never moves, so it cannot also be \"movable\" or \"graspable\"");
      out |= it->second;
    }
    // Whatever a hand picks up moves with it.
    if (out & kGraspable) out |= kMovable;
    return out;
  }

  std::vector<Site> sites(Node n) const {
    expect_object(n, "\"sites\"");
    std::vector<Site> out;
    for (std::size_t i = 0; i < n.where->members.size(); ++i) {
      const auto& [name, where] = n.where->members[i];
      if (name.empty()) fail(where.key_offset, "expected a non-empty site name in \"sites\"");
      if (name == "centre" || name == "center")
        fail(where.key_offset, "site name " + in_quotes(name) +
                                   " is reserved (the centre of the object's bounds); expected another name");
      Node v{&n.value->at(name), &where};
      out.push_back(Site{name, vec3(v, "\"sites\"." + in_quotes(name), any_coordinate)});
    }
    return out;
  }

  ObjectState state(Node n) const {
    expect_object(n, "\"state\"");
    Fields f(*this, n, "\"state\"", {"name", "values", "value"});
    ObjectState s;
    s.name = identifier(f.require("name"), "\"state\".\"name\"");
    Node values = f.require("values");
    s.values = words(values, "\"state\".\"values\"");
    if (s.values.empty()) expected(values, "a non-empty array of state values", "\"state\".\"values\"");
    for (std::size_t i = 1; i < s.values.size(); ++i)
      if (std::find(s.values.begin(), s.values.begin() + static_cast<std::ptrdiff_t>(i), s.values[i]) !=
          s.values.begin() + static_cast<std::ptrdiff_t>(i))
        fail(element(values, i), "duplicate state value " + in_quotes(s.values[i]) + "; expected each value once");
    s.value = s.values.front();
    if (auto v = f.get("value")) {
      s.value = text(*v, "\"state\".\"value\"");
      if (std::find(s.values.begin(), s.values.end(), s.value) == s.values.end())
        expected(*v, "one of " + quoted_list(s.values), "\"state\".\"value\"");
    }
    return s;
  }

  ObjectDesc object(Node n, const std::string& fallback) {
    expect_object(n, fallback);
    Fields f(*this, n, owner_label(n, "object", fallback),
             {"name", "category", "synonyms", "adjectives", "shape", "size", "mesh", "position", "yaw",
              "flags", "sites", "state", "color"});
    ObjectDesc d;
    d.loc = at(n);
    Node name = f.require("name");
    d.name = identifier(name, "\"name\"");
    claim_name(d.name, name);
    d.category = d.name;
    if (auto c = f.get("category")) d.category = word(*c, "\"category\"");
    if (auto s = f.get("synonyms")) d.synonyms = words(*s, "\"synonyms\"");
    if (auto a = f.get("adjectives")) d.adjectives = words(*a, "\"adjectives\"");
    d.shape = shape(f);
    d.position = vec3(f.require("position"), "\"position\"", any_coordinate);
    if (auto y = f.get("yaw")) d.yaw = radians(number(*y, "\"yaw\"", angle_degrees));
    if (auto fl = f.get("flags")) d.flags = flags(*fl);
    if (auto s = f.get("sites")) d.sites = sites(*s);
    if (auto s = f.get("state")) d.state = state(*s);
    if (auto c = f.get("color")) d.color = color(*c, "\"color\"");
    return d;
  }

  par::Effort effort(Node n) const {
    expect_object(n, "\"effort\"");
    Fields f(*this, n, "\"effort\"", {"space", "weight", "time", "flow"});
    par::Effort e;
    auto factor = [&](const char* key, float& out) {
      if (auto v = f.get(key)) out = static_cast<float>(number(*v, "\"effort\"." + in_quotes(key), effort_factor));
    };
    factor("space", e.space);
    factor("weight", e.weight);
    factor("time", e.time);
    factor("flow", e.flow);
    return e;
  }

  std::map<std::string, AgentParam> params(Node n) const {
    expect_object(n, "\"params\"");
    std::map<std::string, AgentParam> out;
    for (const auto& [name, where] : n.where->members) {
      if (name.empty()) fail(where.key_offset, "expected a non-empty parameter name in \"params\"");
      Node v{&n.value->at(name), &where};
      double value = number(v, "\"params\"." + in_quotes(name), [](double) -> const char* { return nullptr; });
      out[name] = AgentParam{value, at(v), at(where.key_offset)};
    }
    return out;
  }

  AgentDesc agent(Node n, const std::string& fallback) {
    expect_object(n, fallback);
    Fields f(*this, n, owner_label(n, "agent", fallback),
             {"name", "position", "heading", "height", "effort", "color", "params"});
    AgentDesc a;
    a.loc = at(n);
    Node name = f.require("name");
    a.name = identifier(name, "\"name\"");
    claim_name(a.name, name);
    a.position = vec3(f.require("position"), "\"position\"", any_coordinate);
    if (auto h = f.get("heading")) a.heading = radians(number(*h, "\"heading\"", angle_degrees));
    if (auto h = f.get("height")) a.height = static_cast<float>(number(*h, "\"height\"", agent_height));
    if (auto e = f.get("effort")) a.effort = effort(*e);
    if (auto c = f.get("color")) a.color = color(*c, "\"color\"");
    if (auto p = f.get("params")) a.params = params(*p);
    return a;
  }

  std::string_view text_;
  const std::string& file_;
  LineIndex lines_;
  std::unordered_map<std::string, std::size_t> names_;  // name → offset of its value
};

Fields::Fields(const SceneReader& reader, Node node, std::string owner, std::vector<std::string> allowed)
    : reader_(reader), node_(node), owner_(std::move(owner)) {
  for (const auto& [key, where] : node.where->members) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string hint = did_you_mean(key, allowed);
    reader.fail(where.key_offset, "unknown key " + in_quotes(key) + " in " + owner_ +
                                      (hint.empty() ? "; expected one of " + quoted_list(allowed) : hint));
  }
}

std::optional<Node> Fields::get(std::string_view key) const {
  const JsonLocation* where = node_.where->member(key);
  if (!where) return std::nullopt;
  return Node{&node_.value->at(std::string(key)), where};
}

Node Fields::require(std::string_view key) const {
  if (auto n = get(key)) return *n;
  reader_.fail(node_, "missing required key " + in_quotes(key) + " in " + owner_);
}

}  // namespace

const char* to_string(ShapeKind k) {
  for (const auto& [name, kind] : kShapes)
    if (kind == k) return name;
  return "unknown";
}

SceneDesc parse_scene(std::string_view json_text, const std::string& filename) {
  if (json_text.size() > kMaxSceneBytes)
    throw InputError(SourceLoc{filename}, "the file is larger than 16 MiB; expected a scene file of at most 16 MiB");
  SceneDesc scene = SceneReader(json_text, filename).read();
  check_nav_grid(scene);
  return scene;
}

SceneDesc load_scene_file(const std::string& path) {
  const data::FileBytes f = data::read_regular_file(path, kMaxSceneBytes);
  switch (f.problem) {
    case data::FileProblem::None: break;
    case data::FileProblem::CannotOpen:
      throw InputError(SourceLoc{path}, "cannot open the scene file; expected a readable JSON file");
    case data::FileProblem::NotRegular:
      throw InputError(SourceLoc{path}, "not a regular file (a folder, a device or a pipe); expected a scene file: "
                                        "a regular JSON file");
    case data::FileProblem::TooLarge:
      throw InputError(SourceLoc{path}, "the file is larger than 16 MiB; expected a scene file of at most 16 MiB");
    case data::FileProblem::CannotRead:
      throw InputError(SourceLoc{path}, "cannot read the scene file; expected a readable JSON file");
  }
  return parse_scene(f.bytes, path);
}

SceneDesc default_scene() {
  static const SceneDesc scene = [] {
    std::optional<std::string_view> text = data::file("default_scene.json");
    if (!text) throw std::logic_error("default_scene.json is not embedded in this build");
    // A `--data` replacement is named by its path, so its errors point into it.
    const std::string origin = data::origin("default_scene.json");
    return parse_scene(*text, origin == "default_scene.json" ? "<default>" : origin);
  }();
  return scene;
}

}  // namespace vh::world
