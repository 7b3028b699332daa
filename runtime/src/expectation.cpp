#include "vh/runtime/expectation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "story_refs.h"
#include "story_text.h"
#include "vh/runtime/bml.h"
#include "vh/runtime/simulation.h"

namespace vh::runtime {
namespace {

using story_text::LineError;
using story_text::trim;

constexpr float kRadToDeg = 57.2957795f;

const std::vector<std::string> kVerbs = {"looks", "is", "reaches", "holds", "says", "sees", "never", "always"};
const char* kPredicates =
    "'AGENT looks at X', 'AGENT is near X', 'AGENT reaches X', 'AGENT holds X', 'AGENT is doing "
    "ACTION', 'AGENT is idle', 'AGENT says \"TEXT\"', 'AGENT sees X' or 'X is on Y' "
    "(with 'never' or 'always' before the verb)";

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}
std::string fmt(const char* f, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

// "walking" / "looking at" / "look at" → "walk" / "look_at": task names.
bool same_action(std::string want, const std::string& task) {
  std::replace(want.begin(), want.end(), ' ', '_');
  if (want == task) return true;
  std::string t = task, rest;
  if (auto u = t.find('_'); u != std::string::npos) {
    rest = t.substr(u);
    t = t.substr(0, u);
  }
  for (const std::string& form : {t + "ing", (t.empty() ? t : t.substr(0, t.size() - 1)) + "ing",
                                   t + (t.empty() ? "" : std::string(1, t.back())) + "ing"})
    if (want == form + rest) return true;
  return false;
}

Predicate parse_predicate(std::string_view text) {
  Predicate p;
  auto w = story_text::words(text);
  if (w.empty()) throw LineError(text, std::string("expected a predicate: ") + kPredicates);
  // "X is on Y": X may be several words.
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    if (w[i] == "is" && w[i + 1] == "on") {
      p.kind = Predicate::Kind::On;
      std::string_view subject = trim(text.substr(0, static_cast<std::size_t>(w[i].data() - text.data())));
      p.subject = std::string(subject);
      p.subject_loc.column = static_cast<int>(subject.data() - text.data());
      std::string_view obj = story_text::after_word(text, w[i + 1]);
      if (obj.empty()) throw LineError(text.substr(text.size()), "expected what X is on after 'is on'");
      p.object = std::string(obj);
      p.object_loc.column = static_cast<int>(obj.data() - text.data());
      return p;
    }
  }
  // BML feedback: "bml1:g1 stroke", "bml1 end" or "bml1:g1:stroke".
  if (w.size() <= 2 && (w[0].find(':') != std::string_view::npos || (w.size() == 2 && (w[1] == "start" || w[1] == "end")))) {
    p.kind = Predicate::Kind::Bml;
    p.subject = std::string(w[0]);
    p.object = w.size() == 2 ? std::string(w[0]) + ":" + std::string(w[1]) : std::string(w[0]);
    return p;
  }
  p.subject = story_text::lower(w[0]);
  p.subject_loc.column = 0;
  std::size_t i = 1;
  auto mode_word = [&] {
    if (i < w.size() && (w[i] == "never" || w[i] == "always")) {
      p.mode = w[i] == "never" ? Predicate::Mode::Never : Predicate::Mode::Always;
      ++i;
    }
  };
  mode_word();
  bool is = i < w.size() && w[i] == "is";
  if (is) {
    ++i;
    mode_word();
  }
  if (i >= w.size()) throw LineError(text.substr(text.size()), std::string("expected a predicate: ") + kPredicates);
  std::string_view verb = w[i];
  auto rest_after = [&](std::string_view word) { return story_text::after_word(text, word); };
  auto object = [&](std::string_view after, const char* what) {
    std::string_view obj = rest_after(after);
    if (obj.empty()) throw LineError(text.substr(text.size()), std::string("expected ") + what + " after '" +
                                                                    std::string(after) + "'");
    p.object = std::string(obj);
    p.object_loc.column = static_cast<int>(obj.data() - text.data());
  };
  if (is) {
    if (verb == "near") { p.kind = Predicate::Kind::Near; object(verb, "what the agent is near"); }
    else if (verb == "doing") { p.kind = Predicate::Kind::Doing; object(verb, "an action (like 'walk')"); p.object = story_text::lower(p.object); }
    else if (verb == "idle") {
      p.kind = Predicate::Kind::Idle;
      if (i + 1 < w.size()) throw LineError(w[i + 1], "unexpected '" + std::string(w[i + 1]) + "' after 'idle'");
    } else {
      throw LineError(verb, "expected 'near', 'doing' or 'idle' after 'is', got '" + story_text::shown(verb) + "'" +
                                story_text::did_you_mean(verb, {"near", "doing", "idle"}));
    }
    return p;
  }
  if (verb == "looks") {
    if (i + 1 >= w.size() || w[i + 1] != "at")
      throw LineError(i + 1 < w.size() ? w[i + 1] : text.substr(text.size()), "expected 'looks at X'");
    p.kind = Predicate::Kind::LooksAt;
    object(w[i + 1], "what the agent looks at");
  } else if (verb == "reaches") {
    p.kind = Predicate::Kind::Near;
    object(verb, "what the agent reaches");
  } else if (verb == "holds") {
    p.kind = Predicate::Kind::Holds;
    object(verb, "what the agent holds");
  } else if (verb == "sees") {
    p.kind = Predicate::Kind::Sees;
    object(verb, "what the agent sees");
  } else if (verb == "says") {
    p.kind = Predicate::Kind::Says;
    std::string_view q = rest_after(verb);
    if (q.size() < 2 || q.front() != '"' || q.back() != '"')
      throw LineError(q.empty() ? text.substr(text.size()) : q, "expected the words in double quotes after 'says' "
                                                                "(like says \"table\")");
    p.text = std::string(q.substr(1, q.size() - 2));
  } else {
    throw LineError(verb, "expected a predicate after '" + std::string(w[0]) + "': " + kPredicates + ", got '" +
                              story_text::shown(verb) + "'" + story_text::did_you_mean(verb, kVerbs));
  }
  return p;
}

// Angle in degrees between dir (unit) and the nearest point of box seen from
// eye, found by alternating projection between the ray and the box (the two are
// convex, so it converges to their closest points).
float angle_to_box(const glm::vec3& eye, const glm::vec3& dir, const world::Aabb& box) {
  glm::vec3 p = glm::clamp(eye, box.min, box.max);
  for (int k = 0; k < 32; ++k) {
    float s = std::max(0.0f, glm::dot(p - eye, dir));
    glm::vec3 next = glm::clamp(eye + dir * s, box.min, box.max);
    if (glm::distance(next, p) < 1e-5f) {
      p = next;
      break;
    }
    p = next;
  }
  glm::vec3 to = p - eye;
  float len = glm::length(to);
  if (len < 1e-6f) return 0.0f;
  return std::acos(std::clamp(glm::dot(to / len, dir), -1.0f, 1.0f)) * kRadToDeg;
}

float footprint_distance(const glm::vec3& root, const world::Aabb& b) {
  float dx = std::max({b.min.x - root.x, 0.0f, root.x - b.max.x});
  float dz = std::max({b.min.z - root.z, 0.0f, root.z - b.max.z});
  return std::sqrt(dx * dx + dz * dz);
}

const Agent* find_agent(const Simulation& sim, const std::string& name) {
  for (const auto& a : sim.agents())
    if (a->body.name == name) return a.get();
  return nullptr;
}

std::string where(const glm::vec3& p) { return fmt("(%.2f, ", p.x) + fmt("%.2f)", p.z); }

}  // namespace

