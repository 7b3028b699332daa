#include "vh/attention/gaze_params.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <variant>

#include "vh/base/diagnostic.h"

namespace vh::attention {
namespace {

using Member = std::variant<float GazeParams::*, int GazeParams::*, std::uint64_t GazeParams::*>;

struct ParamSpec {
  std::string_view name;
  Member member;
  double min, max;  // inclusive
};

constexpr double kBig = 1e9;

// The ranges of gaze_params.h: wide enough for impaired or unusual agents,
// narrow enough that the dynamics stay well defined.
const ParamSpec kSpecs[] = {
    {"latency_s", &GazeParams::latency_s, 0, 1},
    {"correction_latency_s", &GazeParams::correction_latency_s, 0, 1},
    {"exogenous_latency_s", &GazeParams::exogenous_latency_s, 0, 1},
    {"min_fixation_s", &GazeParams::min_fixation_s, 0, 2},
    {"saccade_intercept_s", &GazeParams::saccade_intercept_s, 0.005, 0.1},
    {"saccade_slope_s_per_deg", &GazeParams::saccade_slope_s_per_deg, 0.0005, 0.01},
    {"peak_velocity_eta_dps", &GazeParams::peak_velocity_eta_dps, 100, 1000},
    {"peak_velocity_c_deg", &GazeParams::peak_velocity_c_deg, 1, 30},
    {"head_threshold_deg", &GazeParams::head_threshold_deg, 0, 90},
    {"head_gain", &GazeParams::head_gain, 0, 1},
    {"eye_range_deg", &GazeParams::eye_range_deg, 5, 45},
    {"head_lag_s", &GazeParams::head_lag_s, 0, 0.2},
    {"head_peak_velocity_dps", &GazeParams::head_peak_velocity_dps, 20, 600},
    {"pursuit_max_dps", &GazeParams::pursuit_max_dps, 1, 100},
    {"pursuit_window_deg", &GazeParams::pursuit_window_deg, 0.1, 10},
    {"pursuit_latency_s", &GazeParams::pursuit_latency_s, 0, 0.5},
    {"pursuit_gain", &GazeParams::pursuit_gain, 0, 1.2},
    {"pursuit_position_gain", &GazeParams::pursuit_position_gain, 0, 20},
    {"pursuit_head_onset_dps", &GazeParams::pursuit_head_onset_dps, 0, 200},
    {"pursuit_head_full_dps", &GazeParams::pursuit_head_full_dps, 0, 400},
    {"pursuit_head_share", &GazeParams::pursuit_head_share, 0, 1},
    {"rest_after_s", &GazeParams::rest_after_s, 0, 60},
    {"field_half_width_deg", &GazeParams::field_half_width_deg, 10, 180},
    {"field_half_height_deg", &GazeParams::field_half_height_deg, 10, 90},
    {"parafovea_deg", &GazeParams::parafovea_deg, 1, 60},
    {"min_visible_fraction", &GazeParams::min_visible_fraction, 0.01, 1},
    {"visibility_refresh_s", &GazeParams::visibility_refresh_s, 0, 1},
    {"max_visibility_checks", &GazeParams::max_visibility_checks, 0, 1000},
    {"sense_range_m", &GazeParams::sense_range_m, 0.5, 1000},
    {"max_sensed_people", &GazeParams::max_sensed_people, 1, 10000},
    {"sensed_people_refresh_s", &GazeParams::sensed_people_refresh_s, 0, 5},
    {"search_undershoot", &GazeParams::search_undershoot, 0, 0.5},
    {"search_fixation_s", &GazeParams::search_fixation_s, 0.05, 2},
    {"search_sweep_yaw_deg", &GazeParams::search_sweep_yaw_deg, 0, 120},
    {"search_sweep_step_deg", &GazeParams::search_sweep_step_deg, 5, 90},
    {"search_sweep_upper_pitch_deg", &GazeParams::search_sweep_upper_pitch_deg, -60, 60},
    {"search_sweep_lower_pitch_deg", &GazeParams::search_sweep_lower_pitch_deg, -60, 60},
    {"track_predict_horizon_s", &GazeParams::track_predict_horizon_s, 0.1, 10},
    {"track_predict_step_s", &GazeParams::track_predict_step_s, 0.005, 0.5},
    {"track_velocity_smoothing", &GazeParams::track_velocity_smoothing, 0.001, 1},
    {"monitor_rate_per_s", &GazeParams::monitor_rate_per_s, 0, 100},
    {"monitor_speed_gain", &GazeParams::monitor_speed_gain, 0, 100},
    {"monitor_threshold", &GazeParams::monitor_threshold, 0.001, 100},
    {"monitor_dwell_s", &GazeParams::monitor_dwell_s, 0.05, 5},
    {"overdue_priority_gain", &GazeParams::overdue_priority_gain, 0, 100},
    {"track_rate_per_s", &GazeParams::track_rate_per_s, 0, 100},
    {"limit_caution_gain", &GazeParams::limit_caution_gain, 1, 100},
    {"limit_critical_gain", &GazeParams::limit_critical_gain, 1, 100},
    {"destination_rate_per_s", &GazeParams::destination_rate_per_s, 0, 100},
    {"ground_rate_per_s", &GazeParams::ground_rate_per_s, 0, 100},
    {"ground_ahead_m", &GazeParams::ground_ahead_m, 0.2, 20},
    {"ground_dwell_s", &GazeParams::ground_dwell_s, 0.05, 5},
    {"distractibility", &GazeParams::distractibility, 0, 1},
    {"capture_rate_per_s", &GazeParams::capture_rate_per_s, 0, 100},
    {"capture_window_s", &GazeParams::capture_window_s, 0.05, 60},
    {"capture_refractory_s", &GazeParams::capture_refractory_s, 0, 60},
    {"capture_dwell_s", &GazeParams::capture_dwell_s, 0.05, 5},
    {"capture_priority", &GazeParams::capture_priority, -kBig, kBig},
    {"person_notice_rate_per_s", &GazeParams::person_notice_rate_per_s, 0, 100},
    {"person_onset_s", &GazeParams::person_onset_s, 0.05, 60},
    {"capture_load_blindness", &GazeParams::capture_load_blindness, 0, 10},
    {"motion_threshold_mps", &GazeParams::motion_threshold_mps, 0, 10},
    {"collision_radius_m", &GazeParams::collision_radius_m, 0, 10},
    {"collision_horizon_s", &GazeParams::collision_horizon_s, 0.1, 30},
    {"collision_priority", &GazeParams::collision_priority, -kBig, kBig},
    {"diffuse_search", &GazeParams::diffuse_search, 0, 1},
    {"diffuse_monitor", &GazeParams::diffuse_monitor, 0, 1},
    {"diffuse_locomotion", &GazeParams::diffuse_locomotion, 0, 1},
    {"diffuse_look", &GazeParams::diffuse_look, 0, 1},
    {"diffuse_track", &GazeParams::diffuse_track, 0, 1},
    {"diffuse_reach", &GazeParams::diffuse_reach, 0, 1},
    {"speaker_look_min_s", &GazeParams::speaker_look_min_s, 0.1, 30},
    {"speaker_look_max_s", &GazeParams::speaker_look_max_s, 0.1, 30},
    {"speaker_away_min_s", &GazeParams::speaker_away_min_s, 0.1, 30},
    {"speaker_away_max_s", &GazeParams::speaker_away_max_s, 0.1, 30},
    {"listener_look_min_s", &GazeParams::listener_look_min_s, 0.1, 30},
    {"listener_look_max_s", &GazeParams::listener_look_max_s, 0.1, 30},
    {"listener_away_min_s", &GazeParams::listener_away_min_s, 0.1, 30},
    {"listener_away_max_s", &GazeParams::listener_away_max_s, 0.1, 30},
    {"long_utterance_s", &GazeParams::long_utterance_s, 0, 60},
    {"speech_end_look_s", &GazeParams::speech_end_look_s, 0, 10},
    {"pause_look_s", &GazeParams::pause_look_s, 0, 10},
    {"aversion_yaw_deg", &GazeParams::aversion_yaw_deg, 0, 90},
    {"aversion_pitch_deg", &GazeParams::aversion_pitch_deg, 0, 60},
    {"idle_view_width", &GazeParams::idle_view_width, 8, 4096},
    {"idle_view_height", &GazeParams::idle_view_height, 8, 4096},
    {"idle_view_vfov_deg", &GazeParams::idle_view_vfov_deg, 5, 150},
    {"idle_points", &GazeParams::idle_points, 1, 256},
    {"idle_separation_px", &GazeParams::idle_separation_px, 1, 1000},
    {"idle_onset_s", &GazeParams::idle_onset_s, 0, 10},
    {"idle_fixation_median_s", &GazeParams::idle_fixation_median_s, 0.05, 10},
    {"idle_fixation_sigma", &GazeParams::idle_fixation_sigma, 0, 2},
    {"idle_fixation_min_s", &GazeParams::idle_fixation_min_s, 0.05, 10},
    {"idle_fixation_max_s", &GazeParams::idle_fixation_max_s, 0.05, 10},
    {"idle_small_saccade_probability", &GazeParams::idle_small_saccade_probability, 0, 1},
    {"idle_small_saccade_deg", &GazeParams::idle_small_saccade_deg, 0.5, 20},
    {"idle_refresh_s", &GazeParams::idle_refresh_s, 0.1, 600},
    {"idle_moved_m", &GazeParams::idle_moved_m, 0.01, 100},
    {"idle_turned_deg", &GazeParams::idle_turned_deg, 0.1, 180},
    {"ior_radius_deg", &GazeParams::ior_radius_deg, 0, 90},
    {"ior_memory", &GazeParams::ior_memory, 0, 64},
    {"blink_rate_per_min", &GazeParams::blink_rate_per_min, 0, 60},
    {"blink_rate_busy_per_min", &GazeParams::blink_rate_busy_per_min, 0, 60},
    {"blink_refractory_s", &GazeParams::blink_refractory_s, 0, 10},
    {"blink_interval_sigma", &GazeParams::blink_interval_sigma, 0, 2},
    {"blink_close_min_s", &GazeParams::blink_close_min_s, 0.01, 0.5},
    {"blink_close_max_s", &GazeParams::blink_close_max_s, 0.01, 0.5},
    {"blink_closed_s", &GazeParams::blink_closed_s, 0, 0.5},
    {"blink_open_ratio", &GazeParams::blink_open_ratio, 1, 5},
    {"blink_shift_min_deg", &GazeParams::blink_shift_min_deg, 0, 180},
    {"blink_shift_full_deg", &GazeParams::blink_shift_full_deg, 0, 180},
    {"blink_shift_probability", &GazeParams::blink_shift_probability, 0, 1},
    {"load_latency_s", &GazeParams::load_latency_s, 0, 1},
    {"latency_max_s", &GazeParams::latency_max_s, 0, 2},
    {"load_weight_task", &GazeParams::load_weight_task, 0, 10},
    {"load_weight_monitor", &GazeParams::load_weight_monitor, 0, 10},
    {"load_weight_distractor", &GazeParams::load_weight_distractor, 0, 10},
    {"seed", &GazeParams::seed, 0, 9007199254740992.0},
};
constexpr std::size_t kCount = std::size(kSpecs);

const std::array<std::string_view, kCount> kNames = [] {
  std::array<std::string_view, kCount> n{};
  for (std::size_t i = 0; i < kCount; ++i) n[i] = kSpecs[i].name;
  return n;
}();

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::span<const std::string_view> gaze_param_names() { return kNames; }

std::optional<double> gaze_param(const GazeParams& p, std::string_view name) {
  auto it = std::find_if(std::begin(kSpecs), std::end(kSpecs), [&](const ParamSpec& s) { return s.name == name; });
  if (it == std::end(kSpecs)) return std::nullopt;
  return std::visit([&](auto member) { return static_cast<double>(p.*member); }, it->member);
}

bool set_gaze_param(GazeParams& p, std::string_view name, double value, const SourceLoc& loc) {
  auto it = std::find_if(std::begin(kSpecs), std::end(kSpecs), [&](const ParamSpec& s) { return s.name == name; });
  if (it == std::end(kSpecs)) return false;
  const ParamSpec& s = *it;
  bool integral = !std::holds_alternative<float GazeParams::*>(s.member);
  if (!std::isfinite(value) || value < s.min || value > s.max ||
      (integral && value != std::floor(value))) {
    throw InputError(loc, "parameter '" + std::string(name) + "' expects " +
                              (integral ? "a whole number" : "a number") + " from " + number(s.min) +
                              " to " + number(s.max) + ", got " + number(value));
  }
  std::visit(
      [&](auto member) {
        using T = std::remove_reference_t<decltype(p.*member)>;
        p.*member = static_cast<T>(value);
      },
      s.member);
  return true;
}

void apply_agent_params(GazeParams& p, const std::map<std::string, world::AgentParam>& params,
                        std::span<const std::string> other_modules) {
  for (const auto& [name, param] : params) {
    if (set_gaze_param(p, name, param.value, param.loc)) continue;
    if (std::find(other_modules.begin(), other_modules.end(), name) != other_modules.end()) continue;
    std::string known;
    for (std::string_view n : kNames) known += (known.empty() ? "" : ", ") + std::string(n);
    throw InputError(param.name_loc, "unknown agent parameter '" + name +
                                         "'; attention parameters are: " + known);
  }
  if (p.idle_fixation_max_s < p.idle_fixation_min_s) {
    auto it = params.find("idle_fixation_max_s");
    if (it == params.end()) it = params.find("idle_fixation_min_s");
    throw InputError(it->second.loc, "idle_fixation_max_s (" + number(p.idle_fixation_max_s) +
                                         " s) must be at least idle_fixation_min_s (" +
                                         number(p.idle_fixation_min_s) + " s)");
  }
}

}  // namespace vh::attention
