#include "hip_planner/navigator_params.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <utility>

namespace hip_planner {

namespace {

using Setter = std::function<void(NavigatorParams&, double)>;

// Scalar keys: how each sets its field.
const std::vector<std::pair<std::string, Setter>>& scalarKeys() {
  static const std::vector<std::pair<std::string, Setter>> keys = {
      {"phi", [](NavigatorParams& p, double v) { p.planner.phi = v; }},
      {"directive_width", [](NavigatorParams& p, double v) { p.planner.directive.width = v; }},
      {"directive_offset", [](NavigatorParams& p, double v) { p.planner.directive.offset = v; }},
      {"directive_length", [](NavigatorParams& p, double v) { p.planner.directive.length = v; }},
      {"directive_delta", [](NavigatorParams& p, double v) { p.planner.directive.delta = v; }},
      {"directive_near_goal_radius",
       [](NavigatorParams& p, double v) { p.planner.directive.near_goal_radius = v; }},
      {"directive_distance_weight",
       [](NavigatorParams& p, double v) { p.planner.directive.distance_weight = v; }},
      {"learned_length_weight", [](NavigatorParams& p, double v) { p.planner.length_weight = v; }},
      // A YAML value of 0 or less: no cap (the paper's).
      {"learned_cap",
       [](NavigatorParams& p, double v) {
         p.planner.learned_cap = v > 0 ? v : std::numeric_limits<double>::infinity();
       }},
      {"cost_to_go_lookahead",
       [](NavigatorParams& p, double v) { p.planner.cost_to_go_lookahead = v; }},
      {"cost_to_go_weight", [](NavigatorParams& p, double v) { p.planner.cost_to_go_weight = v; }},
      // A YAML value of 0 or less means a wall: infinite.
      {"cost_to_go_blocked_cost",
       [](NavigatorParams& p, double v) {
         p.planner.cost_to_go_blocked_cost = v > 0 ? v : std::numeric_limits<double>::infinity();
       }},
      {"footprint_length", [](NavigatorParams& p, double v) { p.planner.footprint_length = v; }},
      {"footprint_width", [](NavigatorParams& p, double v) { p.planner.footprint_width = v; }},
      {"cost_to_go_inflation",
       [](NavigatorParams& p, double v) { p.planner.cost_to_go_inflation = v; }},
      {"admissible_quantile",
       [](NavigatorParams& p, double v) { p.planner.admissible_quantile = v; }},
      {"adaptive_phi", [](NavigatorParams& p, double v) { p.planner.adaptive_phi = v != 0; }},
      {"phi_unfamiliar", [](NavigatorParams& p, double v) { p.planner.phi_unfamiliar = v; }},
      {"unfamiliarity_low", [](NavigatorParams& p, double v) { p.planner.unfamiliarity_low = v; }},
      {"unfamiliarity_high",
       [](NavigatorParams& p, double v) { p.planner.unfamiliarity_high = v; }},
      {"pid_lookahead", [](NavigatorParams& p, double v) { p.pid.lookahead = v; }},
      {"pid_kp_speed", [](NavigatorParams& p, double v) { p.pid.kp_speed = v; }},
      {"pid_kp_yaw", [](NavigatorParams& p, double v) { p.pid.kp_yaw = v; }},
      {"pid_kd_yaw", [](NavigatorParams& p, double v) { p.pid.kd_yaw = v; }},
      {"max_speed", [](NavigatorParams& p, double v) { p.pid.max_speed = v; }},
      {"goal_radius", [](NavigatorParams& p, double v) { p.goal_radius = v; }},
      {"time_limit", [](NavigatorParams& p, double v) { p.time_limit = v; }},
      {"max_goal_distance", [](NavigatorParams& p, double v) { p.max_goal_distance = v; }},
      {"costmap_timeout", [](NavigatorParams& p, double v) { p.costmap_timeout = v; }},
      {"replan_rate", [](NavigatorParams& p, double v) { p.replan_period = 1.0 / v; }},
      {"bc_rate", [](NavigatorParams& p, double v) { p.bc_period = 1.0 / v; }},
      {"oracle_inflation", [](NavigatorParams& p, double v) { p.oracle_inflation = v; }},
      {"oracle_speed", [](NavigatorParams& p, double v) { p.oracle_speed = v; }},
      {"seed", [](NavigatorParams& p, double v) { p.seed = static_cast<unsigned long>(v); }},
      {"cost_to_go_global", [](NavigatorParams& p, double v) { p.global_cost_to_go = v != 0; }},
      {"cost_to_go_learned", [](NavigatorParams& p, double v) { p.learned_cost_to_go = v != 0; }},
      {"recovery", [](NavigatorParams& p, double v) { p.recovery.enabled = v != 0; }},
      {"recovery_stall_window", [](NavigatorParams& p, double v) { p.recovery.stall_window = v; }},
      {"recovery_stall_distance",
       [](NavigatorParams& p, double v) { p.recovery.stall_distance = v; }},
      {"recovery_stall_command",
       [](NavigatorParams& p, double v) { p.recovery.stall_command = v; }},
      {"recovery_progress_window",
       [](NavigatorParams& p, double v) { p.recovery.progress_window = v; }},
      {"recovery_progress_distance",
       [](NavigatorParams& p, double v) { p.recovery.progress_distance = v; }},
      {"recovery_backup_distance",
       [](NavigatorParams& p, double v) { p.recovery.backup_distance = v; }},
      {"recovery_backup_speed", [](NavigatorParams& p, double v) { p.recovery.backup_speed = v; }},
      {"recovery_backup_timeout",
       [](NavigatorParams& p, double v) { p.recovery.backup_timeout = v; }},
      {"recovery_blocked_radius",
       [](NavigatorParams& p, double v) { p.recovery.blocked_radius = v; }},
      {"recovery_blocked_ahead",
       [](NavigatorParams& p, double v) { p.recovery.blocked_ahead = v; }},
      {"recovery_max_attempts",
       [](NavigatorParams& p, double v) { p.recovery.max_attempts = static_cast<int>(v); }},
      {"recovery_boxed_replans",
       [](NavigatorParams& p, double v) { p.recovery.boxed_replans = static_cast<int>(v); }},
      {"recovery_boxed_min_lethal",
       [](NavigatorParams& p, double v) { p.recovery.boxed_min_lethal = static_cast<int>(v); }},
      {"recovery_boxed_max_attempts",
       [](NavigatorParams& p, double v) { p.recovery.boxed_max_attempts = static_cast<int>(v); }},
  };
  return keys;
}

// Keys that take a list (or need another key: hold_frames needs frame_rate_hz).
const std::vector<std::string> kListKeys = {"speeds", "yaw_rates", "hold_frames", "frame_rate_hz"};

[[noreturn]] void refuse(const std::string& key, const std::string& why) {
  throw std::invalid_argument("navigator parameter '" + key + "': " + why);
}

double scalar(const std::string& key, const ParamValue& v) {
  if (v.size() != 1) refuse(key, "expected one number, got a list of " + std::to_string(v.size()));
  if (!std::isfinite(v[0])) refuse(key, "not a finite number");
  return v[0];
}

}  // namespace

const std::vector<std::string>& navigatorParamNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"method"};
    for (const auto& key : scalarKeys()) n.push_back(key.first);
    n.insert(n.end(), kListKeys.begin(), kListKeys.end());
    return n;
  }();
  return names;
}

