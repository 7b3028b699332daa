#include "vh/motion/gesture.h"

#include <cctype>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "vh/data/embedded.h"
#include "vh/base/diagnostic.h"

namespace vh::motion {

namespace {

using nlohmann::json;

// Where the direct members (objects) or elements (arrays) of the JSON value
// starting at byte `open` begin, with their keys ("" for arrays). The text has
// already parsed, so the scan only tracks strings and nesting. nlohmann/json
// keeps no positions; this lets semantic errors name the offending value.
std::vector<std::pair<std::string, std::size_t>> children(std::string_view t, std::size_t open) {
  std::vector<std::pair<std::string, std::size_t>> out;
  if (open >= t.size() || (t[open] != '{' && t[open] != '[')) return out;
  const bool object = t[open] == '{';
  bool want_key = object, want_value = !object;
  std::string key;
  int depth = 0;
  for (std::size_t i = open + 1; i < t.size(); ++i) {
    const char c = t[i];
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    if (c == '"') {
      const std::size_t start = i;
      for (++i; i < t.size() && t[i] != '"'; ++i) {
        if (t[i] == '\\') ++i;
      }
      if (depth == 0 && want_key) {
        key.assign(t.substr(start + 1, i - start - 1));
        want_key = false;
      } else if (depth == 0 && want_value) {
        out.emplace_back(key, start);
        want_value = false;
      }
      continue;
    }
    if (depth == 0) {
      if (c == ',') {
        want_key = object;
        want_value = !object;
        continue;
      }
      if (c == ':') {
        want_value = true;
        continue;
      }
      if (c == '}' || c == ']') break;
      if (want_value) {
        out.emplace_back(key, i);
        want_value = false;
      }
    }
    if (c == '{' || c == '[') ++depth;
    if (c == '}' || c == ']') --depth;
  }
  return out;
}

std::size_t member_offset(std::string_view t, std::size_t object, std::string_view key) {
  for (const auto& [k, off] : children(t, object)) {
    if (k == key) return off;
  }
  return object;
}

struct Reporter {
  std::string_view text;
  const std::string& file;
  std::size_t offset = 0;

  [[noreturn]] void fail(const std::string& message) const { throw InputError(locate(file, text, offset), message); }
  // A reporter at the value of `key` in the object at this reporter's offset
  // (or at the object when the key is absent).
  Reporter at(std::string_view key) const { return Reporter{text, file, member_offset(text, offset, key)}; }
  // A reporter at element n of the array at this reporter's offset.
  Reporter element(std::size_t n) const {
    const auto c = children(text, offset);
    return Reporter{text, file, n < c.size() ? c[n].second : offset};
  }
};

float number(const json& obj, const char* key, float fallback, const Reporter& at_obj, const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end()) return fallback;
  const Reporter r = at_obj.at(key);
  if (!it->is_number()) r.fail(where + ": \"" + key + "\" must be a number");
  const double v = it->get<double>();
  if (!std::isfinite(v)) r.fail(where + ": \"" + key + "\" must be finite");
  return static_cast<float>(v);
}

bool boolean(const json& obj, const char* key, bool fallback, const Reporter& at_obj, const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end()) return fallback;
  const Reporter r = at_obj.at(key);
  if (!it->is_boolean()) r.fail(where + ": \"" + key + "\" must be true or false");
  return it->get<bool>();
}

GestureKey parse_key(const json& k, const Reporter& r, const std::string& where) {
  if (!k.is_object()) r.fail(where + ": expected an object {\"p\": [x, y, z], ...}");
  static const char* const known[] = {"p", "goal", "duration", "swivel", "frame", "at_target"};
  for (const auto& [key, value] : k.items()) {
    bool ok = false;
    for (const char* n : known) ok = ok || key == n;
    if (!ok) r.at(key).fail(where + ": unknown field \"" + key + "\"");
  }
  GestureKey g;
  g.at_target = boolean(k, "at_target", false, r, where);
  const auto p = k.find("p");
  if (p == k.end()) {
    if (!g.at_target) r.fail(where + ": expected \"p\": [x, y, z] (metres)");
  } else {
    const Reporter rp = r.at("p");
    if (!p->is_array() || p->size() != 3) rp.fail(where + ": \"p\" must be [x, y, z] (metres)");
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(*p)[i].is_number()) rp.element(i).fail(where + ": \"p\" must hold three numbers");
      const double v = (*p)[i].get<double>();
      if (!std::isfinite(v) || std::abs(v) > 2.0) rp.element(i).fail(where + ": \"p\" values must be within ±2 m");
      g.p[static_cast<int>(i)] = static_cast<float>(v);
    }
  }
  g.goal = boolean(k, "goal", true, r, where);
  g.duration = number(k, "duration", 0.0f, r, where);
  if (g.duration < 0.0f) r.at("duration").fail(where + ": \"duration\" must be >= 0 seconds");
  g.swivel = number(k, "swivel", kDefaultSwivel, r, where);
  const auto f = k.find("frame");
  if (f != k.end()) {
    if (*f == "shoulder") {
      g.frame = GestureFrame::Shoulder;
    } else if (*f == "target") {
      g.frame = GestureFrame::Target;
    } else {
      r.at("frame").fail(where + ": \"frame\" must be \"shoulder\" or \"target\"");
    }
  }
  return g;
}

}  // namespace

