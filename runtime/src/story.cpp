#include "vh/runtime/story.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "story_text.h"
#include "vh/data/embedded.h"
#include "vh/data/read_file.h"
#include "vh/parser/parser.h"
#include "vh/world/scene.h"

namespace vh::runtime {
namespace {

using story_text::LineError;
using story_text::trim;

const std::vector<std::string> kStatements = {"scene", "seed", "fps", "end", "camera",
                                              "at", "after", "when", "expect"};
// Longest line a story may have, bytes: an instruction the parser accepts
// (parser::kMaxInputBytes) and its "at T: AGENT," fit with room to spare.
constexpr std::size_t kMaxLineBytes = 32 * 1024;
// Errors listed in one message; reading stops at the last.
constexpr std::size_t kMaxListed = 20;
// Longest newcomer name, bytes: a scene's limit for agent names.
constexpr std::size_t kMaxNameBytes = 256;
// Largest story file, bytes: a storyboard is a script written by hand.
constexpr std::size_t kMaxStoryBytes = 4 * 1024 * 1024;

const std::vector<std::string> kWorldVerbs = {"move", "set", "bring", "remove"};
const char* kWorldForms =
    "'move X to X Y Z [over T]', 'set X to VALUE', 'bring in NAME at PLACE' or 'remove X'";

// Effort words and the factor each sets (Laban's poles: DESIGN.md).
struct EffortWord {
  const char* word;
  float par::Effort::*factor;
  float sign;
};
constexpr EffortWord kEffortWords[] = {
    {"direct", &par::Effort::space, 1.0f},   {"indirect", &par::Effort::space, -1.0f},
    {"strong", &par::Effort::weight, 1.0f},  {"light", &par::Effort::weight, -1.0f},
    {"sudden", &par::Effort::time, 1.0f},    {"sustained", &par::Effort::time, -1.0f},
    {"bound", &par::Effort::flow, 1.0f},     {"free", &par::Effort::flow, -1.0f},
};

std::vector<std::string> effort_words() {
  std::vector<std::string> out;
  for (const auto& e : kEffortWords) out.push_back(e.word);
  return out;
}

// Strips the punctuation people put around coordinates: "(2," → "2".
std::string_view bare_number(std::string_view w) {
  while (!w.empty() && (w.front() == '(' || w.front() == '[')) w.remove_prefix(1);
  while (!w.empty() && (w.back() == ',' || w.back() == ')' || w.back() == ']')) w.remove_suffix(1);
  return w;
}

// Three numbers from words[i..i+2]; throws at the first that is not one.
glm::vec3 parse_point(const std::vector<std::string_view>& w, std::size_t i, std::string_view end_of,
                      const char* what) {
  float v[3];
  for (int k = 0; k < 3; ++k) {
    if (i + k >= w.size())
      throw LineError(end_of, std::string("expected three numbers (x y z, metres) for ") + what);
    auto n = story_text::number(bare_number(w[i + k]));
    if (!n)
      throw LineError(w[i + k], std::string("expected a number (x y z, metres) for ") + what +
                                    ", got '" + story_text::shown(w[i + k]) + "'");
    // The scene's own limit: a point beyond it reaches the ray scene (Embree
    // asserts on a ray from 1e20) and the navigation queries.
    if (std::abs(*n) > world::kMaxCoordinate)
      throw LineError(w[i + k], std::string("expected a number from -10000 to 10000 (x y z, metres: the "
                                            "scene's limits) for ") +
                                    what + ", got '" + story_text::shown(w[i + k]) + "'");
    v[k] = static_cast<float>(*n);
  }
  return {v[0], v[1], v[2]};
}

// The view of `line` from `from` to its end (both views into the same text).
std::string_view from_here(std::string_view line, std::string_view from) {
  return line.substr(static_cast<std::size_t>(from.data() - line.data()));
}

std::string_view end_of(std::string_view s) { return s.substr(s.size()); }

// An agent's name as scenes allow it: letters, digits and '_', a letter first.
bool is_name(std::string_view s) {
  auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  return !s.empty() && alpha(s.front()) &&
         std::all_of(s.begin(), s.end(), [&](char c) { return alpha(c) || (c >= '0' && c <= '9') || c == '_'; });
}

// Finds " WORD " (a whole word) in s; npos if absent.
std::size_t find_word(std::string_view s, std::string_view word) {
  for (std::size_t p = s.find(word); p != std::string_view::npos; p = s.find(word, p + 1)) {
    bool left = p == 0 || story_text::is_space(s[p - 1]);
    bool right = p + word.size() == s.size() || story_text::is_space(s[p + word.size()]);
    if (left && right) return p;
  }
  return std::string_view::npos;
}

WorldEvent parse_world_event(std::string_view text) {
  auto w = story_text::words(text);
  WorldEvent e;
  std::string verb = story_text::lower(w.front());
  auto phrase_between = [&](std::string_view after, std::string_view before, const char* what) {
    std::string_view s = trim(text.substr(static_cast<std::size_t>(after.data() + after.size() - text.data()),
                                          static_cast<std::size_t>(before.data() - after.data() - after.size())));
    if (s.empty()) throw LineError(before, std::string("expected ") + what + " before '" + std::string(before) + "'");
    return s;
  };
  if (verb == "move") {
    std::size_t to = find_word(text, "to");
    if (to == std::string_view::npos)
      throw LineError(end_of(text), "expected 'move X to X Y Z [over T]' (missing 'to')");
    std::string_view to_view = text.substr(to, 2);
    std::string_view obj = phrase_between(w.front(), to_view, "what to move");
    e.kind = WorldEvent::Kind::Move;
    e.object = std::string(obj);
    e.object_loc.column = static_cast<int>(obj.data() - text.data());
    auto rest = story_text::words(trim(text.substr(to + 2)));
    e.to = parse_point(rest, 0, end_of(text), "where to move it");
    if (rest.size() > 3) {
      if (story_text::lower(rest[3]) != "over")
        throw LineError(rest[3], "expected 'over T' after the destination, got '" + story_text::shown(rest[3]) + "'");
      if (rest.size() < 5) throw LineError(end_of(text), "expected a duration in seconds after 'over'");
      auto d = story_text::seconds(rest[4]);
      if (!d) throw LineError(rest[4], "expected a duration in seconds after 'over' (like 1.5s), got '" +
                                           story_text::shown(rest[4]) + "'");
      if (rest.size() > 5) throw LineError(rest[5], "unexpected '" + std::string(rest[5]) + "' after the duration");
      e.over_s = *d;
    }
    return e;
  }
  if (verb == "set") {
    std::size_t to = find_word(text, "to");
    if (to == std::string_view::npos) throw LineError(end_of(text), "expected 'set X to VALUE' (missing 'to')");
    std::string_view obj = phrase_between(w.front(), text.substr(to, 2), "what to set");
    std::string_view value = trim(text.substr(to + 2));
    if (value.empty() || story_text::words(value).size() != 1)
      throw LineError(value.empty() ? end_of(text) : value, "expected one state value after 'to' (like 'yellow')");
    e.kind = WorldEvent::Kind::SetState;
    e.object = std::string(obj);
    e.object_loc.column = static_cast<int>(obj.data() - text.data());
    e.value = story_text::lower(value);
    e.value_loc.column = static_cast<int>(value.data() - text.data());
    return e;
  }
  if (verb == "bring") {
    if (w.size() < 2 || story_text::lower(w[1]) != "in")
      throw LineError(w.size() < 2 ? end_of(text) : w[1], "expected 'bring in NAME at PLACE'");
    if (w.size() < 3) throw LineError(end_of(text), "expected the newcomer's name after 'bring in'");
    if (w.size() < 5 || story_text::lower(w[3]) != "at")
      throw LineError(w.size() < 4 ? end_of(text) : w[3], "expected 'at PLACE' after the name (like 'at the door')");
    // Held to a scene's agent names: the name becomes the file NAME.bvh.
    if (!is_name(w[2]) || w[2].size() > kMaxNameBytes)
      throw LineError(w[2], "expected the newcomer's name: letters, digits and '_', a letter first, at most " +
                                std::to_string(kMaxNameBytes) + " bytes (as a scene's agent names), got '" +
                                story_text::shown(w[2]) + "'");
    e.kind = WorldEvent::Kind::BringIn;
    e.value = story_text::lower(w[2]);
    e.value_loc.column = static_cast<int>(w[2].data() - text.data());
    std::string_view place = trim(from_here(text, w[4]));
    e.object = std::string(place);
    e.object_loc.column = static_cast<int>(place.data() - text.data());
    return e;
  }
  if (verb == "remove") {
    std::string_view obj = story_text::after_word(text, w.front());
    if (obj.empty()) throw LineError(end_of(text), "expected what to remove (like 'remove the ball')");
    e.kind = WorldEvent::Kind::Remove;
    e.object = std::string(obj);
    e.object_loc.column = static_cast<int>(obj.data() - text.data());
    return e;
  }
  throw LineError(w.front(), "expected a world event: " + std::string(kWorldForms) + ", got '" +
                                 story_text::shown(w.front()) + "'" + story_text::did_you_mean(verb, kWorldVerbs));
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& file) : text_(text) { story_.file = file; }

