#include "vh/io/narrator.h"

#include <algorithm>
#include <cstdio>
#include <type_traits>

namespace vh::io {
namespace {

std::string plain(std::string_view s) {
  std::string out(s);
  std::replace(out.begin(), out.end(), '_', ' ');
  return out;
}

}  // namespace

std::string Narrator::noun_phrase(std::string_view name) const {
  if (is_agent_(name)) return std::string(name);
  return "the " + plain(name);
}

std::string Narrator::task_phrase(std::string_view task, std::string_view object) const {
  // The verb as a person says it, and the word that joins it to its object.
  struct Phrase {
    const char* task;
    const char* verb;
    const char* join;
  };
  static const Phrase kPhrases[] = {
      {"look_at", "look at", " "},     {"glance_at", "glance at", " "}, {"point_at", "point at", " "},
      {"wave", "wave", " at "},        {"search", "look for", " "},     {"pick_up", "pick up", " "},
      {"turn_on", "turn on", " "},     {"turn_off", "turn off", " "},   {"reach_for", "reach for", " "},
      {"shake_head", "shake my head", " "}, {"walk", "walk", " to "},  {"run", "run", " to "},
      {"follow", "follow", " "},       {"turn", "turn", " to "},        {"put", "put down", " "},
      {"wait", "wait for", " "},       {"sit_down", "sit down", " on "}, {"knock", "knock", " on "}};
  std::string verb = plain(task), join = " ";
  for (const Phrase& p : kPhrases)
    if (task == p.task) {
      verb = p.verb;
      join = p.join;
    }
  if (object.empty()) return verb;
  return verb + join + noun_phrase(object);
}

std::string Narrator::could_not(std::string_view task, std::string_view object) const {
  return "I couldn't " + task_phrase(task, object) + ".";
}

void Narrator::narrate(const SimEvent& event, std::vector<Narration>& out) {
  auto line = [&](std::string agent, std::string text) { out.push_back({event.t, std::move(agent), std::move(text)}); };
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, SayEvent>) {
          line(event.agent, "\"" + v.text + "\"");
        } else if constexpr (std::is_same_v<T, WorldEvent>) {
          line("world", v.text);
        } else if constexpr (std::is_same_v<T, NoticeEvent>) {
          line(event.agent, v.text);
        } else if constexpr (std::is_same_v<T, planner::TaskEvent>) {
          using planner::TaskStatus;
          if (v.status == TaskStatus::Started)
            line(event.agent, "starts to " + task_phrase(v.task, v.object));
          else if (v.status == TaskStatus::Done)
            line(event.agent, "done: " + task_phrase(v.task, v.object));
          else if (v.status == TaskStatus::Interrupted)
            line(event.agent, "stops: " + task_phrase(v.task, v.object) + " (" + v.reason + ")");
        } else if constexpr (std::is_same_v<T, attention::GazeShift>) {
          // The terminal hears about new targets; every shift is in the trace.
          std::string& told = told_gaze_[event.agent];
          if (v.target.empty() || v.target == told) return;
          told = v.target;
          char buf[96];
          std::snprintf(buf, sizeof buf, " (%s %s, %.0f deg, head %.0f deg)", attention::to_string(v.level),
                        attention::to_string(v.behavior), v.amplitude_deg, v.head_amplitude_deg);
          line(event.agent, "looks at " + noun_phrase(v.target) + buf);
        } else if constexpr (std::is_same_v<T, BmlFeedback>) {
          line(event.agent, to_xml(v));
        }
      },
      event.data);
}

}  // namespace vh::io
