// hip_planner_node: drives the robot to goals with the method of ~method, running
// the core's planner and PID tracker. Message conversion, service calls and timing.
//
// Subscribes odom, ~cost_topic (hip_msgs/CostGrid), /move_base_simple/goal
// (geometry_msgs/PoseStamped, any frame tf knows), ~events_topic
// (hip_msgs/CollisionEvent) and, for the Oracle, ~global_map_topic
// (nav_msgs/OccupancyGrid in ~map_frame, with tf map -> odom). Calls the scoring
// service (~scoring_service) with a timeout; while the learner is down or too slow,
// HIP and Learner plan on the costmap alone (status learner_available false) and
// resume when it answers. BC asks ~bc_service (hip_msgs/PredictControl) for its
// control at ~bc_rate and stands still while it does not answer.
// Publishes cmd_vel at ~control_rate (always: in lockstep the simulator advances
// on it), ~plan (nav_msgs/Path), ~library (MarkerArray coloured by total cost) and
// ~status (hip_msgs/EpisodeStatus) at each replan.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <hip_msgs/CollisionEvent.h>
#include <hip_msgs/CostGrid.h>
#include <hip_msgs/EpisodeStatus.h>
#include <hip_msgs/PredictControl.h>
#include <hip_msgs/ScoreTrajectories.h>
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
#include <chrono>
#include <cmath>
#include <future>
#include <memory>
#include <optional>

#include "hip_costmap/cost_grid.hpp"
#include "hip_planner/global_planner.hpp"
#include "hip_planner/hybrid_planner.hpp"
#include "hip_planner/methods.hpp"
#include "hip_planner/pid_tracker.hpp"
#include "hip_planner/trajectory_library.hpp"

namespace {

using namespace hip_planner;

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
}

// Blue (cheap) to red (costly), for the library's markers.
std_msgs::ColorRGBA costColor(double t) {
  std_msgs::ColorRGBA c;
  t = std::clamp(t, 0.0, 1.0);
  c.r = static_cast<float>(t);
  c.g = static_cast<float>(0.2 * (1 - t));
  c.b = static_cast<float>(1 - t);
  c.a = 0.6f;
  return c;
}

