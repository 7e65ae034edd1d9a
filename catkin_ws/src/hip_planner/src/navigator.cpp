#include "hip_planner/navigator.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "hip_planner/param_checks.hpp"

namespace hip_planner {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

HybridPlannerParams withMethodPhi(const NavigatorParams& p) {
  HybridPlannerParams hp = p.planner;
  hp.phi = phiOf(p.method, hp.phi);
  hp.adaptive_phi = hp.adaptive_phi && p.method == Method::Hip;  // the others' phi is fixed
  return hp;
}

}  // namespace

const char* toString(EpisodeState state) {
  switch (state) {
    case EpisodeState::Idle:
      return "idle";
    case EpisodeState::Active:
      return "active";
    case EpisodeState::Succeeded:
      return "succeeded";
    case EpisodeState::Failed:
      return "failed";
  }
  return "unknown";
}

const char* toString(Failure failure) {
  switch (failure) {
    case Failure::None:
      return "none";
    case Failure::Stuck:
      return "stuck";
    case Failure::Trapped:
      return "trapped";
    case Failure::Capsized:
      return "capsized";
    case Failure::Contact:
      return "contact";
    case Failure::Timeout:
      return "timeout";
    case Failure::Unreachable:
      return "unreachable";
    case Failure::NoProgress:
      return "no_progress";
    case Failure::SimFault:
      return "sim_fault";
  }
  return "unknown";
}

void NavigatorParams::validate() const {
  const auto positive = [](double v, const char* name) { requirePositive("navigator", name, v); };
  positive(goal_radius, "goal_radius");
  positive(time_limit, "time_limit");
  positive(max_goal_distance, "max_goal_distance");
  positive(costmap_timeout, "costmap_timeout");
  positive(replan_period, "replan_period");
  positive(bc_period, "bc_period");
  positive(straight_speed, "straight_speed");
  positive(oracle_speed, "oracle_speed");
  if (!(oracle_inflation >= 0)) throw std::invalid_argument("navigator: oracle_inflation < 0");
  planner.validate();
  pid.validate();
  recovery.validate();
}

Navigator::Navigator(const NavigatorParams& params, TrajectoryLibrary library)
    : params_(params),
      library_(std::move(library)),
      planner_(withMethodPhi(params)),
      tracker_(params.pid),
      recovery_(params.recovery),
      random_(params.speeds, params.yaw_rates, params.hold_min, params.hold_max, params.seed) {
  params_.validate();
  if (library_.size() == 0) throw std::invalid_argument("navigator: empty trajectory library");
  status_.phi = scoresLibrary(params_.method) ? planner_.params().phi : NAN;
}

void Navigator::setGoal(const Eigen::Vector2d& goal, double time) {
  goal_ = goal;
  // Before the first pose the episode clock waits for it (see update()).
  goal_time_ = last_pose_ ? time : NAN;
  goal_checked_ = false;
  last_replan_ = -1;
  const bool available = status_.learner_available;
  status_ = NavigatorStatus();
  status_.state = EpisodeState::Active;
  status_.learner_available = available;
  status_.phi = scoresLibrary(params_.method) ? planner_.params().phi : NAN;
  if (last_pose_)
    status_.distance_to_goal = (goal_ - Eigen::Vector2d(last_pose_->x, last_pose_->y)).norm();
  last_plan_ = Plan();
  last_cost_to_go_.reset();
  recovery_.reset();
  boxed_due_ = false;
  global_lethal_.clear();
  learned_free_.clear();
  if (!goal.allFinite()) {
    finish(
        EpisodeState::Failed, Failure::Unreachable,
        "goal (" + std::to_string(goal.x()) + ", " + std::to_string(goal.y()) + ") is not finite");
  }
}