NavigatorParams navigatorParamsFrom(const std::map<std::string, ParamValue>& values,
                                    const std::string& method) {
  NavigatorParams p;
  p.method = parseMethod(method);
  for (const auto& [key, value] : values) {
    if (key == "method") refuse(key, "give the method by name (navigatorParamsFrom's argument)");
    bool known = false;
    for (const auto& [name, set] : scalarKeys()) {
      if (name != key) continue;
      const double v = scalar(key, value);
      if ((key == "replan_rate" || key == "bc_rate") && !(v > 0.0)) refuse(key, "must be > 0 Hz");
      if (key == "seed" && v < 0.0) refuse(key, "must be >= 0");
      if ((key == "recovery_max_attempts" || key.rfind("recovery_boxed_", 0) == 0) &&
          (v < 0.0 || v != std::floor(v)))
        refuse(key, "must be a whole number >= 0");
      set(p, v);
      known = true;
      break;
    }
    if (known) continue;
    if (key == "speeds") {
      p.speeds = value;
    } else if (key == "yaw_rates") {
      p.yaw_rates = value;
    } else if (key != "hold_frames" && key != "frame_rate_hz") {
      std::string known_keys;
      for (const std::string& name : navigatorParamNames()) known_keys += " " + name;
      refuse(key, "unknown; the known keys are" + known_keys);
    }
  }
  double rate = 30.0;  // Hz, the worlds' sim.frame_rate_hz
  if (const auto it = values.find("frame_rate_hz"); it != values.end()) {
    rate = scalar("frame_rate_hz", it->second);
    if (!(rate > 0.0)) refuse("frame_rate_hz", "must be > 0 Hz");
  }
  std::vector<double> hold{15, 60};  // frames (action_space.yaml)
  if (const auto it = values.find("hold_frames"); it != values.end()) {
    // The rule hip_learner.data.ActionSpace applies to the same file.
    if (it->second.size() != 2 || !(0 < it->second[0] && it->second[0] <= it->second[1]))
      refuse("hold_frames", "must be [min, max] frames with 0 < min <= max");
    hold = it->second;
  }
  p.hold_min = hold[0] / rate;
  p.hold_max = hold[1] / rate;
  return p;
}

}  // namespace hip_planner
