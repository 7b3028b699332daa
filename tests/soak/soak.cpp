// Soak test (docs/reliability.md): many agents take a seeded random stream of
// well-formed instructions (and some that must be refused) on the default scene
// for a long simulated time. Every tick it checks the invariants that a long
// run breaks first:
//  * every agent's root, heading, pose, world pose and gaze state are finite;
//  * every joint rotation is within its limits (Skeleton::limits) widened by
//    --tolerance radians;
//  * no task other than the open-ended ones (watch/track/monitor/follow) stays
//    running for more than --task-bound simulated seconds;
//  * after a final "stop" every agent is idle within 5 s;
//  * resident memory (/proc/self/statm) grows by at most --rss-bound MB over
//    the second half of the run: the first half is the warm-up (every agent's
//    view buffers, the trace's in-memory text filling up to its bound), after
//    which nothing is meant to grow. It is also read at a quarter and three
//    quarters of the run, for the report.
// Exit code 0 and "soak: passed" when all hold; 1 with the first violation.
//   vh_soak [--agents N] [--seconds S] [--seed K] [--fps F] [--tolerance R]
//           [--head-tolerance R] [--task-bound S] [--rss-bound MB] [--hold MB]
// --hold MB makes the soak itself keep MB of touched memory, a little every
// tick of the second half: a leak of known size the RSS check must catch.
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "vh/motion/skeleton.h"
#include "vh/base/diagnostic.h"
#include "vh/runtime/simulation.h"
#include "vh/world/scene.h"

// Under AddressSanitizer RSS says nothing about leaks: freed memory waits in
// its quarantine (up to 256 MB) and glibc's heap counters read 0. The memory
// check is for the plain build; ASan reports real leaks itself.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

namespace {

using vh::runtime::Agent;
using vh::runtime::Simulation;

struct Options {
  int agents = 10;
  double seconds = 30.0;
  std::uint64_t seed = 1;
  int fps = 60;
  float tolerance = 0.02f;   // radians beyond a joint limit that still pass
  float head_tolerance = -1.0f;  // the same for the Head joint; < 0: `tolerance`
  double task_bound = 90.0;  // seconds a bounded task may run
  double rss_bound_mb = 8.0;  // MB over the second half: docs/reliability.md says why
  double hold_mb = 0.0;  // MB the soak itself allocates and keeps over the second half (checks the check)
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "vh_soak: %s\nusage: vh_soak [--agents N] [--seconds S] [--seed K] [--fps F] "
               "[--tolerance R] [--head-tolerance R] [--task-bound S] [--rss-bound MB] [--hold MB]\n",
               why);
  std::exit(2);
}

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string flag = argv[i];
    if (i + 1 >= argc) usage(("missing value after " + flag).c_str());
    char* end = nullptr;
    double v = std::strtod(argv[++i], &end);
    if (*end != '\0' || !std::isfinite(v) || v <= 0) usage(("bad value for " + flag).c_str());
    if (flag == "--agents") o.agents = static_cast<int>(v);
    else if (flag == "--seconds") o.seconds = v;
    else if (flag == "--seed") o.seed = static_cast<std::uint64_t>(v);
    else if (flag == "--fps") o.fps = static_cast<int>(v);
    else if (flag == "--tolerance") o.tolerance = static_cast<float>(v);
    else if (flag == "--head-tolerance") o.head_tolerance = static_cast<float>(v);
    else if (flag == "--task-bound") o.task_bound = v;
    else if (flag == "--rss-bound") o.rss_bound_mb = v;
    else if (flag == "--hold") o.hold_mb = v;
    else usage(("unknown option " + flag).c_str());
  }
  if (o.head_tolerance < 0.0f) o.head_tolerance = o.tolerance;
  if (o.agents < 1 || o.agents > 50) usage("--agents is 1 to 50");
  if (o.fps < 1 || o.fps > 1000) usage("--fps is 1 to 1000");
  if (o.seconds * o.fps < 4) usage("--seconds times --fps is under 4 ticks: no checkpoints");
  return o;
}

double rss_mb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// Bytes the program has allocated and not freed, MB (glibc's count): unlike
// RSS it leaves out pages the allocator keeps after a free, so the two
// together tell a live grower from allocator slack. -1 without glibc 2.33+.
double heap_mb() {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
  struct mallinfo2 mi = mallinfo2();
  return static_cast<double>(mi.uordblks + mi.hblkhd) / (1024.0 * 1024.0);
#else
  return -1.0;
#endif
}

