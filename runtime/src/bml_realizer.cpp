// Performing BML blocks (docs/bml.md): each behaviour becomes a task chain on
// the character's own task manager at its scheduled time, wrapped in a probe
// whose measurements become the feedback.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "bml_speech.h"
#include "bml_tasks.h"
#include "vh/runtime/bml.h"
#include "vh/parser/parser.h"
#include "vh/planner/planner.h"
#include "vh/planner/timing.h"
#include "vh/runtime/expectation.h"
#include "vh/runtime/simulation.h"

namespace vh::runtime {
namespace {

std::string secs(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", t);
  return buf;
}

// Gaze timing for scheduling, seconds: a deliberate shift's latency and
// saccade (GazeNet's, for the amplitudes of a room) until the eyes are on
// the target; how long a gaze with no relax or end holds it (as "look at").
constexpr double kGazeReady = 0.25;
constexpr double kGazeHold = planner::kLookHold;
// A wait with no duration, seconds.
constexpr double kWaitDefault = 1.0;
// Locomotion timing for scheduling (the planner's speeds, vh/planner/timing.h)
// and the time to get going and to stop, s. A walk's end is measured; this
// only predicts it.
constexpr double kWalkOverhead = 0.6;
// A sit-to-stand or stand-to-sit, seconds (adults take about 1.5–2 s), for
// the prediction; its end is measured.
constexpr double kPostureS = 1.8;
// A face behaviour's envelope, seconds: the rise to its attackPeak, the
// decay from relax to end, and the hold between them when no end is given
// (expressions rise and fade over a few tenths of a second).
constexpr double kFaceAttack = 0.3;
constexpr double kFaceDecay = 0.3;
constexpr double kFaceHold = 1.0;

using K = BmlBehaviour::Kind;

}  // namespace

struct BmlRealizer::Running {
  enum class State : std::uint8_t { Waiting, Started, Done };
  struct Beh {
    std::shared_ptr<BmlProgress> progress = std::make_shared<BmlProgress>();
    std::vector<std::unique_ptr<planner::Task>> chain;  // until submitted
    bool submitted = false;
    bool skip = false;       // could not be built: warned, not performed
    bool finished = false;   // its end (or failure) reported
    std::size_t emitted = 0; // sync points reported, in timing order
  };
  BmlBlock block;
  std::string character;
  BmlSchedule schedule;
  std::vector<Beh> behs;
  State state = State::Waiting;
  double t0 = 0.0;  // global start, seconds
  std::optional<double> slip(int a) const;
};

namespace {

// posture: STANDING and SITTING are the planner's stand_up and sit_down, on
// the target chair or the nearest one. Returns what keeps it from being
// performed (empty: nothing).
std::string plan_posture(const BmlBehaviour& b, const par::Manner& manner, const planner::AgentBody& body,
                         const world::World& world, BmlTiming& tm, std::vector<std::unique_ptr<planner::Task>>& chain) {
  tm.syncs = {{"start", 0.0}, {"ready", kPostureS}, {"relax", kPostureS}, {"end", kPostureS}};
  tm.measured_end = true;
  const std::string action = b.lexeme == "SITTING" ? "sit_down" : b.lexeme == "STANDING" ? "stand_up" : "";
  if (action.empty()) return "has stance '" + b.lexeme + "'; vhuman's agents take STANDING and SITTING";
  std::string chair = b.target;
  std::optional<world::ObjectId> seat;
  if (!chair.empty() && !(seat = world.find_by_name(chair)))
    return "targets '" + chair + "', which is no object in the scene";
  if (chair.empty() && action == "sit_down") {
    float best = std::numeric_limits<float>::infinity();
    world.for_each([&](const world::Object& o) {
      const float d = std::hypot(o.desc.position.x - body.root.x, o.desc.position.z - body.root.z);
      if (o.desc.category == "chair" && d < best) {
        best = d;
        chair = o.desc.name;
      }
    });
    if (chair.empty()) return "is a SITTING with no chair in the scene";
  }
  // The prediction (the end is measured): a walk to the chair, then the
  // stand-to-sit.
  double walk = 0.0;
  if (auto o = world.find_by_name(chair); o && action == "sit_down") {
    const glm::vec3 at = world.bounds(*o).center();
    walk = std::hypot(at.x - body.root.x, at.z - body.root.z) / (planner::kPreferredWalkSpeed * manner.speed);
  }
  const double end = walk + kPostureS;
  tm.syncs = {{"start", 0.0}, {"ready", end}, {"relax", end}, {"end", end}};
  par::Par p;
  p.action = action;
  p.agent = body.name;
  if (!chair.empty()) p.objects.push_back({par::Role::Theme, {chair, chair, {}, chair, {}}});
  p.manner = manner;
  planner::Plan plan = planner::expand(p, body, world);
  chain = std::move(plan.steps);
  return plan.error;
}

// faceLexeme, faceFacs, faceShift: scheduled with a face's envelope; the
// jaw-related ones (OPEN_MOUTH, AU 25–27) open the jaw, the rest have no face
// shape to move: the returned warning says so (empty: all is rendered).
std::string plan_face(const BmlBehaviour& b, BmlTiming& tm, std::shared_ptr<BmlProgress> progress, float* face_jaw,
                      std::vector<std::unique_ptr<planner::Task>>& chain) {
  const bool lasting = b.element == "faceShift";
  if (lasting) {
    tm.syncs = {{"start", 0.0}, {"attackPeak", kFaceAttack}, {"end", kFaceAttack}};
  } else {
    tm.syncs = {{"start", 0.0}, {"attackPeak", kFaceAttack}, {"relax", kFaceAttack + kFaceHold},
                {"end", kFaceAttack + kFaceHold + kFaceDecay}};
    tm.stretchable = true;
  }
  // How far each opens the jaw at amount 1: lips part (AU 25) a little, the
  // jaw drops (AU 26) and the mouth stretches (AU 27) wide.
  float jaw = 0.0f;
  if (b.lexeme == "OPEN_MOUTH" || b.lexeme == "AU26" || b.lexeme == "AU27") jaw = 1.0f;
  else if (b.lexeme == "AU25") jaw = 0.3f;
  chain.push_back(std::make_unique<BmlFaceTask>(jaw * static_cast<float>(b.amount), face_jaw, std::move(progress),
                                                static_cast<float>(kFaceAttack), static_cast<float>(kFaceDecay), lasting));
  if (jaw > 0.0f) return {};
  return b.element + " '" + b.id + "' (" + (b.lexeme.empty() ? "no lexeme" : b.lexeme) +
         ") is scheduled and its sync points reported, but vhuman's bodies have no face shapes yet: it is not rendered";
}

}  // namespace

BmlRealizer::BmlRealizer(Simulation& sim) : sim_(sim) {}
BmlRealizer::~BmlRealizer() = default;

void BmlRealizer::emit(const std::string& character, io::BmlFeedback f) {
  f.character = character;
  if (f.kind != io::BmlFeedback::Kind::Warning) reached_.emplace(f.id, f.global_time);
  feedback_.push_back(f);
  sim_.emit(character, std::move(f));
}

void BmlRealizer::warn(const std::string& character, const std::string& id, const std::string& type,
                       const std::string& text) {
  io::BmlFeedback f;
  f.kind = io::BmlFeedback::Kind::Warning;
  f.id = id;
  f.type = type;
  f.text = text;
  f.global_time = sim_.time();
  emit(character, std::move(f));
}

void BmlRealizer::write_wav(const std::string& path, int rate, const std::vector<std::int16_t>& samples) {
  runtime::write_wav(path, rate, samples);
}

float BmlRealizer::jaw_open(const std::string& agent, double t) const {
  float open = 0.0f;
  if (auto it = jaw_.find(agent); it != jaw_.end()) open = it->second.at(t);
  if (auto it = face_jaw_.find(agent); it != face_jaw_.end()) open = std::max(open, it->second);
  return std::clamp(open, 0.0f, 1.0f);
}

void BmlRealizer::voice_line(const std::string& agent, const std::string& text, double now) {
  if (auto it = voiced_at_.find(agent); it != voiced_at_.end() && std::abs(it->second - now) < 1e-9) return;
  std::vector<std::string> words;
  std::stringstream ws(text);
  for (std::string w; ws >> w && words.size() < kMaxBmlWords;) words.push_back(w);
  std::optional<SpeechAudio> audio = synthesize(words);
  if (!audio) return;
  if (audio_rate_ == 0) audio_rate_ = audio->rate;
  place_audio(audio_[agent], *audio, now);
  jaw_[agent].place(audio->visemes, now);
}

std::optional<double> BmlRealizer::reached(std::string_view id) const {
  auto it = reached_.find(id);
  if (it == reached_.end()) return std::nullopt;
  return it->second;
}

bool BmlRealizer::idle() const {
  return std::all_of(blocks_.begin(), blocks_.end(), [](const auto& r) { return r->state == Running::State::Done; });
}

// What a block's behaviours are planned against: the character, her scene,
// and the warnings (type, text) the behaviour in hand has raised so far.
struct BmlPlanning {
  Simulation& sim;
  Agent& agent;
  const planner::AgentBody& body;
  const world::World& world;
  std::vector<std::pair<std::string, std::string>> notes;
};

namespace {

// A behaviour's target: a scene object's or another agent's name.
struct Target {
  attention::GazeTarget gaze;
  glm::vec3 at{0.0f};
};

std::optional<Target> target_of(BmlPlanning& pl, const std::string& name) {
  Target t;
  t.gaze.name = name;
  if (Agent* other = pl.sim.agent(name)) {
    if (other == &pl.agent) return std::nullopt;
    t.gaze.kind = attention::GazeTarget::Kind::Body;
    t.gaze.body = other->body.body;
    t.at = other->body.eye();
    return t;
  }
  if (auto o = pl.world.find_by_name(name)) {
    t.gaze.kind = attention::GazeTarget::Kind::Object;
    t.gaze.object = *o;
    t.at = pl.world.bounds(*o).center();
    return t;
  }
  return std::nullopt;
}

// gaze, gazeShift, locomotion and pointing need a target in the scene: sets
// *target and returns why there is none (empty: there is).
std::string find_target(const BmlBehaviour& b, BmlPlanning& pl, std::optional<Target>& target) {
  if (b.kind != K::Gaze && b.kind != K::GazeShift && b.kind != K::Locomotion && b.kind != K::Pointing) return {};
  if (b.target.empty()) return "has no target";
  if ((target = target_of(pl, b.target))) return {};
  std::vector<std::string> names = pl.sim.agent_names();
  pl.world.for_each([&](const world::Object& o) { names.push_back(o.desc.name); });
  std::string hint = suggest(b.target, names);
  return "targets '" + b.target + "', which is nothing in the scene" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)");
}

// A chain from the planner for one PAR; returns the planner's error.
std::string expand_into(const par::Par& p, const BmlPlanning& pl, std::vector<std::unique_ptr<planner::Task>>& chain) {
  planner::Plan plan = planner::expand(p, pl.body, pl.world);
  chain = std::move(plan.steps);
  return plan.error;
}

par::Par par_of(const std::string& action, const BmlPlanning& pl, const par::Manner& manner) {
  par::Par p;
  p.action = action;
  p.agent = pl.body.name;
  p.manner = manner;
  return p;
}

// gaze: a "look at" held until the schedule's relax; influence sets
// GazeNet's head share.
void plan_gaze(const BmlBehaviour& b, const par::Manner& manner, BmlPlanning& pl, BmlProgress& progress,
               BmlTiming& tm, std::vector<std::unique_ptr<planner::Task>>& chain, std::string& problem) {
  tm.syncs = {{"start", 0.0}, {"ready", kGazeReady}, {"relax", kGazeReady + kGazeHold}, {"end", kGazeReady + kGazeHold}};
  tm.stretchable = true;
  if (!b.influence.empty() && b.influence != "EYES" && b.influence != "HEAD" && b.influence != "NECK" &&
      b.influence != "SHOULDER" && b.influence != "WAIST" && b.influence != "WHOLE")
    pl.notes.emplace_back("unknown_value", "influence '" + b.influence +
                                               "' is not one of EYES, HEAD, NECK, SHOULDER, WAIST, WHOLE; the agent's own is used");
  // EYES keeps the head still; SHOULDER and beyond turn it all the way (the
  // body turns for targets behind).
  if (b.influence == "EYES") {
    progress.head_gain = 0.0f;
    progress.head_threshold_deg = 90.0f;
  } else if (b.influence == "SHOULDER" || b.influence == "WAIST" || b.influence == "WHOLE") {
    progress.head_gain = 1.0f;
    progress.head_threshold_deg = 0.0f;
  }
  if (!problem.empty()) return;
  par::Par p = par_of("look_at", pl, manner);
  p.objects.push_back({par::Role::Theme, {b.target, b.target, {}, b.target, {}}});
  p.duration_s = std::numeric_limits<float>::infinity();
  problem = expand_into(p, pl, chain);
  progress.gaze_target = b.target;
}

// locomotion: the planner's walk or run to the target, its end measured.
void plan_locomotion(const BmlBehaviour& b, const par::Manner& manner, const std::optional<Target>& target,
                     BmlPlanning& pl, BmlTiming& tm, std::vector<std::unique_ptr<planner::Task>>& chain,
                     std::string& problem) {
  double d = 1.0;
  if (target) d = std::hypot(target->at.x - pl.body.root.x, target->at.z - pl.body.root.z);
  const bool run = b.lexeme == "RUN";
  const double v = planner::kPreferredWalkSpeed * manner.speed * (run ? planner::kRunFactor : 1.0f);
  const double end = d / std::max(v, 0.1) + kWalkOverhead;
  tm.syncs = {{"start", 0.0}, {"ready", 0.0}, {"relax", end}, {"end", end}};
  tm.measured_end = true;
  if (!b.lexeme.empty() && b.lexeme != "WALK" && b.lexeme != "RUN")
    pl.notes.emplace_back("unknown_value", "locomotion manner '" + b.lexeme + "' is walked");
  if (!problem.empty()) return;
  par::Par p = par_of(run ? "run" : "walk", pl, manner);
  p.objects.push_back({par::Role::Destination, {b.target, b.target, {}, b.target, "to"}});
  problem = expand_into(p, pl, chain);
}

// gesture and pointing: a library gesture (or the beat) on the arms mode
// names, its sync points from its phases under the Effort.
void plan_gesture(const BmlBehaviour& b, const par::Manner& manner, const std::optional<Target>& target,
                  BmlPlanning& pl, BmlTiming& tm, std::vector<std::unique_ptr<planner::Task>>& chain,
                  std::string& problem) {
  const motion::Gesture* g = nullptr;
  const std::string lex = b.kind == K::Pointing ? "POINT" : b.lexeme;
  static const std::pair<std::string_view, std::string_view> kLexemes[] = {
      {"WAVE", "wave"}, {"POINT", "point_at"}, {"BECKON", "beckon"}, {"SHRUG", "shrug"},
      {"PUSH", "push"}, {"PUNCH", "punch"},    {"STIR", "stir"}};
  if (lex == "BEAT") g = &beat_gesture();
  for (const auto& [l, name] : kLexemes)
    if (lex == l) g = motion::GestureLibrary::builtin().find(name);
  if (!g) {
    if (problem.empty())
      problem = "has lexeme '" + b.lexeme + "', which vhuman does not perform (BEAT, WAVE, POINT, BECKON, SHRUG, PUSH, PUNCH, STIR)";
    g = &beat_gesture();
  }
  if (g->needs_target && !target && problem.empty() && b.target.empty()) problem = "is a " + lex + " with no target";
  tm.syncs = gesture_syncs(*g, pl.body.skeleton, manner.effort, b.kind == K::Pointing || g->name == "point_at");
  std::array<bool, 2> arms{g->both_arms || g->arm == motion::Side::Left, g->both_arms || g->arm == motion::Side::Right};
  if (b.mode == "LEFT_HAND") arms = {true, false};
  else if (b.mode == "RIGHT_HAND") arms = {false, true};
  else if (b.mode == "BOTH_HANDS") arms = {true, true};
  else if (!b.mode.empty())
    pl.notes.emplace_back("unknown_value",
                          "mode '" + b.mode + "' is not LEFT_HAND, RIGHT_HAND or BOTH_HANDS; the gesture's own arm is used");
  if (problem.empty())
    chain.push_back(std::make_unique<BmlGestureTask>(*g, arms, manner.effort,
                                                     target ? std::optional<glm::vec3>(target->at) : std::nullopt, b.target));
}

// wait: holds the character until the schedule's end.
void plan_wait(const BmlBehaviour& b, const BmlPlanning& pl, BmlTiming& tm,
               std::vector<std::unique_ptr<planner::Task>>& chain) {
  tm.syncs = {{"start", 0.0}, {"end", b.duration.value_or(kWaitDefault)}};
  tm.stretchable = true;
  par::Par p = par_of("wait", pl, {});
  p.duration_s = std::numeric_limits<float>::infinity();
  expand_into(p, pl, chain);
}

}  // namespace

