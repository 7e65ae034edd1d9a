// hip_planner_node: drives the robot to goals with the method of ~method. The
// decisions are the core's hip_planner::Navigator; this node converts messages,
// calls the learner's services with a timeout and times the control loop.
//
// Subscribes odom, ~cost_topic (hip_msgs/CostGrid), ~goal_topic
// (/move_base_simple/goal: geometry_msgs/PoseStamped, any frame tf knows), ~events_topic
// (hip_msgs/CollisionEvent) and, for the Oracle, ~global_map_topic
// (nav_msgs/OccupancyGrid in ~map_frame, with tf map -> odom). Calls the scoring
// service (~scoring_service) with a timeout; while the learner is down or too slow,
// HIP and Learner plan on the costmap alone (status learner_available false) and
// resume when it answers. BC asks ~bc_service (hip_msgs/PredictControl) for its
// control at ~bc_rate and stands still while it does not answer.
// Publishes cmd_vel at ~control_rate (always: in lockstep the simulator advances
// on it), ~plan (nav_msgs/Path), ~library (MarkerArray: the library coloured by the
// total and by each term, the directive's aim, phi and the learner's unfamiliarity),
// ~recovery (MarkerArray: recovery's blocked discs and attempt, when it acts),
// ~cost_to_go (nav_msgs/OccupancyGrid, when used) and ~status (hip_msgs/EpisodeStatus)
// at each replan. Serves move_base_msgs/MoveBaseAction at ~action_namespace (move_base,
// in the node's namespace): feedback with the base pose, SUCCEEDED, ABORTED with the
// failure's name, PREEMPTED on cancel or a newer goal. A goal that is not finite or
// cannot be transformed is refused (the status's goal_refused says why; an action goal
// is aborted) and the current goal goes on. Publishes /diagnostics (diagnostic_updater,
// every wall second): the goal, the learner (its latency, the image's age, the fallback),
// the cost grid's age and rate, the cmd_vel rate.
#include <actionlib/server/simple_action_server.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <hip_msgs/CollisionEvent.h>
#include <hip_msgs/CostGrid.h>
#include <hip_msgs/EpisodeStatus.h>
#include <hip_msgs/PredictControl.h>
#include <hip_msgs/ScoreTrajectories.h>
#include <hip_planner/PlannerConfig.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <utility>

#include "hip_costmap/cost_grid.hpp"
#include "hip_grid/rate_counter.hpp"
#include "hip_planner/conversions.hpp"
#include "hip_planner/navigator.hpp"
#include "hip_planner/navigator_params.hpp"
#include "hip_planner/node_params.hpp"