void Navigator::setGlobalMap(const OccupancyGrid& map) {
  if (map.width <= 0 || map.height <= 0 || map.data.size() != map.cells()) {
    throw std::invalid_argument("navigator: global map of " + std::to_string(map.width) + "x" +
                                std::to_string(map.height) + " cells has " +
                                std::to_string(map.data.size()) + " values");
  }
  global_map_ = inflateObstacles(map, params_.oracle_inflation);
}

void Navigator::fail(Failure failure, const std::string& why) {
  if (active()) finish(EpisodeState::Failed, failure, why);
}

void Navigator::reconfigure(const NavigatorParams& params) {
  params.validate();
  const auto library_method = [](Method m) {
    return m == Method::Hip || m == Method::Costmap || m == Method::Learner;
  };
  if (params.method != params_.method &&
      !(library_method(params.method) && library_method(params_.method))) {
    throw std::invalid_argument(std::string("navigator: the method can change among hip, "
                                            "costmap and learner only, not from ") +
                                toString(params_.method) + " to " + toString(params.method));
  }
  HybridPlanner planner(withMethodPhi(params));
  recovery_.setParams(params.recovery);
  tracker_.setParams(params.pid);
  planner_ = std::move(planner);
  params_ = params;
  if (scoresLibrary(params_.method)) status_.phi = planner_.params().phi;
}

void Navigator::cancel(const std::string& why) {
  if (active()) finish(EpisodeState::Idle, Failure::None, why);
}

void Navigator::finish(EpisodeState state, Failure failure, const std::string& why) {
  status_.state = state;
  status_.failure = failure;
  status_.message = why;
  tracker_.stop();
}

Command Navigator::update(double time, const Pose2D& pose, double dt,
                          const Perception& perception) {
  replanned_ = false;
  const Eigen::Vector2d here(pose.x, pose.y);
  if (last_pose_ && active()) {
    status_.path_length += (here - Eigen::Vector2d(last_pose_->x, last_pose_->y)).norm();
  }
  last_pose_ = pose;
  if (!active()) return {};
  if (std::isnan(goal_time_)) goal_time_ = time;
  status_.elapsed = time - goal_time_;
  status_.distance_to_goal = (goal_ - here).norm();
  if (status_.distance_to_goal < params_.goal_radius) {
    finish(EpisodeState::Succeeded, Failure::None, "within goal radius");
    return {};
  }
  if (status_.elapsed > params_.time_limit) {
    finish(EpisodeState::Failed, Failure::Timeout, "time limit");
    return {};
  }
  if (status_.distance_to_goal > params_.max_goal_distance) {
    finish(EpisodeState::Failed, Failure::Unreachable,
           "goal " + std::to_string(status_.distance_to_goal) +
               " m away, beyond max_goal_distance " + std::to_string(params_.max_goal_distance) +
               " m");
    return {};
  }
  if (geofence_ && !goal_checked_ && perception.map_from_odom) {
    goal_checked_ = true;
    const Eigen::Vector2d in_map = *perception.map_from_odom * goal_;
    if (!geofence_->contains(in_map)) {
      const Geofence& g = *geofence_;
      char why[200];
      std::snprintf(why, sizeof why,
                    "goal (%.2f, %.2f) in the map frame is outside the geofence "
                    "[%.2f, %.2f] x [%.2f, %.2f]",
                    in_map.x(), in_map.y(), g.x_min, g.x_max, g.y_min, g.y_max);
      finish(EpisodeState::Failed, Failure::Unreachable, why);
      return {};
    }
  }
  Command recovering;
  const double commanded = last_command_.v;  // what the robot was asked since the last update
  last_command_ = {};
  if (recover(time, pose, commanded, recovering)) return last_command_ = recovering;
  if (!active()) return {};  // recovery gave up
  if (replanDue(time)) replan(time, pose, perception);
  if (!active()) return {};  // the replan ended it (an unreachable goal)
  if (boxed_due_) return last_command_ = backOut(time, pose);
  switch (params_.method) {
    case Method::Random:
      return random_.command(time);
    case Method::Bc:
      return bc_command_;
    default:
      return last_command_ = tracker_.update(time, pose, dt);
  }
}