  Story run() {
    int number = 0;
    // A UTF-8 byte order mark (some Windows editors write one) is skipped;
    // columns of the first line count from after it, as an editor shows them.
    std::size_t pos = text_.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    // Past kMaxListed errors the rest is not read: a message stays readable and
    // a file of garbage costs no more than its first lines.
    while (pos <= text_.size() && errors_.size() < kMaxListed) {
      std::size_t nl = text_.find('\n', pos);
      std::string_view raw = text_.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
      pos = nl == std::string_view::npos ? text_.size() + 1 : nl + 1;
      ++number;
      raw_ = raw;
      line_ = number;
      std::string_view line = raw;
      // '#' starts a comment, except inside a quoted "TEXT" of an expectation.
      bool quoted = false;
      for (std::size_t i = 0; i < line.size(); ++i) {
        if (line[i] == '"') quoted = !quoted;
        if (line[i] == '#' && !quoted) {
          line = line.substr(0, i);
          break;
        }
      }
      // Checked on the whole line, comment included: the file is text.
      if (raw.size() > kMaxLineBytes) {
        error(raw.substr(kMaxLineBytes), "the line is " + std::to_string(raw.size()) + " bytes long; expected at most " +
                                             std::to_string(kMaxLineBytes) + " bytes per line");
        continue;
      }
      if (std::size_t bad = story_text::first_non_text(raw); bad != std::string_view::npos) {
        error(raw.substr(bad), story_text::non_text_message(raw, bad));
        continue;
      }
      line = trim(line);
      if (line.empty()) continue;
      ++story_.statements;
      try {
        statement(line);
      } catch (const LineError& e) {
        error(e.at, e.what());
      } catch (const InputError& e) {
        if (errors_.empty()) first_ = e.loc();
        errors_.push_back(e.what());
      }
    }
    if (!errors_.empty()) {
      std::string msg = errors_.front().substr(first_.str().size() + std::string(": error: ").size());
      for (std::size_t i = 1; i < errors_.size(); ++i) msg += "\n" + errors_[i];
      if (pos <= text_.size())
        msg += "\n" + story_.file + ":" + std::to_string(number + 1) + ": error: stopped after " +
               std::to_string(kMaxListed) + " errors; the rest, from line " + std::to_string(number + 1) +
               ", is not checked";
      throw InputError(first_, msg);
    }
    std::stable_sort(story_.cues.begin(), story_.cues.end(),
                     [](const Cue& a, const Cue& b) { return a.t < b.t; });
    return std::move(story_);
  }

