#include "web_server.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "vh/data/read_file.h"
#include "vh/motion/skeleton.h"
#include "web_assets.h"

namespace vh::app {
namespace {

// What a request may name: the page's own files, then three.js's, by the
// path the page's import map gives them.
//
// Scripts go as "application/javascript; charset=utf-8", a type cpp-httplib
// does not compress: Debian's build would brotli-compress text/javascript on
// every request (8 s of a busy core for three.core.js), a waste on loopback.
constexpr const char* kScript = "application/javascript; charset=utf-8";
struct Asset {
  const char* path;
  const char* file;  // embedded name, or the file under the three package
  const char* type;
};
constexpr Asset kPageAssets[] = {
    {"/", "index.html", "text/html; charset=utf-8"},
    {"/index.html", "index.html", "text/html; charset=utf-8"},
    {"/style.css", "style.css", "text/css; charset=utf-8"},
    {"/viewer.js", "viewer.js", kScript},
    {"/stream.js", "stream.js", kScript},
    {"/replay.js", "replay.js", kScript},
};
constexpr Asset kThreeAssets[] = {
    {"/three/three.module.js", "build/three.module.js", kScript},
    {"/three/three.core.js", "build/three.core.js", kScript},
    {"/three/addons/loaders/GLTFLoader.js", "examples/jsm/loaders/GLTFLoader.js", kScript},
    {"/three/addons/controls/OrbitControls.js", "examples/jsm/controls/OrbitControls.js",
     kScript},
    {"/three/addons/renderers/CSS2DRenderer.js", "examples/jsm/renderers/CSS2DRenderer.js",
     kScript},
    {"/three/addons/utils/BufferGeometryUtils.js", "examples/jsm/utils/BufferGeometryUtils.js",
     kScript},
    {"/three/addons/utils/SkeletonUtils.js", "examples/jsm/utils/SkeletonUtils.js", kScript},
};

// A new viewer is sent the last this many log lines.
constexpr std::size_t kBacklog = 200;
// A stream with nothing new sends a comment this often (a dead client is
// found at the next write).
constexpr std::chrono::milliseconds kKeepAlive{2000};

void error(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_content(nlohmann::json{{"error", message}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
                  "application/json");
}

nlohmann::json joint_names() {
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t j = 0; j < motion::kJointCount; ++j) joints.push_back(motion::joint_name(static_cast<motion::Joint>(j)));
  return joints;
}

nlohmann::json status_json(const LiveStatus& s, int viewers) {
  return {{"mode", "live"},
          {"t", s.t},
          {"tick", s.tick},
          {"paused", s.paused},
          {"speed", s.speed},
          {"running_wall", s.running_wall},
          {"running_sim", s.running_sim},
          {"scheduled_sim", s.scheduled_sim},
          {"slipped", s.slipped},
          {"frames", s.frames},
          {"viewers", viewers},
          {"agents", s.agents},
          {"objects", s.objects},
          {"joints", joint_names()}};
}

// A JSON object body, or nullopt after answering 400.
std::optional<nlohmann::json> json_body(const httplib::Request& req, httplib::Response& res) {
  nlohmann::json j = nlohmann::json::parse(req.body, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error(res, 400, "expected a JSON object as the body");
    return std::nullopt;
  }
  return j;
}

}  // namespace

struct WebServer::Impl {
  LiveRun* live;  // null: a replay
  WebOptions options;
  std::string glb;
  ReplayRun replay;
  std::map<std::string, std::string> three;  // by request path; missing files absent
  std::vector<std::string> missing;
  httplib::Server server;
  std::thread thread;
  std::atomic<int> viewers{0};
  std::mutex bucket_mu;
  double tokens = kInstructionBurst;
  std::chrono::steady_clock::time_point refilled = std::chrono::steady_clock::now();

  Impl(LiveRun* l, std::vector<std::uint8_t> scene, WebOptions o, ReplayRun r)
      : live(l), options(std::move(o)), glb(scene.begin(), scene.end()), replay(std::move(r)) {}

  bool take_token() {
    std::lock_guard lock(bucket_mu);
    auto now = std::chrono::steady_clock::now();
    tokens = std::min(kInstructionBurst,
                      tokens + std::chrono::duration<double>(now - refilled).count() * kInstructionsPerSecond);
    refilled = now;
    if (tokens < 1.0) return false;
    tokens -= 1.0;
    return true;
  }

