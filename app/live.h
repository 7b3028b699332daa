#pragma once
// The live run behind `vhuman serve`: a storyboard (or an empty one) played on
// its own thread at real time × a speed, with the REPL's session over the same
// simulation. Lines from the terminal and the page are queued to that thread
// and handled between ticks, so the simulation is only ever touched by it;
// what it shows goes out through a Broadcast (pose frames, narration) and a
// callback for the terminal.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "broadcast.h"
#include "vh/runtime/session.h"
#include "vh/runtime/story.h"
#include "vh/runtime/story_runner.h"
#include "vh/world/scene.h"

namespace vh::app {

// Simulation speed: simulated seconds per wall second.
inline constexpr double kMinSpeed = 0.25;
inline constexpr double kMaxSpeed = 4.0;
// Pose frames go out this often, per wall second, on a fixed grid: above the
// 30 a second the page needs, with room for a busy machine's late wake-ups.
// At speed 1 and 60 ticks a second a frame is 1.5 ticks on; each carries its
// simulated time, and the page interpolates.
inline constexpr double kStreamHz = 40.0;
// When the simulation falls this far behind its wall clock (seconds: a tick
// that took long, a machine that is busy) it stops catching up and counts the
// time as slipped instead of running ticks back to back.
inline constexpr double kMaxLagSeconds = 0.25;
// Lines waiting for the simulation thread; past this a line is refused.
inline constexpr std::size_t kMaxPendingLines = 64;
// Narration lines kept for viewers that join late or fall behind.
inline constexpr std::size_t kLogLines = 512;

// Where a line came from: the terminal may do everything the REPL does; the
// page may instruct and ask (:help, :scene, :agents, :objects) but not write
// files or stop the server.
enum class Origin { Terminal, Page };

struct LiveOptions {
  runtime::Story story;          // what to play (empty: nothing scripted)
  world::SceneDesc scene;        // the scene it plays in
  std::optional<int> fps;        // override the story's
  std::optional<std::uint64_t> seed;
  // A line for the terminal (narration, what the page said); called on the
  // simulation thread, and on others (pause, speed).
  std::function<void(const std::string&)> on_terminal;
};

// What the page's status shows and the load test reads.
struct LiveStatus {
  double t = 0.0;            // simulated seconds
  std::uint64_t tick = 0;
  bool paused = false;
  double speed = 1.0;
  double running_wall = 0.0;  // wall seconds spent not paused
  double running_sim = 0.0;   // simulated seconds advanced in them
  double scheduled_sim = 0.0; // simulated seconds the clock asked for in them (wall × speed)
  double slipped = 0.0;       // wall seconds the simulation could not keep up with
  std::uint64_t frames = 0;   // pose frames published
  std::vector<std::string> agents;   // in the frames' order
  std::vector<std::string> objects;  // as the scene's glb has them
};

class LiveRun {
 public:
  explicit LiveRun(LiveOptions options);
  ~LiveRun();  // stops and joins
  LiveRun(const LiveRun&) = delete;
  LiveRun& operator=(const LiveRun&) = delete;

  // Starts the simulation thread and waits for the first tick: returns the
  // scene as glTF bytes (io::GltfRecorder, one sample), or rethrows what
  // stopped the run before it (a malformed story: vh::InputError).
  std::vector<std::uint8_t> start();
  // Ends the run at the next tick and joins the thread. Idempotent.
  void stop();
  // True once the thread has finished (stop(), :quit from the terminal, or an error).
  bool finished() const { return finished_; }

  // Queues a line for the session; the future gets its reply (may be empty;
  // narration follows in the log). Refused lines get an "error: ..." reply
  // at once. addressee: the agent a line naming nobody is for.
  std::future<std::string> post(std::string line, std::string addressee, Origin origin);
  // Queues a BML 1.0 block (XML text) for the realizer; the reply says it was
  // posted, or "error: <bml>:LINE:COL: ..." when it cannot be read. Its
  // feedback (blockProgress, syncPointProgress, warningFeedback) follows in
  // the log, as it happens. character: who a block naming nobody is for.
  std::future<std::string> post_bml(std::string xml, std::string character);
  // Tab completion on the simulation thread (empty if it does not answer in time).
  std::vector<std::string> completions(const std::string& prefix);

  void set_paused(bool paused);
  // Throws std::invalid_argument outside [kMinSpeed, kMaxSpeed].
  void set_speed(double speed);

  LiveStatus status() const;
  Broadcast& broadcast() { return broadcast_; }

 private:
  // A queued line or question; run with the session, or with null once the
  // run has ended (so its poster still gets an answer).
  struct Job {
    std::function<void(runtime::Session*)> run;
  };
  std::future<std::string> queue(std::function<std::string(runtime::Session&)> work);
  void thread_main(std::promise<std::vector<std::uint8_t>> ready);
  // What ended the run early: before the first tick, start() rethrows it;
  // after, it is told to the terminal and the page.
  void stopped(std::exception_ptr error, const std::string& what);
  // The story runner's per-tick hook.
  bool on_tick(runtime::Simulation& sim);
  void run_jobs(runtime::Session* session);
  void publish_frame(const runtime::Simulation& sim);
  void log(const std::string& kind, const std::string& agent, const std::string& text, double t);
  std::vector<std::uint8_t> scene_glb(const runtime::Simulation& sim) const;

  LiveOptions options_;
  Broadcast broadcast_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> finished_{false};

  mutable std::mutex mu_;  // guards what follows
  std::condition_variable wake_;
  std::deque<Job> jobs_;
  bool paused_ = false;
  double speed_ = 1.0;
  bool reanchor_ = true;  // the clock changed: pace from now
  LiveStatus status_;

  // Simulation thread only.
  std::unique_ptr<runtime::Session> session_;
  std::optional<std::promise<std::vector<std::uint8_t>>> ready_;
  std::chrono::steady_clock::time_point anchor_wall_, next_frame_wall_, last_running_wall_;
  double anchor_sim_ = 0.0;
  // The objects as the glb has them; one that has moved or gone since is
  // streamed from then on.
  struct TrackedObject {
    world::ObjectId id;
    std::string name;
    glm::vec3 position{0.0f};
    float yaw = 0.0f;
    bool streamed = false;
  };
  std::vector<TrackedObject> objects_;
};

}  // namespace vh::app
