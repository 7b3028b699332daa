#include "vh/planner/planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "conditions.h"
#include "object_tasks.h"
#include "posture_tasks.h"
#include "tasks.h"
#include "vh/planner/timing.h"
#include "vh/base/angles.h"
#include "vh/par/actionary.h"

namespace vh::planner {
namespace {

// Gaze holds and the run factor: vh/planner/timing.h.
// Speeds relative to the preferred walking speed (1.35 m/s). A walk stays
// below the walk-to-run transition (≈ 2 m/s, when the gait starts running);
// "run" is ≈ 3 m/s, its manner scaling it within [0.8, 1.5]; an urgent
// manner ("hurriedly", "as fast as you can") makes any walk a run, at least a
// jog of ≈ 2.5 m/s.
constexpr float kMaxWalkFactor = 1.4f;
constexpr float kUrgent = 1.9f;
constexpr float kJogFactor = 1.85f;
// An object is within reach when its footprint is this close to the root,
// metres: the arm (≈ 0.33 × height to the wrist) plus a forward lean, or a
// step the arm task takes as it turns (tasks.cpp: kMaxStep); further, a walk
// goes there first.
constexpr float kWithinReach = 1.0f;
// A seat's front further than this (m) is walked to before sitting; nearer,
// the sit steps there as it turns.
constexpr float kSeatStep = 0.8f;
// Preparatory actions nest at most this deep (pick up → approach → …).
constexpr int kMaxDepth = 4;

// What the plan will have changed by the time a step runs: preparatory
// conditions are checked against this, not against the world as it is now.
struct PlanState {
  glm::vec3 root{0.0f};
  std::vector<world::ObjectId> holding;
  int free_hands = 2;
  world::ObjectId seat;  // valid: seated on it
};

struct Planning {
  const AgentBody& agent;
  const world::World& world;
  PlanState state;
  Plan plan;
};

std::optional<Place> place_of(const par::ObjectRef& ref, const world::World& world) {
  if (ref.resolved.empty()) return std::nullopt;
  return place_named(ref.resolved, world);
}

// Walking speed from manner: the PAR's speed factor, and Time Effort (Sudden
// hurries, Sustained lingers) by up to ±25%.
// The manner's pace before any cap: speed × a Time boost.
float manner_pace(const par::Par& par) { return par.manner.speed * (1.0f + 0.25f * par.manner.effort.time); }

float walk_speed(const par::Par& par) { return std::min(manner_pace(par), kMaxWalkFactor); }

bool urgent(const par::Par& par) { return manner_pace(par) >= kUrgent; }

float run_speed(const par::Par& par) {
  return std::max(kRunFactor * std::clamp(manner_pace(par), 0.8f, 1.5f), kJogFactor);
}

float direction_angle(const std::string& d) {
  if (d == "left") return kPi / 2;
  if (d == "right") return -kPi / 2;
  if (d == "back" || d == "backward" || d == "backwards" || d == "around") return kPi;
  return 0.0f;
}

std::string what(const par::ObjectRef& ref) { return ref.text.empty() ? ref.category : ref.text; }

// Horizontal distance from a floor point to a place's footprint, metres.
float distance_to(const Planning& p, const glm::vec3& from, const Place& place) {
  if (place.target.kind == attention::GazeTarget::Kind::Object) {
    world::Aabb b = p.world.bounds(place.target.object);
    float dx = std::max({b.min.x - from.x, 0.0f, from.x - b.max.x});
    float dz = std::max({b.min.z - from.z, 0.0f, from.z - b.max.z});
    return std::hypot(dx, dz);
  }
  auto pos = place.position(p.world);
  return pos ? std::hypot(pos->x - from.x, pos->z - from.z) : std::numeric_limits<float>::max();
}

// The place a role names, or an error said to the user.
struct Resolved {
  std::optional<Place> place;
  std::string error;
};

Resolved resolve(const par::Par& par, par::Role role, const Planning& p, const std::string& missing) {
  const par::ObjectRef* ref = par.object(role);
  if (!ref) return {std::nullopt, missing};
  auto place = place_of(*ref, p.world);
  if (!place) return {std::nullopt, "I don't know where " + what(*ref) + " is."};
  return {place, ""};
}

bool holds(const PlanState& s, world::ObjectId id) {
  return std::find(s.holding.begin(), s.holding.end(), id) != s.holding.end();
}

bool fail(Planning& p, std::string why) {
  p.plan.error = std::move(why);
  return false;
}

// A spot 0.3 m in front of the agent's feet, where things are put down.
Place at_the_feet(const Planning& p) {
  Place floor;
  floor.target.point = p.state.root + forward(p.agent.heading) * 0.3f;
  floor.target.name = "floor";
  return floor;
}

bool add_steps(const par::Par& par, Planning& p, int depth);

// The object with a "seat" site nearest the agent, as a place.
std::optional<Place> nearest_seat(const Planning& p) {
  std::optional<Place> best;
  float nearest = std::numeric_limits<float>::max();
  p.world.for_each([&](const world::Object& o) {
    auto spot = seat_spot(p.world, o.id, p.agent.skeleton);
    if (!spot) return;
    const float d = std::hypot(spot->feet.x - p.state.root.x, spot->feet.z - p.state.root.z);
    if (d >= nearest) return;
    nearest = d;
    best = place_named(o.desc.name, p.world);
  });
  return best;
}

// A preparatory action, made into a PAR of its own with the roles it needs.
bool prepare(const par::Par& par, const std::string& action, par::Role role, Planning& p, int depth) {
  par::Par sub;
  sub.action = action;
  sub.agent = par.agent;
  sub.manner = par.manner;
  if (const par::ObjectRef* ref = par.object(role)) sub.objects.push_back({par::Role::Theme, *ref});
  return add_steps(sub, p, depth + 1);
}

// Checks the uPAR's preparatory specifications in order; runs the action of
// each that does not hold. False with p.plan.error set if one cannot be met.
bool preparations(const par::Par& par, const par::UPar& u, Planning& p, int depth) {
  for (const auto& [condition, action] : u.preparatory) {
    if (condition == "theme_within_reach" || condition == "destination_within_reach" ||
        condition == "recipient_within_reach") {
      par::Role role = condition == "theme_within_reach"         ? par::Role::Theme
                       : condition == "destination_within_reach" ? par::Role::Destination
                                                                 : par::Role::Recipient;
      const par::ObjectRef* ref = par.object(role);
      if (!ref) continue;
      auto place = place_of(*ref, p.world);
      // What is in the agent's own hands is within reach.
      if (place && place->target.kind == attention::GazeTarget::Kind::Object &&
          holds(p.state, place->target.object))
        continue;
      if (place && distance_to(p, p.state.root, *place) <= kWithinReach) continue;
      if (!prepare(par, action, role, p, depth)) return false;
    } else if (condition == "holding_theme") {
      const par::ObjectRef* ref = par.object(par::Role::Theme);
      auto place = ref ? place_of(*ref, p.world) : std::nullopt;
      if (place && place->target.kind == attention::GazeTarget::Kind::Object &&
          holds(p.state, place->target.object))
        continue;
      if (!prepare(par, action, par::Role::Theme, p, depth)) return false;
    } else if (condition == "hand_free") {
      if (p.state.free_hands > 0) continue;
      // Both hands full: put down what the right hand holds, at the feet.
      world::ObjectId id = p.state.holding.back();
      const world::Object* o = p.world.get(id);
      if (!o) continue;
      p.plan.steps.push_back(std::make_unique<PutTask>(id, o->desc.name, at_the_feet(p), par.manner.effort));
      p.state.holding.pop_back();
      ++p.state.free_hands;
    } else if (condition == "standing") {
      if (!p.state.seat.valid()) continue;
      p.plan.steps.push_back(std::make_unique<StandTask>(par.manner.effort));
      p.state.seat = {};
    }
    // "crossing_safe": a crossing waits for the light through its conditions.
  }
  return true;
}

// The expanders: each adds the step (or steps) that performs one family of
// actions, after its preparations; false with p.plan.error set if it cannot.
bool expand_locomotion(const par::Par& par, Planning& p) {
  const std::string& a = par.action;
  const bool run = a == "run" || (a != "follow" && urgent(par));
  const float speed = run ? (a == "run" ? run_speed(par) : kJogFactor) : walk_speed(par);
  par::Role role = par.object(par::Role::Destination) ? par::Role::Destination : par::Role::Theme;
  if (par.object(role)) {
    Resolved r = resolve(par, role, p, "");
    if (!r.place) return fail(p, r.error);
    p.plan.steps.push_back(std::make_unique<WalkTask>(*r.place, speed, run, par.manner.effort, a == "follow"));
    if (auto pos = r.place->position(p.world)) p.state.root = {pos->x, 0.0f, pos->z};
    return true;
  }
  if (par.distance_m || !par.direction.empty()) {
    p.plan.steps.push_back(std::make_unique<WalkTask>(direction_angle(par.direction), par.distance_m.value_or(1.0f),
                                                      speed, par.manner.effort));
    return true;
  }
  return fail(p, "Where should I " + a + " to?");
}

bool expand_look(const par::Par& par, Planning& p) {
  const std::string& a = par.action;
  Resolved r = resolve(par, par::Role::Theme, p, "What should I look at?");
  if (!r.place) return fail(p, r.error);
  bool follow = a == "watch" || a == "track" || a == "monitor";
  double hold = follow ? std::numeric_limits<double>::infinity() : a == "glance_at" ? kGlanceHold : kLookHold;
  if (par.duration_s) hold = *par.duration_s;
  attention::Behavior behavior = !follow          ? attention::Behavior::Look
                                 : a == "monitor" ? attention::Behavior::Monitor
                                                  : attention::Behavior::Track;
  p.plan.steps.push_back(std::make_unique<LookTask>(a, *r.place, hold, behavior, 5));
  return true;
}

// The thing a "look for" names when nothing in the scene is one (an
// unresolved theme with no category): its head noun, searched for like a
// hidden thing (an object that is not there is never seen).
std::optional<Place> absent_thing(const par::ObjectRef& ref) {
  if (!ref.resolved.empty() || !ref.category.empty() || ref.text.empty()) return std::nullopt;
  std::string noun = ref.text;
  if (auto space = noun.find_last_of(' '); space != std::string::npos) noun = noun.substr(space + 1);
  Place absent;
  absent.target.kind = attention::GazeTarget::Kind::Object;
  absent.target.name = noun;
  return absent;
}

bool expand_search(const par::Par& par, Planning& p) {
  Resolved r = resolve(par, par::Role::Theme, p, "What should I look for?");
  if (!r.place)
    if (const par::ObjectRef* ref = par.object(par::Role::Theme)) r.place = absent_thing(*ref);
  if (!r.place) return fail(p, r.error);
  p.plan.steps.push_back(std::make_unique<SearchTask>(*r.place));
  return true;
}

bool expand_turn(const par::Par& par, Planning& p) {
  par::Role role = par.object(par::Role::Theme) ? par::Role::Theme : par::Role::Destination;
  if (par.object(role)) {
    Resolved r = resolve(par, role, p, "");
    if (!r.place) return fail(p, r.error);
    p.plan.steps.push_back(std::make_unique<TurnTask>(*r.place));
    return true;
  }
  float angle = par.angle_rad ? *par.angle_rad : direction_angle(par.direction);
  if (par.direction == "right" && par.angle_rad) angle = -std::abs(*par.angle_rad);
  if (angle == 0.0f) return fail(p, "Which way should I turn?");
  p.plan.steps.push_back(std::make_unique<TurnTask>(angle));
  return true;
}

bool expand_pick_up(const par::Par& par, Planning& p) {
  Resolved r = resolve(par, par::Role::Theme, p, "What should I pick up?");
  if (!r.place) return fail(p, r.error);
  if (r.place->target.kind != attention::GazeTarget::Kind::Object)
    return fail(p, "I can't pick up " + r.place->name() + ".");
  p.plan.steps.push_back(std::make_unique<PickUpTask>(*r.place, par.manner.effort));
  p.state.holding.push_back(r.place->target.object);
  --p.state.free_hands;
  return true;
}

// put, drop, give, carry: the theme leaves the hands (carry keeps it until the
// destination, or for the next walk when none is named).
bool expand_transfer(const par::Par& par, Planning& p) {
  const std::string& a = par.action;
  const par::Effort& effort = par.manner.effort;
  auto& steps = p.plan.steps;
  Resolved theme = resolve(par, par::Role::Theme, p, "What should I " + a + "?");
  if (!theme.place || theme.place->target.kind != attention::GazeTarget::Kind::Object)
    return fail(p, theme.place ? "I can't " + a + " " + theme.place->name() + "." : theme.error);
  world::ObjectId id = theme.place->target.object;
  std::string name = theme.place->name();
  if (a == "give") {
    Resolved to = resolve(par, par::Role::Recipient, p, "Who should I give it to?");
    if (!to.place) return fail(p, to.error);
    if (to.place->target.kind != attention::GazeTarget::Kind::Body) return fail(p, "I can only give things to people.");
    steps.push_back(std::make_unique<GiveTask>(id, name, *to.place, effort));
  } else if (a == "drop" || !par.object(par::Role::Destination)) {
    if (a == "put") return fail(p, "Where should I put it?");
    if (a == "carry") return true;  // picked up: carried wherever the agent goes next
    steps.push_back(std::make_unique<PutTask>(id, name, at_the_feet(p), effort));
  } else {
    Resolved dest = resolve(par, par::Role::Destination, p, "");
    if (!dest.place) return fail(p, dest.error);
    if (a == "carry") {
      steps.push_back(std::make_unique<WalkTask>(*dest.place, walk_speed(par), false, effort));
      if (auto pos = dest.place->position(p.world)) p.state.root = {pos->x, 0.0f, pos->z};
    }
    const world::Object* support = dest.place->target.kind == attention::GazeTarget::Kind::Object
                                       ? p.world.get(dest.place->target.object)
                                       : nullptr;
    if (!support || !(support->desc.flags & world::kSupport))
      return fail(p, "I can't put things on " + dest.place->name() + ".");
    steps.push_back(std::make_unique<PutTask>(id, name, *dest.place, effort));
  }
  std::erase(p.state.holding, id);
  ++p.state.free_hands;
  return true;
}

// turn on/off, open, close, reach for: the hand goes to the object and, at
// contact, sets its state; push is a gesture at it.
bool expand_touch(const par::Par& par, Planning& p) {
  const std::string& a = par.action;
  Resolved r = resolve(par, par::Role::Theme, p, "What should I " + a + "?");
  if (!r.place) return fail(p, r.error);
  if (a == "push") {
    p.plan.steps.push_back(std::make_unique<GestureTask>(a, "push", *r.place, par.manner.effort));
    return true;
  }
  std::string value = a == "turn_on" ? "on" : a == "turn_off" ? "off" : a == "open" ? "open" : a == "close" ? "closed" : "";
  p.plan.steps.push_back(std::make_unique<TouchTask>(a, *r.place, value, par.manner.effort));
  return true;
}

bool expand_knock(const par::Par& par, Planning& p) {
  Resolved r = resolve(par, par::Role::Theme, p, "What should I knock on?");
  if (!r.place) return fail(p, r.error);
  if (r.place->target.kind != attention::GazeTarget::Kind::Object)
    return fail(p, "I can't knock on " + r.place->name() + ".");
  p.plan.steps.push_back(std::make_unique<KnockTask>(*r.place, par.manner.effort));
  return true;
}

bool expand_gesture(const par::Par& par, Planning& p) {
  const std::string& a = par.action;
  std::optional<Place> target;
  par::Role role = a == "point_at" || a == "punch" ? par::Role::Theme : par::Role::Recipient;
  if (par.object(role)) {
    Resolved r = resolve(par, role, p, "");
    if (!r.place) return fail(p, r.error);
    target = r.place;
  }
  if (a == "point_at" && !target) return fail(p, "What should I point at?");
  // "demonstrate" performs the five-keypoint EMOTE demonstration (the
  // paper's Fig. 3); the others are the gestures of the same name.
  p.plan.steps.push_back(std::make_unique<GestureTask>(a, a == "demonstrate" ? "emote_demo" : a, target, par.manner.effort));
  return true;
}

bool expand_head_gesture(const par::Par& par, Planning& p) {
  p.plan.steps.push_back(std::make_unique<HeadGestureTask>(
      par.action == "nod" ? motion::HeadGesture::Kind::Nod : motion::HeadGesture::Kind::Shake, par.manner.effort));
  return true;
}

bool expand_wait(const par::Par& par, Planning& p) {
  // "wait until …" waits for its condition alone.
  bool until = std::any_of(par.conditions.begin(), par.conditions.end(),
                           [](const par::Condition& c) { return c.kind == par::ConditionKind::Until; });
  double forever = std::numeric_limits<double>::infinity();
  p.plan.steps.push_back(std::make_unique<WaitTask>(par.duration_s ? *par.duration_s : until ? forever : 1.0));
  return true;
}

bool expand_say(const par::Par& par, Planning& p) {
  const auto* ref = par.object(par::Role::Theme);
  const auto* to = par.object(par::Role::Recipient);
  std::optional<Place> listener = to ? place_of(*to, p.world) : std::nullopt;
  if (listener && listener->target.kind != attention::GazeTarget::Kind::Body) listener.reset();
  // "greet ben" names whom to speak to and no words: a greeting.
  if ((!ref || ref->text.empty()) && listener) {
    p.plan.steps.push_back(std::make_unique<SayTask>("Hello, " + listener->name() + "!", listener));
    return true;
  }
  if (!ref || ref->text.empty()) return fail(p, "What should I say?");
  p.plan.steps.push_back(std::make_unique<SayTask>(ref->text, listener));
  return true;
}

// sit down (on a seat: the theme or destination, or the nearest seat) and
// stand up. Standing already, a stand up does nothing.
bool expand_posture(const par::Par& par, Planning& p) {
  if (par.action == "stand_up") {
    p.plan.steps.push_back(std::make_unique<StandTask>(par.manner.effort));
    p.state.seat = {};
    return true;
  }
  par::Role role = par.object(par::Role::Theme) ? par::Role::Theme : par::Role::Destination;
  std::optional<Place> seat;
  if (par.object(role)) {
    Resolved r = resolve(par, role, p, "");
    if (!r.place) return fail(p, r.error);
    seat = r.place;
  } else {
    seat = nearest_seat(p);
    if (!seat) return fail(p, "There is nothing here to sit on.");
  }
  if (seat->target.kind != attention::GazeTarget::Kind::Object)
    return fail(p, "I can't sit on " + seat->name() + ".");
  auto spot = seat_spot(p.world, seat->target.object, p.agent.skeleton);
  if (!spot) return fail(p, "I can't sit on the " + seat->name() + ".");
  if (p.state.seat == seat->target.object) return fail(p, "I'm already sitting on the " + seat->name() + ".");
  // Far from the seat: walk to its front first (the sit steps the rest).
  if (std::hypot(spot->feet.x - p.state.root.x, spot->feet.z - p.state.root.z) > kSeatStep) {
    Place front;
    front.target.point = spot->feet;
    front.target.name = seat->name();
    p.plan.steps.push_back(std::make_unique<WalkTask>(front, walk_speed(par), false, par.manner.effort));
  }
  p.plan.steps.push_back(std::make_unique<SitTask>(*seat, par.manner.effort));
  p.state.root = spot->feet;
  p.state.seat = seat->target.object;
  return true;
}

using Expander = bool (*)(const par::Par&, Planning&);

// Actionary action → the expander that performs it. An action the parser
// knows but that is not here is answered "I don't know how to … yet.".
struct Expansion {
  std::string_view action;
  Expander expand;
};
constexpr Expansion kExpansions[] = {
    {"walk", expand_locomotion},   {"run", expand_locomotion},      {"go", expand_locomotion},
    {"come", expand_locomotion},   {"approach", expand_locomotion}, {"cross", expand_locomotion},
    {"follow", expand_locomotion}, {"look_at", expand_look},        {"glance_at", expand_look},
    {"watch", expand_look},        {"track", expand_look},          {"monitor", expand_look},
    {"look", expand_look},         {"look_for", expand_search},     {"turn", expand_turn},
    {"face", expand_turn},         {"pick_up", expand_pick_up},     {"put", expand_transfer},
    {"drop", expand_transfer},     {"give", expand_transfer},       {"carry", expand_transfer},
    {"turn_on", expand_touch},     {"turn_off", expand_touch},      {"open", expand_touch},
    {"close", expand_touch},       {"reach_for", expand_touch},     {"push", expand_touch},
    {"point_at", expand_gesture},  {"wave", expand_gesture},        {"beckon", expand_gesture},
    {"punch", expand_gesture},     {"demonstrate", expand_gesture}, {"nod", expand_head_gesture},
    {"shake_head", expand_head_gesture}, {"wait", expand_wait},     {"say", expand_say},
    {"tell", expand_say},          {"sit_down", expand_posture},    {"stand_up", expand_posture},
    {"knock", expand_knock},
};

// The step that performs the action itself, after its preparations.
bool core(const par::Par& par, Planning& p) {
  for (const Expansion& e : kExpansions)
    if (e.action == par.action) return e.expand(par, p);
  return fail(p, "I don't know how to " + (par.text.empty() ? par.action : par.text) + " yet.");
}

bool add_steps(const par::Par& par, Planning& p, int depth) {
  if (depth > kMaxDepth) {
    p.plan.error = "That needs too many steps before it; tell me one thing at a time.";
    return false;
  }
  if (const par::UPar* u = par::Actionary::builtin().find(par.action))
    if (!preparations(par, *u, p, depth)) return false;
  return core(par, p);
}

// Start conditions ("when …", "after …") put a wait before the steps; end
// conditions ("until …") bound the action's own step.
bool apply_conditions(const par::Par& par, Planning& p) {
  if (par.conditions.empty() || p.plan.steps.empty()) return true;
  std::optional<Place> theme;
  if (const par::ObjectRef* ref = par.object(par::Role::Theme)) theme = place_of(*ref, p.world);
  std::vector<std::unique_ptr<Task>> before;
  for (const par::Condition& c : par.conditions) {
    if (c.kind == par::ConditionKind::While) continue;  // the parser runs both at once
    std::string error;
    auto test = ConditionTest::from(c, p.world, theme, error);
    if (!test) {
      p.plan.error = error;
      return false;
    }
    if (c.kind == par::ConditionKind::Until) {
      auto& last = p.plan.steps.back();
      last = std::make_unique<UntilTask>(std::move(last), std::move(*test));
    } else {
      before.push_back(std::make_unique<WaitForTask>(std::move(*test)));
    }
  }
  for (auto& s : p.plan.steps) before.push_back(std::move(s));
  p.plan.steps = std::move(before);
  return true;
}

}  // namespace

Plan expand(const par::Par& par, const AgentBody& agent, const world::World& world) {
  Planning p{agent, world, {}, {}};
  p.state.root = agent.root;
  for (Hand h : {Hand::Left, Hand::Right}) {
    world::ObjectId id = agent.held[static_cast<std::size_t>(h)];
    if (world.get(id)) p.state.holding.push_back(id);
  }
  p.state.free_hands = 2 - static_cast<int>(p.state.holding.size());
  if (agent.seated()) p.state.seat = agent.seat;
  if (!add_steps(par, p, 0) || !apply_conditions(par, p)) p.plan.steps.clear();
  return std::move(p.plan);
}

}  // namespace vh::planner