GestureLibrary GestureLibrary::parse(std::string_view text, const std::string& file) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    throw InputError(locate(file, text, at), std::string("malformed JSON: ") + e.what());
  }
  const Reporter top{text, file, text.find_first_not_of(" \t\r\n")};
  if (!doc.is_object()) top.fail("expected a JSON object with \"gestures\"");
  if (doc.value("format", std::string()) != "vhuman-gestures") {
    top.at("format").fail("expected \"format\": \"vhuman-gestures\"");
  }
  const auto list = doc.find("gestures");
  if (list == doc.end() || !list->is_array()) top.at("gestures").fail("expected \"gestures\": [ ... ]");
  const Reporter at_list = top.at("gestures");

  GestureLibrary lib;
  for (std::size_t gi = 0; gi < list->size(); ++gi) {
    const json& g = (*list)[gi];
    const Reporter r = at_list.element(gi);
    const std::string where0 = "gesture " + std::to_string(gi + 1);
    if (!g.is_object()) r.fail(where0 + ": expected an object");
    const auto name = g.find("name");
    if (name == g.end() || !name->is_string() || name->get<std::string>().empty()) {
      r.at("name").fail(where0 + ": expected \"name\": \"...\"");
    }
    Gesture out;
    out.name = name->get<std::string>();
    const std::string where = "gesture \"" + out.name + "\"";
    if (lib.find(out.name)) r.at("name").fail(where + " is defined twice");
    out.description = g.value("description", std::string());
    const std::string arm = g.value("arm", std::string("right"));
    if (arm == "right") {
      out.arm = Side::Right;
    } else if (arm == "left") {
      out.arm = Side::Left;
    } else if (arm == "both") {
      out.both_arms = true;
    } else {
      r.at("arm").fail(where + ": \"arm\" must be \"left\", \"right\" or \"both\"");
    }
    const auto keys = g.find("keypoints");
    const Reporter at_keys = r.at("keypoints");
    if (keys == g.end() || !keys->is_array() || keys->size() < 2) {
      at_keys.fail(where + ": expected \"keypoints\": [ at least two ]");
    }
    for (std::size_t ki = 0; ki < keys->size(); ++ki) {
      out.keys.push_back(parse_key((*keys)[ki], at_keys.element(ki), where + ", keypoint " + std::to_string(ki + 1)));
      const GestureKey& k = out.keys.back();
      out.needs_target = out.needs_target || k.at_target || k.frame == GestureFrame::Target;
    }
    if (!out.keys.front().goal || !out.keys.back().goal) {
      at_keys.fail(where + ": the first and last keypoints must be goals");
    }
    if (boolean(g, "needs_target", out.needs_target, r, where) != out.needs_target) {
      r.at("needs_target").fail(where + ": \"needs_target\" disagrees with its keypoints");
    }
    lib.gestures_.push_back(std::move(out));
  }
  return lib;
}

const GestureLibrary& GestureLibrary::builtin() {
  static const GestureLibrary lib = [] {
    const auto text = data::file("gestures.json");
    if (!text) throw std::logic_error("gestures.json is not embedded");
    return parse(*text, data::origin("gestures.json"));
  }();
  return lib;
}

const Gesture* GestureLibrary::find(std::string_view name) const {
  for (const Gesture& g : gestures_) {
    if (g.name == name) return &g;
  }
  return nullptr;
}

std::vector<std::string> GestureLibrary::names() const {
  std::vector<std::string> out;
  for (const Gesture& g : gestures_) out.push_back(g.name);
  return out;
}

glm::vec3 rest_wrist(const Skeleton& skeleton, Side side) {
  const ArmJoints j = arm_joints(side);
  const float reach = glm::length(skeleton.offset[index(j.elbow)]) + glm::length(skeleton.offset[index(j.wrist)]);
  const float out = side == Side::Left ? 1.0f : -1.0f;
  return 0.96f * reach * glm::normalize(glm::vec3(out * 0.05f, -1.0f, 0.14f));
}

ArmMotionDef gesture_motion(const Gesture& g, const Skeleton& skeleton, Side side, const par::Effort& effort,
                            std::optional<glm::vec3> target, std::optional<glm::vec3> start) {
  if (g.needs_target && !target) {
    throw std::invalid_argument("gesture \"" + g.name + "\" needs a target");
  }
  const float out = side == Side::Left ? 1.0f : -1.0f;
  const float scale = skeleton.height / kGestureReferenceHeight;
  // The target frame: +z toward the target, x outward, y as near up as possible.
  glm::vec3 tx(out, 0, 0), ty(0, 1, 0), tz(0, 0, 1);
  if (target && glm::length(*target) > 1e-4f) {
    tz = glm::normalize(*target);
    glm::vec3 side_dir = glm::cross(glm::vec3(0, 1, 0), tz) * out;
    if (glm::length(side_dir) < 1e-4f) side_dir = glm::vec3(out, 0, 0);
    tx = glm::normalize(side_dir);
    ty = glm::normalize(out > 0 ? glm::cross(tz, tx) : glm::cross(tx, tz));
  }
  ArmMotionDef def;
  def.side = side;
  def.effort = effort;
  for (const GestureKey& k : g.keys) {
    Keypoint kp;
    const glm::vec3 p = k.p * scale;
    if (k.at_target) {
      kp.position = *target + (k.frame == GestureFrame::Target ? p.x * tx + p.y * ty + p.z * tz
                                                               : glm::vec3(out * p.x, p.y, p.z));
    } else if (k.frame == GestureFrame::Target) {
      kp.position = p.x * tx + p.y * ty + p.z * tz;
    } else {
      kp.position = glm::vec3(out * p.x, p.y, p.z);
    }
    kp.goal = k.goal;
    kp.duration = k.duration;
    kp.swivel = k.swivel;
    def.keypoints.push_back(kp);
  }
  if (start) def.keypoints.front().position = *start;
  return def;
}

}  // namespace vh::motion
