#include "vh/runtime/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "answers.h"
#include "vh/base/angles.h"
#include "vh/attention/gaze_params.h"
#include "vh/motion/pose_layers.h"
#include "vh/planner/planner.h"

namespace vh::runtime {
namespace {

using nlohmann::ordered_json;
using motion::Joint;
using motion::index;

// Relaxed arms: the T-pose's upper arms lowered this far (radians) toward the sides.
constexpr float kArmsDown = 1.3f;
// The head's gaze share is spread over neck and head in this proportion: at
// GazeNet's largest head turn (75°) the Head turns 45° and the Neck 30°, each
// within its limits.
constexpr float kNeckShare = 0.4f;
// A held object's centre sits this far in front of the wrist, metres (the palm).
constexpr float kPalmOffset = 0.06f;
// How fast the body leans and crouches towards a task's posture: radians and
// metres per second.
constexpr float kLeanRate = 1.2f;
constexpr float kCrouchRate = 0.6f;
// An arm task's layer fades in over this long, seconds.
constexpr float kArmFadeIn = 0.15f;
// Avoidance may choose velocities up to this much above the walk's pace and
// change velocity this quickly (m/s²): locomotion sets the pace; these only
// bound the crowd's steering.
constexpr float kCrowdSpeedMargin = 1.1f;
constexpr float kCrowdMaxAcceleration = 3.0f;
// A root this far (m, horizontally) from where the crowd holds it has been
// moved by something else (or pushed while standing) and is put back.
constexpr float kCrowdSlack = 1e-3f;
// The last this many metres of a walk go straight when there is room.
constexpr float kFinalApproach = 0.75f;
// A root that starts off the walkable area closes the gap by this fraction
// of the distance it walks.
constexpr float kOffsetClosing = 0.5f;
// A movable object is a crowd obstacle while it moves and for this long
// after (s), if it is no wider than a crowd member may be (m, radius of its
// footprint) and its underside is within kObstacleClearance (m) of the
// walkable surface, so people walk into it, not under it.
constexpr double kObstacleRestS = 0.5;
constexpr float kObstacleMaxRadius = 1.0f;
constexpr float kObstacleClearance = 0.5f;

// Trace numbers are rounded so that the file reads well and diffs stay small;
// 0.1 mm and 1e-4 rad are below anything a viewer can see.
double round4(double v) { return std::round(v * 1e4) / 1e4; }
ordered_json vec(const glm::vec3& v) { return {round4(v.x), round4(v.y), round4(v.z)}; }

ordered_json effort_json(const par::Effort& e) {
  return {{"space", round4(e.space)}, {"weight", round4(e.weight)}, {"time", round4(e.time)},
          {"flow", round4(e.flow)}};
}

glm::quat yaw_pitch(float yaw, float pitch) {
  // Yaw about +Y (left positive), then pitch about the turned +X (up positive).
  return glm::angleAxis(yaw, glm::vec3(0, 1, 0)) * glm::angleAxis(-pitch, glm::vec3(1, 0, 0));
}

// FNV-1a: a name hash that is the same on every platform and library.
std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string plain(std::string s) {
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

}  // namespace

Simulation::Simulation(const world::SceneDesc& scene, SimOptions options)
    : options_(options), world_(scene), trace_(options.fps, options.seed) {
  if (options_.fps < 1 || options_.fps > 1000)
    throw InputError({}, "--fps must be between 1 and 1000, got " + std::to_string(options_.fps));
  if (options_.trace_every < 1) options_.trace_every = 1;
  if (!(options_.said_seconds > 0.0))
    throw InputError({}, "said_seconds must be above 0, got " + std::to_string(options_.said_seconds));
  for (const world::AgentDesc& d : scene.agents) add_agent(d);
  rays_ = std::make_unique<world::RayScene>(world_);
  nav_ = std::make_unique<world::NavMesh>(world_, world::nav_mesh_params(scene));
  crowd_ = std::make_unique<world::NavCrowd>(
      *nav_, std::clamp(2 * static_cast<int>(agents_.size()), 16, world::NavCrowd::kMaxAgents));
  for (auto& a : agents_) join_crowd(*a);
  for (std::size_t i = 0; i < scene.agents.size(); ++i)
    rays_->set_body_color(agents_[i]->body.body, scene.agents[i].color);
}

bool Simulation::crowd_has_room() {
  if (crowd_->agent_count() < crowd_->capacity()) return true;
  if (crowd_->capacity() >= world::NavCrowd::kMaxAgents) return false;
  crowd_->reserve(std::min(2 * crowd_->capacity(), world::NavCrowd::kMaxAgents));
  return true;
}

void Simulation::track_obstacles(float dt) {
  const auto rest_ticks = static_cast<std::uint64_t>(kObstacleRestS * options_.fps);
  // The centre of an object's underside.
  const auto footprint = [](const world::Aabb& b) {
    return glm::vec3(0.5f * (b.min.x + b.max.x), b.min.y, 0.5f * (b.min.z + b.max.z));
  };
  std::erase_if(obstacles_, [&](CrowdObstacle& t) {
    const world::Object* o = world_.get(t.object);
    if (!o || o->held_by >= 0 || o->moved_tick + rest_ticks < tick_) {
      crowd_->remove(t.member);
      return true;
    }
    const glm::vec3 at = footprint(world_.bounds(t.object));
    if (!crowd_->place(t.member, at, (at - t.at) / dt)) {
      crowd_->remove(t.member);
      return true;
    }
    t.at = at;
    return false;
  });
  // Only what moved since the last tick can join.
  if (world_.last_moved_tick() + 1 < tick_) return;
  world_.for_each([&](const world::Object& o) {
    if (!(o.desc.flags & world::kMovable) || o.held_by >= 0 || o.moved_tick + 1 < tick_) return;
    if (std::any_of(obstacles_.begin(), obstacles_.end(), [&](const CrowdObstacle& t) { return t.object == o.id; }))
      return;
    const world::Aabb b = world_.bounds(o.id);
    const float radius = 0.5f * std::max(b.max.x - b.min.x, b.max.z - b.min.z);
    if (!(radius > 0.0f && radius <= kObstacleMaxRadius)) return;
    const glm::vec3 at = footprint(b);
    // The walkable area keeps a body's radius from walls and furniture, so a
    // ball rolling along a wall is that far from it.
    const auto floor = nav_->nearest_point(at, radius + nav_->params().agent_radius);
    if (!floor || at.y - floor->y > kObstacleClearance) return;
    if (!crowd_has_room()) return;
    world::CrowdAgentParams p;
    p.radius = radius;
    p.height = std::max(b.max.y - b.min.y, 0.01f);
    p.obstacle = true;
    const int member = crowd_->add(at, p);
    if (member >= 0) obstacles_.push_back({o.id, member, at});
  });
}

void Simulation::join_crowd(Agent& a) {
  if (!crowd_has_room()) return;
  world::CrowdAgentParams p;
  p.radius = nav_->params().agent_radius;
  p.height = a.body.skeleton.height;
  p.max_speed = kCrowdSpeedMargin * a.body.locomotion.params().speed;
  p.max_acceleration = kCrowdMaxAcceleration;
  a.crowd = crowd_->add(a.body.root, p);
  if (a.crowd >= 0) {
    const glm::vec3 at = crowd_->position(a.crowd);
    a.crowd_offset = {a.body.root.x - at.x, 0.0f, a.body.root.z - at.z};
  }
}

void Simulation::move_roots(float dt) {
  track_obstacles(dt);
  std::vector<glm::vec3>& wanted = wanted_;
  wanted.resize(agents_.size());
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    Agent& a = *agents_[i];
    planner::AgentBody& b = a.body;
    wanted[i] = b.locomotion.steer(dt, b.root, b.heading);
    if (a.crowd < 0) continue;
    const glm::vec3 held = crowd_->position(a.crowd) + a.crowd_offset;
    if (std::hypot(held.x - b.root.x, held.z - b.root.z) > kCrowdSlack && crowd_->place(a.crowd, b.root)) {
      const glm::vec3 at = crowd_->position(a.crowd);
      a.crowd_offset = {b.root.x - at.x, 0.0f, b.root.z - at.z};
    }
    crowd_->set_max_speed(a.crowd, kCrowdSpeedMargin * std::max(b.locomotion.target_speed(), b.locomotion.params().speed));
    crowd_->request_velocity(a.crowd, wanted[i]);
  }
  crowd_->update(dt);
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    Agent& a = *agents_[i];
    planner::AgentBody& b = a.body;
    glm::vec3 v = wanted[i];
    const bool walking = v.x != 0.0f || v.z != 0.0f;
    const glm::vec3 straight{b.root.x + v.x * dt, b.root.y, b.root.z + v.z * dt};
    // The last stretch to the goal goes straight unless someone is in the
    // way: the crowd's avoidance keeps a body's radius from the edge of the
    // walkable area, where goals next to furniture lie.
    const bool approach = b.locomotion.path().size() <= 1 && b.locomotion.remaining(b.root) < kFinalApproach;
    if (a.crowd >= 0 && walking && !(approach && crowd_->clearance(a.crowd, straight) >= 0.0f)) {
      // Where the crowd let it go; a start off the mesh closes up as it walks.
      const glm::vec3 at = crowd_->position(a.crowd);
      const float gap = glm::length(a.crowd_offset);
      if (gap > 0.0f) {
        const float moved = std::hypot(at.x + a.crowd_offset.x - b.root.x, at.z + a.crowd_offset.z - b.root.z);
        a.crowd_offset *= std::max(0.0f, gap - kOffsetClosing * moved) / gap;
      }
      const glm::vec3 next{at.x + a.crowd_offset.x, b.root.y, at.z + a.crowd_offset.z};
      v = (next - b.root) / dt;
      v.y = 0.0f;
      b.root = next;
    } else {
      // No crowd, standing (whatever the others push, it stays) or the last
      // stretch with room to take it.
      b.root = straight;
    }
    b.locomotion.moved(dt, v, b.heading);
  }
}

