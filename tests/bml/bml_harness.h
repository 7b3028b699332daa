#pragma once
// What the BML tests share: a block realized on the default scene at 60 fps,
// its feedback collected as global times by id and warnings by type.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "vh/runtime/bml.h"
#include "vh/runtime/simulation.h"
#include "vh/world/scene.h"

namespace vh::runtime::bml_test {

inline constexpr int kFps = 60;
inline constexpr double kTick = 1.0 / kFps;
inline const std::string kData = std::string(VH_SOURCE_DIR) + "/tests/bml/data/";

struct Realized {
  std::unique_ptr<Simulation> sim = [] {
    SimOptions o;
    o.fps = kFps;
    return std::make_unique<Simulation>(world::default_scene(), o);
  }();
  // Feedback id → global time; warnings by type.
  std::map<std::string, double> at;
  std::multimap<std::string, std::string> warnings;

  void post(const std::string& file) { sim->bml().post(load_bml_file(kData + file)); }
  void collect() {
    for (const io::BmlFeedback& f : sim->bml().feedback()) {
      if (f.kind == io::BmlFeedback::Kind::Warning) warnings.emplace(f.type, f.text);
      else at.emplace(f.id, f.global_time);
    }
  }
  // Steps until the realizer and the agents are idle (or `until` seconds).
  void run(double until = 30.0) {
    do sim->step();
    while (!sim->idle() && sim->time() < until);
    collect();
  }
  double t(const std::string& id) const {
    auto it = at.find(id);
    EXPECT_NE(it, at.end()) << "no feedback " << id;
    return it == at.end() ? NAN : it->second;
  }
};

#define EXPECT_WITHIN_TICK(a, b) EXPECT_NEAR(a, b, kTick + 1e-9)

}  // namespace vh::runtime::bml_test
