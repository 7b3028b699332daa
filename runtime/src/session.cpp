#include "vh/runtime/session.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>

#include "story_text.h"
#include "vh/par/actionary.h"
#include "vh/parser/parser.h"

namespace vh::runtime {
namespace {

const char* const kCommands[] = {":help", ":quit", ":scene", ":agents", ":objects", ":wait", ":trace", ":trace!"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string plain(std::string s) {
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

}  // namespace

std::string format_narration(const Narration& n) {
  char t[32];
  std::snprintf(t, sizeof t, "[%7.2fs] ", n.t);
  std::string out(t);
  if (!n.agent.empty()) out.append(n.agent).append(": ");
  return out.append(n.text);
}

Session::Session(const world::SceneDesc& scene, SimOptions options, double max_wait_s)
    : scene_(scene), owned_(std::make_unique<Simulation>(scene, options)), sim_(*owned_), max_wait_s_(max_wait_s) {}

Session::Session(const world::SceneDesc& scene, Simulation& sim)
    : scene_(scene), sim_(sim), max_wait_s_(0.0), live_(true) {}

std::string Session::help() {
  return "Type an instruction in English, for example:\n"
         "  ava, walk to the table\n"
         "  ben: look at the red cup\n"
         "  where is the ball?\n"
         "Commands:\n"
         "  :help             this text\n"
         "  :scene            the scene's name and size\n"
         "  :agents           the agents, where they are and what they do\n"
         "  :objects          the objects in the scene\n"
         "  :wait SECONDS     let time pass\n"
         "  :trace FILE       write the trace so far to FILE (a new file)\n"
         "  :trace! FILE      the same, replacing FILE if it is there\n"
         "  :quit             leave (also Ctrl-D, or Ctrl-C twice at an empty prompt)\n"
         "help, quit and exit work without the colon. Ctrl-C stops the running instruction.\n"
         "A line starting with # is a comment. Piped in, a line that could not be carried out\n"
         "is reported on stderr and the exit status is 1.\n";
}

std::string Session::run_for(double seconds, bool until_idle) {
  std::string out;
  const double until = sim_.time() + seconds;
  auto drain = [&] {
    for (const Narration& n : sim_.take_narration()) out += format_narration(n) + "\n";
  };
  drain();
  while (sim_.time() < until - 1e-9) {
    if (until_idle && sim_.idle()) break;
    if (interrupted_.exchange(false, std::memory_order_relaxed)) {
      // Ctrl-C: the instruction that runs is stopped; the prompt comes back.
      for (const std::string& name : sim_.agent_names()) sim_.instruct("stop", name);
      drain();
      out += "interrupted\n";
      break;
    }
    sim_.step();
    drain();
  }
  return out;
}

std::string Session::scene_summary() const {
  return "scene '" + scene_.name + "' (" + scene_.file + "): " +
         std::to_string(sim_.world().object_count()) + " objects, " +
         std::to_string(sim_.agents().size()) + " agents\n";
}

bool Session::storable(std::string_view line) {
  return line.size() <= parser::kMaxInputBytes && story_text::first_non_text(line) == std::string_view::npos;
}

std::string Session::handle(std::string_view raw, std::string_view addressee) {
  failed_ = false;
  // Refused before it reaches the simulation, whose trace would keep it: a line
  // the parser would not read anyway, or bytes a JSON trace cannot hold.
  if (raw.size() > parser::kMaxInputBytes) {
    failed_ = true;
    return "error: the line is " + std::to_string(raw.size()) + " bytes long; expected at most " +
           std::to_string(parser::kMaxInputBytes) + " (split it into shorter instructions)\n";
  }
  if (std::size_t bad = story_text::first_non_text(raw); bad != std::string_view::npos) {
    failed_ = true;
    return "error: column " + std::to_string(bad + 1) + ": " + story_text::non_text_message(raw, bad) + "\n";
  }
  std::string_view line = trim(raw);
  if (line.empty() || line.front() == '#') return "";
  // The commands people type without the colon; "exit the room" stays an instruction.
  std::string word(line);
  while (!word.empty() && (word.back() == '.' || word.back() == '!')) word.pop_back();
  std::transform(word.begin(), word.end(), word.begin(), [](unsigned char ch) { return std::tolower(ch); });
  if (word == "help" || word == "quit" || word == "exit") return command(":" + word, {});
  if (line.front() != ':') {
    interrupted_.store(false, std::memory_order_relaxed);
    failed_ = !sim_.instruct(line, addressee);
    return live_ ? std::string() : run_for(max_wait_s_, true);
  }
  std::size_t sp = line.find(' ');
  return command(line.substr(0, sp), sp == std::string_view::npos ? std::string_view() : trim(line.substr(sp)));
}

std::string Session::command(std::string_view cmd, std::string_view arg) {
  failed_ = true;  // until the command is carried out
  if (cmd == ":quit" || cmd == ":q" || cmd == ":exit") {
    quit_ = true;
    failed_ = false;
    return "";
  }
  if (cmd == ":wait") {
    if (live_) return "time passes by itself in the live view; :wait is for the REPL\n";
    double s = 0.0;
    auto [p, ec] = std::from_chars(arg.data(), arg.data() + arg.size(), s);
    if (arg.empty() || ec != std::errc() || p != arg.data() + arg.size() || !std::isfinite(s) ||
        s < 0.0 || s > 3600.0)
      return "usage: :wait SECONDS (a number from 0 to 3600)\n";
    interrupted_.store(false, std::memory_order_relaxed);
    failed_ = false;
    return run_for(s, false);
  }
  if (cmd == ":trace" || cmd == ":trace!") return trace_command(cmd, arg);
  failed_ = false;
  if (cmd == ":help") return help();
  if (cmd == ":scene") return scene_summary();
  if (cmd == ":agents") return agents_summary();
  if (cmd == ":objects") return objects_summary();
  failed_ = true;
  return "unknown command '" + std::string(cmd) + "'; type :help for the list\n";
}

std::string Session::agents_summary() const {
  std::string out;
  for (const auto& a : sim_.agents()) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s at (%.2f, %.2f) facing %.0f deg", a->body.name.c_str(), a->body.root.x,
                  a->body.root.z, a->body.heading * 57.2957795f);
    out += buf;
    auto tasks = a->tasks.running();
    out += tasks.empty() ? ", idle" : ", doing:";
    for (const auto& t : tasks) out.append(" ").append(plain(t));
    const std::string& g = a->body.gaze.state().target;
    if (!g.empty()) out.append(", looking at the ").append(plain(g));
    out += "\n";
  }
  return out;
}

std::string Session::objects_summary() const {
  std::string out;
  sim_.world().for_each([&](const world::Object& o) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%-16s %-10s at (%.2f, %.2f, %.2f)", o.desc.name.c_str(), o.desc.category.c_str(),
                  o.desc.position.x, o.desc.position.y, o.desc.position.z);
    out += buf;
    if (o.desc.state) out += "  " + o.desc.state->name + "=" + o.desc.state->value;
    out += "\n";
  });
  return out;
}