Agent& Simulation::add_agent(const world::AgentDesc& d) {
  if (agent(d.name) || world_.find_by_name(d.name))
    throw InputError(d.loc, "there is already something called '" + d.name + "' in the scene");
  auto a = std::make_unique<Agent>(d.name, d.height);
  a->body.root = {d.position.x, 0.0f, d.position.z};
  a->body.heading = d.heading;
  a->body.effort = d.effort;
  a->body.body = world_.add_body(d.name);
  // Each agent's stream depends on the seed and its name only, so adding an
  // agent does not change what the others do.
  a->rng.seed(options_.seed ^ fnv1a(d.name));
  attention::GazeParams gp = a->body.gaze.params();
  attention::apply_agent_params(gp, d.params);
  a->body.gaze.set_params(gp);
  a->body.gait.reset(a->body.root, a->body.heading, d.effort);
  a->body.motion_effort = d.effort;
  compose_pose(*a);
  world_.set_body(a->body.body, motion::body_capsules(a->body.skeleton, a->body.world_pose), tick_);
  ordered_json params = ordered_json::object();
  for (const auto& [k, v] : d.params) params[k] = v.value;
  trace_.add_agent({{"name", d.name}, {"height", round4(d.height)},
                    {"effort", effort_json(d.effort)}, {"parameters", params}});
  agents_.push_back(std::move(a));
  bodies_.push_back(&agents_.back()->body);
  if (crowd_) join_crowd(*agents_.back());
  if (rays_) {
    rays_->update(world_);
    rays_->set_body_color(agents_.back()->body.body, d.color);
  }
  return *agents_.back();
}

