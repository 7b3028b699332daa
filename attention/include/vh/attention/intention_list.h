#pragma once
// The IntentionList (AVA): the deliberate requests tasks post, each with its
// behaviour's state, and the bids those behaviours make for the gaze (the
// behaviours themselves are in attention/src/behaviours.h). Part of GazeNet
// (gaze_net.h), which arbitrates the bids against the PList's and idle looking's.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/attention/bid.h"
#include "vh/attention/gaze_params.h"
#include "vh/attention/gaze_types.h"
#include "vh/attention/percept.h"

namespace vh::attention {

struct Tick;  // one update's inputs (attention/src/perception.h)

// One request and its behaviour's state. Times are in s; points in the world frame.
struct Intention {
  int id = 0;
  AttentionRequest request;
  double posted = 0.0;
  Behavior mode = Behavior::Look;  // the behaviour that runs it (a task behaviour)
  RequestStatus status = RequestStatus::Pending;
  Percept seen;               // what the agent perceived of the target
  double last_fixated = 0.0;  // uncertainty grows from here
  bool due = false;           // monitor: uncertainty crossed the threshold
  double due_since = 0.0;
  // monitor: time on the item while due, summed across the catch-up saccades
  // that break it: the stretches that ended, and the one under way (s)
  double dwell = 0.0;
  double stretch = 0.0;
  int sub = 0;                // the bid's sub-key: a new one for each new point asked for
  // search
  enum class Phase : std::uint8_t { Start, Approach, Sweep, Done } phase = Phase::Start;
  std::vector<glm::vec3> sweep;  // the sweep's fixation points, in order
  std::size_t sweep_next = 0;
  std::optional<glm::vec3> step_point;  // the intermediate point asked for
  double step_asked = 0.0;
  std::optional<glm::vec3> known;  // where the target was found
  // track
  std::optional<glm::vec3> exit_point;  // where a hidden target should reappear
  double exit_asked = 0.0;
  // locomotion: glances at the ground ahead
  double ground_last = 0.0;
  bool ground_due = false;
  double ground_since = 0.0;
  glm::vec3 ground_point{0.0f};
  // speak / listen: the gaze is on the other (or away from it) until phase_until
  bool away = false;
  bool started = false;           // the first phase has been chosen
  double phase_until = 0.0;
  glm::vec3 away_point{0.0f};
  std::size_t pause_next = 0;     // the next of the speech's pauses
  std::vector<int> company;       // bodies near the conversation (a newcomer draws a glance)
  int newcomer = -1;              // the body glanced at, until newcomer_until
  double newcomer_until = 0.0;
};

class IntentionList {
 public:
  // Adds a request; returns its id. A request starts due (what a task asks to
  // monitor is looked at first); GazeNet's own behaviours asked for by a task
  // (rest, spontaneous, capture) mean "look".
  int post(const AttentionRequest& request, double now);
  void withdraw(int id);
  // `fixating`: the gaze is on this request's target now.
  RequestStatus status(int id, bool fixating) const;
  // Where the agent last perceived the request's target (search: once found).
  std::optional<glm::vec3> known_position(int id) const;

  // Perceives each request's target: visibility, position and velocity as seen.
  void perceive(const Tick& k);
  // Each request's behaviour's bids, in the order posted.
  void bid(const Tick& k, std::vector<Bid>& bids);
  // The request's target is fixated at `now`: its uncertainty resets.
  void fixated(int id, double now);

  // Cognitive load of the distinct items asked for: two requests on the same
  // thing count once, at the larger weight (load_weight_monitor / _task).
  float item_load(const GazeParams& p) const;
  // How diffuse attention is while request `id` holds the gaze (0..1);
  // diffuse_track when there is no such request (a collision threat).
  float diffuseness(int id, const GazeParams& p) const;

 private:
  std::vector<Intention> entries_;
  int next_id_ = 1;
};

}  // namespace vh::attention
