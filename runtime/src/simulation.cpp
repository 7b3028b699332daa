#include "vh/runtime/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "answers.h"
#include "vh/base/angles.h"
#include "vh/attention/gaze_params.h"
#include "vh/motion/pose_job.h"
#include "vh/planner/planner.h"
#include "vh/runtime/bml.h"

namespace vh::runtime {
namespace {


// A held object's centre sits this far in front of the wrist, metres (the palm).
constexpr float kPalmOffset = 0.06f;
// An arm task's layer fades in over this long, seconds (eased by the pose
// job; the motion starts where the hand is, so this only hides the twist).
constexpr float kArmFadeIn = 0.05f;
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

// FNV-1a: a name hash that is the same on every platform and library.
std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}


}  // namespace

Simulation::Simulation(const world::SceneDesc& scene, SimOptions options)
    : options_(options),
      world_(scene),
      recorder_(options.fps, options.seed),
      narrator_([this](std::string_view name) {
        return std::any_of(agents_.begin(), agents_.end(), [&](const auto& a) { return a->body.name == name; });
      }) {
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

// Locomotion moves the roots: each walk steers, the crowd keeps them apart.
void Simulation::stage_locomotion(float dt) {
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
  compose_pose(*a);
  world_.set_body(a->body.body, motion::body_capsules(a->body.skeleton, a->body.world_pose), tick_);
  io::AgentInfo info{d.name, d.height, d.effort, {}};
  for (const auto& [k, v] : d.params) info.parameters.emplace_back(k, v.value);
  recorder_.add_agent(info);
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
  emit("", io::WorldEvent{text});
  report();
}

Simulation::~Simulation() = default;

BmlRealizer& Simulation::bml() {
  if (!bml_) bml_ = std::make_unique<BmlRealizer>(*this);
  return *bml_;
}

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
  }) && (!bml_ || bml_->idle());
}

std::vector<Narration> Simulation::take_narration() {
  std::vector<Narration> out;
  out.swap(narration_);
  return out;
}

void Simulation::write_trace(const std::string& path) const { recorder_.writer().write(path, time()); }

void Simulation::say(Agent& agent, const std::string& text) {
  // Voiced as a say task's line is (stage_tasks): an answer is heard too.
  bml().voice_line(agent.body.name, text, time());
  emit(agent.body.name, io::SayEvent{text, {}, {}, {}, 0.0});
  report();
}

void Simulation::emit(const std::string& agent, io::EventData data) {
  events_.push_back({time(), agent, std::move(data)});
}

void Simulation::report() {
  for (; reported_ < events_.size(); ++reported_) {
    io::SimEvent& e = events_[reported_];
    if (auto* say = std::get_if<io::SayEvent>(&e.data)) {
      if (!say->failed_task.empty()) say->text = narrator_.could_not(say->failed_task, say->failed_object);
      said_.push_back({e.t, e.agent, say->text});
      while (said_.front().t < e.t - options_.said_seconds) said_.pop_front();
    } else if (const auto* task = std::get_if<planner::TaskEvent>(&e.data)) {
      if (task->status == planner::TaskStatus::Done) ++stats_.tasks_done;
      if (task->status == planner::TaskStatus::Failed) ++stats_.tasks_failed;
    } else if (const auto* shift = std::get_if<attention::GazeShift>(&e.data)) {
      ++stats_.gaze_shifts[static_cast<int>(shift->level)];
    }
    if (options_.record_trace) recorder_.record(e);
    narrator_.narrate(e, narration_);
  }
}

bool searches_for_absent(const parser::ParseResult& result) {
  if (result.pars.size() != 1 || result.pars.front().action != "look_for" || result.absent.empty()) return false;
  for (std::size_t k = 0; k < result.diagnostics.size(); ++k) {
    const parser::Diagnostic& d = result.diagnostics[k];
    if (d.severity == parser::Diagnostic::Severity::Warning) continue;
    if (d.severity != parser::Diagnostic::Severity::Error ||
        std::find(result.absent.begin(), result.absent.end(), k) == result.absent.end())
      return false;
  }
  return true;
}