void Simulation::world_event(const std::string& text) {
  event("", "world", {{"text", text}});
  narrate("world", text);
}

Simulation::~Simulation() = default;

const world::RayScene& Simulation::rays() const { return *rays_; }

Agent* Simulation::agent(std::string_view name) {
  for (auto& a : agents_)
    if (a->body.name == name) return a.get();
  return nullptr;
}

std::vector<std::string> Simulation::agent_names() const {
  std::vector<std::string> out;
  for (const auto& a : agents_) out.push_back(a->body.name);
  return out;
}

bool Simulation::idle() const {
  return std::all_of(agents_.begin(), agents_.end(), [](const auto& a) {
    return a->tasks.idle() && !a->body.locomotion.active();
  });
}

std::vector<Narration> Simulation::take_narration() {
  std::vector<Narration> out;
  out.swap(narration_);
  return out;
}

void Simulation::write_trace(const std::string& path) const { trace_.write(path, time()); }

std::string Simulation::noun_phrase(const std::string& name) const {
  for (const auto& a : agents_)
    if (a->body.name == name) return name;
  return "the " + plain(name);
}

std::string Simulation::task_phrase(const planner::TaskEvent& e) const {
  // The verb as a person says it, and the word that joins it to its object.
  struct Phrase {
    const char* task;
    const char* verb;
    const char* join;
  };
  static const Phrase kPhrases[] = {
      {"look_at", "look at", " "},     {"glance_at", "glance at", " "}, {"point_at", "point at", " "},
      {"wave", "wave", " at "},        {"search", "look for", " "},     {"pick_up", "pick up", " "},
      {"turn_on", "turn on", " "},     {"turn_off", "turn off", " "},   {"reach_for", "reach for", " "},
      {"shake_head", "shake my head", " "}, {"walk", "walk", " to "},  {"run", "run", " to "},
      {"follow", "follow", " "},       {"turn", "turn", " to "},        {"put", "put down", " "},
      {"wait", "wait for", " "}};
  std::string verb = plain(e.task), join = " ";
  for (const Phrase& p : kPhrases)
    if (e.task == p.task) {
      verb = p.verb;
      join = p.join;
    }
  if (e.object.empty()) return verb;
  return verb + join + noun_phrase(e.object);
}