 private:
  SourceLoc loc(std::string_view at) const {
    return {story_.file, line_, static_cast<int>(at.data() - raw_.data()) + 1};
  }
  void error(std::string_view at, const std::string& msg) {
    SourceLoc l = loc(at);
    if (errors_.empty()) first_ = l;
    errors_.push_back(l.str() + ": error: " + msg);
  }

  void statement(std::string_view line) {
    auto w = story_text::words(line);
    std::string_view word = w.front();
    std::string_view rest = story_text::after_word(line, word);
    std::string_view rest_or_end = rest.empty() ? end_of(line) : rest;
    if (word == "scene") {
      if (rest.empty()) throw LineError(rest_or_end, "expected a scene after 'scene': 'default' or a file path");
      story_.scene = std::string(rest);
      story_.scene_loc = loc(rest);
    } else if (word == "seed") {
      std::uint64_t v = 0;
      auto [p, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), v);
      if (rest.empty() || ec != std::errc() || p != rest.data() + rest.size())
        throw LineError(rest_or_end, "expected a whole number after 'seed', got '" + story_text::shown(rest) + "'");
      story_.seed = v;
    } else if (word == "fps") {
      int v = 0;
      auto [p, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), v);
      if (rest.empty() || ec != std::errc() || p != rest.data() + rest.size() || v < 1 || v > 1000)
        throw LineError(rest_or_end, "expected a frame rate from 1 to 1000 after 'fps', got '" + story_text::shown(rest) + "'");
      story_.fps = v;
    } else if (word == "end") {
      auto v = story_text::seconds(rest);
      if (!v) throw LineError(rest_or_end, "expected a time in seconds after 'end' (like 20 or 20s), got '" +
                                               story_text::shown(rest) + "'");
      story_.end = *v;
      story_.end_loc = loc(rest_or_end);
    } else if (word == "camera") {
      camera(line, w);
    } else if (word == "at") {
      std::size_t colon = rest.find(':');
      if (colon == std::string_view::npos)
        throw LineError(rest_or_end, "expected 'at TIME: AGENT, INSTRUCTION' (missing ':')");
      auto t = story_text::seconds(rest.substr(0, colon));
      if (!t) throw LineError(rest, "expected a time in seconds after 'at', got '" +
                                        story_text::shown(trim(rest.substr(0, colon))) + "'");
      Cue cue = body(line, rest.substr(colon + 1));
      cue.t = *t;
      story_.cues.push_back(std::move(cue));
    } else if (word == "after") {
      reaction_after(line, rest, rest_or_end);
    } else if (word == "when") {
      reaction_when(line, rest, rest_or_end);
    } else if (word == "expect") {
      story_.expectations.push_back(parse_expectation(rest, loc(rest_or_end)));
      story_.expectations.back().loc = loc(word);
    } else if (w.size() >= 3 && is_name(w[0]) &&
               (w[1] == "effort" || story_text::number(w[2]) || story_text::non_finite_number(w[2]))) {
      setting(w);
    } else {
      std::string hint = story_text::did_you_mean(word, kStatements);
      throw LineError(word, "unknown statement '" + story_text::shown(word) + "'" + hint +
                                "; expected one of: scene, seed, fps, end, camera, at, after, when, "
                                "expect, or 'AGENT PARAMETER VALUE'");
    }
  }

  void camera(std::string_view line, const std::vector<std::string_view>& w) {
    const char* form = "expected 'camera X Y Z looking at X Y Z' (metres)";
    StoryCamera c;
    c.position = parse_point(w, 1, end_of(line), "the camera position");
    if (w.size() < 6 || w[4] != "looking" || w[5] != "at")
      throw LineError(w.size() > 4 ? w[4] : end_of(line), form);
    c.target = parse_point(w, 6, end_of(line), "the point the camera looks at");
    if (w.size() > 9) throw LineError(w[9], "unexpected '" + std::string(w[9]) + "' after the camera target");
    if (c.position == c.target) throw LineError(w[6], "the camera cannot look at its own position");
    story_.camera = c;
  }

  AgentSetting& setting_for(std::string_view agent, std::string_view at) {
    for (AgentSetting& s : story_.settings)
      if (s.agent == agent) return s;
    AgentSetting s;
    s.agent = std::string(agent);
    s.loc = loc(at);
    story_.settings.push_back(std::move(s));
    return story_.settings.back();
  }

  void setting(const std::vector<std::string_view>& w) {
    AgentSetting& s = setting_for(w[0], w[0]);
    if (w[1] == "effort") {
      par::Effort e;
      for (std::size_t i = 2; i < w.size(); ++i) {
        std::string word = story_text::lower(w[i]);
        const EffortWord* found = nullptr;
        for (const auto& ew : kEffortWords)
          if (word == ew.word) found = &ew;
        if (!found)
          throw LineError(w[i], "expected an Effort element (direct, indirect, strong, light, sudden, "
                                "sustained, bound, free), got '" + story_text::shown(w[i]) + "'" +
                                    story_text::did_you_mean(word, effort_words()));
        float amount = 1.0f;
        if (i + 1 < w.size()) {
          auto n = story_text::number(w[i + 1]);
          if ((n && (*n <= 0.0 || *n > 1.0)) || story_text::non_finite_number(w[i + 1]))
            throw LineError(w[i + 1], "expected an amount in (0, 1] after '" + word + "', got '" +
                                          story_text::shown(w[i + 1]) + "'");
          if (n) {
            amount = static_cast<float>(*n);
            ++i;
          }
        }
        e.*(found->factor) = found->sign * amount;
      }
      s.effort = e;
      return;
    }
    if (w.size() != 3) throw LineError(w[3], "expected 'AGENT PARAMETER VALUE', with nothing after the value");
    std::string name(w[1]);
    auto value = story_text::number(w[2]);
    if (!value)
      throw LineError(w[2], "expected a finite number for '" + story_text::shown(name) + "', got '" +
                                story_text::shown(w[2]) + "'");
    s.params[name] = *value;
    s.param_locs[name] = loc(w[2]);
    s.name_locs[name] = loc(w[1]);
  }

  void reaction_after(std::string_view line, std::string_view rest, std::string_view rest_or_end) {
    std::size_t colon = rest.find(':');
    if (colon == std::string_view::npos)
      throw LineError(rest_or_end, "expected 'after AGENT finishes: AGENT, INSTRUCTION' (missing ':')");
    auto w = story_text::words(rest.substr(0, colon));
    if (w.size() != 2 || w[1] != "finishes")
      throw LineError(w.size() >= 2 ? w[1] : rest_or_end,
                      "expected 'after AGENT finishes:'" +
                          (w.size() >= 2 ? story_text::did_you_mean(w[1], {"finishes"}) : std::string()));
    Cue cue = body(line, rest.substr(colon + 1));
    cue.when.kind = Trigger::Kind::AfterFinishes;
    cue.when.agent = std::string(w[0]);
    cue.when.agent_loc = loc(w[0]);
    story_.reactions.push_back(std::move(cue));
  }

  void reaction_when(std::string_view line, std::string_view rest, std::string_view rest_or_end) {
    const char* form = "expected 'when AGENT reaches X:' or 'when AGENT sees X:'";
    std::size_t colon = rest.find(':');
    if (colon == std::string_view::npos) throw LineError(rest_or_end, std::string(form) + " (missing ':')");
    std::string_view head = trim(rest.substr(0, colon));
    auto w = story_text::words(head);
    if (w.size() < 2) throw LineError(rest_or_end, form);
    Trigger t;
    if (w[1] == "reaches") t.kind = Trigger::Kind::WhenReaches;
    else if (w[1] == "sees") t.kind = Trigger::Kind::WhenSees;
    else throw LineError(w[1], std::string(form) + ", got '" + story_text::shown(w[1]) + "'" +
                                   story_text::did_you_mean(w[1], {"reaches", "sees"}));
    std::string_view target = story_text::after_word(head, w[1]);
    if (target.empty()) throw LineError(rest.substr(colon), std::string("expected what ") + std::string(w[0]) +
                                                                " " + std::string(w[1]) + " before ':'");
    t.agent = std::string(w[0]);
    t.agent_loc = loc(w[0]);
    t.target = std::string(target);
    t.target_loc = loc(target);
    Cue cue = body(line, rest.substr(colon + 1));
    cue.when = std::move(t);
    story_.reactions.push_back(std::move(cue));
  }

  // "AGENT, INSTRUCTION" after a trigger's ':'.
  Cue body(std::string_view line, std::string_view after_colon) {
    std::string_view b = trim(after_colon);
    std::string_view at = b.empty() ? end_of(line) : b;
    std::size_t comma = b.find(',');
    if (b.empty() || comma == std::string_view::npos || trim(b.substr(0, comma)).empty() ||
        trim(b.substr(comma + 1)).empty())
      throw LineError(at, "expected 'AGENT, INSTRUCTION' after the time (like 'ava, walk to the table')");
    Cue cue;
    std::string_view agent = trim(b.substr(0, comma));
    std::string_view text = trim(b.substr(comma + 1));
    if (text.size() > parser::kMaxInputBytes)
      throw LineError(text, "expected an instruction of at most " + std::to_string(parser::kMaxInputBytes) +
                                " bytes, got " + std::to_string(text.size()));
    cue.agent = std::string(agent);
    cue.agent_loc = loc(agent);
    cue.instruction = std::string(text);
    cue.loc = loc(b);
    cue.text_loc = loc(text);
    if (cue.agent == "world") {
      WorldEvent e = parse_world_event(text);
      int base = static_cast<int>(text.data() - raw_.data()) + 1;
      e.object_loc = {story_.file, line_, base + e.object_loc.column};
      e.value_loc = {story_.file, line_, base + e.value_loc.column};
      cue.world = std::move(e);
    }
    return cue;
  }

  std::string_view text_;
  std::string_view raw_;
  int line_ = 0;
  Story story_;
  std::vector<std::string> errors_;  // at most kMaxListed
  SourceLoc first_;
};

}  // namespace