// Names unlikely to be English words the parser knows.
const char* const kNames[] = {
    "cleo", "dara", "eli",  "finn", "gus",  "hana", "ivo",  "jax",  "kira", "lev",  "mira", "nico",
    "oona", "pia",  "quin", "rosa", "sami", "tova", "uma",  "vito", "wren", "xena", "yuri", "zara",
    "abe",  "bea",  "cato", "dex",  "edda", "fia",  "gil",  "hugo", "ines", "joel", "kofi", "lina",
    "milo", "nell", "otto", "pax",  "rhea", "saul", "teo",  "ulla", "vera", "wim",  "yara", "zeno"};

// Adds agents on free floor spots of the room, away from furniture and others.
void add_agents(Simulation& sim, int total, std::mt19937_64& rng) {
  std::vector<vh::world::Aabb> obstacles;
  sim.world().for_each([&](const vh::world::Object& o) {
    if (o.desc.category == "floor" || o.desc.category == "rug") return;
    obstacles.push_back(sim.world().bounds(o.id));
  });
  std::vector<glm::vec3> taken;
  for (const auto& a : sim.agents()) taken.push_back(a->body.root);
  std::uniform_real_distribution<float> x(-4.4f, 4.4f), z(-3.4f, 3.4f), h(1.55f, 1.9f), yaw(-3.1f, 3.1f);
  std::size_t next_name = 0;
  for (int tries = 0; static_cast<int>(sim.agents().size()) < total; ++tries) {
    if (tries > 100000) usage("no room for that many agents");
    glm::vec3 p(x(rng), 0.0f, z(rng));
    bool free = true;
    for (const auto& b : obstacles)
      if (p.x > b.min.x - 0.5f && p.x < b.max.x + 0.5f && p.z > b.min.z - 0.5f && p.z < b.max.z + 0.5f) free = false;
    for (const glm::vec3& q : taken)
      if (glm::distance(p, q) < 0.8f) free = false;
    if (!free) continue;
    vh::world::AgentDesc d;
    d.name = kNames[next_name++];
    d.position = p;
    d.heading = yaw(rng);
    d.height = h(rng);
    sim.add_agent(d);
    taken.push_back(p);
  }
}

// Noun phrases for the scene's objects ("the red cup", "the shelf").
struct Things {
  std::vector<std::string> all, graspable, supports, movable;
};

Things things_of(const vh::world::World& world) {
  Things t;
  world.for_each([&](const vh::world::Object& o) {
    const auto& d = o.desc;
    if (d.category == "floor" || d.category == "wall") return;
    std::string np = d.adjectives.empty() ? "the " + d.category : "the " + d.adjectives.front() + " " + d.category;
    t.all.push_back(np);
    if (d.flags & vh::world::kGraspable) t.graspable.push_back(np);
    if (d.flags & vh::world::kSupport) t.supports.push_back(np);
    if (d.flags & vh::world::kMovable) t.movable.push_back(np);
  });
  return t;
}

template <class T>
const T& pick(const std::vector<T>& v, std::mt19937_64& rng) {
  return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)];
}