bool Simulation::instruct(std::string_view text, std::string_view addressee) {
  if (agents_.empty()) {
    emit("", io::NoticeEvent{"There is nobody in the scene to instruct."});
    report();
    return false;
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
  emit(to ? to->body.name : "", io::InstructionEvent{std::string(text)});
  report();

  const bool search_absent = searches_for_absent(result);
  for (const parser::Diagnostic& d : result.diagnostics) {
    if (d.severity == parser::Diagnostic::Severity::Warning || search_absent) continue;
    if (to) say(*to, d.message);
  }
  // A question waits for its answer; only an error means the line failed.
  if (!result.ok() && !search_absent)
    return std::none_of(result.diagnostics.begin(), result.diagnostics.end(), [](const parser::Diagnostic& d) {
      return d.severity == parser::Diagnostic::Severity::Error;
    });
  bool carried_out = true;
  for (const par::Par& p : result.pars) {
    Agent* who = p.agent.empty() ? to : agent(p.agent);
    if (!who) continue;
    emit(who->body.name, io::ParEvent{p});
    report();
    carried_out = act(*who, p) && carried_out;
  }
  return carried_out;
}

bool Simulation::act(Agent& agent, const par::Par& par) {
  if (par.action == "answer") {
    say(agent, answer(*this, agent, par));
    return true;
  }
  if (par.action == "stop") {
    // "don't …" asks for nothing to start; there is nothing running to stop.
    if (par.purpose == "avoid") return true;
    std::vector<planner::SpokenLine> says;
    planner::TaskContext ctx = task_context(agent, says);
    auto named = [&](const planner::Task& t) {
      if (par.subactions.empty()) return true;
      return std::any_of(par.subactions.begin(), par.subactions.end(),
                         [&](const par::Par& s) { return s.action == t.name(); });
    };
    agent.tasks.stop(ctx, named, par.purpose == "cancel" ? "cancelled" : "told to stop");
    return true;
  }
  planner::Plan plan = planner::expand(par, agent.body, world_);
  if (!plan.error.empty()) {
    say(agent, plan.error);
    return false;
  }
  agent.tasks.submit(std::move(plan.steps), par.queued);
  return true;
}

planner::TaskContext Simulation::task_context(Agent& agent, std::vector<planner::SpokenLine>& says) {
  return planner::TaskContext{agent.body, world_, time(), 1.0f / static_cast<float>(options_.fps),
                              says, agent.intent, nav_.get(), bodies_, rays_.get(), tick_};
}

void Simulation::compose_pose(Agent& agent) {
  planner::AgentBody& b = agent.body;
  const attention::GazeState& g = b.gaze.state();
  motion::PoseJob job;
  job.skeleton = &b.skeleton;
  job.root = b.root;
  job.heading = b.heading;
  job.gait = &b.gait;
  for (std::size_t i = 0; i < b.arms.size(); ++i) job.arms[i] = {&b.arms[i], b.arms[i].weight() * b.arm_blend[i]};
  job.lean = b.lean;
  job.crouch = b.crouch;
  job.sit = b.sit;
  job.seat_height = b.seat_height;
  job.head_yaw = g.head_yaw;
  job.head_pitch = g.head_pitch;
  job.eye_yaw = g.eye_yaw;
  job.eye_pitch = g.eye_pitch;
  job.head_gesture = b.head_gesture ? &*b.head_gesture : nullptr;
  job.lid_close = std::clamp(g.eyelid, 0.0f, 1.0f);
  job.jaw_open = bml_ ? bml_->jaw_open(b.name, time()) : 0.0f;
  job.pose = &b.pose;
  job.world_pose = &b.world_pose;
  job.Run();
}

void Simulation::move_held_objects(Agent& agent) {
  planner::AgentBody& b = agent.body;
  for (planner::Hand h : {planner::Hand::Left, planner::Hand::Right}) {
    world::ObjectId id = b.held[static_cast<std::size_t>(h)];
    const world::Object* o = world_.get(id);
    if (!o) continue;
    // The hand holds the object at its centre, a little in front of the wrist.
    glm::vec3 centre = b.hand(h) + forward(b.heading) * kPalmOffset;
    glm::vec3 base = centre - glm::vec3(0.0f, 0.5f * o->desc.shape.size.y, 0.0f);
    world_.set_transform(id, base, b.heading, tick_);
  }
}

void Simulation::step() {
  const float dt = 1.0f / static_cast<float>(options_.fps);
  ++tick_;
  ++profile_.ticks;
  events_.clear();
  reported_ = 0;
  const double now = time();
  auto lap = std::chrono::steady_clock::now();
  // Adds the time since the last lap to one stage's total.
  auto split = [&lap](double& total) {
    const auto t = std::chrono::steady_clock::now();
    total += std::chrono::duration<double>(t - lap).count();
    lap = t;
  };
  if (bml_) bml_->before_tasks();
  stage_tasks();
  if (bml_) bml_->after_tasks();
  split(profile_.tasks);
  stage_attention(now, dt);
  split(profile_.gaze);
  stage_locomotion(dt);
  split(profile_.crowd);
  stage_pose(dt);
  split(profile_.pose);
  stage_world_sync();
  split(profile_.world);
  rays_->update(world_);
  split(profile_.rays);
  if (options_.record_trace && tick_ % static_cast<std::uint64_t>(options_.trace_every) == 0) stage_record();
  report();
  split(profile_.trace);
}

// Tasks start, advance and finish, and post their attention requests; what
// they say and how they end are the stage's events.
void Simulation::stage_tasks() {
  for (auto& a : agents_) {
    std::vector<planner::SpokenLine> says;
    a->intent = {};
    planner::TaskContext ctx = task_context(*a, says);
    a->tasks.step(ctx);
    std::vector<io::SayEvent> lines;
    // Every line said is voiced (eSpeak NG): its audio and the jaw's visemes.
    for (const planner::SpokenLine& s : says) bml().voice_line(a->body.name, s.text, ctx.now);
    for (planner::SpokenLine& s : says) lines.push_back({std::move(s.text), {}, {}, std::move(s.to), s.seconds});
    for (planner::TaskEvent& e : a->tasks.take_events()) {
      if (e.status == planner::TaskStatus::Failed)
        lines.push_back(e.reason.empty() ? io::SayEvent{{}, e.task, e.object, {}, 0.0}
                                         : io::SayEvent{e.reason, {}, {}, {}, 0.0});
      if (e.announce && !e.reason.empty()) lines.push_back({e.reason, {}, {}, {}, 0.0});
      emit(a->body.name, std::move(e));
    }
    for (io::SayEvent& l : lines) emit(a->body.name, std::move(l));
  }
}

// GazeNet: perception, arbitration and eye/head dynamics.
void Simulation::stage_attention(double now, float dt) {
  for (auto& a : agents_) {
    attention::BodyFrame frame{a->body.eye(), a->body.heading};
    attention::Perception perception{world_, rays_.get(), a->body.body, tick_, &a->rng};
    a->body.gaze.update(now, dt, frame, perception);
    for (attention::CaptureEvent& c : a->body.gaze.take_captures()) emit(a->body.name, std::move(c));
    for (attention::GazeShift& s : a->body.gaze.take_shifts()) {
      std::string from = s.averted_from;
      emit(a->body.name, std::move(s));
      if (!from.empty()) emit(a->body.name, io::GazeAversionEvent{std::move(from)});
    }
    for (attention::Blink& b : a->body.gaze.take_blinks()) emit(a->body.name, b);
  }
  mutual_gaze(now);
}

// Two agents whose gazes rest on each other (neither in a saccade) are in
// mutual gaze; its start and end are events of the first of the two.
void Simulation::mutual_gaze(double now) {
  // Which agent each body is (bodies that are no agent's: null).
  std::vector<const Agent*> of_body(world_.bodies().size(), nullptr);
  for (const auto& a : agents_)
    if (a->body.body >= 0 && static_cast<std::size_t>(a->body.body) < of_body.size()) of_body[a->body.body] = a.get();
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    Agent& a = *agents_[i];
    const attention::GazeState& g = a.body.gaze.state();
    std::string with;
    if (g.target_body >= 0 && static_cast<std::size_t>(g.target_body) < of_body.size() && !g.saccade)
      if (const Agent* b = of_body[g.target_body]; b && b != &a) {
        const attention::GazeState& h = b->body.gaze.state();
        if (h.target_body == a.body.body && !h.saccade) with = b->body.name;
      }
    if (with == a.mutual_with) continue;
    // The pair is reported under whichever of the two comes first.
    auto first = [&](const std::string& other) {
      for (std::size_t j = 0; j < i; ++j)
        if (agents_[j]->body.name == other) return false;
      return true;
    };
    if (!a.mutual_with.empty() && first(a.mutual_with))
      emit(a.body.name, io::MutualGazeEvent{a.mutual_with, false, now - a.mutual_since});
    if (!with.empty() && first(with)) emit(a.body.name, io::MutualGazeEvent{with, true, 0.0});
    a.mutual_with = with;
    a.mutual_since = now;
  }
}

