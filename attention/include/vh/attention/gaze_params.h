#pragma once
// Every number GazeNet uses, named, with its unit and where it comes from
// (docs/attention.md has the table with sources). An agent's scene entry sets
// any of them by name: "params": {"distractibility": 0.8, "latency_s": 0.25}.
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vh/world/scene.h"

namespace vh::attention {

struct GazeParams {
  // --- saccades (human-data.md: Becker 1989, Bahill et al. 1975, Carpenter 1988)
  float latency_s = 0.2f;               // saccade latency with one item to attend, s [0, 1]
  float correction_latency_s = 0.12f;   // catch-up saccades on a pursued target, s [0, 1]
  float exogenous_latency_s = 0.15f;    // reflexive saccade to a peripheral event, s [0, 1]
  float min_fixation_s = 0.2f;          // fixation before another voluntary saccade, s [0, 2]
  float saccade_intercept_s = 0.021f;   // main sequence D = intercept + slope·A, s [0.005, 0.1]
  float saccade_slope_s_per_deg = 0.0022f;  // s/° [0.0005, 0.01]
  float peak_velocity_eta_dps = 650.0f; // Vp = eta (1 − e^(−A/c)), °/s [100, 1000]
  float peak_velocity_c_deg = 10.0f;    // °, [1, 30]
  // --- head (Freedman and Sparks 1997, Guitton and Volle 1987)
  float head_threshold_deg = 20.0f;     // no head movement below this gaze amplitude, ° [0, 90]
  float head_gain = 0.75f;              // head share per degree above the threshold [0, 1]
  float eye_range_deg = 35.0f;          // eye-in-head used before the head must take over, ° [5, 45]
  float head_lag_s = 0.03f;             // head starts this long after the eyes, s [0, 0.2]
  float head_peak_velocity_dps = 250.0f;  // for the largest shifts, °/s [20, 600]
  // --- pursuit (Bahill and McDonald 1983; eye_head_dynamics.h)
  float pursuit_max_dps = 30.0f;        // smooth eye-in-head velocity, at most, °/s [1, 100]
  float pursuit_window_deg = 2.0f;      // error pursuit absorbs without a saccade, ° [0.1, 10]
  float pursuit_latency_s = 0.1f;       // pursuit follows the target's motion this late (onset ≈ 0.13 s measured), s [0, 0.5]
  float pursuit_gain = 0.95f;           // smooth gaze velocity / target velocity [0, 1.2]
  float pursuit_position_gain = 4.0f;   // pull toward the target per degree of error, 1/s [0, 20]
  float pursuit_head_onset_dps = 20.0f; // the head joins pursuit of targets faster than this, °/s [0, 200]
  float pursuit_head_full_dps = 90.0f;  // … taking pursuit_head_share of the motion from this speed, °/s [0, 400]
  float pursuit_head_share = 0.4f;      // [0, 1]
  float rest_after_s = 2.0f;            // without scene sensing, rest straight ahead after, s [0, 60]
  // --- field of view (ava.md): relative to the head's direction
  float field_half_width_deg = 100.0f;  // ° [10, 180]
  float field_half_height_deg = 65.0f;  // ° [10, 90]
  float parafovea_deg = 10.0f;          // periphery begins beyond this angle from the gaze, ° [1, 60]
  float min_visible_fraction = 0.1f;    // of RayScene::visibility's samples, to count as seen [0.01, 1]
  float visibility_refresh_s = 0.05f;   // how often a target's visibility is re-checked, s [0, 1]
  int max_visibility_checks = 2;        // ray visibility queries per tick for peripheral sensing [0, 1000]
  float sense_range_m = 15.0f;          // farther things are not sensed, m [0.5, 1000]
  int max_sensed_people = 16;           // only the nearest this many other people are sensed (a crowd) [1, 10000]
  // In a crowd (more people than max_sensed_people), who the nearest are is
  // re-ranked this often; between re-rankings the same people are followed. s [0, 5]
  float sensed_people_refresh_s = 0.25f;
  // --- visual search
  float search_undershoot = 0.1f;       // a large saccade to a seen target falls this share short [0, 0.5]
  float search_fixation_s = 0.25f;      // each search fixation (the next saccade is programmed during it), s [0.05, 2]
  float search_sweep_yaw_deg = 100.0f;  // sweep covers gaze yaw ± this, ° [0, 120]
  float search_sweep_step_deg = 25.0f;  // between sweep fixations, ° [5, 90]
  float search_sweep_upper_pitch_deg = 0.0f;   // first sweep row, ° [-60, 60]
  float search_sweep_lower_pitch_deg = -30.0f; // second sweep row, ° [-60, 60]
  // --- visual tracking
  float track_predict_horizon_s = 3.0f; // how far ahead a hidden target's exit is predicted, s [0.1, 10]
  float track_predict_step_s = 0.02f;   // time step of that prediction, s [0.005, 0.5]
  float track_velocity_smoothing = 0.3f;  // EMA weight of a new velocity sample per tick (0, 1]
  // --- monitoring (Moray 1993): uncertainty u = rate × time since last fixated
  float monitor_rate_per_s = 0.25f;     // base rate for a monitored item, 1/s [0, 100]
  float monitor_speed_gain = 1.0f;      // rate × (1 + gain × speed in m/s) for moving items [0, 100]
  float monitor_threshold = 1.0f;       // u above this puts the item on the IntentionList (0, 100]
  float monitor_dwell_s = 0.3f;         // fixation that resets an item's uncertainty, s [0.05, 5]
  float overdue_priority_gain = 4.0f;   // priority added per threshold of overdue uncertainty [0, 100]
  float track_rate_per_s = 2.0f;        // glances at a tracked target that does not hold the gaze, 1/s
  // --- limit monitoring: rate multipliers by the signal's state
  float limit_caution_gain = 3.0f;      // state "yellow"/"amber"/"caution"/"warning" [1, 100]
  float limit_critical_gain = 2.0f;     // state "red"/"critical"/"danger"/"alarm" [1, 100]
  // --- locomotion: a walking agent watches its destination and the ground
  float destination_rate_per_s = 0.5f;  // destination glances when something else holds the gaze, 1/s
  float ground_rate_per_s = 0.8f;       // ground glances, 1/s [0, 100]
  float ground_ahead_m = 2.0f;          // the ground point glanced at, ahead of the eyes, m [0.2, 20]
  float ground_dwell_s = 0.3f;          // s [0.05, 5]
  // --- involuntary capture (ava.md), in continuous time: while something
  // moves in the periphery its capture hazard is
  //   capture_rate_per_s × distractibility × diffuseness × blindness(load),
  // a person's arrival has person_notice_rate_per_s × blindness(load) for
  // person_onset_s, and blindness(load) = exp(−capture_load_blindness ×
  // max(0, load − 1)): under load, capture comes later and is missed more
  // (inattentional blindness, Simons and Chabris 1999).
  float distractibility = 0.3f;         // 0 never captured … 1 always when attention is diffuse [0, 1]
  float capture_rate_per_s = 8.0f;      // hazard of a fully diffuse, fully distractible observer, 1/s [0, 100]
  float capture_window_s = 1.0f;        // an exposure uncaptured this long is reported missed (and starts anew), s [0.05, 60]
  float capture_refractory_s = 1.0f;    // after a capture the same thing does not capture again for this, s [0, 60]
  float capture_dwell_s = 0.4f;         // glance at a captured event, s [0.05, 5]
  float capture_priority = 10.0f;       // a capture outranks tasks at or below this priority
  float person_notice_rate_per_s = 5.0f;  // hazard of noticing a person entering the field, 1/s [0, 100]
  float person_onset_s = 1.0f;          // an arrival draws attention this long, s [0.05, 60]
  float capture_load_blindness = 1.0f;  // per unit of load above 1 [0, 10]
  float motion_threshold_mps = 0.05f;   // slower things are not seen as moving, m/s [0, 10]
  float collision_radius_m = 0.6f;      // closest approach that counts as a collision course, m
  float collision_horizon_s = 3.0f;     // how far ahead collisions are predicted, s [0.1, 30]
  float collision_priority = 9.0f;      // a threat is tracked at this priority
  // How diffuse a behaviour's attention is: capture probability =
  // distractibility × diffuseness (idle 1).
  float diffuse_search = 0.9f, diffuse_monitor = 0.6f, diffuse_locomotion = 0.6f,
        diffuse_look = 0.4f, diffuse_track = 0.3f, diffuse_reach = 0.2f;
  // --- gaze in conversation (Argyle and Cook 1976; Kendon 1967; human-data.md)
  // Phases alternate between looking at the other and looking away, each
  // drawn uniformly in [min, max]; the means set the share of time at the other.
  float speaker_look_min_s = 1.0f;      // a speaker's glance at the listener, s [0.1, 30]
  float speaker_look_max_s = 2.2f;
  float speaker_away_min_s = 1.6f;      // a speaker's look away, s [0.1, 30]
  float speaker_away_max_s = 3.0f;
  float listener_look_min_s = 4.0f;     // a listener's glance at the speaker (≈ 7 s), s [0.1, 30]
  float listener_look_max_s = 9.0f;
  float listener_away_min_s = 2.0f;     // a listener's look away, s [0.1, 30]
  float listener_away_max_s = 3.4f;
  float long_utterance_s = 2.5f;        // from this long, a speaker starts by looking away, s [0, 60]
  float speech_end_look_s = 1.0f;       // a speaker looks back at the listener this long before the end, s [0, 10]
  float pause_look_s = 0.8f;            // a speaker looking away looks up at a pause for this, s [0, 10]
  float aversion_yaw_deg = 22.0f;       // a look away goes this far aside (± 40 %), ° [0, 90]
  float aversion_pitch_deg = 8.0f;      // and this far down, ° [0, 60]
  // --- spontaneous looking (Kahneman 1973; ava.md)
  int idle_view_width = 1000;           // rendered view, pixels [8, 4096]
  int idle_view_height = 400;           // pixels [8, 4096]
  float idle_view_vfov_deg = 40.0f;     // vertical field of the rendered view, ° [5, 150]
  int idle_points = 12;                 // conspicuous points kept per view [1, 256]
  int idle_separation_px = 40;          // between kept points, pixels [1, 1000]
  // Idle points are held a log-normal time (median idle_fixation_median_s,
  // spread idle_fixation_sigma in ln s) kept within [min, max]; the next
  // shift's latency (latency_s) follows, so fixations as measured run
  // ≈ 0.4 s median: Rayner 1998's 200–350 ms typical, with a long tail.
  float idle_onset_s = 0.2f;            // the last fixation held as idling begins, s [0, 10]
  float idle_fixation_median_s = 0.2f;  // s [0.05, 10]
  float idle_fixation_sigma = 0.45f;    // ln s [0, 2]
  float idle_fixation_min_s = 0.05f;    // s [0.05, 10]
  float idle_fixation_max_s = 1.5f;     // s [0.05, 10], ≥ min
  // Between the larger shifts from one conspicuous point to another, small
  // saccades (≤ idle_small_saccade_deg) look about the point just reached.
  float idle_small_saccade_probability = 0.5f;  // after each idle fixation [0, 1]
  float idle_small_saccade_deg = 8.0f;  // the largest small saccade, ° [0.5, 20]
  float idle_refresh_s = 5.0f;          // re-render after this when something moved in view, s [0.1, 600]
  float idle_moved_m = 0.25f;           // re-render when the eyes moved this far, m
  float idle_turned_deg = 10.0f;        // or the body turned this much, °
  float ior_radius_deg = 6.0f;          // inhibition of return: no look within this of …, °
  int ior_memory = 4;                   // … the last this many idle fixations [0, 64]
  // --- blinks (Bentivoglio et al. 1997; Evinger et al. 1994; human-data.md)
  float blink_rate_per_min = 14.0f;     // spontaneous blinks at rest (gaze-evoked ones add), 1/min [0, 60]
  float blink_rate_busy_per_min = 7.0f; // during a demanding visual task (search, track, reach), 1/min [0, 60]
  float blink_refractory_s = 0.6f;      // no blink sooner than this after the last ended, s [0, 10]
  float blink_interval_sigma = 0.5f;    // log spread of spontaneous inter-blink intervals [0, 2]
  float blink_close_min_s = 0.05f;      // the lid closes in [min, max], s [0.01, 0.5]
  float blink_close_max_s = 0.09f;
  float blink_closed_s = 0.03f;         // fully shut, s [0, 0.5]
  float blink_open_ratio = 2.5f;        // opening lasts this many times the closing [1, 5]
  float blink_shift_min_deg = 25.0f;    // gaze shifts from this amplitude may bring a blink, ° [0, 180]
  float blink_shift_full_deg = 70.0f;   // … with blink_shift_probability from this one, ° [0, 180]
  float blink_shift_probability = 0.85f;  // [0, 1]
  // --- cognitive load: latency = latency_s + load_latency_s × max(0, load − 1),
  // at most latency_max_s; load sums weights over distinct attended items.
  float load_latency_s = 0.06f;         // s per unit of load [0, 1]
  float latency_max_s = 0.6f;           // s [0, 2]
  float load_weight_task = 1.0f;        // look, track, search, reach
  float load_weight_monitor = 0.5f;     // monitor, limit, locomotion
  float load_weight_distractor = 0.5f;  // each captured peripheral event or threat
  std::uint64_t seed = 1;               // the GazeNet's own stream, when the caller passes none
};

// Names of every parameter above, in declaration order.
std::span<const std::string_view> gaze_param_names();

// A parameter's value by name; nullopt for a name GazeParams does not have.
std::optional<double> gaze_param(const GazeParams& p, std::string_view name);

// Sets one parameter by name. Returns false for a name GazeParams does not
// have; throws InputError at `loc` for a value outside its range.
bool set_gaze_param(GazeParams& p, std::string_view name, double value, const SourceLoc& loc = {});

// Applies an agent's scene params. Names in `other_modules` belong to other
// modules and are skipped; any other unknown name throws InputError at its
// name_loc, listing the known ones.
void apply_agent_params(GazeParams& p, const std::map<std::string, world::AgentParam>& params,
                        std::span<const std::string> other_modules = {});

}  // namespace vh::attention