class HipPlannerNode {
 public:
  HipPlannerNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : tf_listener_(tf_) {
    method_ = parseMethod(pnh.param<std::string>("method", "hip"));
    HybridPlannerParams hp;
    hp.phi = pnh.param("phi", 0.75);
    hp.directive.width = pnh.param("directive_width", hp.directive.width);
    hp.directive.offset = pnh.param("directive_offset", hp.directive.offset);
    hp.directive.length = pnh.param("directive_length", hp.directive.length);
    hp.directive.delta = pnh.param("directive_delta", hp.directive.delta);
    hp.directive.near_goal_length =
        pnh.param("directive_near_goal_length", hp.directive.near_goal_length);
    hp.directive.distance_weight =
        pnh.param("directive_distance_weight", hp.directive.distance_weight);
    hp.phi = phiOf(method_, hp.phi);
    phi_ = hp.phi;
    planner_ = std::make_unique<HybridPlanner>(hp);
    PidParams pid;
    pid.lookahead = pnh.param("pid_lookahead", pid.lookahead);
    pid.kp_speed = pnh.param("pid_kp_speed", pid.kp_speed);
    pid.kp_yaw = pnh.param("pid_kp_yaw", pid.kp_yaw);
    pid.kd_yaw = pnh.param("pid_kd_yaw", pid.kd_yaw);
    tracker_ = std::make_unique<PidTracker>(pid);
    library_ = std::make_unique<TrajectoryLibrary>(
        TrajectoryLibrary::load(pnh.param<std::string>("library_file", "")));
    odom_frame_ = pnh.param<std::string>("odom_frame", "odom");
    goal_radius_ = pnh.param("goal_radius", 1.0);
    time_limit_ = pnh.param("time_limit", 120.0);
    replan_period_ = 1.0 / pnh.param("replan_rate", 1.0);
    learner_timeout_ = pnh.param("learner_timeout", 0.5);
    std::vector<double> speeds{0.25, 0.5, 0.75, 1.0}, yaw_rates{-1.5, -0.75, 0.0, 0.75, 1.5};
    pnh.getParam("speeds", speeds);
    pnh.getParam("yaw_rates", yaw_rates);
    std::vector<int> hold{15, 60};
    pnh.getParam("hold_frames", hold);
    random_ = std::make_unique<RandomDriver>(speeds, yaw_rates, hold.at(0) / 30.0,
                                             hold.at(1) / 30.0, pnh.param("seed", 0));
    scoring_ = nh.serviceClient<hip_msgs::ScoreTrajectories>(
        pnh.param<std::string>("scoring_service", "/hip_scoring/score_trajectories"), true);
    bc_ = nh.serviceClient<hip_msgs::PredictControl>(
        pnh.param<std::string>("bc_service", "/hip_control/predict_control"), true);
    if (method_ == Method::Bc) replan_period_ = 1.0 / pnh.param("bc_rate", 5.0);
    map_frame_ = pnh.param<std::string>("map_frame", "map");
    oracle_inflation_ = pnh.param("oracle_inflation", 0.6);
    oracle_speed_ = pnh.param("oracle_speed", 1.0);
    marker_height_ = pnh.param("marker_height", 1.2);

    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    path_pub_ = pnh.advertise<nav_msgs::Path>("plan", 1);
    library_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("library", 1);
    status_pub_ = pnh.advertise<hip_msgs::EpisodeStatus>("status", 1, true);
    odom_sub_ = nh.subscribe("odom", 10, &HipPlannerNode::onOdom, this);
    cost_sub_ = nh.subscribe(pnh.param<std::string>("cost_topic", "/hip_costmap/cost"), 1,
                             &HipPlannerNode::onCost, this);
    goal_sub_ = nh.subscribe("/move_base_simple/goal", 1, &HipPlannerNode::onGoal, this);
    events_sub_ =
        nh.subscribe(pnh.param<std::string>("events_topic", "/husky_sim/collision_events"), 10,
                     &HipPlannerNode::onEvent, this);
    if (method_ == Method::Oracle) {
      map_sub_ = nh.subscribe(pnh.param<std::string>("global_map_topic", "/husky_sim/global_map"),
                              1, &HipPlannerNode::onGlobalMap, this);
    }
    if (needsLearner(method_) || method_ == Method::Bc) {
      // The learner (torch) starts slower than the rest: hold the first cmd_vel (in
      // lockstep that holds simulated time) until its service is registered, for at
      // most learner_wait wall seconds. Asked of the master alone, so nothing blocks.
      waiting_for_learner_ = true;
      const std::string service = method_ == Method::Bc ? bc_.getService() : scoring_.getService();
      const double wait = pnh.param("learner_wait", 60.0);
      const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(wait);
      ROS_INFO("hip_planner: waiting up to %.0f s for %s", wait, service.c_str());
      wait_timer_ = nh.createWallTimer(
          ros::WallDuration(0.2), [this, until, service](const ros::WallTimerEvent&) {
            const bool up = serviceRegistered(service);
            if (!up && ros::WallTime::now() < until) return;
            if (!up) ROS_WARN("hip_planner: %s is not up: starting without it", service.c_str());
            waiting_for_learner_ = false;
            wait_timer_.stop();
            cmd_pub_.publish(geometry_msgs::Twist());  // lets a lockstep simulator move again
          });
    }
    control_timer_ = nh.createTimer(ros::Duration(1.0 / pnh.param("control_rate", 10.0)),
                                    &HipPlannerNode::control, this);
    if (pnh.hasParam("goal_x")) {
      // A goal from the launch file, in the odom frame.
      setGoal(Eigen::Vector2d(pnh.param("goal_x", 0.0), pnh.param("goal_y", 0.0)));
    }
    ROS_INFO("hip_planner: method %s (phi %.2f), library of %zu trajectories, H = %d",
             toString(method_), hp.phi, library_->size(), library_->horizon());
  }