// Each pose is composed from every layer; held objects follow the hands.
void Simulation::stage_pose(float dt) {
  for (auto& a : agents_) {
    planner::AgentBody& b = a->body;
    b.gait.update(dt, b.root, b.heading, a->intent.locomotion_effort.value_or(b.effort));
    for (std::size_t i = 0; i < b.arms.size(); ++i) {
      b.arms[i].update(dt);
      b.arm_blend[i] = b.arms[i].active() ? std::min(1.0f, b.arm_blend[i] + dt / kArmFadeIn) : 0.0f;
    }
    if (b.head_gesture) b.head_gesture->update(dt);
    b.follow_posture(dt, a->intent.posture, a->intent.posture_seconds);
    // The walk turned the body after attention ran: eyes and head take the
    // turn up before the pose is built, so the fixation holds in the world.
    b.gaze.follow_body(b.heading);
    compose_pose(*a);
    move_held_objects(*a);
  }
}

// Bodies follow the poses; the nav mesh sees what moved. (The ray scene's
// refit follows, timed on its own.)
void Simulation::stage_world_sync() {
  for (auto& a : agents_) {
    motion::body_capsules(a->body.skeleton, a->body.world_pose, capsules_);
    world_.set_body(a->body.body, capsules_, tick_);
  }
  nav_->update(world_);
}

