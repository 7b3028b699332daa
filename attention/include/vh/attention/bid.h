#pragma once
// Bids for the line of sight (AVA's arbitration). Every update each level
// offers bids: the IntentionList's behaviours, the PList's captures and
// collision threats, and idle looking when nothing else bids. The highest
// priority wins; ties go to the most recent (posted latest, then listed last).
#include <optional>
#include <string>
#include <vector>

#include "vh/attention/gaze_types.h"

namespace vh::attention {

// Which bid: level, entry (request id, the PList's capture key, or the idle
// index) and a sub-key that changes for each new point a behaviour asks for,
// so a new point is a new gaze shift.
struct BidKey {
  Level level = Level::Idle;
  int entry = 0;
  int sub = 0;
  bool operator==(const BidKey&) const = default;
};

// One level's claim on the eyes this update.
struct Bid {
  BidKey key;
  Behavior behavior = Behavior::Look;
  GazeTarget target;
  std::string site;        // aim at this site of an object target ("grasp")
  double priority = 0.0;
  double posted = 0.0;     // s, when it was asked for (latency runs from here)
  bool is_target = false;  // the request's own target (fixating() reports it)
  std::string averted_from = {};  // a look away (Behavior::Avert): from whom
};

// The winner among `bids`, null when there are none.
inline const Bid* winning_bid(const std::vector<Bid>& bids) {
  const Bid* win = nullptr;
  for (const Bid& b : bids)
    if (!win || b.priority > win->priority || (b.priority == win->priority && b.posted >= win->posted))
      win = &b;
  return win;
}

// The bid the gaze serves. What it was for (level, behaviour, target, site)
// outlives the key, so a shift already asked for still reports it.
struct ServedBid {
  std::optional<BidKey> key;  // none: no bid won the last arbitration
  bool is_target = false;     // the bid is its request's own target
  Level level = Level::Deliberate;
  Behavior behavior = Behavior::Look;
  GazeTarget target;
  std::string site;
  std::string averted_from = {};
};

}  // namespace vh::attention