 private:
  void onOdom(const nav_msgs::Odometry& msg) {
    pose_ = Pose2D{msg.pose.pose.position.x, msg.pose.pose.position.y,
                   yawOf(msg.pose.pose.orientation)};
    have_pose_ = true;
    if (active_ && have_last_) path_length_ += std::hypot(pose_.x - last_.x, pose_.y - last_.y);
    last_ = pose_;
    have_last_ = true;
  }

  void onCost(const hip_msgs::CostGrid& msg) {
    if (msg.header.frame_id != odom_frame_) {
      ROS_WARN_THROTTLE(10.0, "hip_planner: cost grid in %s, expected %s",
                        msg.header.frame_id.c_str(), odom_frame_.c_str());
    }
    hip_costmap::CostGrid grid;
    grid.origin = Eigen::Vector2d(msg.info.origin.position.x, msg.info.origin.position.y);
    grid.resolution = msg.info.resolution;
    grid.width = msg.info.width;
    grid.height = msg.info.height;
    grid.data = msg.data;
    grid.max_cost = msg.max_cost;
    grid.outside_cost = msg.unknown_cost;
    cost_ = std::move(grid);
  }

  void onGlobalMap(const nav_msgs::OccupancyGrid& msg) {
    if (msg.header.frame_id != map_frame_) {
      ROS_WARN("hip_planner: global map in %s, expected %s: ignored", msg.header.frame_id.c_str(),
               map_frame_.c_str());
      return;
    }
    OccupancyGrid grid;
    grid.origin = Eigen::Vector2d(msg.info.origin.position.x, msg.info.origin.position.y);
    grid.resolution = msg.info.resolution;
    grid.width = static_cast<int>(msg.info.width);
    grid.height = static_cast<int>(msg.info.height);
    grid.blocked.resize(msg.data.size());
    for (std::size_t k = 0; k < msg.data.size(); ++k) grid.blocked[k] = msg.data[k] >= 50;
    global_map_ = inflateObstacles(grid, oracle_inflation_);
    ROS_INFO("hip_planner: global map %dx%d at %.2f m, obstacles grown by %.2f m", grid.width,
             grid.height, grid.resolution, oracle_inflation_);
  }

  // The Oracle's plan: A* on the global map from the robot to the goal (both taken
  // into the map frame), shortcut, back in odom, as a timed plan. Empty when the
  // goal cannot be reached; the robot's position when the map or tf is missing.
  std::optional<Trajectory> oraclePlan() {
    const Trajectory stay = polylinePlan(pose_, {}, 0.0, library_->horizon(), (*library_)[0].dt);
    if (!global_map_) {
      oracle_message_ = "no global map yet";
      return stay;
    }
    Eigen::Isometry2d map_from_odom = Eigen::Isometry2d::Identity();
    try {
      const geometry_msgs::TransformStamped t =
          tf_.lookupTransform(map_frame_, odom_frame_, ros::Time(0));
      map_from_odom.translation() << t.transform.translation.x, t.transform.translation.y;
      map_from_odom.linear() = Eigen::Rotation2Dd(yawOf(t.transform.rotation)).toRotationMatrix();
    } catch (const tf2::TransformException& e) {
      oracle_message_ = std::string("no transform ") + map_frame_ + " -> " + odom_frame_;
      return stay;
    }
    oracle_message_.clear();
    const Eigen::Vector2d start = map_from_odom * Eigen::Vector2d(pose_.x, pose_.y);
    std::vector<Eigen::Vector2d> path =
        shortcutPath(*global_map_, planPath(*global_map_, start, map_from_odom * goal_));
    if (path.empty()) return std::nullopt;
    for (Eigen::Vector2d& p : path) p = map_from_odom.inverse() * p;
    return polylinePlan(pose_, path, oracle_speed_, library_->horizon(), (*library_)[0].dt);
  }