void Simulation::narrate(const std::string& agent, std::string text) {
  narration_.push_back({time(), agent, std::move(text)});
}

void Simulation::event(const std::string& agent, const char* type, ordered_json fields) {
  ordered_json e = {{"t", round4(time())}, {"agent", agent}, {"type", type}};
  for (auto& [k, v] : fields.items()) e[k] = v;
  trace_.add_event(e);
}

void Simulation::say(Agent& agent, const std::string& text) {
  event(agent.body.name, "say", {{"text", text}});
  said_.push_back({time(), agent.body.name, text});
  while (said_.front().t < time() - options_.said_seconds) said_.pop_front();
  narrate(agent.body.name, "\"" + text + "\"");
}

void Simulation::instruct(std::string_view text, std::string_view addressee) {
  if (agents_.empty()) {
    narrate("", "There is nobody in the scene to instruct.");
    return;
  }
  parser::Context ctx;
  ctx.world = &world_;
  ctx.agents = agent_names();
  ctx.addressee = addressee.empty() ? agents_.front()->body.name : std::string(addressee);
  for (const auto& a : agents_) ctx.agent_effort[a->body.name] = a->body.effort;
  parser::ParseResult result = parser_.parse(text, ctx);

  Agent* to = agent(ctx.addressee);
  if (!result.pars.empty() && !result.pars.front().agent.empty())
    if (Agent* named = agent(result.pars.front().agent)) to = named;
  event(to ? to->body.name : "", "instruction", {{"text", std::string(text)}});

  for (const parser::Diagnostic& d : result.diagnostics) {
    if (d.severity == parser::Diagnostic::Severity::Warning) continue;
    if (to) say(*to, d.message);
  }
  if (!result.ok()) return;
  for (const par::Par& p : result.pars) {
    Agent* who = p.agent.empty() ? to : agent(p.agent);
    if (!who) continue;
    nlohmann::json pj;
    par::to_json(pj, p);
    event(who->body.name, "par", {{"par", ordered_json(pj)}});
    act(*who, p);
  }
}

