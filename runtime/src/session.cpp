#include "vh/runtime/session.h"

#include <sys/stat.h>

#include <algorithm>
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
         "  :quit             leave (also Ctrl-D)\n";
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

std::string Session::handle(std::string_view raw, std::string_view addressee) {
  // Refused before it reaches the simulation, whose trace would keep it: a line
  // the parser would not read anyway, or bytes a JSON trace cannot hold.
  if (raw.size() > parser::kMaxInputBytes)
    return "error: the line is " + std::to_string(raw.size()) + " bytes long; expected at most " +
           std::to_string(parser::kMaxInputBytes) + " (split it into shorter instructions)\n";
  if (std::size_t bad = story_text::first_non_text(raw); bad != std::string_view::npos)
    return "error: column " + std::to_string(bad + 1) + ": " + story_text::non_text_message(raw, bad) + "\n";
  std::string_view line = trim(raw);
  if (line.empty()) return "";
  if (line.front() != ':') {
    sim_.instruct(line, addressee);
    return live_ ? std::string() : run_for(max_wait_s_, true);
  }

  std::size_t sp = line.find(' ');
  std::string_view cmd = line.substr(0, sp);
  std::string_view arg = sp == std::string_view::npos ? std::string_view() : trim(line.substr(sp));
  if (cmd == ":quit" || cmd == ":q" || cmd == ":exit") {
    quit_ = true;
    return "";
  }
  if (cmd == ":help") return help();
  if (cmd == ":scene") return scene_summary();
  if (cmd == ":agents") {
    std::string out;
    for (const auto& a : sim_.agents()) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "%s at (%.2f, %.2f) facing %.0f deg", a->body.name.c_str(),
                    a->body.root.x, a->body.root.z, a->body.heading * 57.2957795f);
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
  if (cmd == ":objects") {
    std::string out;
    sim_.world().for_each([&](const world::Object& o) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%-16s %-10s at (%.2f, %.2f, %.2f)", o.desc.name.c_str(),
                    o.desc.category.c_str(), o.desc.position.x, o.desc.position.y, o.desc.position.z);
      out += buf;
      if (o.desc.state) out += "  " + o.desc.state->name + "=" + o.desc.state->value;
      out += "\n";
    });
    return out;
  }
  if (cmd == ":wait") {
    if (live_) return "time passes by itself in the live view; :wait is for the REPL\n";
    double s = 0.0;
    auto [p, ec] = std::from_chars(arg.data(), arg.data() + arg.size(), s);
    if (arg.empty() || ec != std::errc() || p != arg.data() + arg.size() || !std::isfinite(s) ||
        s < 0.0 || s > 3600.0)
      return "usage: :wait SECONDS (a number from 0 to 3600)\n";
    return run_for(s, false);
  }
  if (cmd == ":trace" || cmd == ":trace!") {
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
      sim_.write_trace(std::string(arg));
    } catch (const std::exception& e) {
      return std::string("error: ") + e.what() + "\n";
    }
    return "wrote " + std::string(arg) + "\n";
  }
  return "unknown command '" + std::string(cmd) + "'; type :help for the list\n";
}

std::vector<std::string> Session::completions(std::string_view prefix) const {
  std::set<std::string> words;
  if (!prefix.empty() && prefix.front() == ':') {
    for (const char* c : kCommands) words.insert(c);
  } else {
    for (const auto& a : sim_.agents()) words.insert(a->body.name);
    for (const par::UPar& u : par::Actionary::builtin().actions())
      for (const std::string& v : u.verbs) words.insert(v.substr(0, v.find(' ')));
    sim_.world().for_each([&](const world::Object& o) {
      words.insert(o.desc.category);
      for (const auto& s : o.desc.synonyms) words.insert(s);
    });
  }
  std::vector<std::string> out;
  for (const std::string& w : words)
    if (w.compare(0, prefix.size(), prefix) == 0) out.push_back(w);
  return out;
}

}  // namespace vh::runtime