  // The BC model's control for the goal, within the timeout, or nothing.
  std::optional<Command> bcControl() {
    if (!bc_.isValid() || !bc_.exists()) {
      bc_ = ros::NodeHandle().serviceClient<hip_msgs::PredictControl>(bc_.getService(), true);
      learner_message_ = "control service " + bc_.getService() + " is not available";
      return std::nullopt;
    }
    auto call = std::make_shared<hip_msgs::PredictControl>();
    call->request.header.stamp = ros::Time::now();
    call->request.header.frame_id = "base_link";
    const Eigen::Vector2d d = goal_ - Eigen::Vector2d(pose_.x, pose_.y);
    const double c = std::cos(pose_.yaw), s = std::sin(pose_.yaw);
    call->request.goal_x = c * d.x() + s * d.y();
    call->request.goal_y = -s * d.x() + c * d.y();
    ros::ServiceClient client = bc_;
    auto answer =
        std::async(std::launch::async, [client, call]() mutable { return client.call(*call); });
    if (answer.wait_for(std::chrono::duration<double>(learner_timeout_)) !=
        std::future_status::ready) {
      learner_message_ =
          "control service took longer than " + std::to_string(learner_timeout_) + " s";
      pending_ = std::move(answer);
      return std::nullopt;
    }
    if (!answer.get() || !call->response.success) {
      learner_message_ = "control service refused: " + call->response.message;
      return std::nullopt;
    }
    learner_message_.clear();
    return Command{call->response.linear, call->response.angular};
  }

  void onGoal(const geometry_msgs::PoseStamped& msg) {
    geometry_msgs::PoseStamped goal;
    try {
      goal = tf_.transform(msg, odom_frame_, ros::Duration(0.5));
    } catch (const tf2::TransformException& e) {
      ROS_WARN("hip_planner: goal refused, no transform to %s: %s", odom_frame_.c_str(), e.what());
      return;
    }
    setGoal(Eigen::Vector2d(goal.pose.position.x, goal.pose.position.y));
  }

  void setGoal(const Eigen::Vector2d& goal) {
    goal_ = goal;
    active_ = true;
    state_ = hip_msgs::EpisodeStatus::ACTIVE;
    failure_ = hip_msgs::EpisodeStatus::NONE;
    goal_time_ = ros::Time::now();
    last_plan_ = ros::Time(0);
    replans_ = 0;
    path_length_ = 0;
    message_.clear();
    ROS_INFO("hip_planner: goal (%.2f, %.2f) in %s", goal.x(), goal.y(), odom_frame_.c_str());
  }

  void onEvent(const hip_msgs::CollisionEvent& msg) {
    if (!active_ || msg.type == hip_msgs::CollisionEvent::CONTACT) return;
    finish(hip_msgs::EpisodeStatus::FAILED, msg.type, "collision heuristic fired");
  }

  void finish(std::uint8_t state, std::uint8_t failure, const std::string& why) {
    active_ = false;
    state_ = state;
    failure_ = failure;
    message_ = why;
    tracker_->stop();
    ROS_INFO("hip_planner: %s (%s) after %.1f s, %u replans, %.1f m driven",
             state == hip_msgs::EpisodeStatus::SUCCEEDED ? "goal reached" : "failed", why.c_str(),
             (ros::Time::now() - goal_time_).toSec(), replans_, path_length_);
    publishStatus();
  }