void Simulation::act(Agent& agent, const par::Par& par) {
  if (par.action == "answer") {
    say(agent, answer(*this, agent, par));
    return;
  }
  if (par.action == "stop") {
    // "don't …" asks for nothing to start; there is nothing running to stop.
    if (par.purpose == "avoid") return;
    std::vector<std::string> says;
    planner::TaskContext ctx = task_context(agent, says);
    auto named = [&](const planner::Task& t) {
      if (par.subactions.empty()) return true;
      return std::any_of(par.subactions.begin(), par.subactions.end(),
                         [&](const par::Par& s) { return s.action == t.name(); });
    };
    agent.tasks.stop(ctx, named, par.purpose == "cancel" ? "cancelled" : "told to stop");
    return;
  }
  planner::Plan plan = planner::expand(par, agent.body, world_);
  if (!plan.error.empty()) {
    say(agent, plan.error);
    return;
  }
  agent.tasks.submit(std::move(plan.steps), par.queued);
}

planner::TaskContext Simulation::task_context(Agent& agent, std::vector<std::string>& says) {
  return planner::TaskContext{agent.body, world_, time(), 1.0f / static_cast<float>(options_.fps),
                              says, nav_.get(), bodies_, rays_.get(), tick_};
}

void Simulation::compose_pose(Agent& agent) {
  planner::AgentBody& b = agent.body;
  motion::Pose& pose = b.pose;
  // Base: standing with the arms relaxed, facing the heading; then the gait's
  // legs, pelvis and arm swing; the arms' task layers; the lean; the head
  // gesture; and last the gaze, which owns eyes and head.
  pose = motion::Pose{};
  pose.root = b.root + b.skeleton.offset[index(Joint::Hips)];
  pose.rotation[index(Joint::Hips)] = glm::angleAxis(b.heading, glm::vec3(0, 1, 0));
  pose.rotation[index(Joint::LeftArm)] = glm::angleAxis(-kArmsDown, glm::vec3(0, 0, 1));
  pose.rotation[index(Joint::RightArm)] = glm::angleAxis(kArmsDown, glm::vec3(0, 0, 1));
  auto arm_weight = [&](std::size_t i) { return b.arms[i].weight() * b.arm_blend[i]; };
  float arm_busy = std::max(arm_weight(0), arm_weight(1));
  b.gait.apply(pose, 1.0f - arm_busy);
  for (planner::Hand h : {planner::Hand::Left, planner::Hand::Right}) {
    const motion::ArmController& arm = b.arms[static_cast<std::size_t>(h)];
    if (!arm.active()) continue;
    motion::Pose layer = pose;
    arm.write(layer);
    motion::blend_pose(pose, layer, motion::JointMask::arm(planner::side_of(h)),
                       arm_weight(static_cast<std::size_t>(h)));
  }
  if (b.lean > 0.0f || b.crouch > 0.0f) {
    // Bend: lower the pelvis and tip it forward, with the feet kept where the
    // gait put them by leg IK.
    motion::WorldPose feet;
    motion::forward_kinematics(b.skeleton, pose, feet);
    pose.root.y -= b.crouch;
    planner::apply_lean(pose, b.lean);
    motion::WorldPose bent;
    motion::forward_kinematics(b.skeleton, pose, bent);
    for (motion::Side side : {motion::Side::Left, motion::Side::Right}) {
      Joint ankle = side == motion::Side::Left ? Joint::LeftFoot : Joint::RightFoot;
      motion::solve_leg(b.skeleton, side, bent, feet.position[index(ankle)], 0.0f, pose,
                        feet.orientation[index(ankle)]);
    }
  }
  const attention::GazeState& g = b.gaze.state();
  pose.rotation[index(Joint::Neck)] = yaw_pitch(kNeckShare * g.head_yaw, kNeckShare * g.head_pitch);
  pose.rotation[index(Joint::Head)] =
      yaw_pitch((1 - kNeckShare) * g.head_yaw, (1 - kNeckShare) * g.head_pitch);
  if (b.head_gesture) motion::add_pose(pose, b.head_gesture->delta(), motion::JointMask::head(), 1.0f);
  pose.rotation[index(Joint::LeftEye)] = yaw_pitch(g.eye_yaw, g.eye_pitch);
  pose.rotation[index(Joint::RightEye)] = yaw_pitch(g.eye_yaw, g.eye_pitch);
  // The layers together may ask for more than a joint allows (a running arm
  // swing): every joint but the Hips, which carries the heading, is held to its
  // limits.
  for (std::size_t j = 1; j < motion::kJointCount; ++j)
    pose.rotation[j] = motion::clamp_to_limits(pose.rotation[j], b.skeleton.limits[j]);
  motion::forward_kinematics(b.skeleton, pose, b.world_pose);
}