BmlTiming BmlRealizer::plan_speech(const BmlBehaviour& b, BmlPlanning& pl, const std::string& character,
                                   std::vector<std::unique_ptr<planner::Task>>& chain, std::string& problem) {
  BmlTiming tm;
  std::string text;
  for (const std::string& w : b.words) text += (text.empty() ? "" : " ") + w;
  // With eSpeak NG the synthesiser's word events time the syncs; without it,
  // the words at the say task's rate.
  std::optional<SpeechAudio> audio = synthesize(b.words);
  auto word_at = [&](std::size_t k) {
    if (!audio) return kBmlSecondsPerWord * static_cast<double>(k);
    return k < audio->word_starts.size() ? audio->word_starts[k] : audio->duration;
  };
  tm.syncs.emplace_back("start", 0.0);
  for (const auto& [sid, words] : b.text_syncs) tm.syncs.emplace_back(sid, word_at(words));
  // The voice is released on the first tick at or after the audio's end.
  const double fps = sim_.fps();
  tm.syncs.emplace_back("end", std::ceil(word_at(b.words.size()) * fps - 1e-6) / fps);
  std::stable_sort(tm.syncs.begin(), tm.syncs.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
  if (audio) {
    if (audio_rate_ == 0) audio_rate_ = audio->rate;
    chain.push_back(std::make_unique<BmlSpeechTask>(
        text, std::move(*audio), BmlVoice{&audio_[character], &jaw_[character], &voiced_at_[character]}));
    return tm;
  }
  par::Par p = par_of("say", pl, {});
  p.objects.push_back({par::Role::Theme, {text, {}, {}, {}, {}}});
  problem = expand_into(p, pl, chain);
  return tm;
}

BmlTiming BmlRealizer::plan_behaviour(Running& r, std::size_t i, BmlPlanning& pl) {
  const BmlBehaviour& b = r.block.behaviours[i];
  Running::Beh& beh = r.behs[i];
  const par::Manner manner =
      b.manner.empty() ? par::Manner{{}, pl.body.effort, 1.0f} : parser::parse_manner(b.manner, pl.body.effort);
  std::optional<Target> target;
  std::string problem = find_target(b, pl, target);
  BmlTiming tm;
  switch (b.kind) {
    case K::Gaze:
      plan_gaze(b, manner, pl, *beh.progress, tm, beh.chain, problem);
      break;
    case K::GazeShift:
      tm.syncs = {{"start", 0.0}, {"ready", kGazeReady}, {"end", kGazeReady}};
      if (problem.empty()) beh.chain.push_back(std::make_unique<BmlGazeShiftTask>(target->gaze, &standing_gaze_[r.character]));
      break;
    case K::Locomotion:
      plan_locomotion(b, manner, target, pl, tm, beh.chain, problem);
      break;
    case K::Gesture:
    case K::Pointing:
      plan_gesture(b, manner, target, pl, tm, beh.chain, problem);
      break;
    case K::Head: {
      tm.syncs = head_syncs(manner.effort, b.repetition);
      // The task sees the motion done on the tick after its last frame.
      tm.syncs.back().second += 1.0 / sim_.fps();
      std::optional<motion::HeadGesture::Kind> kind;
      if (b.lexeme == "NOD") kind = motion::HeadGesture::Kind::Nod;
      else if (b.lexeme == "SHAKE") kind = motion::HeadGesture::Kind::Shake;
      else problem = "has lexeme '" + b.lexeme + "'; vhuman's heads NOD and SHAKE";
      if (problem.empty())
        beh.chain.push_back(std::make_unique<BmlHeadTask>(*kind, manner.effort, head_amplitude(b.amount), b.repetition,
                                                         &head_owner_[r.character], ++head_serial_));
      break;
    }
    case K::Speech:
      tm = plan_speech(b, pl, r.character, beh.chain, problem);
      break;
    case K::Posture:
      problem = plan_posture(b, manner, pl.body, pl.world, tm, beh.chain);
      break;
    case K::Face:
      if (std::string w = plan_face(b, tm, beh.progress, &face_jaw_[r.character], beh.chain); !w.empty())
        pl.notes.emplace_back("not_rendered", w);
      break;
    case K::Wait:
      plan_wait(b, pl, tm, beh.chain);
      break;
  }
  for (const auto& [type, text] : pl.notes) warn(r.character, r.block.id + ":" + b.id, type, text);
  pl.notes.clear();
  if (!problem.empty()) {
    beh.skip = true;
    beh.chain.clear();
    warn(r.character, r.block.id + ":" + b.id, b.required ? "required" : "cannot_perform",
         b.element + " '" + b.id + "' " + problem + (b.required ? "; it is required, so the block fails" : "; skipped"));
  }
  return tm;
}

Agent* BmlRealizer::admit(Running& r) {
  const std::string& id = r.block.id;
  Agent* agent = sim_.agent(r.character);
  if (!agent) {
    std::string hint = suggest(r.character, sim_.agent_names());
    refuse(r, "unknown_character", "block '" + id + "' is for '" + r.character + "', who is not in the scene" +
                                       (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + "; not performed");
    return nullptr;
  }
  if (std::any_of(blocks_.begin(), blocks_.end(), [&](const auto& b) {
        return b->block.id == id && b->character == r.character && b->state != Running::State::Done;
      })) {
    refuse(r, "duplicate_block", "a block '" + id + "' is still running for " + r.character + "; not performed");
    return nullptr;
  }
  return agent;
}

void BmlRealizer::refuse(const Running& r, const std::string& type, const std::string& why) {
  warn(r.character, r.block.id, type, why);
  sim_.report();
}

void BmlRealizer::post(BmlBlock block, const std::string& character) {
  auto run = std::make_unique<Running>();
  Running& r = *run;
  r.character = !block.character.empty() ? block.character
                : !character.empty()     ? character
                : sim_.agents().empty()  ? std::string()
                                         : sim_.agents().front()->body.name;
  r.block = std::move(block);
  Agent* agent = admit(r);
  if (!agent) return;
  bool fails = false;
  for (const auto& [type, text] : r.block.warnings) {
    warn(r.character, r.block.id, type, text);
    if (type == "required") fails = true;
  }
  BmlPlanning pl{sim_, *agent, agent->body, sim_.world(), {}};
  std::vector<BmlTiming> timings;
  r.behs.resize(r.block.behaviours.size());
  for (std::size_t i = 0; i < r.block.behaviours.size(); ++i) {
    timings.push_back(plan_behaviour(r, i, pl));
    if (r.behs[i].skip && r.block.behaviours[i].required) fails = true;
  }
  if (fails) {
    refuse(r, "failed", "block '" + r.block.id + "' is not performed: a required behaviour cannot be");
    return;
  }
  try {
    r.schedule = schedule_bml(r.block, timings);
  } catch (const InputError& e) {
    refuse(r, "constraint", e.what());
    return;
  }
  for (const std::string& w : r.schedule.warnings) warn(r.character, r.block.id, "timing", w);
  // Wrap each chain's steps; the ends of gaze and wait come from the schedule
  // (absolute once the block starts).
  for (std::size_t i = 0; i < r.behs.size(); ++i) {
    auto& chain = r.behs[i].chain;
    for (std::size_t k = 0; k < chain.size(); ++k)
      chain[k] = std::make_unique<BmlProbeTask>(std::move(chain[k]), r.behs[i].progress, k == 0, k + 1 == chain.size(), &r);
  }
  blocks_.push_back(std::move(run));
  sim_.report();
}

void BmlRealizer::stop_block(Running& r, const std::string& why) {
  if (r.state == Running::State::Done) return;
  if (Agent* agent = sim_.agent(r.character)) {
    std::vector<planner::SpokenLine> says;
    planner::TaskContext ctx = sim_.task_context(*agent, says);
    agent->tasks.stop(ctx, [&](const planner::Task& t) {
      const auto* probe = dynamic_cast<const BmlProbeTask*>(&t);
      return probe && probe->block() == &r;
    }, why);
  }
  warn(r.character, r.block.id, "interrupted", "block '" + r.block.id + "' " + why);
  if (r.state == Running::State::Started) {
    io::BmlFeedback f;
    f.kind = io::BmlFeedback::Kind::BlockProgress;
    f.id = r.block.id + ":end";
    f.global_time = sim_.time();
    f.time = sim_.time() - r.t0;
    emit(r.character, std::move(f));
  }
  r.state = Running::State::Done;
}

void BmlRealizer::start_block(Running& r) {
  for (const std::string& target : r.block.interrupts) {
    bool found = false;
    for (auto& other : blocks_)
      if (other.get() != &r && other->block.id == target && other->state != Running::State::Done) {
        stop_block(*other, "was interrupted by block '" + r.block.id + "'");
        found = true;
      }
    if (!found) warn(r.character, r.block.id, "interrupt", "no block '" + target + "' is running to interrupt");
  }
  if (r.block.composition == BmlBlock::Composition::Replace)
    for (auto& other : blocks_)
      if (other.get() != &r && other->character == r.character)
        stop_block(*other, "was replaced by block '" + r.block.id + "'");
  r.state = Running::State::Started;
  r.t0 = sim_.time();
  io::BmlFeedback f;
  f.kind = io::BmlFeedback::Kind::BlockProgress;
  f.id = r.block.id + ":start";
  f.global_time = r.t0;
  emit(r.character, std::move(f));
}

// How much later than scheduled (global seconds; negative: earlier) the
// measured end of behaviour `a` came; nullopt while it has not ended. A
// behaviour that was skipped ends as scheduled.
std::optional<double> BmlRealizer::Running::slip(int a) const {
  const auto i = static_cast<std::size_t>(a);
  if (behs[i].skip) return 0.0;
  const BmlProgress& p = *behs[i].progress;
  if (p.ended < 0.0) return std::nullopt;
  return p.ended - (t0 + schedule.start[i] + schedule.timing[i].offset("end").value_or(0.0));
}

void BmlRealizer::before_tasks() {
  const double half_tick = 0.5 / sim_.fps();
  const double now = sim_.time();
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    Running& r = *blocks_[bi];
    if (r.state == Running::State::Waiting) {
      // APPEND: after every earlier block of this character has ended.
      const bool wait = r.block.composition == BmlBlock::Composition::Append &&
                        std::any_of(blocks_.begin(), blocks_.begin() + static_cast<std::ptrdiff_t>(bi), [&](const auto& o) {
                          return o->character == r.character && o->state != Running::State::Done;
                        });
      const bool after = std::any_of(blocks_.begin(), blocks_.end(), [&](const auto& o) {
        return o.get() != &r && o->state != Running::State::Done &&
               std::find(r.block.append_after.begin(), r.block.append_after.end(), o->block.id) != r.block.append_after.end();
      });
      if (wait || after) continue;
      start_block(r);
    }
    if (r.state != Running::State::Started) continue;
    Agent* agent = sim_.agent(r.character);
    for (std::size_t i = 0; i < r.behs.size(); ++i) {
      Running::Beh& b = r.behs[i];
      const BmlTiming& tm = r.schedule.timing[i];
      // A stretched end tied to a walk's end: when the walk really arrived.
      if (const int e = r.schedule.end_anchor[i]; e >= 0 && !b.skip && std::isinf(b.progress->end_at))
        if (auto slip = r.slip(e)) b.progress->end_at = r.t0 + r.schedule.start[i] + tm.offset("end").value_or(0.0) + *slip;
      if (b.submitted || b.skip) continue;
      // Tied to a walk's end: wait for its measured end, then keep the
      // offset to it.
      double due = r.t0 + r.schedule.start[i];
      if (const int a = r.schedule.start_anchor[i]; a >= 0) {
        auto slip = r.slip(a);
        if (!slip) continue;
        due += *slip;
      }
      if (due > now + half_tick) continue;
      b.submitted = true;
      if (due < now - half_tick)
        warn(r.character, r.block.id + ":" + r.block.behaviours[i].id, "timing",
             r.block.behaviours[i].element + " '" + r.block.behaviours[i].id + "' starts " + secs(now - due) +
                 " late: its sync is tied to a walk's end, which is known only when the walk arrives");
      if (tm.stretchable && r.schedule.end_anchor[i] < 0)
        b.progress->end_at = std::max(due, now - half_tick) + tm.offset("end").value_or(0.0);
      if (b.chain.empty()) continue;
      if (agent) agent->tasks.submit(std::move(b.chain), false);
    }
  }
}

void BmlRealizer::after_tasks() {
  const double half_tick = 0.5 / sim_.fps();
  const double now = sim_.time();
  for (auto& rp : blocks_) {
    Running& r = *rp;
    if (r.state != Running::State::Started) continue;
    bool all = true;
    for (std::size_t i = 0; i < r.behs.size(); ++i) {
      Running::Beh& b = r.behs[i];
      const BmlBehaviour& def = r.block.behaviours[i];
      const auto& syncs = r.schedule.timing[i].syncs;
      if (b.finished) continue;
      if (b.skip) {
        b.finished = true;
        continue;
      }
      const BmlProgress& p = *b.progress;
      const bool ended = p.ended >= 0.0;
      if (ended && p.how != planner::TaskStatus::Done) {
        warn(r.character, r.block.id + ":" + def.id, p.how == planner::TaskStatus::Failed ? "failed" : "interrupted",
             def.element + " '" + def.id + "' " + planner::to_string(p.how) + (p.reason.empty() ? "" : ": " + p.reason));
        b.finished = true;
        continue;
      }
      if (p.started >= 0.0) {
        while (b.emitted < syncs.size()) {
          const auto& [name, off] = syncs[b.emitted];
          double at = p.started + off;
          if (name == "ready" && !p.gaze_target.empty()) at = p.ready >= 0.0 ? p.ready : std::numeric_limits<double>::infinity();
          // A walk's relax is its measured arrival, and a posture is ready
          // (the stance reached) when it ends; a hold tied to one relaxes as
          // long before its end as scheduled.
          const double end_off = syncs.back().second;
          const bool at_end = (name == "relax" && r.schedule.timing[i].measured_end) ||
                              (name == "ready" && def.kind == K::Posture);
          if (at_end) at = ended ? p.ended : std::numeric_limits<double>::infinity();
          else if (name == "relax" && r.schedule.end_anchor[i] >= 0) at = p.end_at - (end_off - off);
          const bool last = b.emitted + 1 == syncs.size();
          // The end is when the task ended; a sync the model puts later than
          // that is reached with it.
          if (last) at = ended ? p.ended : std::numeric_limits<double>::infinity();
          else if (ended) at = std::min(at, p.ended);
          if (at > now + half_tick) break;
          io::BmlFeedback f;
          f.kind = io::BmlFeedback::Kind::SyncPointProgress;
          f.id = r.block.id + ":" + def.id + ":" + name;
          f.global_time = now;
          f.time = now - r.t0;
          emit(r.character, std::move(f));
          ++b.emitted;
        }
        if (b.emitted == syncs.size()) b.finished = true;
      }
      if (!b.finished) all = false;
    }
    if (all) {
      io::BmlFeedback f;
      f.kind = io::BmlFeedback::Kind::BlockProgress;
      f.id = r.block.id + ":end";
      f.global_time = now;
      f.time = now - r.t0;
      emit(r.character, std::move(f));
      r.state = Running::State::Done;
    }
  }
  // Ended blocks have no tasks left and nothing more to report; a long run
  // keeps only their feedback.
  std::erase_if(blocks_, [](const auto& r) { return r->state == Running::State::Done; });
}

}  // namespace vh::runtime