  // Log-likelihoods from the scoring service within the timeout, or nothing.
  std::optional<std::vector<double>> learnedScores() {
    hip_msgs::ScoreTrajectories srv;
    srv.request.header.stamp = ros::Time::now();
    srv.request.header.frame_id = "base_link";
    srv.request.num_trajectories = library_->size();
    srv.request.horizon = library_->horizon();
    for (const Trajectory& t : library_->trajectories()) {
      for (const Eigen::Vector2d& p : t.positions) {
        srv.request.positions.push_back(static_cast<float>(p.x()));
        srv.request.positions.push_back(static_cast<float>(p.y()));
      }
    }
    if (!scoring_.isValid() || !scoring_.exists()) {
      scoring_ =
          ros::NodeHandle().serviceClient<hip_msgs::ScoreTrajectories>(scoring_.getService(), true);
      learner_message_ = "scoring service " + scoring_.getService() + " is not available";
      return std::nullopt;
    }
    auto call = std::make_shared<hip_msgs::ScoreTrajectories>(srv);
    ros::ServiceClient client = scoring_;
    const Clock::time_point start = Clock::now();
    auto answer =
        std::async(std::launch::async, [client, call]() mutable { return client.call(*call); });
    const bool in_time = answer.wait_for(std::chrono::duration<double>(learner_timeout_)) ==
                         std::future_status::ready;
    learner_call_ms_ = msSince(start);
    if (!in_time) {
      learner_message_ =
          "scoring service took longer than " + std::to_string(learner_timeout_) + " s";
      pending_ = std::move(answer);  // let it finish in the background
      return std::nullopt;
    }
    if (!answer.get() || !call->response.success) {
      learner_message_ = "scoring service refused: " + call->response.message;
      return std::nullopt;
    }
    learner_message_.clear();
    return std::vector<double>(call->response.log_likelihoods.begin(),
                               call->response.log_likelihoods.end());
  }

  void replan(const ros::Time& now) {
    ++replans_;
    const Clock::time_point start = Clock::now();
    plan_cycle_ms_ = learner_call_ms_ = NAN;
    if (method_ == Method::Random) {
      last_plan_ = now;  // it drives without plans; the status still comes at each step
      publishStatus();
      return;
    }
    if (method_ == Method::Bc) {
      const std::optional<Command> c = bcControl();
      learner_available_ = c.has_value();
      if (!c) ROS_WARN_THROTTLE(5.0, "hip_planner: BC stands still: %s", learner_message_.c_str());
      bc_command_ = c.value_or(Command{});
      learner_call_ms_ = plan_cycle_ms_ = msSince(start);
      last_plan_ = now;
      publishStatus();
      return;
    }
    if (method_ == Method::Straight) {
      plan_ = straightPlan(pose_, goal_, 1.0, library_->horizon(), (*library_)[0].dt);
    } else if (method_ == Method::Oracle) {
      const std::optional<Trajectory> plan = oraclePlan();
      if (!plan) {
        finish(hip_msgs::EpisodeStatus::FAILED, hip_msgs::EpisodeStatus::UNREACHABLE,
               "no path to the goal on the global map");
        return;
      }
      if (!oracle_message_.empty())
        ROS_WARN_THROTTLE(5.0, "hip_planner: oracle waits: %s", oracle_message_.c_str());
      plan_ = *plan;
    } else if (scoresLibrary(method_)) {
      std::optional<std::vector<double>> scores;
      if (needsLearner(method_)) {
        scores = learnedScores();
        if (!scores)
          ROS_WARN_THROTTLE(5.0, "hip_planner: costmap only: %s", learner_message_.c_str());
      }
      learner_available_ = !needsLearner(method_) || scores.has_value();
      auto lookup = [this](const std::vector<Eigen::Vector2d>& p, std::vector<float>& out) {
        if (cost_) {
          cost_->costs(p, out);
        } else {
          out.assign(p.size(), 0.f);  // no cost grid yet: nothing known
        }
      };
      last_result_ = planner_->plan(*library_, pose_, goal_, lookup, scores);
      plan_ = last_result_.trajectory;
    }
    tracker_->setPlan(plan_, pose_, now.toSec());
    plan_cycle_ms_ = msSince(start);
    if (scoresLibrary(method_)) publishLibrary(now);
    last_plan_ = now;
    publishPlan(now);
    publishStatus();
  }

