#include "live.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "vh/base/diagnostic.h"
#include "vh/io/gltf_writer.h"
#include "vh/runtime/bml.h"

namespace vh::app {
namespace {

using Clock = std::chrono::steady_clock;
using Seconds = std::chrono::duration<double>;

// Streamed numbers keep 4 decimals: 0.1 mm, 1e-4 of a quaternion component;
// finer than a pixel and a third of the bytes of full floats.
double r4(double x) { return std::round(x * 1e4) / 1e4; }
nlohmann::json vec3(const glm::vec3& v) { return {r4(v.x), r4(v.y), r4(v.z)}; }

std::string trimmed(const std::string& s) {
  std::size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// The commands a page may send: those that only read.
bool page_may_run(const std::string& line) {
  std::string cmd = line.substr(0, line.find(' '));
  return cmd == ":help" || cmd == ":scene" || cmd == ":agents" || cmd == ":objects";
}

std::future<std::string> ready_reply(std::string text) {
  std::promise<std::string> p;
  p.set_value(std::move(text));
  return p.get_future();
}

}  // namespace

LiveRun::LiveRun(LiveOptions options) : options_(std::move(options)), broadcast_(kLogLines) {}

LiveRun::~LiveRun() { stop(); }

std::vector<std::uint8_t> LiveRun::start() {
  std::promise<std::vector<std::uint8_t>> ready;
  auto glb = ready.get_future();
  thread_ = std::thread([this, p = std::move(ready)]() mutable { thread_main(std::move(p)); });
  return glb.get();
}

void LiveRun::stop() {
  stop_ = true;
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void LiveRun::thread_main(std::promise<std::vector<std::uint8_t>> ready) {
  ready_.emplace(std::move(ready));
  try {
    runtime::RunOptions o;
    o.scene_desc = &options_.scene;
    o.fps = options_.fps;
    o.seed = options_.seed;
    o.write_outputs = false;
    o.open_ended = true;
    o.on_tick = [this](runtime::Simulation& sim) { return on_tick(sim); };
    o.on_narration = [this](const runtime::Narration& n) {
      log("narration", n.agent, n.text, n.t);
      if (options_.on_terminal) options_.on_terminal(runtime::format_narration(n));
    };
    runtime::run_story(options_.story, o);
  } catch (const std::exception& e) {
    stopped(std::current_exception(), e.what());
  } catch (...) {
    stopped(std::current_exception(), "unknown error");
  }
  session_.reset();
  {
    // Lines still queued are answered, not dropped: their posters wait.
    std::lock_guard lock(mu_);
    for (Job& j : jobs_) j.run(nullptr);
    jobs_.clear();
  }
  finished_ = true;
  wake_.notify_all();
}

void LiveRun::stopped(std::exception_ptr error, const std::string& what) {
  if (ready_) {
    ready_->set_exception(error);
    ready_.reset();
    return;
  }
  const std::string line = "the simulation stopped: " + what;
  log("system", "", line, status().t);
  if (options_.on_terminal) options_.on_terminal("vhuman: " + line);
}

bool LiveRun::on_tick(runtime::Simulation& sim) {
  const auto now0 = Clock::now();
  if (!session_) {
    session_ = std::make_unique<runtime::Session>(options_.scene, sim);
    std::lock_guard lock(mu_);
    sim.world().for_each([&](const world::Object& o) {
      objects_.push_back({o.id, o.desc.name, o.desc.position, o.desc.yaw, false});
      status_.objects.push_back(o.desc.name);
    });
    for (const auto& a : sim.agents()) status_.agents.push_back(a->body.name);
    last_running_wall_ = now0;
    reanchor_ = true;
  } else {
    std::lock_guard lock(mu_);
    status_.running_sim += 1.0 / sim.fps();  // the step since the last call
  }
  if (ready_) {
    ready_->set_value(scene_glb(sim));
    ready_.reset();
  }
  const double dt = 1.0 / sim.fps();
  const Seconds frame_every(1.0 / kStreamHz);
  while (true) {
    run_jobs(session_.get());
    if (stop_ || session_->quit()) {
      session_.reset();
      return false;
    }
    auto now = Clock::now();
    if (now >= next_frame_wall_) {
      publish_frame(sim);
      // On a fixed grid, so the rate does not drift below kStreamHz; after a
      // stall the grid starts again from now.
      next_frame_wall_ += std::chrono::duration_cast<Clock::duration>(frame_every);
      if (next_frame_wall_ < now) next_frame_wall_ = now + std::chrono::duration_cast<Clock::duration>(frame_every);
    }
    std::unique_lock lock(mu_);
    if (!paused_) {
      status_.running_wall += Seconds(now - last_running_wall_).count();
      status_.scheduled_sim += Seconds(now - last_running_wall_).count() * speed_;
    }
    last_running_wall_ = now;
    if (reanchor_) {
      anchor_wall_ = now;
      anchor_sim_ = sim.time();
      reanchor_ = false;
    }
    const auto until_frame = next_frame_wall_;
    if (paused_) {
      wake_.wait_until(lock, until_frame);
      continue;
    }
    // When the tick about to run ends on the wall clock.
    auto due = anchor_wall_ + std::chrono::duration_cast<Clock::duration>(
                                  Seconds((sim.time() + dt - anchor_sim_) / speed_));
    if (now >= due) {
      double lag = Seconds(now - due).count();
      if (lag > kMaxLagSeconds) {
        status_.slipped += lag;
        reanchor_ = true;
      }
      return true;
    }
    wake_.wait_until(lock, std::min(due, until_frame));
  }
}

void LiveRun::run_jobs(runtime::Session* session) {
  std::deque<Job> jobs;
  {
    std::lock_guard lock(mu_);
    jobs.swap(jobs_);
  }
  for (Job& j : jobs) j.run(session);
}

// Queues work for the simulation thread; its result is the reply. Refused at
// once when the run has stopped or too much is waiting.
std::future<std::string> LiveRun::queue(std::function<std::string(runtime::Session&)> work) {
  auto reply = std::make_shared<std::promise<std::string>>();
  auto future = reply->get_future();
  std::lock_guard lock(mu_);
  if (finished_) return ready_reply("error: the simulation has stopped\n");
  if (jobs_.size() >= kMaxPendingLines) return ready_reply("error: too many lines waiting; try again in a moment\n");
  jobs_.push_back({[reply, work = std::move(work)](runtime::Session* session) {
    reply->set_value(session ? work(*session) : std::string("error: the simulation has stopped\n"));
  }});
  wake_.notify_all();
  return future;
}

std::future<std::string> LiveRun::post(std::string line, std::string addressee, Origin origin) {
  std::string text = trimmed(line);
  if (origin == Origin::Page && !text.empty() && text.front() == ':' && !page_may_run(text))
    return ready_reply("error: '" + text.substr(0, text.find(' ')) +
                       "' is for the terminal; the page may use :help, :scene, :agents and :objects\n");
  return queue([this, line = std::move(line), addressee = std::move(addressee), origin,
                text](runtime::Session& session) {
    if (!text.empty() && text.front() != ':') {
      log("instruction", addressee, (origin == Origin::Page ? "(page) " : "(terminal) ") + text,
          session.sim().time());
      // The terminal hears what the page says, as the page sees what the terminal says.
      if (origin == Origin::Page && options_.on_terminal)
        options_.on_terminal("(page" + (addressee.empty() ? std::string() : ", to " + addressee) + ") " + text);
    }
    return session.handle(line, addressee);
  });
}

std::future<std::string> LiveRun::post_bml(std::string xml, std::string character) {
  return queue([this, xml = std::move(xml), character = std::move(character)](runtime::Session& session) {
    try {
      runtime::BmlBlock block = runtime::parse_bml(xml, "<bml>");
      const std::string id = block.id;
      log("instruction", character, "(page) BML block '" + id + "'", session.sim().time());
      if (options_.on_terminal) options_.on_terminal("(page) BML block '" + id + "'");
      session.sim().bml().post(std::move(block), character);
      return "posted BML block '" + id + "'\n";
    } catch (const InputError& e) {
      return std::string("error: ") + e.what() + "\n";
    }
  });
}

std::vector<std::string> LiveRun::completions(const std::string& prefix) {
  auto out = std::make_shared<std::promise<std::vector<std::string>>>();
  auto future = out->get_future();
  {
    std::lock_guard lock(mu_);
    if (finished_) return {};
    jobs_.push_back({[out, prefix](runtime::Session* session) {
      out->set_value(session ? session->completions(prefix) : std::vector<std::string>{});
    }});
  }
  wake_.notify_all();
  // A tick is milliseconds; a second means the thread is gone or stuck.
  if (future.wait_for(std::chrono::seconds(1)) != std::future_status::ready) return {};
  return future.get();
}

void LiveRun::set_paused(bool paused) {
  {
    std::lock_guard lock(mu_);
    if (paused_ == paused) return;
    paused_ = paused;
    reanchor_ = true;
  }
  wake_.notify_all();
  log("system", "", paused ? "paused" : "resumed", status().t);
}

void LiveRun::set_speed(double speed) {
  if (!(speed >= kMinSpeed && speed <= kMaxSpeed))
    throw std::invalid_argument("speed must be from 0.25 to 4");
  {
    std::lock_guard lock(mu_);
    if (speed_ == speed) return;
    speed_ = speed;
    reanchor_ = true;
  }
  wake_.notify_all();
  char text[32];
  std::snprintf(text, sizeof text, "speed x%g", speed);
  log("system", "", text, status().t);
}

LiveStatus LiveRun::status() const {
  std::lock_guard lock(mu_);
  LiveStatus s = status_;
  s.paused = paused_;
  s.speed = speed_;
  s.frames = broadcast_.frames_published();
  return s;
}

void LiveRun::log(const std::string& kind, const std::string& agent, const std::string& text, double t) {
  nlohmann::json j = {{"kind", kind}, {"t", r4(t)}, {"agent", agent}, {"text", text}};
  // Invalid UTF-8 (a terminal line) is replaced, not thrown on.
  broadcast_.publish_log(j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

void LiveRun::publish_frame(const runtime::Simulation& sim) {
  nlohmann::json agents = nlohmann::json::array();
  std::vector<std::string> names;
  for (const auto& a : sim.agents()) {
    const planner::AgentBody& b = a->body;
    nlohmann::json pose = nlohmann::json::array();
    for (const glm::quat& q : b.pose.rotation) {
      glm::quat n = glm::normalize(q);
      pose.insert(pose.end(), {r4(n.x), r4(n.y), r4(n.z), r4(n.w)});
    }
    const auto& g = b.gaze.state();
    agents.push_back({{"name", b.name},
                      {"root", vec3(b.root)},
                      {"hips", vec3(b.pose.root)},
                      {"heading", r4(b.heading)},
                      {"pose", std::move(pose)},
                      {"eye", vec3(b.eye())},
                      {"gaze", vec3(g.direction)},
                      {"target", g.target},
                      {"tasks", a->tasks.running()}});
    names.push_back(b.name);
  }
  nlohmann::json objects = nlohmann::json::array();
  for (TrackedObject& t : objects_) {
    const world::Object* o = sim.world().get(t.id);
    t.streamed = t.streamed || !o || o->desc.position != t.position || o->desc.yaw != t.yaw;
    if (!t.streamed) continue;
    if (o)
      objects.push_back({{"name", t.name}, {"position", vec3(o->desc.position)}, {"yaw", r4(o->desc.yaw)}});
    else
      objects.push_back({{"name", t.name}, {"gone", true}});
  }
  LiveStatus s = status();
  nlohmann::json frame = {{"t", r4(sim.time())}, {"tick", sim.tick()}, {"paused", s.paused},
                          {"speed", s.speed},    {"agents", std::move(agents)}, {"objects", std::move(objects)}};
  broadcast_.publish_frame(frame.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  std::lock_guard lock(mu_);
  status_.t = sim.time();
  status_.tick = sim.tick();
  status_.agents = std::move(names);
}

std::vector<std::uint8_t> LiveRun::scene_glb(const runtime::Simulation& sim) const {
  io::GltfRecorder rec(sim.world(), static_cast<float>(sim.fps()));
  std::vector<io::GltfAgentFrame> frames;
  for (const auto& a : sim.agents()) {
    glm::vec3 color = world::AgentDesc{}.color;
    for (const auto& d : options_.scene.agents)
      if (d.name == a->body.name) color = d.color;
    frames.push_back({a->body.name, &a->body.skeleton, &a->body.pose, color});
  }
  rec.sample(sim.world(), frames);
  return rec.glb();
}

}  // namespace vh::app