Expectation parse_expectation(std::string_view text, const SourceLoc& at) {
  Expectation e;
  e.text = std::string(trim(text));
  // Errors are located relative to `at`, the column where `text` starts.
  auto fail = [&](std::string_view where_, const std::string& msg) -> InputError {
    SourceLoc l = at;
    l.column += static_cast<int>(where_.data() - text.data());
    return InputError(l, msg);
  };
  auto end = text.substr(text.size());
  const char* form = "expected 'expect at T:', 'expect by T:' or 'expect between T1 and T2:' and a predicate";
  std::size_t colon = text.find(':');
  auto w = story_text::words(colon == std::string_view::npos ? text : text.substr(0, colon));
  if (w.empty()) throw fail(end, form);
  if (colon == std::string_view::npos) throw fail(end, std::string(form) + " (missing ':')");
  auto time = [&](std::string_view s) {
    auto t = story_text::seconds(s);
    if (!t) throw fail(s, "expected a time in seconds, got '" + story_text::shown(s) + "'");
    return *t;
  };
  if (w[0] == "at" || w[0] == "by") {
    if (w.size() != 2) throw fail(w.size() > 2 ? w[2] : text.substr(colon), std::string("expected 'expect ") +
                                                                            std::string(w[0]) + " T:'");
    e.window = w[0] == "at" ? Expectation::Window::At : Expectation::Window::By;
    e.t2 = time(w[1]);
    e.t1 = e.window == Expectation::Window::At ? e.t2 : 0.0;
  } else if (w[0] == "between") {
    if (w.size() != 4 || w[2] != "and")
      throw fail(w.size() > 2 ? w[2] : text.substr(colon), "expected 'expect between T1 and T2:'");
    e.window = Expectation::Window::Between;
    e.t1 = time(w[1]);
    e.t2 = time(w[3]);
    if (e.t2 < e.t1) throw fail(w[3], "expected the second time to be after the first");
  } else {
    throw fail(w[0], std::string(form) + ", got '" + story_text::shown(w[0]) + "'" +
                         story_text::did_you_mean(w[0], {"at", "by", "between"}));
  }
  std::string_view pred = trim(text.substr(colon + 1));
  try {
    e.predicate = parse_predicate(pred.empty() ? text.substr(text.size()) : pred);
  } catch (const LineError& le) {
    throw fail(le.at, le.what());
  }
  int base = at.column + static_cast<int>(pred.data() - text.data());
  e.predicate.subject_loc = {at.file, at.line, base + e.predicate.subject_loc.column};
  e.predicate.object_loc = {at.file, at.line, base + e.predicate.object_loc.column};
  return e;
}