  static bool serviceRegistered(const std::string& name) {
    XmlRpc::XmlRpcValue request, response, payload;
    request[0] = ros::this_node::getName();
    request[1] = name;
    return ros::master::execute("lookupService", request, response, payload, false);
  }

  void control(const ros::TimerEvent& event) {
    if (waiting_for_learner_) return;  // see the constructor
    geometry_msgs::Twist cmd;          // zero unless driving
    const ros::Time now = ros::Time::now();
    if (active_ && have_pose_) {
      const double distance = (goal_ - Eigen::Vector2d(pose_.x, pose_.y)).norm();
      if (distance < goal_radius_) {
        finish(hip_msgs::EpisodeStatus::SUCCEEDED, hip_msgs::EpisodeStatus::NONE,
               "within goal radius");
      } else if ((now - goal_time_).toSec() > time_limit_) {
        finish(hip_msgs::EpisodeStatus::FAILED, hip_msgs::EpisodeStatus::TIMEOUT, "time limit");
      } else if (last_plan_.isZero() || (now - last_plan_).toSec() >= replan_period_ - 1e-6) {
        replan(now);
      }
      if (active_) {  // replan() may have ended the episode (an unreachable goal)
        const double dt =
            event.last_real.isZero() ? 0.1 : (event.current_real - event.last_real).toSec();
        const Command c = command(now, dt > 0 ? dt : 0.1);
        cmd.linear.x = c.v;
        cmd.angular.z = c.w;
      }
    }
    cmd_pub_.publish(cmd);
  }

  // The command of the method in use between replans.
  Command command(const ros::Time& now, double dt) {
    switch (method_) {
      case Method::Random:
        return random_->command(now.toSec());
      case Method::Bc:
        return bc_command_;
      default:
        return tracker_->update(now.toSec(), pose_, dt);
    }
  }

  void publishPlan(const ros::Time& now) {
    nav_msgs::Path path;
    path.header.stamp = now;
    path.header.frame_id = odom_frame_;
    for (std::size_t k = 0; k < plan_.positions.size(); ++k) {
      geometry_msgs::PoseStamped p;
      p.header.stamp = now + ros::Duration(plan_.dt * (k + 1));
      p.header.frame_id = odom_frame_;
      p.pose.position.x = plan_.positions[k].x();
      p.pose.position.y = plan_.positions[k].y();
      p.pose.orientation.w = 1.0;
      path.poses.push_back(p);
    }
    path_pub_.publish(path);
  }

  void publishLibrary(const ros::Time& now) {
    if (library_pub_.getNumSubscribers() == 0) return;
    double lo = INFINITY, hi = -INFINITY;
    for (const TrajectoryCost& c : last_result_.costs) {
      lo = std::min(lo, c.total);
      hi = std::max(hi, c.total);
    }
    visualization_msgs::MarkerArray array;
    for (std::size_t k = 0; k < library_->size(); ++k) {
      visualization_msgs::Marker m;
      m.header.stamp = now;
      m.header.frame_id = odom_frame_;
      m.ns = "library";
      m.id = static_cast<int>(k);
      m.type = visualization_msgs::Marker::LINE_STRIP;
      m.pose.orientation.w = 1.0;
      m.scale.x = k == last_result_.index ? 0.08 : 0.02;
      m.color = costColor(hi > lo ? (last_result_.costs[k].total - lo) / (hi - lo) : 0.0);
      if (k == last_result_.index) m.color.g = 1.0f, m.color.r = m.color.b = 0.f, m.color.a = 1.f;
      geometry_msgs::Point start;
      start.x = pose_.x;
      start.y = pose_.y;
      start.z = marker_height_;
      m.points.push_back(start);
      for (const Eigen::Vector2d& p : (*library_)[k].placedAt(pose_).positions) {
        geometry_msgs::Point q;
        q.x = p.x();
        q.y = p.y();
        q.z = marker_height_;
        m.points.push_back(q);
      }
      array.markers.push_back(m);
    }
    library_pub_.publish(array);
  }