bool Navigator::recover(double time, const Pose2D& pose, double commanded_speed, Command& command) {
  // Not before the first plan: a robot waiting for its first grid is not stalled.
  if (!params_.recovery.enabled || !scoresLibrary(params_.method) || status_.replans == 0)
    return false;
  if (recovery_.backingUp()) {
    command = recovery_.command(time, pose);
    status_.recovering = recovery_.backingUp();
    if (status_.recovering) return true;
    last_replan_ = -1;  // the attempt ended: replan at once, around the disc it marked
    return false;
  }
  const RecoveryTrigger trigger = recovery_.check(time, pose, commanded_speed);
  if (!trigger) return false;
  const std::string& why = trigger.why;
  const int limit = params_.recovery.max_attempts;
  if (recovery_.attempts() >= limit) {
    finish(EpisodeState::Failed, Failure::NoProgress,
           why + " after " + std::to_string(limit) + " recovery attempts");
    return false;
  }
  const bool stalled = trigger.kind == RecoveryTrigger::Kind::Stalled;  // else: no backing up
  recovery_.begin(time, pose, drivingTowards(pose), stalled);
  ++status_.recoveries;
  char what[200];
  if (stalled) {
    std::snprintf(what, sizeof what,
                  "recovery %d of %d (%s): backing up %.1f m, replanning around it",
                  recovery_.attempts(), limit, why.c_str(), params_.recovery.backup_distance);
  } else {
    std::snprintf(what, sizeof what, "recovery %d of %d (%s): replanning around it",
                  recovery_.attempts(), limit, why.c_str());
  }
  status_.message = what;
  if (!stalled) {
    last_replan_ = -1;  // replan on this tick, around the disc
    return false;
  }
  status_.recovering = true;
  tracker_.stop();
  command = recovery_.command(time, pose);
  return true;
}

std::optional<Eigen::Vector2d> Navigator::drivingTowards(const Pose2D& pose) const {
  // The plan's first position blocked_ahead from the robot.
  const Eigen::Vector2d here(pose.x, pose.y);
  for (const Eigen::Vector2d& p : plan_.positions) {
    if ((p - here).norm() >= params_.recovery.blocked_ahead) return p;
  }
  return std::nullopt;
}

Command Navigator::backOut(double time, const Pose2D& pose) {
  boxed_due_ = false;
  recovery_.beginBoxed(time, pose, drivingTowards(pose));
  ++status_.recoveries;
  char what[240];
  std::snprintf(what, sizeof what,
                "recovery, boxed in %d of %d (no trajectory clear of lethal cells at %d replans "
                "in a row, the least lethal passes %d positions): backing up %.1f m, replanning "
                "around it",
                recovery_.boxedAttempts(), params_.recovery.boxed_max_attempts,
                params_.recovery.boxed_replans, last_plan_.least_lethal,
                params_.recovery.backup_distance);
  status_.message = what;
  status_.recovering = true;
  tracker_.stop();
  return recovery_.command(time, pose);
}

bool Navigator::replanDue(double time) const {
  const double period = params_.method == Method::Bc ? params_.bc_period : params_.replan_period;
  return last_replan_ < 0 || time - last_replan_ >= period - 1e-6;
}

bool Navigator::mayReplanAt(double time, const Pose2D& pose) const {
  if (!active()) return false;
  // As recover() decides (it runs only after a first plan).
  if (params_.recovery.enabled && scoresLibrary(params_.method) && status_.replans > 0) {
    if (recovery_.backingUp()) return true;  // the attempt may end now
    if (recovery_.wouldTrigger(time, pose, last_command_.v)) return true;
  }
  return replanDue(time);
}