Observation observe_predicate(const Predicate& p, const Simulation& sim, double since) {
  Observation o;
  const world::World& w = sim.world();
  using K = Predicate::Kind;
  if (p.kind == K::On) {
    Ref a = resolve(sim, p.subject), b = resolve(sim, p.object);
    if (a.kind != Ref::Kind::Object || b.kind != Ref::Kind::Object || !w.get(a.object) || !w.get(b.object)) {
      o.seen = a.kind == Ref::Kind::Object && w.get(a.object) ? display(b) + " is not in the scene"
                                                             : p.subject + " is not in the scene";
      return o;
    }
    o.holds = w.is_on(a.object, b.object);
    glm::vec3 c = w.bounds(a.object).center();
    o.seen = display(a) + (o.holds ? " is on " : " is not on ") + display(b) + ", its centre at " +
             fmt("(%.2f, ", c.x) + fmt("%.2f, ", c.y) + fmt("%.2f)", c.z);
    return o;
  }
  if (p.kind == K::Bml) {
    const BmlRealizer* bml = sim.bml_realizer();
    auto at = bml ? bml->reached(p.object) : std::nullopt;
    o.holds = at && *at <= sim.time() + 1e-9;
    o.seen = o.holds ? p.object + fmt(" reached at %.4f s", *at) : p.object + " not reached";
    return o;
  }
  const Agent* ag = find_agent(sim, p.subject);
  if (!ag) {
    o.seen = p.subject + " is not in the scene";
    return o;
  }
  const planner::AgentBody& body = ag->body;
  auto target = [&](Ref& r) -> bool {
    r = resolve(sim, p.object);
    if (r.kind == Ref::Kind::Object && w.get(r.object)) return true;
    if (r.kind == Ref::Kind::Agent && r.agent) return true;
    o.seen = (r.kind == Ref::Kind::None ? "'" + p.object + "'" : display(r)) + " is not in the scene";
    return false;
  };
  auto bounds = [&](const Ref& r) {
    return r.kind == Ref::Kind::Object ? w.bounds(r.object) : body_bounds(w, r.agent->body.body);
  };
  switch (p.kind) {
    case K::LooksAt: {
      Ref r;
      if (!target(r)) return o;
      const attention::GazeState& g = body.gaze.state();
      float angle = angle_to_box(body.eye(), glm::normalize(g.direction), bounds(r));
      o.holds = angle <= kGazeToleranceDeg;
      o.measure = angle;
      std::string on = g.target.empty() ? "no named target" : display(resolve(sim, g.target));
      o.seen = p.subject + "'s gaze on " + on + ", " + fmt("%.1f deg from ", angle) + display(r);
      return o;
    }
    case K::Near: {
      Ref r;
      if (!target(r)) return o;
      float d = r.kind == Ref::Kind::Object
                    ? footprint_distance(body.root, w.bounds(r.object))
                    : glm::length(glm::vec2(body.root.x - r.agent->body.root.x, body.root.z - r.agent->body.root.z));
      o.holds = d <= kNearDistance;
      o.measure = d;
      o.seen = p.subject + " at " + where(body.root) + fmt(", %.2f m from ", d) + display(r);
      return o;
    }
    case K::Holds: {
      Ref r;
      if (!target(r)) return o;
      std::string held;
      for (const world::ObjectId& h : body.held)
        if (const world::Object* obj = w.get(h)) {
          held += (held.empty() ? "" : " and ") + display({Ref::Kind::Object, h, nullptr, obj->desc.name, {}});
          if (r.kind == Ref::Kind::Object && h == r.object) o.holds = true;
        }
      o.seen = p.subject + " holding " + (held.empty() ? "nothing" : held);
      return o;
    }
    case K::Doing:
    case K::Idle: {
      std::vector<std::string> running = ag->tasks.running();
      std::string list;
      for (const std::string& t : running) {
        list += (list.empty() ? "" : ", ") + t;
        if (p.kind == K::Doing && same_action(p.object, t)) o.holds = true;
      }
      if (p.kind == K::Idle) o.holds = ag->tasks.idle() && !body.locomotion.active();
      o.seen = p.subject + (list.empty() ? (body.locomotion.active() ? " moving with no task" : " doing nothing")
                                         : " doing " + list);
      return o;
    }
    case K::Says: {
      std::string want = story_text::lower(p.text), lines;
      for (const Narration& n : sim.said()) {
        if (n.agent != p.subject || n.t < since - 1e-9) continue;
        lines += (lines.empty() ? "" : ", ") + ("\"" + n.text + "\"");
        if (story_text::lower(n.text).find(want) != std::string::npos) o.holds = true;
      }
      o.seen = p.subject + (lines.empty() ? " said nothing" : " said " + lines);
      return o;
    }
    case K::Sees: {
      Ref r;
      if (!target(r)) return o;
      glm::vec3 eye = body.eye();
      world::Aabb b = bounds(r);
      float vis = r.kind == Ref::Kind::Object ? sim.rays().visibility(eye, r.object, body.body)
                                              : sim.rays().body_visibility(eye, r.agent->body.body, body.body);
      glm::vec3 to = b.center() - eye;
      float off = glm::length(to) < 1e-6f
                      ? 0.0f
                      : std::acos(std::clamp(glm::dot(glm::normalize(to), glm::normalize(body.gaze.state().direction)),
                                             -1.0f, 1.0f)) * kRadToDeg;
      o.holds = vis >= kSeenFraction && off <= kFieldHalfWidthDeg;
      o.measure = off;
      o.seen = display(r) + fmt(" %.0f%% visible to ", vis * 100.0) + p.subject + fmt(", %.0f deg from the gaze", off);
      return o;
    }
    case K::On:
    case K::Bml: break;
  }
  return o;
}