  void publishStatus() {
    hip_msgs::EpisodeStatus s;
    s.header.stamp = ros::Time::now();
    s.header.frame_id = odom_frame_;
    s.state = state_;
    s.failure = failure_;
    s.method = toString(method_);
    // The phi in use (1 while the learner is away); NaN for methods without eq. 1.
    s.phi = !scoresLibrary(method_)      ? NAN
            : last_result_.costs.empty() ? static_cast<float>(phi_)
                                         : static_cast<float>(last_result_.phi);
    s.learner_available = learner_available_;
    s.goal.x = goal_.x();
    s.goal.y = goal_.y();
    s.position.x = pose_.x;
    s.position.y = pose_.y;
    s.distance_to_goal = static_cast<float>((goal_ - Eigen::Vector2d(pose_.x, pose_.y)).norm());
    s.elapsed = static_cast<float>((ros::Time::now() - goal_time_).toSec());
    s.path_length = static_cast<float>(path_length_);
    s.replans = replans_;
    s.plan_cycle_ms = static_cast<float>(plan_cycle_ms_);
    s.learner_call_ms = static_cast<float>(learner_call_ms_);
    if (!last_result_.costs.empty()) {
      const TrajectoryCost& c = last_result_.costs[last_result_.index];
      s.chosen.index = static_cast<std::uint32_t>(last_result_.index);
      s.chosen.directive = static_cast<float>(c.directive);
      s.chosen.learned = static_cast<float>(c.learned);
      s.chosen.costmap = static_cast<float>(c.costmap);
      s.chosen.total = static_cast<float>(c.total);
    }
    s.message = !message_.empty()           ? message_
                : !learner_message_.empty() ? learner_message_
                                            : oracle_message_;
    status_pub_.publish(s);
  }

  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  Method method_ = Method::Hip;
  std::unique_ptr<HybridPlanner> planner_;
  std::unique_ptr<PidTracker> tracker_;
  std::unique_ptr<TrajectoryLibrary> library_;
  std::unique_ptr<RandomDriver> random_;
  std::optional<hip_costmap::CostGrid> cost_;
  ros::ServiceClient scoring_, bc_;
  std::optional<OccupancyGrid> global_map_;
  Command bc_command_;
  std::future<bool> pending_;
  ros::Publisher cmd_pub_, path_pub_, library_pub_, status_pub_;
  ros::Subscriber odom_sub_, cost_sub_, goal_sub_, events_sub_, map_sub_;
  ros::Timer control_timer_;
  ros::WallTimer wait_timer_;
  bool waiting_for_learner_ = false;
  std::string odom_frame_, map_frame_, message_, learner_message_, oracle_message_;
  double goal_radius_ = 1.0, time_limit_ = 120.0, replan_period_ = 1.0, learner_timeout_ = 0.5;
  double oracle_inflation_ = 0.6, oracle_speed_ = 1.0, phi_ = 0.75, marker_height_ = 1.2;
  double plan_cycle_ms_ = NAN, learner_call_ms_ = NAN;
  Pose2D pose_, last_;
  bool have_pose_ = false, have_last_ = false, active_ = false, learner_available_ = true;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  ros::Time goal_time_, last_plan_;
  std::uint8_t state_ = hip_msgs::EpisodeStatus::IDLE, failure_ = hip_msgs::EpisodeStatus::NONE;
  std::uint32_t replans_ = 0;
  double path_length_ = 0;
  Plan last_result_;
  Trajectory plan_;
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
