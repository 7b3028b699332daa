#include "replay.h"

#include <cstring>

#include <nlohmann/json.hpp>

#include "vh/base/diagnostic.h"
#include "vh/data/read_file.h"
#include "vh/io/trace_writer.h"
#include "vh/motion/skeleton.h"

namespace vh::app {
namespace {

std::string read(const std::string& path, std::size_t limit) {
  data::FileBytes f = data::read_regular_file(path, limit);
  switch (f.problem) {
    case data::FileProblem::None: return std::move(f.bytes);
    case data::FileProblem::CannotOpen:
      throw InputError({path}, std::string("cannot open: ") + std::strerror(f.error) +
                                   "; expected the output folder of `vhuman run`");
    case data::FileProblem::NotRegular: throw InputError({path}, "not a regular file");
    case data::FileProblem::TooLarge:
      throw InputError({path}, "over " + std::to_string(limit >> 20) + " MiB; too large to replay");
    case data::FileProblem::CannotRead: throw InputError({path}, std::string("cannot read: ") + std::strerror(f.error));
  }
  throw InputError({path}, "cannot read");
}

}  // namespace

Replay load_replay(const std::string& dir) {
  Replay r;
  const std::string glb_path = dir + "/scene.glb", trace_path = dir + "/trace.json";
  std::string glb = read(glb_path, kMaxReplayGlbBytes);
  if (glb.size() < 12 || glb.compare(0, 4, "glTF") != 0)
    throw InputError({glb_path}, "not a glTF binary file (no 'glTF' magic)");
  r.glb.assign(glb.begin(), glb.end());
  r.run.trace = read(trace_path, kMaxReplayTraceBytes);
  nlohmann::json t = nlohmann::json::parse(r.run.trace, nullptr, false);
  if (t.is_discarded() || !t.is_object() || t.value("format", "") != io::kTraceFormat ||
      t.value("version", 0) != io::kTraceVersion || !t["agents"].is_array() || !t["frames"].is_array() ||
      !t["events"].is_array() || !t["fps"].is_number() || !t["duration"].is_number())
    throw InputError({trace_path}, std::string("not a ") + io::kTraceFormat + " version " +
                                       std::to_string(io::kTraceVersion) + " trace");
  nlohmann::json agents = nlohmann::json::array(), joints = nlohmann::json::array();
  for (const auto& a : t["agents"])
    if (a.is_object() && a["name"].is_string()) agents.push_back(a["name"]);
  for (std::size_t j = 0; j < motion::kJointCount; ++j) joints.push_back(motion::joint_name(static_cast<motion::Joint>(j)));
  r.run.state_json = nlohmann::json{{"mode", "replay"},
                                    {"fps", t["fps"]},
                                    {"duration", t["duration"]},
                                    {"agents", std::move(agents)},
                                    {"objects", nlohmann::json::array()},
                                    {"joints", std::move(joints)},
                                    {"paused", true},
                                    {"speed", 1.0}}
                         .dump();
  return r;
}

}  // namespace vh::app