struct ExpectationChecker::Impl {
  struct State {
    const Expectation* e = nullptr;
    bool decided = false, passed = false;
    std::string happened;
    double best = std::numeric_limits<double>::infinity();
    std::string best_seen;
    bool observed = false;
    double at = 0.0;  // when decided
  };
  std::vector<State> states;
  double half_tick = 0.0;
};

namespace {

std::string expected_text(const Expectation& e) {
  const Predicate& p = e.predicate;
  std::string what;
  using K = Predicate::Kind;
  switch (p.kind) {
    case K::LooksAt: what = p.subject + " looks at " + p.object + fmt(" (gaze within %.0f deg)", kGazeToleranceDeg); break;
    case K::Near: what = p.subject + " is near " + p.object + fmt(" (within %.2f m)", kNearDistance); break;
    case K::Holds: what = p.subject + " holds " + p.object; break;
    case K::Doing: what = p.subject + " is doing " + p.object; break;
    case K::Idle: what = p.subject + " is idle"; break;
    case K::Says: what = p.subject + " says something containing \"" + p.text + "\""; break;
    case K::Sees: what = p.subject + " sees " + p.object + fmt(" (at least %.0f%% visible, ", kSeenFraction * 100.0) +
                         fmt("within %.0f deg of the gaze)", kFieldHalfWidthDeg); break;
    case K::On: what = p.subject + " is on " + p.object; break;
    case K::Bml: what = "BML feedback " + p.object; break;
  }
  std::string when;
  switch (e.window) {
    case Expectation::Window::At: when = fmt(" at %.2f s", e.t1); break;
    case Expectation::Window::By: when = fmt(" by %.2f s", e.t2); break;
    case Expectation::Window::Between: when = fmt(" between %.2f and %.2f s", e.t1, e.t2); break;
  }
  if (p.mode == Predicate::Mode::Never)
    return "never: " + what + (e.window == Expectation::Window::At ? when : fmt(" at no time from %.2f to ", e.t1) + fmt("%.2f s", e.t2));
  if (p.mode == Predicate::Mode::Always && e.window != Expectation::Window::At)
    return what + fmt(" throughout %.2f to ", e.t1) + fmt("%.2f s", e.t2);
  return what + when;
}

}  // namespace

