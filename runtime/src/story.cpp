#include "vh/runtime/story.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vh/data/embedded.h"

namespace vh::runtime {
namespace {

// Largest time a story may name, seconds (a day): beyond it is a typo.
constexpr double kMaxTime = 86400.0;

struct Line {
  std::string_view text;
  int number;
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Column (1-based) of `part` inside `line`, both views into the same text.
int column_of(std::string_view line, std::string_view part) {
  return static_cast<int>(part.data() - line.data()) + 1;
}

std::optional<double> parse_seconds(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.back() == 's') s.remove_suffix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v) || v < 0.0 ||
      v > kMaxTime)
    return std::nullopt;
  return v;
}

template <typename T>
std::optional<T> parse_integer(std::string_view s, T lo, T hi) {
  s = trim(s);
  T v{};
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || s.empty() || v < lo || v > hi)
    return std::nullopt;
  return v;
}

}  // namespace

Story parse_story(std::string_view text, const std::string& filename) {
  Story story;
  story.file = filename;
  std::vector<std::string> errors;
  SourceLoc first;
  auto error = [&](int line, int column, const std::string& msg) {
    SourceLoc loc{filename, line, column};
    if (errors.empty()) first = loc;
    errors.push_back(loc.str() + ": error: " + msg);
  };

  int number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    std::string_view raw = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++number;
    std::string_view line = raw;
    if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;

    std::size_t sp = line.find_first_of(" \t");
    std::string_view word = line.substr(0, sp);
    std::string_view rest = sp == std::string_view::npos ? std::string_view() : trim(line.substr(sp));
    int rest_col = rest.empty() ? column_of(raw, line) + static_cast<int>(line.size())
                                : column_of(raw, rest);

    if (word == "scene") {
      if (rest.empty()) error(number, rest_col, "expected a scene after 'scene': 'default' or a file path");
      else story.scene = std::string(rest);
    } else if (word == "seed") {
      auto v = parse_integer<std::uint64_t>(rest, 0, UINT64_MAX);
      if (!v) error(number, rest_col, "expected a whole number after 'seed', got '" + std::string(rest) + "'");
      else story.seed = *v;
    } else if (word == "fps") {
      auto v = parse_integer<int>(rest, 1, 1000);
      if (!v) error(number, rest_col, "expected a frame rate from 1 to 1000 after 'fps', got '" + std::string(rest) + "'");
      else story.fps = *v;
    } else if (word == "end") {
      auto v = parse_seconds(rest);
      if (!v) error(number, rest_col, "expected a time in seconds after 'end' (like 20 or 20s), got '" + std::string(rest) + "'");
      else story.end = *v;
    } else if (word == "at") {
      std::size_t colon = rest.find(':');
      if (colon == std::string_view::npos) {
        error(number, rest_col, "expected 'at TIME: AGENT, INSTRUCTION' (missing ':')");
        continue;
      }
      auto t = parse_seconds(rest.substr(0, colon));
      if (!t) {
        error(number, rest_col, "expected a time in seconds after 'at', got '" +
                                    std::string(trim(rest.substr(0, colon))) + "'");
        continue;
      }
      std::string_view body = trim(rest.substr(colon + 1));
      int body_col = body.empty() ? column_of(raw, rest) + static_cast<int>(colon) + 1 : column_of(raw, body);
      std::size_t comma = body.find(',');
      if (body.empty() || comma == std::string_view::npos || trim(body.substr(0, comma)).empty() ||
          trim(body.substr(comma + 1)).empty()) {
        error(number, body_col, "expected 'AGENT, INSTRUCTION' after the time (like 'ava, walk to the table')");
        continue;
      }
      Cue cue;
      cue.t = *t;
      cue.agent = std::string(trim(body.substr(0, comma)));
      cue.instruction = std::string(trim(body.substr(comma + 1)));
      cue.loc = {filename, number, body_col};
      story.cues.push_back(std::move(cue));
    } else {
      std::string hint = "expected one of: scene, seed, fps, end, at";
      error(number, column_of(raw, word), "unknown statement '" + std::string(word) + "'; " + hint);
    }
  }

  if (!errors.empty()) {
    std::string all = errors.front();
    for (std::size_t i = 1; i < errors.size(); ++i) all += "\n" + errors[i];
    // The first error's location leads; the rest follow in the message.
    std::string msg = all.substr(first.str().size() + std::string(": error: ").size());
    throw InputError(first, msg);
  }
  std::stable_sort(story.cues.begin(), story.cues.end(),
                   [](const Cue& a, const Cue& b) { return a.t < b.t; });
  return story;
}

Story load_story_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot read the story file");
  std::ostringstream ss;
  ss << in.rdbuf();
  Story s = parse_story(ss.str(), path);
  if (s.scene != "default") {
    std::filesystem::path p(s.scene);
    if (p.is_relative()) s.scene = (std::filesystem::path(path).parent_path() / p).string();
  }
  return s;
}

Story demo_story() {
  auto text = data::file("demo.story");
  return parse_story(text ? *text : std::string_view(), "<demo>");
}

}  // namespace vh::runtime
