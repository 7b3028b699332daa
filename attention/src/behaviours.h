#pragma once
// The deliberate behaviours (AVA): each runs one IntentionList request, turning
// its state into bids for the gaze. Private to attention/; the parameters are
// GazeParams', the states Intention's (vh/attention/intention_list.h).
//   search      intermediate saccades toward a target in sight, else a
//               serpentine sweep of the field; found / not found;
//   track       the target while seen; hidden, the point where it should
//               reappear (its last perceived heading and speed);
//   monitor     the item whenever its uncertainty crosses the threshold; on a
//               signal (or asked as limit) the rate grows toward critical values;
//   locomotion  the destination, with glances at the ground ahead;
//   look, reach the target (reach: its grasp site; the eye leads the hand);
//   speak,      the other agent in a conversation, in glances and looks away
//   listen      (converse.cpp).
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "perception.h"
#include "vh/attention/bid.h"
#include "vh/attention/intention_list.h"

namespace vh::attention {

void bid_search(Intention& e, const Tick& k, std::vector<Bid>& bids);
void bid_track(Intention& e, const Tick& k, std::vector<Bid>& bids);
void bid_monitor(Intention& e, const Tick& k, std::vector<Bid>& bids);  // monitor and limit
void bid_locomotion(Intention& e, const Tick& k, std::vector<Bid>& bids);
void bid_look(const Intention& e, std::vector<Bid>& bids);  // look and reach
void bid_converse(Intention& e, const Tick& k, std::vector<Bid>& bids);  // speak and listen

// The point a request aims at: a reach's grasp site, else the target's point.
std::optional<glm::vec3> aim_point(const Intention& e, const world::World& w);

}  // namespace vh::attention