ExpectationChecker::ExpectationChecker(const std::vector<Expectation>& expectations, const Simulation& sim,
                                       const std::vector<std::string>& later_agents)
    : impl_(std::make_unique<Impl>()) {
  impl_->half_tick = 0.5 / sim.fps();
  std::vector<std::string> errors;
  SourceLoc first;
  auto error = [&](const SourceLoc& l, const std::string& msg) {
    if (errors.empty()) first = l;
    errors.push_back(l.str() + ": error: " + msg);
  };
  std::vector<std::string> agents = sim.agent_names();
  agents.insert(agents.end(), later_agents.begin(), later_agents.end());
  for (const Expectation& e : expectations) {
    const Predicate& p = e.predicate;
    using K = Predicate::Kind;
    if (p.kind == K::On) {
      for (auto [phrase, loc] : {std::pair{p.subject, p.subject_loc}, std::pair{p.object, p.object_loc}}) {
        Ref r = resolve(sim, phrase, later_agents);
        if (r.kind == Ref::Kind::None) error(loc, r.error);
        else if (r.kind == Ref::Kind::Agent) error(loc, "expected an object for 'X is on Y', got the agent '" + r.name + "'");
      }
    } else if (p.kind != K::Bml) {
      if (std::find(agents.begin(), agents.end(), p.subject) == agents.end())
        error(p.subject_loc, "no agent named '" + story_text::shown(p.subject) + "' in the scene" + story_text::did_you_mean(p.subject, agents));
      if (p.kind != K::Doing && p.kind != K::Idle && p.kind != K::Says) {
        Ref r = resolve(sim, p.object, later_agents);
        if (r.kind == Ref::Kind::None) error(p.object_loc, r.error);
        else if (p.kind == K::Holds && r.kind == Ref::Kind::Agent)
          error(p.object_loc, "expected an object to hold, got the agent '" + r.name + "'");
      }
    }
    Impl::State st;
    st.e = &e;
    impl_->states.push_back(std::move(st));
  }
  if (!errors.empty()) {
    std::string msg = errors.front().substr(first.str().size() + std::string(": error: ").size());
    for (std::size_t i = 1; i < errors.size(); ++i) msg += "\n" + errors[i];
    throw InputError(first, msg);
  }
}