std::string Session::trace_command(std::string_view cmd, std::string_view arg) {
  if (arg.empty()) return "usage: :trace FILE (a new file), :trace! FILE (replaces it)\n";
  const std::string path(arg);
  // Not followed: a link, a device or a pipe is not replaced by a file, and
  // a file is replaced only when asked for (":trace!").
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode))
      return "error: " + path + " is not a regular file (a folder, link, device or pipe); expected a new " +
             "file, or a regular file to replace\n";
    if (cmd == ":trace") return "error: " + path + " exists; type :trace! " + path + " to replace it\n";
  }
  try {
    sim_.write_trace(path);
  } catch (const std::exception& e) {
    return std::string("error: ") + e.what() + "\n";
  }
  failed_ = false;
  return "wrote " + path + "\n";
}

std::vector<std::string> Session::completions(std::string_view before, std::string_view prefix) const {
  std::set<std::string> words;
  auto add_verbs = [&] {
    for (const par::UPar& u : par::Actionary::builtin().actions())
      for (const std::string& v : u.verbs) words.insert(v.substr(0, v.find(' ')));
  };
  auto add_agents = [&] {
    for (const auto& a : sim_.agents()) words.insert(a->body.name);
  };
  const bool at_start = trim(before).empty();
  if (!prefix.empty() && prefix.front() == ':') {
    if (at_start)
      for (const char* c : kCommands) words.insert(c);
  } else if (at_start) {
    add_agents();
    add_verbs();
    for (const char* c : {"help", "quit", "exit"}) words.insert(c);
  } else {
    // What the words before say: past a verb, objects; past a name, a verb.
    std::vector<std::string> said;
    std::string w;
    bool after_and = false;
    for (char ch : std::string(before) + " ") {
      if (std::isalpha(static_cast<unsigned char>(ch))) {
        w += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      } else if (!w.empty()) {
        said.push_back(std::move(w));
        w.clear();
      }
    }
    std::set<std::string> verb_words;
    for (const par::UPar& u : par::Actionary::builtin().actions())
      for (const std::string& v : u.verbs) verb_words.insert(v.substr(0, v.find(' ')));
    bool verb = false;
    for (const std::string& s : said) {
      verb = verb || verb_words.count(s) > 0;
      after_and = s == "and";
    }
    if (verb) {
      add_agents();
      sim_.world().for_each([&](const world::Object& o) {
        words.insert(o.desc.category);
        for (const auto& s : o.desc.synonyms) words.insert(s);
        for (const auto& a : o.desc.adjectives) words.insert(a);
        std::size_t from = 0;
        for (std::size_t to; (to = o.desc.name.find('_', from)) != std::string::npos; from = to + 1)
          words.insert(o.desc.name.substr(from, to - from));
        words.insert(o.desc.name.substr(from));
      });
    } else if (after_and) {
      add_agents();
    } else {
      add_verbs();
    }
  }
  std::vector<std::string> out;
  for (const std::string& w : words)
    if (w.compare(0, prefix.size(), prefix) == 0) out.push_back(w);
  return out;
}

}  // namespace vh::runtime