void Simulation::move_held_objects(Agent& agent) {
  planner::AgentBody& b = agent.body;
  for (planner::Hand h : {planner::Hand::Left, planner::Hand::Right}) {
    world::ObjectId id = b.held[static_cast<std::size_t>(h)];
    const world::Object* o = world_.get(id);
    if (!o) continue;
    // The hand holds the object at its centre, a little in front of the wrist.
    glm::vec3 forward{std::sin(b.heading), 0.0f, std::cos(b.heading)};
    glm::vec3 centre = b.hand(h) + forward * kPalmOffset;
    glm::vec3 base = centre - glm::vec3(0.0f, 0.5f * o->desc.shape.size.y, 0.0f);
    world_.set_transform(id, base, b.heading, tick_);
  }
}

void Simulation::step() {
  const float dt = 1.0f / static_cast<float>(options_.fps);
  ++tick_;
  ++profile_.ticks;
  const double now = time();
  auto lap = std::chrono::steady_clock::now();
  // Adds the time since the last lap to one phase's total.
  auto split = [&lap](double& total) {
    const auto t = std::chrono::steady_clock::now();
    total += std::chrono::duration<double>(t - lap).count();
    lap = t;
  };

  // Task managers: start, advance and finish tasks; tasks post attention requests.
  for (auto& a : agents_) {
    std::vector<std::string> says;
    planner::TaskContext ctx = task_context(*a, says);
    a->tasks.step(ctx);
    for (const planner::TaskEvent& e : a->tasks.take_events()) {
      event(a->body.name, "task",
            {{"task", e.task}, {"id", e.id}, {"object", e.object.empty() ? ordered_json() : ordered_json(e.object)},
             {"status", planner::to_string(e.status)},
             {"reason", e.reason.empty() ? ordered_json() : ordered_json(e.reason)}});
      if (e.status == planner::TaskStatus::Done) ++stats_.tasks_done;
      if (e.status == planner::TaskStatus::Failed) ++stats_.tasks_failed;
      if (e.status == planner::TaskStatus::Started)
        narrate(a->body.name, "starts to " + task_phrase(e));
      else if (e.status == planner::TaskStatus::Done)
        narrate(a->body.name, "done: " + task_phrase(e));
      else if (e.status == planner::TaskStatus::Interrupted)
        narrate(a->body.name, "stops: " + task_phrase(e) + " (" + e.reason + ")");
      else if (e.status == planner::TaskStatus::Failed)
        says.push_back(e.reason.empty() ? "I couldn't " + task_phrase(e) + "." : e.reason);
      if (e.announce && !e.reason.empty()) says.push_back(e.reason);
    }
    for (const std::string& s : says) say(*a, s);
  }
  split(profile_.tasks);

  // GazeNet: arbitration and eye/head dynamics.
  for (auto& a : agents_) {
    attention::BodyFrame frame{a->body.eye(), a->body.heading};
    attention::Perception perception{world_, rays_.get(), a->body.body, tick_, &a->rng};
    a->body.gaze.update(now, dt, frame, perception);
    for (const attention::CaptureEvent& c : a->body.gaze.take_captures()) {
      event(a->body.name, "capture",
            {{"object", c.object}, {"noticed", c.noticed}, {"person", c.person},
             {"collision", c.collision}, {"probability", round4(c.probability)}});
    }
    for (const attention::GazeShift& s : a->body.gaze.take_shifts()) {
      ++stats_.gaze_shifts[static_cast<int>(s.level)];
      event(a->body.name, "gaze_shift",
            {{"level", attention::to_string(s.level)},
             {"behavior", s.behavior},
             {"target", s.target.empty() ? ordered_json() : ordered_json(s.target)},
             {"point", vec(s.point)},
             {"amplitude_deg", round4(s.amplitude_deg)},
             {"duration_s", round4(s.duration_s)},
             {"peak_velocity_dps", round4(s.peak_velocity_dps)},
             {"latency_s", round4(s.latency_s)},
             {"head_amplitude_deg", round4(s.head_amplitude_deg)},
             {"load", round4(s.load)}});
      // The terminal hears about new targets; every shift is in the trace.
      if (!s.target.empty() && s.target != a->narrated_gaze) {
        a->narrated_gaze = s.target;
        char buf[96];
        std::snprintf(buf, sizeof buf, " (%s %s, %.0f deg, head %.0f deg)",
                      attention::to_string(s.level), s.behavior.c_str(), s.amplitude_deg,
                      s.head_amplitude_deg);
        narrate(a->body.name, "looks at " + noun_phrase(s.target) + buf);
      }
    }
  }

  split(profile_.gaze);

  // Motion: locomotion moves the roots; each pose is composed from every layer.
  move_roots(dt);
  split(profile_.crowd);
  for (auto& a : agents_) {
    planner::AgentBody& b = a->body;
    b.gait.update(dt, b.root, b.heading, b.motion_effort);
    for (std::size_t i = 0; i < b.arms.size(); ++i) {
      b.arms[i].update(dt);
      b.arm_blend[i] = b.arms[i].active() ? std::min(1.0f, b.arm_blend[i] + dt / kArmFadeIn) : 0.0f;
    }
    if (b.head_gesture) b.head_gesture->update(dt);
    b.lean += std::clamp(b.lean_target - b.lean, -kLeanRate * dt, kLeanRate * dt);
    b.crouch += std::clamp(b.crouch_target - b.crouch, -kCrouchRate * dt, kCrouchRate * dt);
    compose_pose(*a);
    move_held_objects(*a);
  }
  split(profile_.pose);

  // World update: bodies follow the poses.
  for (auto& a : agents_) {
    motion::body_capsules(a->body.skeleton, a->body.world_pose, capsules_);
    world_.set_body(a->body.body, capsules_, tick_);
  }
  nav_->update(world_);
  split(profile_.world);
  rays_->update(world_);
  split(profile_.rays);

  if (tick_ % static_cast<std::uint64_t>(options_.trace_every) == 0) record_frame();
  split(profile_.trace);
}