ExpectationChecker::~ExpectationChecker() = default;

double ExpectationChecker::last_time() const {
  double t = 0.0;
  for (const auto& s : impl_->states) t = std::max(t, s.e->t2);
  return t;
}

void ExpectationChecker::observe(const Simulation& sim) {
  const double now = sim.time(), h = impl_->half_tick;
  for (auto& s : impl_->states) {
    if (s.decided) continue;
    const Expectation& e = *s.e;
    if (now < e.t1 - h) continue;
    const Predicate::Mode mode = e.predicate.mode;
    const double since = e.window == Expectation::Window::Between ? e.t1 : 0.0;
    Observation o = observe_predicate(e.predicate, sim, since);
    s.observed = true;
    std::string at = fmt("at %.2f s: ", now);
    if (e.window == Expectation::Window::At) {
      s.decided = true;
      s.passed = mode == Predicate::Mode::Never ? !o.holds : o.holds;
      s.happened = at + o.seen;
      continue;
    }
    if (mode == Predicate::Mode::Plain && o.holds) {
      s.decided = s.passed = true;
      s.happened = at + o.seen;
    } else if (mode == Predicate::Mode::Never && o.holds) {
      s.decided = true;
      s.happened = at + o.seen;
    } else if (mode == Predicate::Mode::Always && !o.holds) {
      s.decided = true;
      s.happened = at + o.seen;
    } else if (mode == Predicate::Mode::Plain) {
      // Keep the closest miss (smallest angle or distance; else the latest).
      if (o.measure > 0.0 ? o.measure <= s.best : true) {
        s.best = o.measure > 0.0 ? o.measure : s.best;
        s.best_seen = (o.measure > 0.0 ? "closest " : "last ") + at + o.seen;
      }
    }
    if (!s.decided && now >= e.t2 - h) {
      s.decided = true;
      s.passed = mode != Predicate::Mode::Plain;
      s.happened = mode == Predicate::Mode::Plain ? s.best_seen : at + o.seen;
    }
    if (s.decided) s.at = now;
  }
}

std::vector<ExpectationResult> ExpectationChecker::finish(const Simulation& sim) {
  std::vector<ExpectationResult> out;
  for (auto& s : impl_->states) {
    if (!s.decided) {
      s.decided = true;
      s.passed = false;
      s.happened = fmt("the story ended at %.2f s", sim.time()) + (s.observed ? "; " + s.best_seen : std::string());
      s.at = sim.time();
    }
    out.push_back({s.e, s.passed, expected_text(*s.e), s.happened, s.at});
  }
  return out;
}

}  // namespace vh::runtime