void Navigator::replan(double time, const Pose2D& pose, const Perception& perception) {
  const Clock::time_point start = Clock::now();
  replanned_ = true;
  last_replan_ = time;
  ++status_.replans;
  status_.plan_cycle_ms = status_.learner_call_ms = NAN;
  const Method method = params_.method;
  const double dt = library_[0].dt;
  const int horizon = library_.horizon();
  if (method == Method::Random) return;  // it drives without plans
  if (method == Method::Bc) {
    LearnerControl c;
    if (perception.control) {
      c = perception.control(pose.toRobot(goal_ - Eigen::Vector2d(pose.x, pose.y)));
    } else {
      c.why = "no control service";
    }
    status_.learner_available = c.command.has_value();
    status_.message = c.command ? "" : "BC stands still: " + c.why;
    bc_command_ = c.command.value_or(Command{});
    status_.learner_call_ms = c.call_ms;
    status_.plan_cycle_ms = msSince(start);
    return;
  }
  if (method == Method::Straight) {
    plan_ = straightPlan(pose, goal_, params_.straight_speed, horizon, dt);
  } else if (method == Method::Oracle) {
    if (!global_map_ || !perception.map_from_odom) {
      // Stand still and replan on the next tick: the map (latched) or its transform
      // may come any moment, and waiting a whole replan period for them made the
      // ROS episode's timing depend on which message won the race.
      status_.message = !global_map_ ? "oracle waits: no global map yet"
                                     : "oracle waits: no transform map -> odom";
      plan_ = polylinePlan(pose, {}, 0.0, horizon, dt);
      tracker_.setPlan(plan_, pose, time);
      last_replan_ = -1;
      --status_.replans;  // a wait, not a plan
      return;
    }
    const std::optional<Trajectory> plan = oraclePlan(pose, perception);
    if (!plan) {
      finish(EpisodeState::Failed, Failure::Unreachable, "no path to the goal on the global map");
      return;
    }
    plan_ = *plan;
  } else {  // Hip, Costmap, Learner: eq. 1 over the library
    std::optional<std::vector<double>> scores;
    double unfamiliarity = NAN;
    std::string why, learner_note;
    if (needsLearner(method)) {
      LearnerScores s;
      if (perception.score) {
        s = perception.score(library_);
      } else {
        s.why = "no scoring service";
      }
      scores = std::move(s.log_likelihoods);
      unfamiliarity = s.unfamiliarity;
      why = s.why;
      status_.learner_call_ms = s.call_ms;
      status_.image_age = s.image_age;
      learner_note = s.note;
    }
    status_.learner_available = !needsLearner(method) || scores.has_value();
    if (!scores && !perception.costmap) {
      // Nothing known yet (the first tick of an episode: no camera frame, no grid):
      // a plan now is blind, and one blind second drove into a bush beside the start.
      // Stand still and try again on the next tick, as the Oracle waits for its map.
      status_.message = std::string(needsLearner(method) ? "waits: " + why + "; " : "waits: ") +
                        "no cost grid yet";
      plan_ = polylinePlan(pose, {}, 0.0, horizon, dt);
      tracker_.setPlan(plan_, pose, time);
      last_replan_ = -1;
      --status_.replans;  // a wait, not a plan
      return;
    }
    status_.message = status_.learner_available ? "" : "costmap only: " + why;
    if (method != Method::Learner && !(perception.costmap_age <= params_.costmap_timeout)) {
      if (!status_.message.empty()) status_.message += "; ";
      status_.message += std::isfinite(perception.costmap_age)
                             ? "cost grid stale: " + std::to_string(perception.costmap_age) +
                                   " s old (costmap_timeout " +
                                   std::to_string(params_.costmap_timeout) + " s)"
                             : std::string("no cost grid yet");
    }
    const CostmapLookup nothing_known = [](const std::vector<Eigen::Vector2d>& p,
                                           std::vector<float>& out) { out.assign(p.size(), 0.f); };
    // Geometry past the horizon for the methods with a geometric term.
    const HybridPlannerParams& pp = params_.planner;
    // Where recovery found the robot could not pass counts as lethal.
    std::shared_ptr<const OccupancyGrid> lethal = perception.lethal;
    if (lethal && !recovery_.blocked().empty())
      lethal = std::make_shared<const OccupancyGrid>(recovery_.stamped(*lethal));
    // The lethal cells grown by r (0: as they are), each radius grown once per replan.
    std::vector<std::pair<double, std::shared_ptr<const OccupancyGrid>>> grown;
    const auto grownBy = [&grown, &lethal](double r) {
      for (const auto& [radius, grid] : grown)
        if (radius == r) return grid;
      grown.emplace_back(
          r, r > 0 ? std::make_shared<const OccupancyGrid>(inflateObstacles(*lethal, r)) : lethal);
      return grown.back().second;
    };
    // The admissibility rule's grid: where a body disc's centre cannot be (hybrid_planner.hpp).
    std::shared_ptr<const OccupancyGrid> body;
    if (method == Method::Hip && lethal && pp.admissible_quantile > 0)
      body = grownBy(0.5 * pp.footprint_width);
    last_cost_to_go_.reset();
    if (method != Method::Learner && lethal &&
        (pp.cost_to_go_lookahead > 0 || pp.cost_to_go_weight > 0)) {
      // Where the robot's centre cannot be: the lethal cells grown by
      // cost_to_go_inflation (a costmap with an inscribed radius has grown them itself).
      std::shared_ptr<const OccupancyGrid> centre = grownBy(pp.cost_to_go_inflation);
      if (method == Method::Hip && params_.learned_cost_to_go) centre = withLearnedFree(centre);
      if (params_.global_cost_to_go) {
        // Merged after inflation: a remembered obstacle within the inflation radius of
        // the window's border loses that band of its growth, 20 m from the robot.
        global_lethal_.merge(*centre);
        last_cost_to_go_.emplace(global_lethal_.grid(), goal_, pp.cost_to_go_blocked_cost);
      } else {
        last_cost_to_go_.emplace(*centre, goal_, pp.cost_to_go_blocked_cost);
      }
    }
    CostmapLookup costmap = perception.costmap ? perception.costmap : nothing_known;
    if (!recovery_.blocked().empty() && std::isfinite(perception.lethal_cost)) {
      // Recovery's discs cost as lethal cells do in the trajectories' costmap term.
      costmap = [inner = costmap, this, lethal_cost = static_cast<float>(perception.lethal_cost)](
                    const std::vector<Eigen::Vector2d>& p, std::vector<float>& out) {
        inner(p, out);
        for (std::size_t k = 0; k < p.size(); ++k)
          if (recovery_.isBlocked(p[k])) out[k] = std::max(out[k], lethal_cost);
      };
    }
    last_plan_ =
        planner_.plan(library_, pose, goal_, costmap, scores,
                      last_cost_to_go_ ? &*last_cost_to_go_ : nullptr, unfamiliarity, body.get());
    // Boxed in for long enough: back out (update() starts it) rather than drive the least lethal.
    if (method == Method::Hip && body && params_.recovery.enabled)
      boxed_due_ = recovery_.boxedDue(last_plan_.least_lethal);
    if (!last_plan_.clear) {
      if (!status_.message.empty()) status_.message += "; ";
      status_.message += "no trajectory clear of lethal cells";
      if (body)
        status_.message +=
            " (the least lethal passes " + std::to_string(last_plan_.least_lethal) + " positions)";
    }
    if (last_plan_.admissible < library_.size()) {
      if (!status_.message.empty()) status_.message += "; ";
      status_.message += std::to_string(library_.size() - last_plan_.admissible) +
                         " trajectories through lethal cells left out";
    }
    if (!learner_note.empty()) {
      if (!status_.message.empty()) status_.message += "; ";
      status_.message += "learner: " + learner_note;
    }
    if (method == Method::Hip && params_.learned_cost_to_go && scores && lethal &&
        std::isfinite(last_plan_.reference))
      rememberLearnedFree(pose, *scores, lethal->resolution);
    plan_ = last_plan_.trajectory;
    status_.phi = last_plan_.phi;
    status_.unfamiliarity = last_plan_.unfamiliarity;
  }
  tracker_.setPlan(plan_, pose, time);
  status_.plan_cycle_ms = msSince(start);
}

