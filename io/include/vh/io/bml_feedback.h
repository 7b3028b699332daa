#pragma once
// BML 1.0 feedback (docs/bml.md): what a BML realizer tells the behaviour
// planner that sent a block. The runtime's BmlRealizer emits these as
// simulation records; the trace keeps them as "bml" events and `vhuman bml`
// prints them in BML's own XML form (to_xml).
#include <cstdint>
#include <string>

namespace vh::io {

struct BmlFeedback {
  enum class Kind : std::uint8_t {
    BlockProgress,      // id "BLOCK:start" or "BLOCK:end"
    SyncPointProgress,  // id "BLOCK:BEHAVIOUR:SYNC", a sync point reached
    Warning,            // warningFeedback: something was not done as asked
  };
  Kind kind = Kind::Warning;
  std::string id;         // as above; for a warning, the block or "BLOCK:BEHAVIOUR" it is about
  std::string character;  // the characterId
  double time = 0.0;         // seconds since the block started (sync points)
  double global_time = 0.0;  // simulated seconds
  std::string type;  // warnings: "unknown_behavior", "unknown_namespace", "constraint", "failed", "interrupted", …
  std::string text;  // warnings: what happened, in words
};

const char* to_string(BmlFeedback::Kind k);  // "blockProgress", "syncPointProgress", "warningFeedback"
// The feedback as a BML 1.0 element on one line, times to 4 decimals:
// <syncPointProgress id="bml1:g1:stroke" characterId="ava" time="0.6" globalTime="1.6167"/>
std::string to_xml(const BmlFeedback& f);

}  // namespace vh::io