  void routes();
  void stream(httplib::Response& res);
  void instruct(const httplib::Request& req, httplib::Response& res);
  void bml(const httplib::Request& req, httplib::Response& res);
  bool known_agent(const std::string& agent, httplib::Response& res);
  bool admitted(httplib::Response& res);
  void answer(std::future<std::string> reply, httplib::Response& res);
  void control(const httplib::Request& req, httplib::Response& res);
};

WebServer::WebServer(LiveRun* live, std::vector<std::uint8_t> scene_glb, WebOptions options, ReplayRun replay)
    : impl_(std::make_unique<Impl>(live, std::move(scene_glb), std::move(options), std::move(replay))) {
  for (const Asset& a : kThreeAssets) {
    std::string path = impl_->options.three_dir + "/" + a.file;
    data::FileBytes f = data::read_regular_file(path, kMaxAssetBytes);
    if (f.problem == data::FileProblem::None) impl_->three[a.path] = std::move(f.bytes);
    else impl_->missing.push_back(path);
  }
  impl_->routes();
}

WebServer::~WebServer() { stop(); }

std::vector<std::string> WebServer::missing_assets() const { return impl_->missing; }
int WebServer::viewers() const { return impl_->viewers; }

void WebServer::Impl::routes() {
  // Streams hold a thread each for as long as they last; the rest are short.
  server.new_task_queue = [] { return new httplib::ThreadPool(kMaxViewers + 16); };
  server.set_payload_max_length(kMaxRequestBytes);
  server.set_write_timeout(kWriteTimeoutSeconds, 0);
  server.set_read_timeout(kWriteTimeoutSeconds, 0);
  server.set_default_headers({{"X-Content-Type-Options", "nosniff"}, {"Cache-Control", "no-store"}});

  for (const Asset& a : kPageAssets) {
    std::optional<std::string_view> bytes = web::embedded_file(a.file);
    if (!bytes) throw std::logic_error(std::string("web asset not embedded: ") + a.file);
    server.Get(a.path, [bytes, type = a.type](const httplib::Request&, httplib::Response& res) {
      res.set_content(bytes->data(), bytes->size(), type);
    });
  }
  for (const Asset& a : kThreeAssets)
    server.Get(a.path, [this, path = std::string(a.path), type = a.type](const httplib::Request&,
                                                                          httplib::Response& res) {
      auto it = three.find(path);
      if (it == three.end())
        return error(res, 404, "three.js is not installed beside this build (" + options.three_dir +
                                   "); run scripts/setup.sh");
      res.set_content(it->second, type);
    });
  server.Get("/scene.glb", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(glb, "model/gltf-binary");
  });
  if (!live) {
    // A replay: the page plays the glb's animation and reads the trace; there
    // is no simulation to stream, instruct or control.
    server.Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(replay.state_json, "application/json");
    });
    server.Get("/api/trace", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(replay.trace, "application/json");
    });
    auto not_live = [](const httplib::Request&, httplib::Response& res) {
      error(res, 409, "this is a replay of a finished run: there is nothing live to stream or instruct");
    };
    server.Get("/api/stream", not_live);
    server.Post("/api/instruct", not_live);
    server.Post("/api/bml", not_live);
    server.Post("/api/control", not_live);
  } else {
    server.Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(status_json(live->status(), viewers).dump(), "application/json");
    });
    server.Get("/api/stream", [this](const httplib::Request&, httplib::Response& res) { stream(res); });
    server.Post("/api/instruct", [this](const httplib::Request& req, httplib::Response& res) { instruct(req, res); });
    server.Post("/api/bml", [this](const httplib::Request& req, httplib::Response& res) { bml(req, res); });
    server.Post("/api/control", [this](const httplib::Request& req, httplib::Response& res) { control(req, res); });
  }
  // Anything else: a message, not an empty page. (413 and 400 from the
  // library itself come here too.)
  server.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    std::string what = res.status == 404 ? "no such page: " + req.path.substr(0, 200)
                       : res.status == 413 ? "request body over " + std::to_string(kMaxRequestBytes) + " bytes"
                                           : "bad request";
    error(res, res.status, what);
  });
  server.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
    error(res, 500, "internal error");
  });
}

void WebServer::Impl::stream(httplib::Response& res) {
  if (++viewers > kMaxViewers) {
    --viewers;
    return error(res, 503, "too many viewers (" + std::to_string(kMaxViewers) + "); try again later");
  }
  // Counts the viewer until the provider (and every copy of it) is gone.
  std::shared_ptr<void> seat(nullptr, [this](void*) { --viewers; });
  auto cursor = std::make_shared<Broadcast::Cursor>(live->broadcast().join(kBacklog));
  auto first = std::make_shared<bool>(true);
  res.set_chunked_content_provider(
      "text/event-stream", [this, seat, cursor, first](std::size_t, httplib::DataSink& sink) {
        std::string out;
        if (*first) {
          // Reconnect after a second if the stream breaks.
          out = "retry: 1000\n\n";
          *first = false;
        }
        if (!live->broadcast().next(*cursor, out, kKeepAlive)) {
          sink.done();
          return true;
        }
        if (out.empty()) out = ": keep-alive\n\n";
        return sink.write(out.data(), out.size());
      });
}