namespace {

// A point's cell on the odom lattice of `resolution` (the lethal grid's: its origin lies
// on that lattice, as the global layer relies on), packed into one key.
std::uint64_t latticeKey(const Eigen::Vector2d& p, double resolution) {
  const auto i = static_cast<std::int32_t>(std::floor(p.x() / resolution));
  const auto j = static_cast<std::int32_t>(std::floor(p.y() / resolution));
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) |
         static_cast<std::uint32_t>(j);
}

Eigen::Vector2d latticeCentre(std::uint64_t key, double resolution) {
  const auto i = static_cast<std::int32_t>(static_cast<std::uint32_t>(key >> 32));
  const auto j = static_cast<std::int32_t>(static_cast<std::uint32_t>(key & 0xffffffffu));
  return {(i + 0.5) * resolution, (j + 0.5) * resolution};
}

}  // namespace

void Navigator::rememberLearnedFree(const Pose2D& pose, const std::vector<double>& scores,
                                    double resolution) {
  if (resolution != learned_resolution_) learned_free_.clear();  // a reconfigured costmap
  learned_resolution_ = resolution;
  for (std::size_t i = 0; i < library_.size(); ++i) {
    const TrajectoryCost& c = last_plan_.costs[i];
    if (c.lethal == 0 || !(scores[i] >= last_plan_.reference)) continue;
    // The centre's path, sampled at half a cell (the positions lie up to 0.1 m apart).
    Eigen::Vector2d previous(pose.x, pose.y);
    for (const Eigen::Vector2d& p : library_[i].placedAt(pose).positions) {
      const int steps =
          std::max(1, static_cast<int>(std::ceil((p - previous).norm() / (0.5 * resolution))));
      for (int s = 1; s <= steps; ++s) {
        const Eigen::Vector2d q = previous + (p - previous) * (static_cast<double>(s) / steps);
        if (!recovery_.isBlocked(q)) learned_free_.insert(latticeKey(q, resolution));
      }
      previous = p;
    }
  }
}