namespace {

using namespace hip_planner;
using Clock = std::chrono::steady_clock;
using MoveBaseServer = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;
using ReconfigureServer = dynamic_reconfigure::Server<hip_planner::PlannerConfig>;

// The core's codes are the messages' codes: a change to either fails the build.
using Status = hip_msgs::EpisodeStatus;
using Event = hip_msgs::CollisionEvent;
static_assert(static_cast<int>(EpisodeState::Idle) == Status::IDLE &&
              static_cast<int>(EpisodeState::Active) == Status::ACTIVE &&
              static_cast<int>(EpisodeState::Succeeded) == Status::SUCCEEDED &&
              static_cast<int>(EpisodeState::Failed) == Status::FAILED);
static_assert(static_cast<int>(Failure::None) == Status::NONE &&
              static_cast<int>(Failure::Stuck) == Status::STUCK &&
              static_cast<int>(Failure::Trapped) == Status::TRAPPED &&
              static_cast<int>(Failure::Capsized) == Status::CAPSIZED &&
              static_cast<int>(Failure::Contact) == Status::CONTACT &&
              static_cast<int>(Failure::Timeout) == Status::TIMEOUT &&
              static_cast<int>(Failure::Unreachable) == Status::UNREACHABLE &&
              static_cast<int>(Failure::NoProgress) == Status::NO_PROGRESS &&
              static_cast<int>(Failure::SimFault) == Status::SIM_FAULT &&
              kFailureCount == Status::SIM_FAULT + 1);
// A collision event's type is the failure it causes.
static_assert(int{Event::STUCK} == int{Status::STUCK} &&
              int{Event::TRAPPED} == int{Status::TRAPPED} &&
              int{Event::CAPSIZED} == int{Status::CAPSIZED} &&
              int{Event::CONTACT} == int{Status::CONTACT} &&
              int{Event::SIM_FAULT} == int{Status::SIM_FAULT});

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The node's own keys (node_params.hpp), each read once, its default the struct's.
NodeParams nodeParams(ros::NodeHandle& pnh) {
  NodeParams p;
  nodeParamTable().forEach(
      p, [&](const std::string& key, auto& value) { pnh.param(key, value, value); });
  return p;
}

// The Navigator's parameters from ~ (hip_planner.yaml, action_space.yaml, the launch
// file's); every other key under ~ that neither the table nor the node knows is
// reported (once, at start-up: `report_unknown`), since a misspelt key would otherwise
// silently keep its default.
NavigatorParams navigatorParams(ros::NodeHandle& pnh, const std::string& rate_param,
                                bool report_unknown) {
  std::map<std::string, ParamValue> values;
  const auto& names = navigatorParamNames();
  const std::vector<std::string> node_keys = nodeParamTable().names();
  for (const std::string& name : names) {
    XmlRpc::XmlRpcValue v;
    if (name == "method" || !pnh.getParam(name, v)) continue;
    if (!paramValue(v, values[name])) {
      throw std::invalid_argument("navigator parameter '" + name +
                                  "': expected a number or a list of numbers");
    }
  }
  std::vector<std::string> all;
  if (report_unknown) ros::param::getParamNames(all);
  const std::string prefix = pnh.getNamespace() + "/";
  for (const std::string& full : all) {
    if (full.rfind(prefix, 0) != 0) continue;
    const std::string key = full.substr(prefix.size());
    const std::string top = key.substr(0, key.find('/'));
    if (std::find(names.begin(), names.end(), top) == names.end() &&
        std::find(node_keys.begin(), node_keys.end(), top) == node_keys.end()) {
      ROS_WARN("hip_planner: unknown parameter '%s' (ignored)", full.c_str());
    }
  }
  // hold_frames count the world's frames: its rate comes from the simulator's
  // parameter that ~frame_rate_param names (waited for a few seconds: the nodes start
  // together), unless ~frame_rate_hz gives it.
  if (!values.count("frame_rate_hz") && !rate_param.empty()) {
    double rate = 0;
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(5.0);
    while (!ros::param::get(rate_param, rate) && ros::WallTime::now() < until && ros::ok()) {
      ros::WallDuration(0.05).sleep();
    }
    if (rate > 0) {
      values["frame_rate_hz"] = {rate};
    } else {
      ROS_WARN("hip_planner: no frame rate at %s after 5 s: hold_frames count 30 Hz frames",
               rate_param.c_str());
    }
  }
  return navigatorParamsFrom(values, pnh.param<std::string>("method", "hip"));
}

class HipPlannerNode {
 public:
  // tf without Nagle too (see the subscribers below).
  HipPlannerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : tf_listener_(tf_, nh, true, ros::TransportHints().tcpNoDelay()) {
    const NodeParams node = nodeParams(pnh);
    const NavigatorParams params = navigatorParams(pnh, node.frame_rate_param, true);
    method_ = params.method;
    navigator_ = std::make_unique<Navigator>(params, TrajectoryLibrary::load(node.library_file));
    odom_frame_ = node.odom_frame;
    map_frame_ = node.map_frame;
    learner_timeout_ = node.learner_timeout;
    learner_wall_timeout_ = node.learner_wall_timeout;
    marker_height_ = node.marker_height;
    scoring_ = nh.serviceClient<hip_msgs::ScoreTrajectories>(node.scoring_service, true);
    bc_ = nh.serviceClient<hip_msgs::PredictControl>(node.bc_service, true);

    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    path_pub_ = pnh.advertise<nav_msgs::Path>("plan", 1);
    library_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("library", 1);
    recovery_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("recovery", 1, true);
    // The geometric look past the horizon, for rviz (Costmap and HIP with a cost-to-go).
    cost_to_go_pub_ = pnh.advertise<nav_msgs::OccupancyGrid>("cost_to_go", 1);
    status_pub_ = pnh.advertise<hip_msgs::EpisodeStatus>("status", 1, true);
    // TCP_NODELAY: without it Nagle's algorithm held odometry back for up to a second in
    // lockstep (the pose froze while simulated time ran on and the robot crawled).
    const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
    odom_sub_ = nh.subscribe("odom", 10, &HipPlannerNode::onOdom, this, fast);
    cost_sub_ = nh.subscribe(node.cost_topic, 1, &HipPlannerNode::onCost, this, fast);
    goal_sub_ = nh.subscribe(node.goal_topic, 1, &HipPlannerNode::onGoal, this);
    // No execute thread: the goal and preempt callbacks run on the node's queue, beside
    // the control timer, so the navigator is only ever touched from one thread.
    action_ = std::make_unique<MoveBaseServer>(nh, node.action_namespace, false);
    action_->registerGoalCallback([this] { onActionGoal(); });
    action_->registerPreemptCallback([this] { onActionPreempt(); });
    action_->start();
    // rqt_reconfigure: starts from the parameter server's values (hip_planner.yaml).
    frame_rate_param_ = node.frame_rate_param;
    reconfigure_ = std::make_unique<ReconfigureServer>(reconfigure_mutex_, pnh);
    reconfigure_->setCallback([this, pnh](hip_planner::PlannerConfig& config,
                                          std::uint32_t) mutable { onReconfigure(pnh, config); });
    events_sub_ = nh.subscribe(node.events_topic, 10, &HipPlannerNode::onEvent, this, fast);
    if (method_ == Method::Oracle) {
      map_sub_ = nh.subscribe(node.global_map_topic, 1, &HipPlannerNode::onGlobalMap, this);
    }
    if (needsLearner(method_) || method_ == Method::Bc) {
      // The learner (torch) starts slower than the rest: hold the first cmd_vel (in
      // lockstep that holds simulated time) until its service is registered, for at
      // most learner_wait wall seconds. Asked of the master alone, so nothing blocks.
      waiting_for_learner_ = true;
      const std::string service = method_ == Method::Bc ? bc_.getService() : scoring_.getService();
      const double wait = node.learner_wait;
      const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(wait);
      ROS_INFO("hip_planner: waiting up to %.0f s for %s", wait, service.c_str());
      wait_timer_ = nh.createWallTimer(
          ros::WallDuration(0.2), [this, until, service](const ros::WallTimerEvent&) {
            const bool up = serviceRegistered(service);
            if (!up && ros::WallTime::now() < until) return;
            if (!up) ROS_WARN("hip_planner: %s is not up: starting without it", service.c_str());
            // A persistent client made before its service existed stays invalid: make
            // it now, so that the first replan already asks the learner.
            if (up) reconnectLearner();
            waiting_for_learner_ = false;
            wait_timer_.stop();
            cmd_pub_.publish(geometry_msgs::Twist());  // lets a lockstep simulator move again
          });
    }
    geofence_param_ = node.geofence_param.empty() ? "" : pnh.resolveName(node.geofence_param);
    control_period_ = 1.0 / node.control_rate;
    control_timer_ = nh.createTimer(ros::Duration(control_period_), &HipPlannerNode::control, this);
    // A lockstep simulator advances only on cmd_vel, and this node's control timer only
    // as simulated time advances: if the simulator ran its first frames before the timer
    // existed, its next tick lies beyond the time the simulator waits at. Whenever no
    // tick came for a wall second, a zero cmd_vel lets the simulator go on.
    last_tick_ = ros::WallTime::now();
    kick_timer_ = nh.createWallTimer(ros::WallDuration(0.5), [this](const ros::WallTimerEvent&) {
      if (waiting_for_learner_ || (ros::WallTime::now() - last_tick_).toSec() < 1.0) return;
      cmd_pub_.publish(geometry_msgs::Twist());
    });
    diagnostics_.setHardwareID("hip_planner");
    // Every task, whatever the method: rqt_reconfigure may switch it while it runs.
    diagnostics_.add("navigation", this, &HipPlannerNode::diagnoseNavigation);
    diagnostics_.add("learner", this, &HipPlannerNode::diagnoseLearner);
    diagnostics_.add("cost grid", this, &HipPlannerNode::diagnoseCostGrid);
    diagnostics_.add("control", this, &HipPlannerNode::diagnoseControl);
    // Wall time: in lockstep a stalled simulation must not silence its diagnostics.
    diagnostics_timer_ =
        nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) {
          diagnostics_.force_update();
          grids_since_ = commands_since_ = 0;
          rates_.restart(ros::WallTime::now().toSec());
        });
    if (pnh.hasParam("goal_x")) {
      // A goal from the launch file, in the odom frame.
      setGoal(Eigen::Vector2d(pnh.param("goal_x", 0.0), pnh.param("goal_y", 0.0)));
    }
    ROS_INFO("hip_planner: method %s (phi %.2f), library of %zu trajectories, H = %d",
             toString(method_), phiOf(method_, params.planner.phi), navigator_->library().size(),
             navigator_->library().horizon());
  }

 private:
  void onOdom(const nav_msgs::Odometry& msg) {
    pose_ = poseOf(msg);
    pose_stamp_ = msg.header.stamp;
    have_pose_ = true;
    if (deferred_ && pose_stamp_ >= deferred_->first) {
      const auto [stamp, dt] = *deferred_;
      deferred_.reset();
      tick(stamp, dt);
    }
  }

  void onCost(const hip_msgs::CostGrid& msg) {
    if (msg.header.frame_id != odom_frame_) {
      ROS_WARN_THROTTLE(10.0, "hip_planner: cost grid in %s, expected %s",
                        msg.header.frame_id.c_str(), odom_frame_.c_str());
    }
    try {
      auto lethal = lethalCellsOf(msg);  // both or neither
      cost_ = hip_costmap::costGridOf(msg);
      lethal_ = std::move(lethal);
    } catch (const MalformedGrid& e) {
      ROS_ERROR_THROTTLE(10.0, "hip_planner: cost grid refused: %s", e.what());
      return;
    }
    cost_received_ = ros::Time::now();
    ++grids_since_;
  }

  void onGlobalMap(const nav_msgs::OccupancyGrid& msg) {
    if (msg.header.frame_id != map_frame_) {
      ROS_WARN("hip_planner: global map in %s, expected %s: ignored", msg.header.frame_id.c_str(),
               map_frame_.c_str());
      return;
    }
    OccupancyGrid grid;
    try {
      grid = occupancyGridOf(msg);
    } catch (const MalformedGrid& e) {
      ROS_ERROR("hip_planner: global map refused: %s", e.what());
      return;
    }
    try {
      navigator_->setGlobalMap(grid);
    } catch (const std::invalid_argument& e) {
      ROS_ERROR("hip_planner: global map refused: %s", e.what());
      return;
    }
    ROS_INFO("hip_planner: global map %dx%d at %.2f m, obstacles grown by %.2f m", grid.width,
             grid.height, grid.resolution, navigator_->params().oracle_inflation);
  }

  using Diagnostic = diagnostic_updater::DiagnosticStatusWrapper;
  using Level = diagnostic_msgs::DiagnosticStatus;

  double perWallSecond(unsigned count) const {
    return rates_.perSecond(count, ros::WallTime::now().toSec());
  }

  void diagnoseNavigation(Diagnostic& d) {
    const NavigatorStatus& s = navigator_->status();
    if (!s.goal_refused.empty()) {
      d.summaryf(Level::WARN, "goal refused: %s", s.goal_refused.c_str());
    } else if (s.state == EpisodeState::Failed) {
      d.summaryf(Level::WARN, "goal failed (%s): %s", toString(s.failure), s.message.c_str());
    } else {
      d.summaryf(Level::OK, "%s", toString(s.state));
    }
    d.add("method", toString(method_));
    d.add("phi", s.phi);
    d.add("replans", s.replans);
    d.add("recoveries", s.recoveries);
    d.add("recovering", s.recovering);
    d.add("distance to goal (m)", s.distance_to_goal);
    d.add("message", s.message);
  }

  void diagnoseLearner(Diagnostic& d) {
    const NavigatorStatus& s = navigator_->status();
    if (!needsLearner(method_)) {
      d.summaryf(Level::OK, "not used by the method %s", toString(method_));
    } else if (waiting_for_learner_) {
      d.summary(Level::WARN, "waiting for the scoring service");
    } else if (!s.learner_available) {
      d.summaryf(Level::WARN, "costmap only: the learner is away (%s)", s.message.c_str());
    } else if (s.image_age > 1.0) {
      d.summaryf(Level::WARN, "the scored camera image is %.1f s old", s.image_age);
    } else {
      d.summary(Level::OK, "answering");
    }
    d.add("learner_call_ms", s.learner_call_ms);
    d.add("image age (s)", s.image_age);
    d.add("unfamiliarity", s.unfamiliarity);
    d.add("service", scoring_.getService());
  }

  void diagnoseCostGrid(Diagnostic& d) {
    const double age = cost_ ? (ros::Time::now() - cost_received_).toSec() : INFINITY;
    if (!scoresLibrary(method_) || method_ == Method::Learner) {
      d.summaryf(Level::OK, "not read by the method %s", toString(method_));
    } else if (!cost_) {
      d.summary(Level::ERROR, "no cost grid yet");
    } else if (!(age <= navigator_->params().costmap_timeout)) {
      d.summaryf(Level::WARN, "cost grid stale: %.1f s old", age);
    } else {
      d.summary(Level::OK, "fresh");
    }
    d.add("age (s, ROS clock)", age);
    d.add("grids per wall second", perWallSecond(grids_since_));
  }

  void diagnoseControl(Diagnostic& d) {
    const double rate = perWallSecond(commands_since_);
    // In lockstep cmd_vel comes as fast as the simulation runs; it stops only when stuck.
    if (commands_since_ == 0) {
      d.summary(Level::ERROR, "no cmd_vel in the last second");
    } else {
      d.summary(Level::OK, "cmd_vel flowing");
    }
    d.add("cmd_vel per wall second", rate);
    d.add("plan_cycle_ms", navigator_->status().plan_cycle_ms);
  }

  // A change from rqt_reconfigure: applied when the navigator takes it (validated as the
  // YAML is), else logged and the config reverted to what is in use.
  void onReconfigure(ros::NodeHandle& pnh, hip_planner::PlannerConfig& config) {
    if (!reconfigured_) {  // the server's first call: the values it starts from
      reconfigured_ = true;
      applied_ = config;
      return;
    }
    config.__toServer__(pnh);  // the navigator's parameters are read from the server
    try {
      const NavigatorParams params = navigatorParams(pnh, frame_rate_param_, false);
      navigator_->reconfigure(params);
      method_ = params.method;
      applied_ = config;
      ROS_INFO("hip_planner: reconfigured: method %s, phi %.2f", toString(method_),
               phiOf(method_, params.planner.phi));
    } catch (const std::exception& e) {
      ROS_ERROR("hip_planner: reconfiguration refused: %s", e.what());
      config = applied_;
      config.__toServer__(pnh);
    }
    publishStatus();
  }

  // The goal in the odom frame, or nothing: then the refusal is in the status (the
  // current goal goes on) and `why` says it.
  std::optional<Eigen::Vector2d> goalInOdom(const geometry_msgs::PoseStamped& msg,
                                            std::string& why) {
    std::optional<std::string> refusal = goalRefusal(msg);
    geometry_msgs::PoseStamped goal;
    if (!refusal) {
      // At the latest transform, without waiting, as move_base does: a goal is a place,
      // and a wait on the ROS clock would never end in lockstep (the simulator waits
      // for this node's cmd_vel), freezing the node on a frame nobody publishes.
      geometry_msgs::PoseStamped latest = msg;
      latest.header.stamp = ros::Time(0);
      try {
        goal = tf_.transform(latest, odom_frame_);
      } catch (const tf2::TransformException& e) {
        refusal =
            "no transform from " + msg.header.frame_id + " to " + odom_frame_ + ": " + e.what();
      }
    }
    if (!refusal) return Eigen::Vector2d(goal.pose.position.x, goal.pose.position.y);
    why = *refusal;
    ROS_WARN("hip_planner: goal refused: %s", why.c_str());
    navigator_->refuseGoal(why);
    publishStatus();
    return std::nullopt;
  }

  void onGoal(const geometry_msgs::PoseStamped& msg) {
    std::string why;
    const std::optional<Eigen::Vector2d> goal = goalInOdom(msg, why);
    if (!goal) return;
    if (action_->isActive()) {
      action_->setPreempted(move_base_msgs::MoveBaseResult(),
                            "preempted by a goal on the goal topic");
    }
    action_goal_ = false;
    setGoal(*goal);
  }

  void onActionGoal() {
    // Accepting preempts the action goal before it (SimpleActionServer's rule).
    const bool served_action = action_goal_;
    const auto msg = action_->acceptNewGoal();
    action_goal_ = false;
    std::string why;
    const std::optional<Eigen::Vector2d> goal = goalInOdom(msg->target_pose, why);
    if (!goal) {
      action_->setAborted(move_base_msgs::MoveBaseResult(), "goal refused: " + why);
      // The goal driven to was the action's, preempted now: nobody holds it any more.
      if (served_action) navigator_->cancel("goal preempted by an action goal that was refused");
      publishStatus();
      return;
    }
    action_goal_ = true;
    setGoal(*goal);
    if (action_->isPreemptRequested()) onActionPreempt();  // cancelled as it came
  }

  void onActionPreempt() {
    if (!action_->isActive()) return;
    if (action_goal_) navigator_->cancel("goal cancelled by its action client");
    action_goal_ = false;
    action_->setPreempted(move_base_msgs::MoveBaseResult(), "cancelled");
    publishStatus();
  }

  // The action's end or feedback, after every navigator update.
  void updateAction(const ros::Time& now) {
    if (!action_goal_ || !action_->isActive()) return;
    const NavigatorStatus& s = navigator_->status();
    if (s.state == EpisodeState::Active) {
      move_base_msgs::MoveBaseFeedback feedback;
      feedback.base_position = poseStampedOf(pose_, now, odom_frame_);
      action_->publishFeedback(feedback);
      return;
    }
    action_goal_ = false;
    if (s.state == EpisodeState::Succeeded) {
      action_->setSucceeded(move_base_msgs::MoveBaseResult(), "goal reached");
    } else {
      action_->setAborted(move_base_msgs::MoveBaseResult(),
                          std::string(toString(s.failure)) + ": " + s.message);
    }
  }

  // [x_min, x_max, y_min, y_max] in the map frame from the parameter `geofence_param_`
  // names (read at each goal: the simulator sets its own when it starts).
  std::optional<hip_planner::Geofence> readGeofence() const {
    XmlRpc::XmlRpcValue v;
    if (geofence_param_.empty() || !ros::param::get(geofence_param_, v)) return std::nullopt;
    const std::optional<Geofence> fence = geofenceOf(v);
    if (!fence) {
      ROS_WARN_THROTTLE(10.0,
                        "hip_planner: %s is not [x_min, x_max, y_min, y_max]: no geofence check",
                        geofence_param_.c_str());
    }
    return fence;
  }

  void setGoal(const Eigen::Vector2d& goal) {
    navigator_->setGeofence(readGeofence());
    goal_time_ = ros::Time::now();
    navigator_->setGoal(goal, goal_time_.toSec());
    ROS_INFO("hip_planner: goal (%.2f, %.2f) in %s", goal.x(), goal.y(), odom_frame_.c_str());
  }

  void onEvent(const hip_msgs::CollisionEvent& msg) {
    if (!navigator_->active() || msg.type == hip_msgs::CollisionEvent::CONTACT) return;
    // An event about the robot before this goal (still queued) is not this goal's failure.
    if (msg.header.stamp < goal_time_) return;
    navigator_->fail(static_cast<Failure>(msg.type),
                     msg.type == Event::SIM_FAULT ? "simulator fault: " + msg.object_label
                                                  : std::string("collision heuristic fired"));
    reportEnd();
  }

  void reportEnd() {
    updateAction(ros::Time::now());
    const NavigatorStatus& s = navigator_->status();
    ROS_INFO("hip_planner: %s (%s) after %.1f s, %u replans, %.1f m driven",
             s.state == EpisodeState::Succeeded ? "goal reached" : "failed", s.message.c_str(),
             s.elapsed, s.replans, s.path_length);
    publishStatus();
  }

  void reconnectLearner() {
    ros::NodeHandle nh;
    scoring_ = nh.serviceClient<hip_msgs::ScoreTrajectories>(scoring_.getService(), true);
    bc_ = nh.serviceClient<hip_msgs::PredictControl>(bc_.getService(), true);
  }

  // A service call within learner_timeout on a thread of its own, or nothing and why.
  template <typename Srv>
  std::optional<std::string> callWithin(ros::ServiceClient& client,
                                        const std::shared_ptr<Srv>& call, const char* what) {
    // A call that timed out may still hang (a suspended node): never start another
    // beside it, and never replace its future before it is ready, since a std::async
    // future's destructor waits for the call (that froze cmd_vel for seconds). Checked
    // first: nothing below may touch a hung node.
    if (pending_.valid()) {
      if (pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
        return std::string(what) + " has not answered a call of " +
               std::to_string(msSince(pending_since_) / 1000.0) + " s ago";
      }
      pending_ = std::future<bool>();  // ready: dropping it does not wait
    }
    // Whether the service is there, asked of the master alone. ServiceClient::exists()
    // opens a connection to the service's node: a suspended rospy node never accepts
    // it, and once its listen backlog (5) was full each such connect blocked for
    // seconds, freezing cmd_vel for as long as the learner hung (19 s of a 25 s hang).
    if (!client.isValid() || !serviceRegistered(client.getService())) {
      client = ros::NodeHandle().serviceClient<Srv>(client.getService(), true);
      return std::string(what) + " " + client.getService() + " is not available";
    }
    ros::ServiceClient copy = client;
    auto answer =
        std::async(std::launch::async, [copy, call]() mutable { return copy.call(*call); });
    // learner_timeout is on the ROS clock: in lockstep simulated time stands still while
    // the planner waits (the learner's time is free, as the paper's planner assumes), so
    // only learner_wall_timeout ends the wait there, for a learner that hangs.
    const ros::Time ros_start = ros::Time::now();
    const Clock::time_point wall_start = Clock::now();
    while (answer.wait_for(std::chrono::milliseconds(2)) != std::future_status::ready) {
      const bool late = (ros::Time::now() - ros_start).toSec() >= learner_timeout_;
      const bool hung = msSince(wall_start) >= 1000.0 * learner_wall_timeout_;
      if (late || hung) {
        pending_ = std::move(answer);  // let it finish in the background
        pending_since_ = Clock::now();
        return std::string(what) + " took longer than " +
               std::to_string(late ? learner_timeout_ : learner_wall_timeout_) +
               (late ? " s" : " s of wall time");
      }
    }
    if (!answer.get()) return std::string(what) + " call failed";
    if (!call->response.success) return std::string(what) + " refused: " + call->response.message;
    return std::nullopt;
  }

  LearnerScores score(const TrajectoryLibrary& library) {
    auto call = std::make_shared<hip_msgs::ScoreTrajectories>();
    call->request = scoreRequest(library, ros::Time::now());
    LearnerScores out;
    const Clock::time_point start = Clock::now();
    const std::optional<std::string> why = callWithin(scoring_, call, "scoring service");
    out.call_ms = msSince(start);
    if (why) {
      out.why = *why;
      ROS_WARN_THROTTLE(5.0, "hip_planner: costmap only: %s", why->c_str());
      return out;
    }
    LearnerScores scores = scoresOf(call->response);
    scores.call_ms = out.call_ms;
    return scores;
  }

  LearnerControl control(const Eigen::Vector2d& goal_in_robot) {
    auto call = std::make_shared<hip_msgs::PredictControl>();
    call->request = controlRequest(goal_in_robot, ros::Time::now());
    LearnerControl out;
    const Clock::time_point start = Clock::now();
    const std::optional<std::string> why = callWithin(bc_, call, "control service");
    out.call_ms = msSince(start);
    if (why) {
      out.why = *why;
      ROS_WARN_THROTTLE(5.0, "hip_planner: BC stands still: %s", why->c_str());
      return out;
    }
    out.command = commandOf(call->response);
    return out;
  }

  std::optional<Eigen::Isometry2d> mapFromOdom() {
    try {
      return planarOf(tf_.lookupTransform(map_frame_, odom_frame_, ros::Time(0)).transform);
    } catch (const tf2::TransformException&) {
      return std::nullopt;
    }
  }

  static bool serviceRegistered(const std::string& name) {
    XmlRpc::XmlRpcValue request, response, payload;
    request[0] = ros::this_node::getName();
    request[1] = name;
    return ros::master::execute("lookupService", request, response, payload, false);
  }

  void control(const ros::TimerEvent& event) {
    last_tick_ = ros::WallTime::now();
    if (waiting_for_learner_) return;  // see the constructor
    // No cmd_vel before the first odometry: in lockstep each one would run the simulated
    // clock on while the robot stands, by as much as this node's connection took (a
    // start-up offset that shifted borderline episodes under load). The kick timer
    // releases a simulator that waits.
    if (!have_pose_) return;
    const ros::Time now = ros::Time::now();
    const double dt =
        event.last_real.isZero() ? 0.1 : (event.current_real - event.last_real).toSec();
    // Simulated time: the simulator sends a frame's clock before its odometry, and which
    // of the two reaches this node first is up to the scheduler. Waiting for the odometry
    // of this tick's frame makes a lockstep run decide on the same pose every time (and
    // as the in-process harness does). Odometry up to 1.5 control periods old is waited
    // for: a lockstep step runs 3 frames, and the clock of its last can come before the
    // odometry of its first, the latest odometry then being exactly one period old (a
    // strict "< one period" let such ticks go on with that stale pose, a race that
    // changed borderline episodes). Older (or unstamped) odometry is late for some other
    // reason, and the tick goes on with it.
    const ros::Duration lag = now - pose_stamp_;
    if (ros::Time::isSimTime() && have_pose_ && lag > ros::Duration(0) &&
        lag <= ros::Duration(1.5 * control_period_)) {
      deferred_ = std::make_pair(now, dt);
      return;
    }
    tick(now, dt);
  }

  // One control step at `now`: the navigator's update and cmd_vel.
  void tick(const ros::Time& now, double dt) {
    Command c;  // zero unless driving
    if (have_pose_ && navigator_->active()) {
      Perception perception;
      perception.costmap = [this](const std::vector<Eigen::Vector2d>& p, std::vector<float>& out) {
        if (cost_) {
          cost_->costs(p, out);
        } else {
          out.assign(p.size(), 0.f);  // no cost grid yet: nothing known
        }
      };
      perception.lethal = lethal_;
      if (cost_) perception.lethal_cost = cost_->max_cost;
      perception.costmap_age = cost_ ? (now - cost_received_).toSec() : INFINITY;
      if (!(perception.costmap_age <= navigator_->params().costmap_timeout) &&
          method_ != Method::Learner && scoresLibrary(method_)) {
        ROS_WARN_THROTTLE(5.0, "hip_planner: %s", cost_ ? "cost grid stale" : "no cost grid yet");
      }
      perception.score = [this](const TrajectoryLibrary& l) { return score(l); };
      perception.control = [this](const Eigen::Vector2d& g) { return control(g); };
      if (navigator_->needsMapFromOdom()) perception.map_from_odom = mapFromOdom();
      c = navigator_->update(now.toSec(), pose_, dt > 0 ? dt : 0.1, perception);
      const NavigatorStatus& s = navigator_->status();
      if (s.recovering != was_recovering_ || s.recoveries != published_recoveries_) {
        // An attempt began or ended: rviz and the status say so at once.
        was_recovering_ = s.recovering;
        published_recoveries_ = s.recoveries;
        recovery_pub_.publish(
            recoveryMarkers(*navigator_, pose_, marker_height_, now, odom_frame_));
        if (navigator_->active() && !navigator_->replanned()) publishStatus();
      }
      if (navigator_->replanned()) {
        if (method_ != Method::Random && method_ != Method::Bc) publishPlan(now);
        if (scoresLibrary(method_)) publishLibrary(now);
        if (navigator_->active()) publishStatus();
      }
      if (navigator_->active()) {
        updateAction(now);
      } else {
        reportEnd();
      }
    }
    geometry_msgs::Twist cmd;
    cmd.linear.x = c.v;
    cmd.angular.z = c.w;
    cmd_pub_.publish(cmd);
    ++commands_since_;
  }

  void publishPlan(const ros::Time& now) {
    path_pub_.publish(pathOf(navigator_->plan(), now, odom_frame_));
  }

  void publishLibrary(const ros::Time& now) {
    if (navigator_->lastCostToGo() && cost_to_go_pub_.getNumSubscribers()) {
      cost_to_go_pub_.publish(costToGoGrid(*navigator_->lastCostToGo(), now, odom_frame_));
    }
    if (library_pub_.getNumSubscribers() == 0 || navigator_->lastPlan().costs.empty()) return;
    library_pub_.publish(libraryMarkers(navigator_->library(), navigator_->lastPlan(), pose_,
                                        marker_height_, now, odom_frame_));
  }

  void publishStatus() {
    status_pub_.publish(statusOf(*navigator_, method_, pose_, ros::Time::now(), odom_frame_));
  }

  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  Method method_ = Method::Hip;
  std::unique_ptr<Navigator> navigator_;
  std::unique_ptr<MoveBaseServer> action_;
  std::unique_ptr<ReconfigureServer> reconfigure_;
  boost::recursive_mutex reconfigure_mutex_;
  hip_planner::PlannerConfig applied_;  // the runtime parameters in use
  bool reconfigured_ = false;
  std::string frame_rate_param_;
  bool action_goal_ = false;  // the navigator's goal is the action server's active goal
  std::optional<hip_costmap::CostGrid> cost_;
  std::shared_ptr<const OccupancyGrid> lethal_;  // cost_'s cells the robot cannot enter
  ros::Time cost_received_;     // ROS clock: in lockstep a stalled simulation ages nothing
  ros::Time goal_time_;         // when the current goal came: older collision events are not its
  std::string geofence_param_;  // names the geofence list (see readGeofence)
  ros::ServiceClient scoring_, bc_;
  std::future<bool> pending_;  // a call that timed out, until it ends
  Clock::time_point pending_since_;
  ros::Publisher cmd_pub_, path_pub_, library_pub_, status_pub_, cost_to_go_pub_, recovery_pub_;
  bool was_recovering_ = false;
  std::uint32_t published_recoveries_ = 0;
  ros::Subscriber odom_sub_, cost_sub_, goal_sub_, events_sub_, map_sub_;
  ros::Timer control_timer_;
  ros::WallTimer wait_timer_, kick_timer_, diagnostics_timer_;
  diagnostic_updater::Updater diagnostics_;
  unsigned grids_since_ = 0, commands_since_ = 0;  // since counted_since_ (the last report)
  hip_grid::RateCounter rates_{ros::WallTime::now().toSec()};  // since the last report
  ros::WallTime last_tick_;
  ros::Time pose_stamp_;
  std::optional<std::pair<ros::Time, double>> deferred_;  // a tick waiting for its odometry
  bool waiting_for_learner_ = false, have_pose_ = false;
  std::string odom_frame_, map_frame_;
  double learner_timeout_ = 0, learner_wall_timeout_ = 0, marker_height_ = 0,
         control_period_ = 0;  // from NodeParams
  Pose2D pose_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "hip_planner");
  ros::NodeHandle nh, pnh("~");
  try {
    HipPlannerNode node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("hip_planner: %s", e.what());
    return 1;
  }
  return 0;
}
