#include "vh/runtime/story_runner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <tuple>

#include <glm/geometric.hpp>

#include "story_refs.h"
#include "story_text.h"
#include "vh/base/angles.h"
#include "vh/io/bvh.h"
#include "vh/io/contact_sheet.h"
#include "vh/io/file_output.h"
#include "vh/io/frame_renderer.h"
#include "vh/io/gltf_writer.h"
#include "vh/io/output_folder.h"
#include "vh/parser/parser.h"
#include "vh/runtime/bml.h"

namespace vh::runtime {
namespace {

// A newcomer stands this far outside the bounds of the place named (metres),
// on the side facing the room's centre.
constexpr float kEntryClearance = 0.45f;
// Newcomers' height (metres) and colours (linear RGB), by order of entry.
constexpr float kNewcomerHeight = 1.75f;
const glm::vec3 kNewcomerColors[] = {{0.2f, 0.5f, 0.25f}, {0.6f, 0.45f, 0.1f}, {0.35f, 0.2f, 0.55f}};
// Vertical field of view of a story's `camera`, radians (about 50°, as auto_camera).
constexpr float kStoryVfov = 0.87f;
// Instruction lines found unreadable before the check stops reading more: each
// costs a parse (WordNet look-ups included), and a file of 4 MiB of nonsense
// should be refused in a moment, not after a minute.
constexpr int kMaxUnreadable = 20;
// Per-run limits (docs/reliability.md, "Limits"), checked before the first tick.
// Agents in one run, the scene's and those brought in: 1000 run at about real
// time (docs/performance.md) and the crowd slows with their square; 10 000
// brought in never finished.
constexpr std::size_t kMaxRunAgents = 1000;
// Instruction and world-event lines (timed and triggered): each is parsed
// before the run, WordNet look-ups included (2000 lines: 5 s).
constexpr std::size_t kMaxStoryLines = 10000;
// Agent-frames (agents x ticks) a run that writes outputs may record: the BVH
// and glTF writers keep every agent's pose of every tick in memory, about
// 2.1 KB per agent-frame at the peak (when the glb is built), so 500 000 (two
// agents for 69 minutes at 60 fps) is about 1.2 GB. `at 86400` ran out of
// memory (std::bad_alloc) after simulating for minutes.
constexpr double kMaxAgentFrames = 500000;
// Contact-sheet tiles: 320 x 180 RGB each, all held until the sheet is
// written; 200 make a 1624 x 7424 px sheet (35 MB of pixels). --sheet 1 on the
// demo asked for 1624 x 59804 px (713 MB).
constexpr std::size_t kMaxSheetTiles = 200;
// Lines that ask a question a line may be answering, tried per such line: how
// an answer reads hardly depends on the question, so a few are enough.
constexpr int kMaxQuestionsTried = 8;

// Collects every problem found before the story starts; reported in line order.
struct Problems {
  std::vector<std::pair<SourceLoc, std::string>> lines;  // location, full message
  std::string stopped;  // a last line saying what was not checked, or empty
  void add(const SourceLoc& l, const std::string& msg) { lines.push_back({l, l.str() + ": error: " + msg}); }
  // An error of several lines ("file:line:column: error: …" each) adds each.
  void add(const InputError& e) {
    std::string_view all = e.what();
    const std::string prefix = e.loc().file + ":";
    while (!all.empty()) {
      std::size_t nl = all.find('\n');
      std::string_view one = all.substr(0, nl);
      SourceLoc l = e.loc();
      if (one.substr(0, prefix.size()) == prefix) {
        int line = 0, column = 0;
        if (std::sscanf(std::string(one.substr(prefix.size())).c_str(), "%d:%d", &line, &column) == 2) {
          l.line = line;
          l.column = column;
        }
      }
      lines.push_back({l, std::string(one)});
      all = nl == std::string_view::npos ? std::string_view() : all.substr(nl + 1);
    }
  }
  void throw_if_any() {
    if (lines.empty()) return;
    std::stable_sort(lines.begin(), lines.end(), [](const auto& a, const auto& b) {
      return std::tie(a.first.line, a.first.column) < std::tie(b.first.line, b.first.column);
    });
    // The first ones listed, the rest counted (all are known by now).
    constexpr std::size_t kMaxListed = 20;
    const SourceLoc& first = lines.front().first;
    std::string msg = lines.front().second.substr(first.str().size() + std::string(": error: ").size());
    for (std::size_t i = 1; i < std::min(lines.size(), kMaxListed); ++i) msg += "\n" + lines[i].second;
    if (lines.size() > kMaxListed)
      msg += "\n" + first.file + ": error: ... and " + std::to_string(lines.size() - kMaxListed) +
             " more errors (the first " + std::to_string(kMaxListed) + " are listed)";
    if (!stopped.empty()) msg += "\n" + stopped;
    throw InputError(first, msg);
  }
};

struct Move {
  world::ObjectId id;
  std::string name;
  glm::vec3 from{0.0f}, to{0.0f};
  float yaw = 0.0f;
  double t0 = 0.0, duration = 0.0;
};

struct Reaction {
  const Cue* cue;
  Predicate condition;  // for reaches / sees
  bool fired = false;
  bool busy_seen = false;  // for finishes: the agent was busy since it was armed
};

class StoryRun {
 public:
  StoryRun(const Story& story, const RunOptions& options) : story_(story), options_(options) {}