// One instruction for `who`: a movement, manipulation, search, watch, look,
// question, stop, or one the agent must refuse (unknown word or object).
std::string instruction(const std::string& who, const std::vector<std::string>& names, const Things& t,
                        std::mt19937_64& rng) {
  const std::string& obj = pick(t.all, rng);
  switch (std::uniform_int_distribution<int>(0, 16)(rng)) {
    case 0: return who + ", walk to " + obj;
    case 1: return who + ", run to " + obj;
    case 2: return who + ", walk slowly to " + obj + " and look at " + pick(t.all, rng);
    case 3: return who + ", pick up " + pick(t.graspable, rng);
    case 4: return who + ", pick up " + pick(t.graspable, rng) + " and put it on " + pick(t.supports, rng);
    case 5: return who + ", put " + pick(t.graspable, rng) + " on " + pick(t.supports, rng);
    case 6: return who + ", look for " + pick(t.graspable, rng);
    case 7: return who + ", watch " + (t.movable.empty() ? obj : pick(t.movable, rng));
    case 8: return who + ", watch " + pick(names, rng);
    case 9: return who + ", look at " + obj;
    case 10: return who + ", glance at " + obj + " then wave";
    case 11: return who + ", where is " + obj + "?";
    case 12: return who + ", what are you doing?";
    case 13: return who + ", what are you holding?";
    case 14: return who + ", stop";
    case 15: return who + ", frobnicate " + obj;
    default: return who + ", walk to the unicorn";
  }
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

// The first broken invariant of an agent's body, or "".
std::string check_body(const Agent& a, float tolerance, float head_tolerance) {
  const auto& b = a.body;
  if (!finite(b.root) || !std::isfinite(b.heading)) return "root or heading is not finite";
  if (!finite(b.pose.root)) return "pose.root is not finite";
  for (std::size_t j = 0; j < vh::motion::kJointCount; ++j) {
    const char* name = vh::motion::joint_name(static_cast<vh::motion::Joint>(j));
    if (!finite(b.pose.rotation[j])) return std::string("pose rotation of ") + name + " is not finite";
    if (!finite(b.world_pose.position[j]) || !finite(b.world_pose.orientation[j]))
      return std::string("world pose of ") + name + " is not finite";
    float tol = j == vh::motion::index(vh::motion::Joint::Head) ? head_tolerance : tolerance;
    if (!vh::motion::within_limits(b.pose.rotation[j], b.skeleton.limits[j], tol)) {
      glm::vec3 e = vh::motion::joint_angles(b.pose.rotation[j]);
      const auto& l = b.skeleton.limits[j];
      char buf[256];
      std::snprintf(buf, sizeof buf, "%s angles (%.3f, %.3f, %.3f) rad beyond limits [%.3f..%.3f, %.3f..%.3f, %.3f..%.3f]",
                    name, e.x, e.y, e.z, l.min.x, l.max.x, l.min.y, l.max.y, l.min.z, l.max.z);
      return buf;
    }
  }
  const auto& g = b.gaze.state();
  for (float v : {g.gaze_yaw, g.gaze_pitch, g.head_yaw, g.head_pitch, g.eye_yaw, g.eye_pitch, g.load})
    if (!std::isfinite(v)) return "gaze state angle or load is not finite";
  if (!finite(g.direction)) return "gaze direction is not finite";
  return "";
}

// How far (radians) a rotation's joint angles lie outside the limits, worst axis.
float excess(const glm::quat& q, const vh::motion::JointLimits& l) {
  glm::vec3 e = vh::motion::joint_angles(q);
  float worst = 0.0f;
  for (int k = 0; k < 3; ++k) worst = std::max({worst, l.min[k] - e[k], e[k] - l.max[k]});
  return worst;
}

bool open_ended(const std::string& task) {
  return task == "watch" || task == "track" || task == "monitor" || task == "follow";
}

}  // namespace