std::vector<std::string> Story::newcomers() const {
  std::vector<std::string> out;
  for (const auto* list : {&cues, &reactions})
    for (const Cue& c : *list)
      if (c.world && c.world->kind == WorldEvent::Kind::BringIn) out.push_back(c.world->value);
  return out;
}

Story parse_story(std::string_view text, const std::string& filename) {
  return Parser(text, filename).run();
}

Story load_story_file(const std::string& path) {
  const data::FileBytes f = data::read_regular_file(path, kMaxStoryBytes);
  switch (f.problem) {
    case data::FileProblem::None: break;
    case data::FileProblem::CannotOpen:
    case data::FileProblem::CannotRead: throw InputError({path, 0, 0}, "cannot read the story file");
    case data::FileProblem::NotRegular:
      throw InputError({path, 0, 0}, "not a regular file (a folder, a device or a pipe); expected a story file");
    case data::FileProblem::TooLarge:
      throw InputError({path, 0, 0}, "the file is larger than 4 MiB; expected a story of at most 4 MiB "
                                     "(a storyboard is a script, one statement a line)");
  }
  Story s = parse_story(f.bytes, path);
  if (s.statements == 0)
    throw InputError({path, 0, 0}, "the story file has no statements; expected lines such as "
                                   "'at 0: ava, walk to the table' (docs/storyboard.md)");
  if (s.scene != "default") {
    std::filesystem::path p(s.scene);
    if (p.is_relative()) s.scene = (std::filesystem::path(path).parent_path() / p).string();
  }
  return s;
}

Story demo_story() {
  auto text = data::file("demo.story");
  // A --data replacement is named by its path, so its errors point into it.
  std::string origin = data::origin("demo.story");
  return parse_story(text ? *text : std::string_view(), origin == "demo.story" ? "<demo>" : origin);
}

}  // namespace vh::runtime