// 400 unless `agent` is empty or in the scene.
bool WebServer::Impl::known_agent(const std::string& agent, httplib::Response& res) {
  if (agent.empty()) return true;
  std::vector<std::string> names = live->status().agents;
  if (std::find(names.begin(), names.end(), agent) != names.end()) return true;
  error(res, 400, "no agent named '" + agent.substr(0, 100) + "' in the scene");
  return false;
}

// 429 past the instruction rate.
bool WebServer::Impl::admitted(httplib::Response& res) {
  if (take_token()) return true;
  error(res, 429, "too many instructions; at most " + std::to_string(int(kInstructionsPerSecond)) + " a second");
  return false;
}

// The simulation thread's reply: "error: ..." is a 400, anything else the
// reply. A line is handled at the next tick; seconds mean the simulation is stuck.
void WebServer::Impl::answer(std::future<std::string> reply, httplib::Response& res) {
  if (reply.wait_for(std::chrono::seconds(5)) != std::future_status::ready)
    return error(res, 503, "the simulation did not answer in time");
  std::string r = reply.get();
  if (r.rfind("error: ", 0) == 0) return error(res, 400, r.substr(7, r.find_last_not_of('\n') - 6));
  res.set_content(nlohmann::json{{"reply", r}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
                  "application/json");
}

void WebServer::Impl::instruct(const httplib::Request& req, httplib::Response& res) {
  auto body = json_body(req, res);
  if (!body) return;
  auto text = body->find("text");
  if (text == body->end() || !text->is_string())
    return error(res, 400, "expected {\"text\": \"an instruction\", \"agent\": \"a name (optional)\"}");
  std::string agent;
  if (auto a = body->find("agent"); a != body->end() && !a->is_null()) {
    if (!a->is_string()) return error(res, 400, "\"agent\" must be a name");
    agent = a->get<std::string>();
  }
  if (!known_agent(agent, res) || !admitted(res)) return;
  answer(live->post(text->get<std::string>(), agent, Origin::Page), res);
}

// A BML block from a dialogue manager or the page: the body is the <bml>
// XML itself (at most kMaxRequestBytes, as every body); ?agent=NAME says who a
// block with no characterId is for. Its feedback streams with the log.
void WebServer::Impl::bml(const httplib::Request& req, httplib::Response& res) {
  const std::string agent = req.has_param("agent") ? req.get_param_value("agent") : std::string();
  if (!known_agent(agent, res)) return;
  if (req.body.empty()) return error(res, 400, "expected a <bml> block as the request body");
  if (!admitted(res)) return;
  answer(live->post_bml(req.body, agent), res);
}

void WebServer::Impl::control(const httplib::Request& req, httplib::Response& res) {
  auto body = json_body(req, res);
  if (!body) return;
  auto paused = body->find("paused");
  auto speed = body->find("speed");
  if (paused == body->end() && speed == body->end())
    return error(res, 400, "expected {\"paused\": true|false} and/or {\"speed\": 0.25 to 4}");
  if (paused != body->end() && !paused->is_boolean()) return error(res, 400, "\"paused\" must be true or false");
  if (speed != body->end()) {
    if (!speed->is_number() || !(speed->get<double>() >= kMinSpeed && speed->get<double>() <= kMaxSpeed))
      return error(res, 400, "\"speed\" must be a number from 0.25 to 4");
    live->set_speed(speed->get<double>());
  }
  if (paused != body->end()) live->set_paused(paused->get<bool>());
  res.set_content(status_json(live->status(), viewers).dump(), "application/json");
}

int WebServer::start() {
  int port = impl_->options.port;
  if (port == 0) {
    port = impl_->server.bind_to_any_port(impl_->options.host);
    if (port < 0) throw std::runtime_error("cannot listen on " + impl_->options.host + " (any port)");
  } else if (!impl_->server.bind_to_port(impl_->options.host, port)) {
    throw std::runtime_error("cannot listen on " + impl_->options.host + ":" + std::to_string(port) +
                             " (in use, or not an address of this machine); try --port");
  }
  impl_->thread = std::thread([this] { impl_->server.listen_after_bind(); });
  return port;
}

void WebServer::stop() {
  if (impl_->live) impl_->live->broadcast().close();
  impl_->server.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

}  // namespace vh::app
