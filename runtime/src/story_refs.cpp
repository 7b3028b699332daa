#include "story_refs.h"

#include <algorithm>

#include <glm/common.hpp>

#include "story_text.h"
#include "vh/runtime/expectation.h"

namespace vh::runtime {

std::string display(const Ref& r) {
  if (r.kind == Ref::Kind::Agent) return r.name;
  std::string s = r.name;
  std::replace(s.begin(), s.end(), '_', ' ');
  return "the " + s;
}

world::Aabb body_bounds(const world::World& world, int body) {
  world::Aabb b;
  const auto& bodies = world.bodies();
  if (body < 0 || body >= static_cast<int>(bodies.size())) return b;
  bool first = true;
  for (const world::Capsule& c : bodies[static_cast<std::size_t>(body)].capsules) {
    glm::vec3 lo = glm::min(c.a, c.b) - glm::vec3(c.radius), hi = glm::max(c.a, c.b) + glm::vec3(c.radius);
    b.min = first ? lo : glm::min(b.min, lo);
    b.max = first ? hi : glm::max(b.max, hi);
    first = false;
  }
  return b;
}

Ref resolve(const Simulation& sim, std::string_view phrase, const std::vector<std::string>& later_agents) {
  Ref r;
  std::string text = story_text::lower(story_text::strip_article(phrase));
  for (const auto& a : sim.agents())
    if (a->body.name == text) {
      r.kind = Ref::Kind::Agent;
      r.agent = a.get();
      r.name = text;
      return r;
    }
  if (std::find(later_agents.begin(), later_agents.end(), text) != later_agents.end()) {
    r.kind = Ref::Kind::Agent;
    r.name = text;
    return r;
  }
  const world::World& w = sim.world();
  std::string joined = text;
  std::replace(joined.begin(), joined.end(), ' ', '_');
  if (auto id = w.find_by_name(joined)) {
    r.kind = Ref::Kind::Object;
    r.object = *id;
    r.name = w.get(*id)->desc.name;
    return r;
  }
  auto words = story_text::words(text);
  std::vector<world::ObjectId> found;
  if (!words.empty()) {
    world::ObjectQuery q;
    q.noun = std::string(words.back());
    for (std::size_t i = 0; i + 1 < words.size(); ++i) q.adjectives.emplace_back(words[i]);
    found = w.find(q);
  }
  if (found.size() == 1) {
    r.kind = Ref::Kind::Object;
    r.object = found.front();
    r.name = w.get(found.front())->desc.name;
    return r;
  }
  if (found.size() > 1) {
    std::string names;
    for (const auto& id : found) names += (names.empty() ? "" : ", ") + display({Ref::Kind::Object, id, nullptr, w.get(id)->desc.name, {}});
    r.error = "'" + story_text::shown(phrase) + "' could be any of: " + names + "; say which";
    return r;
  }
  std::vector<std::string> names = sim.agent_names();
  names.insert(names.end(), later_agents.begin(), later_agents.end());
  w.for_each([&](const world::Object& o) {
    std::string n = o.desc.name;
    std::replace(n.begin(), n.end(), '_', ' ');
    names.push_back(n);
  });
  r.error = "nothing called '" + story_text::shown(phrase) + "' in the scene" + story_text::did_you_mean(text, names);
  return r;
}

}  // namespace vh::runtime
