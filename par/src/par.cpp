#include "vh/par/par.h"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace vh::par {
namespace {

constexpr Role kRoles[] = {Role::Theme,  Role::Destination, Role::Source,
                           Role::Instrument, Role::Path,    Role::Recipient};
constexpr Structure kStructures[] = {Structure::Sequence, Structure::ParallelJoin,
                                     Structure::ParallelIndependent, Structure::Select,
                                     Structure::RepeatWhile};
struct ResourceName {
  Resource r;
  const char* name;
};
constexpr ResourceName kResourceNames[] = {{kLegs, "legs"},
                                           {kLeftArm, "left_arm"},
                                           {kRightArm, "right_arm"},
                                           {kEitherArm, "either_arm"},
                                           {kVoice, "voice"}};

template <typename T>
nlohmann::json optional_json(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

const char* to_string(Role r) {
  switch (r) {
    case Role::Theme: return "theme";
    case Role::Destination: return "destination";
    case Role::Source: return "source";
    case Role::Instrument: return "instrument";
    case Role::Path: return "path";
    case Role::Recipient: return "recipient";
  }
  return "theme";
}

std::optional<Role> role_from_string(std::string_view s) {
  for (Role r : kRoles)
    if (s == to_string(r)) return r;
  return std::nullopt;
}

const char* to_string(ConditionKind k) {
  switch (k) {
    case ConditionKind::After: return "after";
    case ConditionKind::While: return "while";
    case ConditionKind::When: return "when";
    case ConditionKind::Until: return "until";
  }
  return "after";
}

const char* to_string(Structure s) {
  switch (s) {
    case Structure::Sequence: return "sequence";
    case Structure::ParallelJoin: return "parallel_join";
    case Structure::ParallelIndependent: return "parallel_independent";
    case Structure::Select: return "select";
    case Structure::RepeatWhile: return "repeat_while";
  }
  return "sequence";
}

std::optional<Structure> structure_from_string(std::string_view s) {
  for (Structure st : kStructures)
    if (s == to_string(st)) return st;
  return std::nullopt;
}

std::optional<Resource> resource_from_string(std::string_view s) {
  for (const ResourceName& rn : kResourceNames)
    if (s == rn.name) return rn.r;
  return std::nullopt;
}

std::vector<std::string> resource_names(Resources r) {
  std::vector<std::string> out;
  for (const ResourceName& rn : kResourceNames)
    if (r & rn.r) out.emplace_back(rn.name);
  return out;
}

const ObjectRef* Par::object(Role r) const {
  for (const RoleBinding& b : objects)
    if (b.role == r) return &b.object;
  return nullptr;
}

bool UPar::takes(Role r) const { return std::find(roles.begin(), roles.end(), r) != roles.end(); }

void to_json(nlohmann::json& j, const Effort& e) {
  j = nlohmann::json{{"space", e.space}, {"weight", e.weight}, {"time", e.time}, {"flow", e.flow}};
}

void to_json(nlohmann::json& j, const Par& p) {
  nlohmann::json objects = nlohmann::json::array();
  for (const RoleBinding& b : p.objects) {
    objects.push_back({{"role", to_string(b.role)},
                       {"text", b.object.text},
                       {"category", b.object.category},
                       {"adjectives", b.object.adjectives},
                       {"resolved", b.object.resolved},
                       {"relation", b.object.relation}});
  }
  nlohmann::json conditions = nlohmann::json::array();
  for (const Condition& c : p.conditions)
    conditions.push_back({{"kind", to_string(c.kind)}, {"text", c.text}, {"subject", c.subject}, {"value", c.value}});
  nlohmann::json subactions = nlohmann::json::array();
  for (const Par& s : p.subactions) subactions.push_back(s);
  j = nlohmann::json{
      {"action", p.action},
      {"agent", p.agent},
      {"objects", std::move(objects)},
      {"location", optional_json(p.location)},
      {"direction", p.direction},
      {"distance_m", optional_json(p.distance_m)},
      {"angle_rad", optional_json(p.angle_rad)},
      {"duration_s", optional_json(p.duration_s)},
      {"conditions", std::move(conditions)},
      {"manner", {{"words", p.manner.words}, {"effort", p.manner.effort}, {"speed", p.manner.speed}}},
      {"purpose", p.purpose},
      {"text", p.text},
      {"mapping", p.mapping},
      {"structure", to_string(p.structure)},
      {"subactions", std::move(subactions)},
      {"priority", p.priority},
      {"queued", p.queued},
      {"instead", p.instead},
  };
}

void to_json(nlohmann::json& j, const UPar& u) {
  nlohmann::json roles = nlohmann::json::array();
  for (Role r : u.roles) roles.push_back(to_string(r));
  nlohmann::json required = nlohmann::json::array();
  for (Role r : u.required_roles) required.push_back(to_string(r));
  nlohmann::json prep = nlohmann::json::array();
  for (const auto& [cond, action] : u.preparatory) prep.push_back({{"condition", cond}, {"action", action}});
  j = nlohmann::json{{"name", u.name},
                     {"parent", u.parent},
                     {"verbs", u.verbs},
                     {"roles", std::move(roles)},
                     {"required_roles", std::move(required)},
                     {"resources", resource_names(u.resources)},
                     {"attention", u.attention},
                     {"applicability", u.applicability},
                     {"preparatory", std::move(prep)},
                     {"culmination", u.culmination},
                     {"post_assertions", u.post_assertions},
                     {"core", u.core},
                     {"subactions", u.subactions},
                     {"structure", to_string(u.structure)}};
}

}  // namespace vh::par
