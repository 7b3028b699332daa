#include "vh/planner/planner.h"

#include <cmath>
#include <limits>

#include "tasks.h"

namespace vh::planner {
namespace {

constexpr float kPi = 3.14159265358979f;
// Gaze holds, seconds: how long "look at" and "glance at" rest on the target.
constexpr double kLookHold = 2.0;
constexpr double kGlanceHold = 0.3;
// Running speed relative to the preferred walking speed (≈ 3 m/s).
constexpr float kRunFactor = 2.2f;

std::optional<Place> place_of(const par::ObjectRef& ref, const world::World& world) {
  if (ref.resolved.empty()) return std::nullopt;
  Place p;
  p.target.name = ref.resolved;
  if (auto id = world.find_by_name(ref.resolved)) {
    p.target.kind = attention::GazeTarget::Kind::Object;
    p.target.object = *id;
    return p;
  }
  const auto& bodies = world.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].agent != ref.resolved) continue;
    p.target.kind = attention::GazeTarget::Kind::Body;
    p.target.body = static_cast<int>(i);
    return p;
  }
  return std::nullopt;
}

// Walking speed from manner: the PAR's speed factor, and Time Effort (Sudden
// hurries, Sustained lingers) by up to ±25%.
float walk_speed(const par::Par& par) {
  return par.manner.speed * (1.0f + 0.25f * par.manner.effort.time);
}

float direction_angle(const std::string& d) {
  if (d == "left") return kPi / 2;
  if (d == "right") return -kPi / 2;
  if (d == "back" || d == "backward" || d == "backwards" || d == "around") return kPi;
  return 0.0f;
}

// The object a PAR is about: its destination for motion verbs, else its theme.
const par::ObjectRef* focus(const par::Par& par) {
  if (const auto* d = par.object(par::Role::Destination)) return d;
  return par.object(par::Role::Theme);
}

Plan fail(std::string why) {
  Plan p;
  p.error = std::move(why);
  return p;
}

std::string what(const par::ObjectRef& ref) { return ref.text.empty() ? ref.category : ref.text; }

}  // namespace

Plan expand(const par::Par& par, const AgentBody&, const world::World& world) {
  Plan plan;
  const std::string& a = par.action;

  if (a == "walk" || a == "run" || a == "go" || a == "come" || a == "approach" || a == "cross") {
    bool run = a == "run";
    float speed = walk_speed(par) * (run ? kRunFactor : 1.0f);
    if (const auto* ref = focus(par)) {
      auto place = place_of(*ref, world);
      if (!place) return fail("I don't know where " + what(*ref) + " is.");
      plan.steps.push_back(std::make_unique<WalkTask>(*place, speed, run));
      return plan;
    }
    if (par.distance_m || !par.direction.empty()) {
      float distance = par.distance_m.value_or(1.0f);
      plan.steps.push_back(
          std::make_unique<WalkTask>(direction_angle(par.direction), distance, speed));
      return plan;
    }
    return fail("Where should I " + a + " to?");
  }

  if (a == "look_at" || a == "glance_at" || a == "watch" || a == "track" || a == "monitor" ||
      a == "look") {
    const auto* ref = focus(par);
    if (!ref) return fail("What should I look at?");
    auto place = place_of(*ref, world);
    if (!place) return fail("I don't know where " + what(*ref) + " is.");
    bool follow = a == "watch" || a == "track" || a == "monitor";
    double hold = follow ? std::numeric_limits<double>::infinity()
                 : a == "glance_at" ? kGlanceHold
                                    : kLookHold;
    if (par.duration_s) hold = *par.duration_s;
    std::string behavior = follow ? (a == "monitor" ? "monitor" : "track") : "look";
    plan.steps.push_back(std::make_unique<LookTask>(a, *place, hold, behavior, 5));
    return plan;
  }

  if (a == "turn" || a == "face") {
    if (const auto* ref = focus(par)) {
      auto place = place_of(*ref, world);
      if (!place) return fail("I don't know where " + what(*ref) + " is.");
      plan.steps.push_back(std::make_unique<TurnTask>(*place));
      return plan;
    }
    float angle = par.angle_rad ? *par.angle_rad : direction_angle(par.direction);
    if (par.direction == "right" && par.angle_rad) angle = -std::abs(*par.angle_rad);
    if (angle == 0.0f) return fail("Which way should I turn?");
    plan.steps.push_back(std::make_unique<TurnTask>(angle));
    return plan;
  }

  if (a == "wait") {
    plan.steps.push_back(std::make_unique<WaitTask>(par.duration_s.value_or(1.0f)));
    return plan;
  }

  if (a == "say" || a == "tell") {
    const auto* ref = par.object(par::Role::Theme);
    if (!ref || ref->text.empty()) return fail("What should I say?");
    plan.steps.push_back(std::make_unique<SayTask>(ref->text));
    return plan;
  }

  return fail("I don't know how to " + (par.text.empty() ? a : par.text) + " yet.");
}

}  // namespace vh::planner