// A trace frame of every agent's state.
void Simulation::stage_record() {
  io::FrameSample frame{time(), {}};
  frame.agents.reserve(agents_.size());
  for (const auto& a : agents_) {
    const planner::AgentBody& b = a->body;
    const attention::GazeState& g = b.gaze.state();
    io::AgentSample& s = frame.agents.emplace_back();
    s.name = b.name;
    s.root = b.root;
    s.heading = b.heading;
    s.eye = b.eye();
    s.gaze_target = g.target;
    s.gaze_dir = g.direction;
    s.eye_yaw = g.eye_yaw;
    s.eye_pitch = g.eye_pitch;
    s.head_yaw = g.head_yaw;
    s.head_pitch = g.head_pitch;
    s.eyelid = g.eyelid;
    s.jaw = bml_ ? bml_->jaw_open(b.name, time()) : 0.0f;
    s.left_hand = b.world_pose.position[motion::index(motion::Joint::LeftHand)];
    s.right_hand = b.world_pose.position[motion::index(motion::Joint::RightHand)];
    for (const world::ObjectId& h : b.held)
      if (const world::Object* o = world_.get(h)) s.holding.push_back(o->desc.name);
    s.tasks = a->tasks.running();
    s.effort = b.effort;
  }
  recorder_.record(frame);
}

void Simulation::run_until_idle(double max_seconds) {
  const double until = time() + max_seconds;
  do {
    step();
  } while (!idle() && time() < until);
}

}  // namespace vh::runtime
