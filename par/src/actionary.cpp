#include "vh/par/actionary.h"

#include <nlohmann/json.hpp>

#include "vh/data/embedded.h"
#include "vh/base/diagnostic.h"

namespace vh::par {
namespace {

using nlohmann::json;

// Places errors found after parsing: the byte offset of the index-th "name" key,
// which by the format's rule belongs to the index-th action.
std::size_t action_offset(std::string_view text, std::size_t index) {
  std::size_t pos = 0;
  for (std::size_t i = 0;; ++i) {
    const std::size_t found = text.find("\"name\"", pos);
    if (found == std::string_view::npos) return 0;
    if (i == index) return found;
    pos = found + 1;
  }
}

class Loader {
 public:
  Loader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  [[noreturn]] void fail(std::size_t offset, const std::string& msg) const {
    throw InputError(locate(file_, text_, offset), msg);
  }
  [[noreturn]] void fail_action(std::size_t index, const std::string& msg) const {
    fail(action_offset(text_, index), msg);
  }

  std::string string_field(const json& a, std::size_t i, const char* key, bool required) const {
    auto it = a.find(key);
    if (it == a.end()) {
      if (required) fail_action(i, std::string("action is missing \"") + key + "\" (expected a string)");
      return {};
    }
    if (!it->is_string()) fail_action(i, std::string("\"") + key + "\" must be a string");
    return it->get<std::string>();
  }

  std::vector<std::string> strings_field(const json& a, std::size_t i, const char* key) const {
    std::vector<std::string> out;
    auto it = a.find(key);
    if (it == a.end()) return out;
    if (!it->is_array()) fail_action(i, std::string("\"") + key + "\" must be an array of strings");
    for (const json& v : *it) {
      if (!v.is_string()) fail_action(i, std::string("\"") + key + "\" must be an array of strings");
      out.push_back(v.get<std::string>());
    }
    return out;
  }

  std::vector<Role> roles_field(const json& a, std::size_t i, const char* key) const {
    std::vector<Role> out;
    for (const std::string& s : strings_field(a, i, key)) {
      auto r = role_from_string(s);
      if (!r)
        fail_action(i, "unknown role \"" + s +
                           "\" (expected theme, destination, source, instrument, path or recipient)");
      out.push_back(*r);
    }
    return out;
  }

  UPar action(const json& a, std::size_t i) const {
    if (!a.is_object()) fail_action(i, "each action must be a JSON object");
    UPar u;
    u.name = string_field(a, i, "name", true);
    if (u.name.empty()) fail_action(i, "action name must not be empty");
    u.parent = string_field(a, i, "parent", false);
    u.verbs = strings_field(a, i, "verbs");
    for (const std::string& v : u.verbs) {
      if (v.empty() || v.front() == ' ' || v.back() == ' ' || v.find("  ") != std::string::npos)
        fail_action(i, "verb \"" + v + "\" must be words separated by single spaces");
      for (char c : v)
        if (c >= 'A' && c <= 'Z') fail_action(i, "verb \"" + v + "\" must be lower case");
    }
    u.roles = roles_field(a, i, "roles");
    u.required_roles = roles_field(a, i, "required_roles");
    for (Role r : u.required_roles)
      if (!u.takes(r))
        fail_action(i, std::string("required role \"") + to_string(r) + "\" is not among the action's roles");
    for (const std::string& s : strings_field(a, i, "resources")) {
      auto r = resource_from_string(s);
      if (!r) fail_action(i, "unknown resource \"" + s + "\" (expected legs, left_arm, right_arm, either_arm or voice)");
      u.resources |= *r;
    }
    u.attention = string_field(a, i, "attention", false);
    u.applicability = strings_field(a, i, "applicability");
    if (auto it = a.find("preparatory"); it != a.end()) {
      if (!it->is_array()) fail_action(i, "\"preparatory\" must be an array of {condition, action}");
      for (const json& p : *it) {
        if (!p.is_object() || !p.contains("condition") || !p.contains("action") ||
            !p["condition"].is_string() || !p["action"].is_string())
          fail_action(i, "each preparatory entry must be {\"condition\": string, \"action\": string}");
        u.preparatory.emplace_back(p["condition"].get<std::string>(), p["action"].get<std::string>());
      }
    }
    u.culmination = string_field(a, i, "culmination", false);
    u.post_assertions = strings_field(a, i, "post_assertions");
    u.core = string_field(a, i, "core", false);
    u.subactions = strings_field(a, i, "subactions");
    const std::string structure = string_field(a, i, "structure", false);
    if (!structure.empty()) {
      auto s = structure_from_string(structure);
      if (!s)
        fail_action(i, "unknown structure \"" + structure +
                           "\" (expected sequence, parallel_join, parallel_independent, select or repeat_while)");
      u.structure = *s;
    }
    return u;
  }

 private:
  std::string_view text_;
  const std::string& file_;
};

}  // namespace

Actionary Actionary::from_json(std::string_view text, const std::string& filename) {
  Loader loader(text, filename);
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    loader.fail(e.byte > 0 ? e.byte - 1 : 0, std::string("invalid JSON: ") + e.what());
  }
  if (!doc.is_object() || !doc.contains("actions") || !doc["actions"].is_array())
    loader.fail(0, "expected an object with an \"actions\" array");
  Actionary out;
  const json& actions = doc["actions"];
  for (std::size_t i = 0; i < actions.size(); ++i) {
    UPar u = loader.action(actions[i], i);
    if (out.by_name_.count(u.name)) loader.fail_action(i, "duplicate action \"" + u.name + "\"");
    out.by_name_.emplace(u.name, out.actions_.size());
    for (const std::string& v : u.verbs) {
      auto [it, inserted] = out.verbs_.emplace(v, out.actions_.size());
      if (!inserted)
        loader.fail_action(i, "verb \"" + v + "\" already names action \"" + out.actions_[it->second].name + "\"");
    }
    out.actions_.push_back(std::move(u));
  }
  for (std::size_t i = 0; i < out.actions_.size(); ++i) {
    const UPar& u = out.actions_[i];
    for (const auto& [cond, action] : u.preparatory)
      if (!out.by_name_.count(action))
        loader.fail_action(i, "preparatory action \"" + action + "\" is not in the Actionary");
    for (const std::string& s : u.subactions)
      if (!out.by_name_.count(s)) loader.fail_action(i, "sub-action \"" + s + "\" is not in the Actionary");
  }
  return out;
}

const Actionary& Actionary::builtin() {
  static const Actionary instance = [] {
    auto text = data::file("actions.json");
    if (!text) throw InputError(SourceLoc{"actions.json"}, "the embedded Actionary is missing");
    return from_json(*text, data::origin("actions.json"));
  }();
  return instance;
}

const UPar* Actionary::find(std::string_view name) const {
  auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : &actions_[it->second];
}

const UPar* Actionary::find_verb(std::string_view verb) const {
  auto it = verbs_.find(verb);
  return it == verbs_.end() ? nullptr : &actions_[it->second];
}

}  // namespace vh::par