int main(int argc, char** argv) {
  Options opt = parse_options(argc, argv);
  auto wall_start = std::chrono::steady_clock::now();
  std::mt19937_64 rng(opt.seed);
  vh::runtime::SimOptions so;
  so.fps = opt.fps;
  so.seed = opt.seed;
  so.trace_every = opt.fps * 10;  // a trace frame every 10 s: the soak watches memory, not the trace
  so.said_seconds = 60.0;         // nothing here reads further back; hours of speech would grow
  try {
    Simulation sim(vh::world::default_scene(), so);
    add_agents(sim, opt.agents, rng);
    std::vector<std::string> names = sim.agent_names();
    Things things = things_of(sim.world());

    const auto ticks = static_cast<std::uint64_t>(opt.seconds * opt.fps);
    // Each agent hears an instruction every 2 to 8 s.
    std::uniform_real_distribution<double> gap(2.0, 8.0);
    std::vector<double> next_at;
    for (std::size_t i = 0; i < names.size(); ++i) next_at.push_back(gap(rng) * 0.5);
    // Per agent and task name, the start times (seconds) of the instances
    // running, oldest first. Only names are visible, so when fewer run than
    // before the oldest are taken to have ended: the oldest time kept is then
    // never later than the real start of the oldest instance still running.
    std::vector<std::map<std::string, std::deque<double>>> running_since(names.size());
    std::vector<std::string> last_instruction(names.size());  // for the failure report
    std::array<float, vh::motion::kJointCount> worst_excess{};  // radians, over all agents and ticks
    long instructions = 0;
    // RSS (MB) at a quarter, half and three quarters of the ticks, then at the end.
    std::array<double, 4> rss{}, heap{};
    std::array<bool, 3> rss_taken{};
    std::vector<std::vector<char>> held;  // --hold
    const auto hold_per_tick = static_cast<std::size_t>(opt.hold_mb * 1024.0 * 1024.0 / static_cast<double>(ticks - ticks / 2));
    auto fail = [&](const std::string& agent, const std::string& what) {
      std::fprintf(stderr, "soak: FAILED at t=%.3f s (tick %llu), %s%s\n", sim.time(),
                   static_cast<unsigned long long>(sim.tick()), agent.empty() ? "" : (agent + ": ").c_str(),
                   what.c_str());
      for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] != agent) continue;
        std::string tasks;
        for (const std::string& t : sim.agents()[i]->tasks.running()) tasks += " " + t;
        std::fprintf(stderr, "soak: last instruction \"%s\"; running:%s\n", last_instruction[i].c_str(),
                     tasks.empty() ? " nothing" : tasks.c_str());
      }
      std::exit(1);
    };

    for (std::uint64_t k = 0; k < ticks; ++k) {
      for (std::size_t i = 0; i < names.size(); ++i) {
        if (sim.time() < next_at[i]) continue;
        last_instruction[i] = instruction(names[i], names, things, rng);
        sim.instruct(last_instruction[i], names[i]);
        ++instructions;
        next_at[i] = sim.time() + gap(rng);
      }
      sim.step();
      (void)sim.take_narration();
      const auto& agents = sim.agents();
      for (std::size_t i = 0; i < agents.size() && i < names.size(); ++i) {
        std::string broken = check_body(*agents[i], opt.tolerance, opt.head_tolerance);
        if (!broken.empty()) fail(names[i], broken);
        const auto& body = agents[i]->body;
        for (std::size_t j = 0; j < vh::motion::kJointCount; ++j)
          worst_excess[j] = std::max(worst_excess[j], excess(body.pose.rotation[j], body.skeleton.limits[j]));
        std::map<std::string, std::size_t> now;
        for (const std::string& t : agents[i]->tasks.running()) ++now[t];
        auto& since = running_since[i];
        for (auto it = since.begin(); it != since.end();)
          it = now.count(it->first) ? std::next(it) : since.erase(it);
        for (const auto& [t, count] : now) {
          std::deque<double>& starts = since[t];
          while (starts.size() > count) starts.pop_front();
          while (starts.size() < count) starts.push_back(sim.time());
          if (!open_ended(t) && sim.time() - starts.front() > opt.task_bound)
            fail(names[i], "task '" + t + "' has run for over " + std::to_string(opt.task_bound) + " s");
        }
      }
      for (std::size_t q = 0; q < rss_taken.size(); ++q)
        if (!rss_taken[q] && (k + 1) * 4 >= ticks * (q + 1)) {
          rss[q] = rss_mb();
          heap[q] = heap_mb();
          rss_taken[q] = true;
        }
      if (hold_per_tick > 0 && k + 1 > ticks / 2) held.emplace_back(hold_per_tick, static_cast<char>(k | 1));
    }
    rss[3] = rss_mb();
    heap[3] = heap_mb();
    const double rss_growth = rss[3] - rss[1];

    for (const std::string& n : names) sim.instruct(n + ", stop", n);
    for (int k = 0; k < 5 * opt.fps && !sim.idle(); ++k) sim.step();
    for (const auto& a : sim.agents())
      if (!a->tasks.idle()) fail(a->body.name, "still busy 5 s after \"stop\"");

    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const auto& st = sim.stats();
    std::printf("soak: %zu agents, %.1f s simulated at %d fps, %ld instructions, tasks %d done %d failed\n",
                names.size(), opt.seconds, opt.fps, instructions, st.tasks_done, st.tasks_failed);
    std::printf("soak: RSS %.1f / %.1f / %.1f / %.1f MB at 1/4, 1/2, 3/4 and the end; %+.1f MB over the second half "
                "(bound +%.1f MB); %.1f s wall\n",
                rss[0], rss[1], rss[2], rss[3], rss_growth, opt.rss_bound_mb, wall);
    std::printf("soak: heap in use %.1f / %.1f / %.1f / %.1f MB at the same points\n", heap[0], heap[1], heap[2],
                heap[3]);
    const auto& trace = sim.trace();
    std::printf("soak: trace %zu events, %zu frames: %.1f MB in its temporary file, %.1f MB in memory\n",
                trace.event_count(), trace.frame_count(), static_cast<double>(trace.spilled_bytes()) / (1024.0 * 1024.0),
                static_cast<double>(trace.buffered_bytes()) / (1024.0 * 1024.0));
    for (std::size_t j = 0; j < vh::motion::kJointCount; ++j)
      if (worst_excess[j] > 1e-3f)
        std::printf("soak: %s went up to %.3f rad beyond its limits\n",
                    vh::motion::joint_name(static_cast<vh::motion::Joint>(j)), worst_excess[j]);
    if (kAddressSanitizer) {
      std::printf("soak: memory not judged: AddressSanitizer keeps freed memory in quarantine, so RSS grows\n");
    } else if (rss_growth > opt.rss_bound_mb) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "resident memory grew by %.1f MB over the second half (%.1f -> %.1f MB), over the bound of %.1f MB",
                    rss_growth, rss[1], rss[3], opt.rss_bound_mb);
      fail("", buf);
    }
    if (st.tasks_done == 0) fail("", "no task ever finished");
  } catch (const vh::InputError& e) {
    std::fprintf(stderr, "soak: FAILED: InputError escaped: %s\n", e.what());
    return 1;
  }
  std::printf("soak: passed\n");
  return 0;
}
