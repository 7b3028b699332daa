#include "vh/attention/gaze_types.h"

namespace vh::attention {

const char* to_string(Level l) {
  switch (l) {
    case Level::Deliberate: return "deliberate";
    case Level::Exogenous: return "exogenous";
    case Level::Idle: return "idle";
  }
  return "deliberate";
}

const char* to_string(Behavior b) {
  switch (b) {
    case Behavior::Look: return "look";
    case Behavior::Search: return "search";
    case Behavior::Track: return "track";
    case Behavior::Monitor: return "monitor";
    case Behavior::Limit: return "limit";
    case Behavior::Locomotion: return "locomotion";
    case Behavior::Reach: return "reach";
    case Behavior::Speak: return "speak";
    case Behavior::Listen: return "listen";
    case Behavior::Rest: return "rest";
    case Behavior::Spontaneous: return "spontaneous";
    case Behavior::Collision: return "collision";
    case Behavior::Peripheral: return "peripheral";
    case Behavior::Avert: return "avert";
  }
  return "look";
}

const char* to_string(RequestStatus s) {
  switch (s) {
    case RequestStatus::Unknown: return "unknown";
    case RequestStatus::Pending: return "pending";
    case RequestStatus::Fixating: return "fixating";
    case RequestStatus::Searching: return "searching";
    case RequestStatus::Found: return "found";
    case RequestStatus::NotFound: return "not_found";
    case RequestStatus::Hidden: return "hidden";
  }
  return "unknown";
}

}  // namespace vh::attention