std::shared_ptr<const OccupancyGrid> Navigator::withLearnedFree(
    const std::shared_ptr<const OccupancyGrid>& grid) const {
  if (learned_free_.empty() || grid->resolution != learned_resolution_) return grid;
  auto out = std::make_shared<OccupancyGrid>(*grid);
  for (const std::uint64_t key : learned_free_) {
    int i, j;
    if (out->cellOf(latticeCentre(key, learned_resolution_), i, j)) out->cell(i, j) = 0;
  }
  return out;
}

std::optional<Trajectory> Navigator::oraclePlan(const Pose2D& pose, const Perception& perception) {
  const int horizon = library_.horizon();
  const double dt = library_[0].dt;
  status_.message.clear();
  const Eigen::Isometry2d& map_from_odom = *perception.map_from_odom;
  const Eigen::Vector2d start = map_from_odom * Eigen::Vector2d(pose.x, pose.y);
  std::vector<Eigen::Vector2d> path =
      shortcutPath(*global_map_, planPath(*global_map_, start, map_from_odom * goal_));
  if (path.empty()) return std::nullopt;
  for (Eigen::Vector2d& p : path) p = map_from_odom.inverse() * p;
  return polylinePlan(pose, path, params_.oracle_speed, horizon, dt);
}

}  // namespace hip_planner