void Simulation::record_frame() {
  ordered_json agents = ordered_json::object();
  for (const auto& a : agents_) {
    const planner::AgentBody& b = a->body;
    const attention::GazeState& g = b.gaze.state();
    ordered_json holding = ordered_json::array();
    for (const world::ObjectId& h : b.held)
      if (const world::Object* o = world_.get(h)) holding.push_back(o->desc.name);
    ordered_json tasks = ordered_json::array();
    for (const std::string& t : a->tasks.running()) tasks.push_back(t);
    agents[b.name] = {
        {"root", vec(b.root)},
        {"heading_deg", round4(b.heading * kRadToDeg)},
        {"gaze_target", g.target.empty() ? ordered_json() : ordered_json(g.target)},
        {"gaze_dir", vec(g.direction)},
        {"eye_yaw_deg", round4(g.eye_yaw * kRadToDeg)},
        {"eye_pitch_deg", round4(g.eye_pitch * kRadToDeg)},
        {"head_yaw_deg", round4(g.head_yaw * kRadToDeg)},
        {"head_pitch_deg", round4(g.head_pitch * kRadToDeg)},
        {"left_hand", vec(b.world_pose.position[index(Joint::LeftHand)])},
        {"right_hand", vec(b.world_pose.position[index(Joint::RightHand)])},
        {"holding", holding},
        {"tasks", tasks},
        {"effort", effort_json(b.effort)}};
  }
  trace_.add_frame({{"t", round4(time())}, {"agents", agents}});
}

void Simulation::run_until_idle(double max_seconds) {
  const double until = time() + max_seconds;
  do {
    step();
  } while (!idle() && time() < until);
}

}  // namespace vh::runtime