  RunSummary run();

 private:
  world::SceneDesc prepare_scene(Problems& problems);
  void check_names(const world::SceneDesc& scene, Problems& problems);
  void check_instructions(Problems& problems);
  void read_bml(Problems& problems);
  bool asks_a_question(const Cue& line, parser::Context ctx);
  bool answers_a_question(const Cue& line, parser::Context ctx);
  void check_counts(const world::SceneDesc& scene, Problems& problems);
  void check_limits(const world::SceneDesc& scene, int fps, Problems& problems);
  void fire(const Cue& cue);
  void world_event(const Cue& cue);
  void bring_in(const WorldEvent& e, const std::string& text);
  void apply_moves(double t, std::uint64_t tick);
  void react();
  void tell(const std::string& agent, const std::string& text);
  world::Camera camera(float aspect) const;
  void record();

  const Story& story_;
  const RunOptions& options_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<ExpectationChecker> checker_;
  std::vector<Reaction> reactions_;
  std::vector<Move> moves_;
  std::map<std::string, glm::vec3> colors_;      // by agent name, for glTF
  std::unique_ptr<io::GltfRecorder> gltf_;
  std::vector<std::string> newcomers_;
  int entered_ = 0;
  std::map<const Cue*, bool> asks_;  // asks_a_question, by line, once each
  std::map<const Cue*, BmlBlock> bml_;  // `AGENT, bml "FILE"` and inline blocks, read at load
};

// A line told `bml "FILE"` (relative to the story's folder) or `bml <bml …>`
// gives its agent a BML block (docs/bml.md); the block is read before the
// story starts and its errors are the story's.
bool is_bml_line(const Cue& c) { return !c.world && c.instruction.rfind("bml ", 0) == 0; }

void StoryRun::read_bml(Problems& problems) {
  for (const auto* list : {&story_.cues, &story_.reactions})
    for (const Cue& c : *list) {
      if (!is_bml_line(c)) continue;
      std::string rest = c.instruction.substr(4);
      SourceLoc at = c.text_loc;
      at.column += 4;
      try {
        if (rest.size() >= 2 && rest.front() == '"' && rest.back() == '"') {
          std::filesystem::path p = rest.substr(1, rest.size() - 2);
          if (p.is_relative()) p = std::filesystem::path(story_.file).parent_path() / p;
          try {
            bml_.emplace(&c, load_bml_file(p.string()));
          } catch (const InputError& e) {
            // A file that cannot be opened has no line of its own: the story's line names it.
            if (e.loc().line > 0) throw;
            throw InputError(at, "'" + p.string() + "': " + e.message());
          }
        } else if (!rest.empty() && rest.front() == '<') {
          bml_.emplace(&c, parse_bml(rest, at.file, at));
        } else {
          throw InputError(at, "expected bml \"FILE.xml\" or an inline <bml …> block after 'bml'");
        }
      } catch (const InputError& e) {
        problems.add(e);
      }
    }
}

world::SceneDesc StoryRun::prepare_scene(Problems& problems) {
  world::SceneDesc scene;
  try {
    scene = options_.scene_desc ? *options_.scene_desc
                                : load_story_scene(options_.scene.empty() ? story_.scene : options_.scene);
  } catch (const InputError& e) {
    // A file that cannot be read has no line of its own to point at: point at
    // the story's line that names it.
    if (!options_.scene.empty() || e.loc().line > 0 || story_.scene_loc.line == 0) throw;
    throw InputError(story_.scene_loc, "'" + story_.scene + "': " + e.message());
  }
  for (const AgentSetting& s : story_.settings) {
    auto it = std::find_if(scene.agents.begin(), scene.agents.end(),
                           [&](const world::AgentDesc& a) { return a.name == s.agent; });
    if (it == scene.agents.end()) {
      if (std::find(newcomers_.begin(), newcomers_.end(), s.agent) == newcomers_.end()) {
        std::vector<std::string> names;
        for (const auto& a : scene.agents) names.push_back(a.name);
        problems.add(s.loc, "no agent named '" + story_text::shown(s.agent) + "' in the scene" +
                                story_text::did_you_mean(s.agent, names));
      }
      continue;
    }
    for (const auto& [name, value] : s.params)
      it->params[name] = world::AgentParam{value, s.param_locs.at(name), s.name_locs.at(name)};
    if (s.effort) it->effort = *s.effort;
  }
  return scene;
}

// "2.5" for a time in seconds.
std::string seconds_text(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", t);
  return buf;
}

void StoryRun::check_names(const world::SceneDesc& scene, Problems& problems) {
  // Objects removed by timed world events so far, in firing order (cues are
  // sorted by time, file order kept), with the cue that removes each.
  std::vector<std::pair<world::ObjectId, const Cue*>> removed;
  std::vector<std::string> agents = sim_->agent_names();
  agents.insert(agents.end(), newcomers_.begin(), newcomers_.end());
  auto known_agent = [&](const std::string& name, const SourceLoc& loc) {
    if (std::find(agents.begin(), agents.end(), name) != agents.end()) return;
    std::string list;
    for (const auto& a : agents) list += (list.empty() ? "" : ", ") + story_text::shown(a);
    problems.add(loc, "no agent named '" + story_text::shown(name) + "' in the scene" +
                          story_text::did_you_mean(name, agents) +
                          "; it has: " + list);
  };
  for (const auto* list : {&story_.cues, &story_.reactions}) {
    for (const Cue& c : *list) {
      if (c.when.kind != Trigger::Kind::At) known_agent(c.when.agent, c.when.agent_loc);
      if (c.when.kind == Trigger::Kind::WhenReaches || c.when.kind == Trigger::Kind::WhenSees) {
        Ref r = resolve(*sim_, c.when.target, newcomers_);
        if (r.kind == Ref::Kind::None) problems.add(c.when.target_loc, r.error);
      }
      if (!c.world) {
        known_agent(c.agent, c.agent_loc);
        continue;
      }
      const WorldEvent& e = *c.world;
      Ref r = resolve(*sim_, e.object, e.kind == WorldEvent::Kind::BringIn ? newcomers_ : std::vector<std::string>{});
      if (r.kind == Ref::Kind::None) {
        problems.add(e.object_loc, r.error);
        continue;
      }
      if (e.kind == WorldEvent::Kind::BringIn) {
        if (std::count(agents.begin(), agents.end(), e.value) > 1 || sim_->world().find_by_name(e.value))
          problems.add(e.value_loc, "there is already something called '" + story_text::shown(e.value) + "' in the scene");
        continue;
      }
      if (r.kind != Ref::Kind::Object) {
        problems.add(e.object_loc, "expected an object, got the agent '" + story_text::shown(r.name) + "'");
        continue;
      }
      if (list == &story_.cues) {
        auto gone = std::find_if(removed.begin(), removed.end(), [&](const auto& g) { return g.first == r.object; });
        if (gone != removed.end()) {
          problems.add(e.object_loc, display(r) + " is removed at " + seconds_text(gone->second->t) + " s (" +
                                         gone->second->world->object_loc.str() +
                                         "); expected an object still in the scene at " + seconds_text(c.t) + " s");
          continue;
        }
        if (e.kind == WorldEvent::Kind::Remove) removed.emplace_back(r.object, &c);
      }
      const world::Object* o = sim_->world().get(r.object);
      if (e.kind == WorldEvent::Kind::SetState) {
        if (!o->desc.state) {
          problems.add(e.object_loc, display(r) + " has no state to set");
        } else if (std::find(o->desc.state->values.begin(), o->desc.state->values.end(), e.value) ==
                   o->desc.state->values.end()) {
          std::string vals;
          for (const auto& v : o->desc.state->values) vals += (vals.empty() ? "" : ", ") + v;
          problems.add(e.value_loc, "expected one of " + display(r) + "'s " + o->desc.state->name +
                                        " values (" + vals + "), got '" + story_text::shown(e.value) + "'" +
                                        story_text::did_you_mean(e.value, o->desc.state->values));
        }
      } else if (e.kind == WorldEvent::Kind::Move && !(o->desc.flags & world::kMovable)) {
        problems.add(e.object_loc, display(r) + " is fixed in place (its scene entry is not \"movable\")");
      }
    }
  }
  // Each agent's motion is written to AGENT.bvh: its name must be a file name
  // in --out (io::OutputNames), checked here so a run never fails at its end.
  io::OutputNames files;
  for (const char* fixed : {"trace.json", "scene.glb", "sheet.png"}) files.claim(fixed);
  auto claim_file = [&](const std::string& name, const SourceLoc& loc) {
    if (std::string problem = files.claim(name + ".bvh"); !problem.empty())
      problems.add(loc, "the agent '" + story_text::shown(name) + "' cannot be written to " +
                            story_text::shown(name) + ".bvh: " + problem + "; expected a name unique in any case");
  };
  for (const world::AgentDesc& a : scene.agents) claim_file(a.name, a.loc);
  std::vector<std::string> claimed;
  for (const Cue& c : story_.cues) {
    if (!c.world || c.world->kind != WorldEvent::Kind::BringIn) continue;
    const std::string& name = c.world->value;
    // The same name twice is "already something called" above.
    if (std::find(claimed.begin(), claimed.end(), name) != claimed.end()) continue;
    claimed.push_back(name);
    claim_file(name, c.world->value_loc);
  }
}

// Run before the other checks, whose cost grows with these counts (10 000
// newcomers made check_names compare every pair of names).
void StoryRun::check_counts(const world::SceneDesc& scene, Problems& problems) {
  if (story_.cues.size() + story_.reactions.size() > kMaxStoryLines) {
    const Cue& c = story_.cues.size() > kMaxStoryLines ? story_.cues[kMaxStoryLines] : story_.reactions.front();
    problems.add(c.loc, "the story has " + std::to_string(story_.cues.size() + story_.reactions.size()) +
                            " instruction and world-event lines; expected at most " + std::to_string(kMaxStoryLines));
  }
  const std::size_t agents = scene.agents.size() + newcomers_.size();
  if (agents > kMaxRunAgents) {
    SourceLoc at{story_.file};
    std::size_t n = scene.agents.size();
    for (const Cue& c : story_.cues)
      if (c.world && c.world->kind == WorldEvent::Kind::BringIn && ++n > kMaxRunAgents) {
        at = c.world->value_loc;
        break;
      }
    problems.add(at, "the run would have " + std::to_string(agents) + " agents (" +
                         std::to_string(scene.agents.size()) + " in the scene, " + std::to_string(newcomers_.size()) +
                         " brought in); expected at most " + std::to_string(kMaxRunAgents));
  }
}

void StoryRun::check_limits(const world::SceneDesc& scene, int fps, Problems& problems) {
  const std::size_t agents = scene.agents.size() + newcomers_.size();
  // The shortest the run can be, and where the story sets it.
  const double last_cue = story_.cues.empty() ? 0.0 : story_.cues.back().t;
  double least = story_.end ? *story_.end : std::max(last_cue, checker_->last_time());
  SourceLoc at = story_.end ? story_.end_loc : story_.cues.empty() ? SourceLoc{story_.file} : story_.cues.back().loc;
  if (!options_.write_outputs) return;
  // With no `end` the run may then wait for agents to go idle: that wait
  // stops at the limit (run()).
  const double frames = static_cast<double>(agents) * least * fps;
  if (frames > kMaxAgentFrames) {
    char what[320];
    std::snprintf(what, sizeof what,
                  "the run would record %.0f agent-frames (%zu agents for %g s at %d fps); expected at most %.0f, "
                  "as the BVH and glTF outputs keep every frame in memory (a shorter story, a lower fps, or "
                  "vhuman test, which records nothing)",
                  frames, agents, least, fps, kMaxAgentFrames);
    problems.add(at, what);
  }
  if (options_.sheet_every > 0) {
    const double tiles = std::floor(least * fps / options_.sheet_every) + 1.0;
    if (tiles > static_cast<double>(kMaxSheetTiles))
      problems.add(SourceLoc{"--sheet"}, "a tile every " + std::to_string(options_.sheet_every) + " ticks makes at least " +
                                             std::to_string(static_cast<long long>(tiles)) +
                                             " tiles for this story; expected at most " +
                                             std::to_string(kMaxSheetTiles) + " (use --sheet " +
                                             std::to_string(static_cast<long long>(
                                                 std::ceil(least * fps / (kMaxSheetTiles - 1)))) +
                                             " or more)");
  }
}

// Every instruction line is read once, as the agents will hear it but with no
// world (parser::Context::world null): objects stay unresolved, so no error
// can come from what the world holds when the line runs (an object removed by
// then, an agent not yet brought in, two cups to choose from). What such a
// reading still refuses (an unknown verb, "or", an empty clause, a number out
// of range, a name nobody in the story has) fails whenever the line runs: it is
// a mistake in the file, reported at its line and column before anything runs.
void StoryRun::check_instructions(Problems& problems) {
  parser::Context ctx;
  ctx.agents = sim_->agent_names();
  ctx.agents.insert(ctx.agents.end(), newcomers_.begin(), newcomers_.end());
  for (const auto& a : sim_->agents()) ctx.agent_effort[a->body.name] = a->body.effort;
  std::vector<const Cue*> lines;
  for (const auto* list : {&story_.cues, &story_.reactions})
    for (const Cue& c : *list)
      if (!c.world && !is_bml_line(c)) lines.push_back(&c);
  // In file order, so that the lines past the last one checked are the ones
  // the message says are not.
  std::stable_sort(lines.begin(), lines.end(), [](const Cue* a, const Cue* b) {
    return std::tie(a->text_loc.line, a->text_loc.column) < std::tie(b->text_loc.line, b->text_loc.column);
  });
  int unreadable = 0;
  for (const Cue* c : lines) {
    if (unreadable == kMaxUnreadable) {
      problems.stopped = c->text_loc.file + ":" + std::to_string(c->text_loc.line) + ": error: stopped after " +
                         std::to_string(kMaxUnreadable) + " instructions that cannot be read; the rest, from line " +
                         std::to_string(c->text_loc.line) + ", is not checked";
      return;
    }
    ctx.addressee = c->agent;
    // A parser of its own: the line is read as if nothing came before it.
    parser::Parser parser;
    parser::ParseResult r = parser.parse(c->instruction, ctx);
    std::vector<const parser::Diagnostic*> errors;
    for (const parser::Diagnostic& d : r.diagnostics)
      if (d.severity == parser::Diagnostic::Severity::Error && !depends_on_world(d.code)) errors.push_back(&d);
    // A noun that names nothing in the scene ("walk to the tabel") can never
    // resolve: stories bring in agents, not objects. Read against the scene
    // as it starts, it is a typo to report now, so that no test passes on it.
    std::vector<parser::Diagnostic> absent;
    if (errors.empty()) {
      parser::Context with_world = ctx;
      with_world.world = &sim_->world();
      parser::Parser scene_parser;
      const parser::ParseResult s = scene_parser.parse(c->instruction, with_world);
      if (!searches_for_absent(s))
        for (std::size_t k : s.absent) absent.push_back(s.diagnostics[k]);
      for (const parser::Diagnostic& d : absent) errors.push_back(&d);
    }
    if (errors.empty() || (absent.empty() && answers_a_question(*c, ctx))) continue;
    ++unreadable;
    for (const parser::Diagnostic* d : errors) {
      SourceLoc at = c->text_loc;
      at.column += static_cast<int>(d->begin);
      problems.add(at, "cannot read the instruction to " + c->agent + ": " + d->message);
    }
  }
}

// Whether `line`, read on its own against the scene as it starts, asks a
// question back (parser::Parser::pending): "pick up the cup" with two cups.
// No world event adds an object, so a noun that fits one object at the start
// fits at most one later; a phrase that becomes ambiguous only after a move
// ("the cup on the table" once a second cup is put there) is not found, and
// an answer to it is reported as unreadable.
bool StoryRun::asks_a_question(const Cue& line, parser::Context ctx) {
  auto [it, added] = asks_.try_emplace(&line, false);
  if (!added) return it->second;
  ctx.world = &sim_->world();
  ctx.addressee = line.agent;
  parser::Parser parser;
  parser.parse(line.instruction, ctx);
  return it->second = parser.pending();
}

// "the red one" reads as nothing on its own, but answers "Which cup: the red
// cup or the blue cup?" when the instruction heard just before asked it: the
// parser keeps one dialogue for the whole scene (Simulation::instruct), and
// any other instruction drops the question. Heard just before a timed line may
// be the timed instruction before it (or, when that one's agent has not come
// in yet and is not told, the one before that) or any triggered line; before a
// triggered line, any line. Each of those that asks is replayed with `line`
// after it: read as an answer (a question back, "That is none of them. Which
// cup…?", is still one), `line` is left to the run.
bool StoryRun::answers_a_question(const Cue& line, parser::Context ctx) {
  std::vector<const Cue*> before;
  if (line.when.kind == Trigger::Kind::At) {
    // story_.cues is sorted by time, file order kept: the order they are told.
    for (auto k = static_cast<std::size_t>(&line - story_.cues.data()); k-- > 0;) {
      const Cue& c = story_.cues[k];
      if (c.world) continue;
      before.push_back(&c);
      if (sim_->agent(c.agent)) break;
    }
    for (const Cue& c : story_.reactions)
      if (!c.world) before.push_back(&c);
  } else {
    for (const auto* list : {&story_.cues, &story_.reactions})
      for (const Cue& c : *list)
        if (!c.world && &c != &line) before.push_back(&c);
  }
  int tried = 0;
  for (const Cue* a : before) {
    if (!asks_a_question(*a, ctx)) continue;
    if (tried++ == kMaxQuestionsTried) return false;
    parser::Context with_world = ctx;
    with_world.world = &sim_->world();
    parser::Parser parser;
    with_world.addressee = a->agent;
    parser.parse(a->instruction, with_world);
    with_world.addressee = line.agent;
    parser::ParseResult r = parser.parse(line.instruction, with_world);
    if (std::none_of(r.diagnostics.begin(), r.diagnostics.end(), [](const parser::Diagnostic& d) {
          return d.severity == parser::Diagnostic::Severity::Error;
        }))
      return true;
  }
  return false;
}

void StoryRun::tell(const std::string& agent, const std::string& text) {
  if (!sim_->agent(agent)) {
    if (options_.on_narration)
      options_.on_narration({sim_->time(), "", agent + " is not in the scene yet; not told: " + text});
    return;
  }
  sim_->instruct(text, agent);
}

void StoryRun::fire(const Cue& cue) {
  if (cue.world) world_event(cue);
  else if (auto b = bml_.find(&cue); b != bml_.end()) sim_->bml().post(b->second, cue.agent);
  else tell(cue.agent, cue.instruction);
}

void StoryRun::bring_in(const WorldEvent& e, const std::string& text) {
  Ref place = resolve(*sim_, e.object, newcomers_);
  glm::vec3 centre{0.0f};
  world::Aabb b;
  if (place.kind == Ref::Kind::Object && sim_->world().get(place.object)) {
    b = sim_->world().bounds(place.object);
    centre = b.center();
  } else if (place.kind == Ref::Kind::Agent && place.agent) {
    centre = place.agent->body.root;
    b = {centre - glm::vec3(0.3f), centre + glm::vec3(0.3f)};
  } else {
    sim_->world_event(text + " (" + display(place) + " is not in the scene: nobody enters)");
    return;
  }
  world::Aabb room = io::scene_bounds(sim_->world());
  glm::vec3 to_room = room.center() - centre;
  to_room.y = 0.0f;
  glm::vec3 dir = glm::length(to_room) < 1e-3f ? glm::vec3(0, 0, 1) : glm::normalize(to_room);
  // Leave the place's bounds along dir (the ray from its centre exits at the
  // nearest face), then keep a clearance.
  float out = 0.0f;
  float limit = std::numeric_limits<float>::infinity();
  for (int axis : {0, 2})
    if (std::abs(dir[axis]) > 1e-4f) limit = std::min(limit, 0.5f * (b.max[axis] - b.min[axis]) / std::abs(dir[axis]));
  if (std::isfinite(limit)) out = limit;
  world::AgentDesc d;
  d.name = e.value;
  d.position = {centre.x + dir.x * (out + kEntryClearance), 0.0f, centre.z + dir.z * (out + kEntryClearance)};
  d.heading = heading_of(dir);
  d.height = kNewcomerHeight;
  d.color = kNewcomerColors[entered_++ % 3];
  colors_[d.name] = d.color;
  for (const AgentSetting& s : story_.settings) {
    if (s.agent != d.name) continue;
    for (const auto& [name, value] : s.params)
      d.params[name] = world::AgentParam{value, s.param_locs.at(name), s.name_locs.at(name)};
    if (s.effort) d.effort = *s.effort;
  }
  sim_->add_agent(d);
  sim_->world_event(text);
}

void StoryRun::world_event(const Cue& cue) {
  const WorldEvent& e = *cue.world;
  if (e.kind == WorldEvent::Kind::BringIn) {
    bring_in(e, cue.instruction);
    return;
  }
  Ref r = resolve(*sim_, e.object);
  world::World& w = sim_->world();
  const world::Object* o = r.kind == Ref::Kind::Object ? w.get(r.object) : nullptr;
  if (!o) {
    sim_->world_event(cue.instruction + " (" + e.object + " is gone: nothing happens)");
    return;
  }
  switch (e.kind) {
    case WorldEvent::Kind::Move: {
      if (o->held_by >= 0) {
        sim_->world_event(cue.instruction + " (" + display(r) + " is held: not moved)");
        return;
      }
      moves_.erase(std::remove_if(moves_.begin(), moves_.end(), [&](const Move& m) { return m.id == r.object; }),
                   moves_.end());
      Move m{r.object, r.name, o->desc.position, e.to, o->desc.yaw, sim_->time(), e.over_s};
      sim_->world_event(cue.instruction);
      if (m.duration <= 0.0) w.set_transform(m.id, m.to, m.yaw, sim_->tick());
      else moves_.push_back(m);
      return;
    }
    case WorldEvent::Kind::SetState:
      w.set_state(r.object, e.value);
      sim_->world_event(cue.instruction);
      return;
    case WorldEvent::Kind::Remove:
      for (const auto& a : sim_->agents())
        for (auto& h : a->body.held)
          if (h == r.object) h = world::ObjectId{};
      moves_.erase(std::remove_if(moves_.begin(), moves_.end(), [&](const Move& m) { return m.id == r.object; }),
                   moves_.end());
      w.remove(r.object);
      sim_->world_event(cue.instruction);
      return;
    case WorldEvent::Kind::BringIn: return;
  }
}

// Interpolates scripted moves to time t (the tick about to be simulated).
void StoryRun::apply_moves(double t, std::uint64_t tick) {
  world::World& w = sim_->world();
  for (auto it = moves_.begin(); it != moves_.end();) {
    const world::Object* o = w.get(it->id);
    if (!o || o->held_by >= 0) {  // removed or picked up: the script lets go
      it = moves_.erase(it);
      continue;
    }
    float u = static_cast<float>(std::clamp((t - it->t0) / it->duration, 0.0, 1.0));
    w.set_transform(it->id, it->from + (it->to - it->from) * u, it->yaw, tick);
    it = u >= 1.0f ? moves_.erase(it) : it + 1;
  }
}

void StoryRun::react() {
  for (Reaction& r : reactions_) {
    if (r.fired) continue;
    const Trigger& t = r.cue->when;
    bool go = false;
    if (t.kind == Trigger::Kind::AfterFinishes) {
      // Lines for the same agent wait their turn, in file order.
      bool turn = true;
      for (const Reaction& other : reactions_) {
        if (&other == &r) break;
        if (!other.fired && other.cue->when.kind == Trigger::Kind::AfterFinishes && other.cue->when.agent == t.agent)
          turn = false;
      }
      Agent* a = sim_->agent(t.agent);
      if (!turn || !a) continue;
      bool idle = a->tasks.idle() && !a->body.locomotion.active();
      if (!idle) r.busy_seen = true;
      go = idle && r.busy_seen;
    } else {
      go = observe_predicate(r.condition, *sim_, 0.0).holds;
    }
    if (!go) continue;
    r.fired = true;
    fire(*r.cue);
  }
}

world::Camera StoryRun::camera(float aspect) const {
  if (story_.camera) {
    world::Camera c;
    c.position = story_.camera->position;
    c.target = story_.camera->target;
    c.vfov = kStoryVfov;
    return c;
  }
  std::vector<glm::vec3> heads;
  for (const auto& a : sim_->agents()) heads.push_back(a->body.eye());
  return io::auto_camera(io::scene_bounds(sim_->world()), heads, aspect);
}

void StoryRun::record() {
  std::vector<io::GltfAgentFrame> frames;
  for (const auto& a : sim_->agents()) {
    auto c = colors_.find(a->body.name);
    frames.push_back({a->body.name, &a->body.skeleton, &a->body.pose,
                      c == colors_.end() ? world::AgentDesc{}.color : c->second});
  }
  gltf_->sample(sim_->world(), frames);
}

RunSummary StoryRun::run() {
  newcomers_ = story_.newcomers();
  Problems problems;
  world::SceneDesc scene = prepare_scene(problems);

  SimOptions so;
  so.fps = options_.fps.value_or(story_.fps.value_or(60));
  so.seed = options_.seed.value_or(story_.seed.value_or(1));
  so.trace_every = options_.trace_every;
  // A live run keeps one for the REPL's :trace.
  so.record_trace = options_.write_outputs || options_.open_ended;
  try {
    sim_ = std::make_unique<Simulation>(scene, so);
  } catch (const InputError& e) {
    // A bad agent parameter: the module that owns it names it (at the story's line).
    problems.add(e);
    problems.throw_if_any();
  }
  check_counts(scene, problems);
  problems.throw_if_any();
  check_names(scene, problems);
  check_instructions(problems);
  read_bml(problems);
  try {
    checker_ = std::make_unique<ExpectationChecker>(story_.expectations, *sim_, newcomers_);
  } catch (const InputError& e) {
    problems.add(e);
  }
  if (checker_) check_limits(scene, so.fps, problems);
  problems.throw_if_any();
  for (const Cue& c : story_.reactions) {
    Reaction r{&c, {}};
    r.condition.kind = c.when.kind == Trigger::Kind::WhenSees ? Predicate::Kind::Sees : Predicate::Kind::Near;
    r.condition.subject = c.when.agent;
    r.condition.object = c.when.target;
    reactions_.push_back(r);
  }

  for (const auto& a : scene.agents) colors_[a.name] = a.color;
  RunSummary summary;
  const bool out = options_.write_outputs;
  if (out) gltf_ = std::make_unique<io::GltfRecorder>(sim_->world(), static_cast<float>(so.fps));
  io::ContactSheet sheet;
  world::ViewBuffers sheet_view;
  // Made before the first tick, so a --out that cannot take the outputs is
  // found before the story runs; the outputs go in as a set at the end.
  std::optional<io::OutputFolder> folder;
  if (out) folder.emplace(options_.out_dir);
  world::ViewBuffers view;
  if (out && options_.frames_every > 0) io::ensure_directory(folder->path("frames"));
  auto render_frame = [&] {
    float aspect = static_cast<float>(options_.frame_width) / static_cast<float>(options_.frame_height);
    sim_->rays().render(camera(aspect), options_.frame_width, options_.frame_height, view);
    char name[32];
    std::snprintf(name, sizeof name, "frames/frame_%05llu.png", static_cast<unsigned long long>(sim_->tick()));
    io::write_png(folder->path(name), view);
    summary.files.push_back(options_.out_dir + "/" + name);
  };
  auto flush = [&] {
    for (const Narration& n : sim_->take_narration())
      if (options_.on_narration) options_.on_narration(n);
  };

  const double last_cue = story_.cues.empty() ? 0.0 : story_.cues.back().t;
  const double last_needed = std::max(last_cue, checker_->last_time());
  const double half_tick = 0.5 / so.fps;
  std::size_t next = 0;
  while (true) {
    while (next < story_.cues.size() && story_.cues[next].t <= sim_->time() + half_tick) fire(story_.cues[next++]);
    react();
    checker_->observe(*sim_);
    flush();
    if (out) record();
    if (out && options_.frames_every > 0 &&
        sim_->tick() % static_cast<std::uint64_t>(options_.frames_every) == 0)
      render_frame();
    // Past kMaxSheetTiles (a run waiting longer than its story for agents to
    // go idle) frames are not tiled: the sheet keeps the first ones.
    if (out && options_.sheet_every > 0 && sheet.size() < kMaxSheetTiles &&
        sim_->tick() % static_cast<std::uint64_t>(options_.sheet_every) == 0) {
      float aspect = static_cast<float>(options_.sheet_tile_width) / static_cast<float>(options_.sheet_tile_height);
      sim_->rays().render(camera(aspect), options_.sheet_tile_width, options_.sheet_tile_height, sheet_view);
      sheet.add(sheet_view, sim_->time());
    }
    const double expected_end = story_.end ? *story_.end : last_needed;
    if (options_.on_progress) options_.on_progress(sim_->time(), expected_end);
    if (options_.max_ticks > 0 && sim_->tick() >= options_.max_ticks) break;
    if (options_.on_tick && !options_.on_tick(*sim_)) break;
    if (!options_.open_ended) {
      if (story_.end) {
        if (sim_->time() + half_tick >= *story_.end) break;
      } else if (next == story_.cues.size() && sim_->idle() && moves_.empty() &&
                 sim_->time() + half_tick >= last_needed) {
        break;
      } else if (next == story_.cues.size() && sim_->time() > last_needed + options_.idle_limit_s) {
        break;
      } else if (next == story_.cues.size() && out &&
                 static_cast<double>(sim_->agents().size()) * static_cast<double>(sim_->tick() + 1) > kMaxAgentFrames) {
        // Waiting for agents to go idle would record past the limit that
        // check_limits holds the story itself to.
        break;
      }
    }
    apply_moves(static_cast<double>(sim_->tick() + 1) / so.fps, sim_->tick() + 1);
    sim_->step();
  }
  flush();
  summary.expectations = checker_->finish(*sim_);
  summary.duration = sim_->time();
  summary.stats = sim_->stats();
  if (!out) return summary;

  // Names checked by check_names (io::OutputNames).
  auto written = [&](const std::string& name) {
    summary.files.push_back(options_.out_dir + "/" + name);
    return folder->path(name);
  };
  sim_->write_trace(written("trace.json"));
  // The poses the glTF recorder keeps: a run holds each agent's once, and
  // the BVH and glb are streamed from them.
  for (const auto& a : sim_->agents()) {
    const std::string& name = a->body.name;
    io::write_bvh(written(name + ".bvh"), a->body.skeleton, gltf_->pose_count(name),
                  [&](std::size_t first, std::span<motion::Pose> poses) { gltf_->read_poses(name, first, poses); },
                  static_cast<float>(so.fps));
  }
  // BML speech: each speaker's voice (docs/bml.md).
  if (const BmlRealizer* bml = sim_->bml_realizer())
    for (const auto& [agent, samples] : bml->audio())
      BmlRealizer::write_wav(written(agent + ".wav"), bml->audio_rate(), samples);
  gltf_->write(written("scene.glb"));
  if (sheet.size() > 0) sheet.write(written("sheet.png"));
  folder->commit();
  return summary;
}

}  // namespace

int RunSummary::passed() const {
  return static_cast<int>(std::count_if(expectations.begin(), expectations.end(),
                                        [](const ExpectationResult& r) { return r.passed; }));
}
int RunSummary::failed() const { return static_cast<int>(expectations.size()) - passed(); }

world::SceneDesc load_story_scene(const std::string& scene) {
  if (scene.empty() || scene == "default") return world::default_scene();
  return world::load_scene_file(scene);
}

RunSummary run_story(const Story& story, const RunOptions& options) { return StoryRun(story, options).run(); }

std::string format_failure(const ExpectationResult& r) {
  const Expectation& e = *r.expectation;
  return e.loc.str() + ": expect " + e.text + "\n  expected: " + r.expected + "\n  happened: " + r.happened;
}

}  // namespace vh::runtime
