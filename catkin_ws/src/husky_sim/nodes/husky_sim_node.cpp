// husky_sim_node: runs husky_sim::Simulator under ROS. Everything it does is
// message conversion and timing; the simulation is the core library's.
//
// Publishes /clock, odom (wheel odometry), ground_truth/odom, imu/data,
// camera/rgb/{image_raw,camera_info}, camera/depth/{image_raw,camera_info},
// lidar/points, tf (map -> odom -> base_link; the static sensor frames unless
// ~publish_sensor_frames is false, when robot_state_publisher gives them from the URDF),
// ~world_markers and ~global_map (latched; the Oracle's map: nav_msgs/OccupancyGrid in
// the map frame, 100 where a rigid part blocks the robot or outside the geofence) and
// ~collision_events. Subscribes cmd_vel, ~goal_topic (/move_base_simple/goal; "" for
// none) and ~action_goal_topic (/move_base/goal, the planner's move_base action): each
// goal restarts the collision heuristics' windows, so a goal sent after a long drive is
// not judged stuck or trapped on what came before it; and ~status_topic
// (/hip_planner/status): once the goal's episode has ended (succeeded, failed,
// cancelled) the heuristics stop until the next goal.
// Services ~reset (hip_msgs/ResetEpisode) and ~pause (std_srvs/SetBool); each
// reset is announced on ~episode_start (std_msgs/Header, the odom frame restarted:
// the costmap forgets its map).
//
// Publishes /diagnostics (every wall second): frames per wall second, the real-time
// factor, whether lockstep waits for cmd_vel, whether the episode is judged.
//
// Lockstep mode (~lockstep true): each cmd_vel message allows ~lockstep_frames
// more frames, so simulated time only advances when the stack has answered and
// a seeded episode replays identically, however slow the stack is.
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <hip_msgs/CollisionEvent.h>
#include <hip_msgs/EpisodeStatus.h>
#include <hip_msgs/ResetEpisode.h>
#include <move_base_msgs/MoveBaseActionGoal.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>
#include <std_srvs/SetBool.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "husky_sim/conversions.hpp"
#include "husky_sim/simulator.hpp"

namespace {

using husky_sim::Simulator;

// The core's event codes are the message's: a change to either fails the build.
using Event = hip_msgs::CollisionEvent;
using husky_sim::EventType;
static_assert(static_cast<int>(EventType::Stuck) == Event::STUCK &&
              static_cast<int>(EventType::Trapped) == Event::TRAPPED &&
              static_cast<int>(EventType::Capsized) == Event::CAPSIZED &&
              static_cast<int>(EventType::Contact) == Event::CONTACT &&
              static_cast<int>(EventType::SimFault) == Event::SIM_FAULT);

using husky_sim::Stamp;
using husky_sim::toColor;
using husky_sim::toPose;
using husky_sim::toTransform;

class HuskySimNode {
 public:
  HuskySimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {
    const std::string world_file = pnh.param<std::string>("world_file", "");
    const int layout_seed = pnh.param("layout_seed", 0);
    husky_sim::SimulatorOptions options;
    options.odometry_noise = pnh.param("odometry_noise", 0.0);
    sim_ = std::make_unique<Simulator>(husky_sim::loadWorldSpec(world_file), layout_seed, options);
    lockstep_ = pnh.param("lockstep", false);
    lockstep_frames_ = pnh.param("lockstep_frames", 3);
    real_time_factor_ = pnh.param("real_time_factor", 1.0);
    cmd_timeout_ = pnh.param("cmd_vel_timeout", 0.5);
    map_frame_ = pnh.param<std::string>("map_frame", "map");
    odom_frame_ = pnh.param<std::string>("odom_frame", "odom");
    base_frame_ = pnh.param<std::string>("base_frame", "base_link");
    camera_frame_ = pnh.param<std::string>("camera_frame", "camera_optical");
    lidar_frame_ = pnh.param<std::string>("lidar_frame", "lidar");

    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 10);
    truth_pub_ = nh.advertise<nav_msgs::Odometry>("ground_truth/odom", 10);
    imu_pub_ = nh.advertise<sensor_msgs::Imu>("imu/data", 10);
    rgb_pub_ = nh.advertise<sensor_msgs::Image>("camera/rgb/image_raw", 2);
    rgb_info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/rgb/camera_info", 2);
    depth_pub_ = nh.advertise<sensor_msgs::Image>("camera/depth/image_raw", 2);
    depth_info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/depth/camera_info", 2);
    cloud_pub_ = nh.advertise<sensor_msgs::PointCloud2>("lidar/points", 2);
    markers_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("world_markers", 1, true);
    events_pub_ = pnh.advertise<hip_msgs::CollisionEvent>("collision_events", 10);
    global_map_pub_ = pnh.advertise<nav_msgs::OccupancyGrid>("global_map", 1, true);
    episode_pub_ = pnh.advertise<std_msgs::Header>("episode_start", 1);
    // TCP_NODELAY: lockstep waits on every cmd_vel; Nagle's algorithm would batch them.
    cmd_sub_ = nh.subscribe("cmd_vel", 10, &HuskySimNode::onCmdVel, this,
                            ros::TransportHints().tcpNoDelay());
    const std::string goal_topic = pnh.param<std::string>("goal_topic", "/move_base_simple/goal");
    if (!goal_topic.empty()) {
      goal_sub_ = nh.subscribe(goal_topic, 1, &HuskySimNode::onGoal, this);
    }
    const std::string action_topic = pnh.param<std::string>("action_goal_topic", "/move_base/goal");
    if (!action_topic.empty()) {
      action_goal_sub_ = nh.subscribe(action_topic, 1, &HuskySimNode::onActionGoal, this);
    }
    const std::string status_topic = pnh.param<std::string>("status_topic", "/hip_planner/status");
    if (!status_topic.empty()) {
      status_sub_ = nh.subscribe(status_topic, 5, &HuskySimNode::onStatus, this);
    }
    diagnostics_.setHardwareID("husky_sim");
    diagnostics_.add("simulation", this, &HuskySimNode::diagnose);
    diagnostics_timer_ =
        nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) {
          diagnostics_.force_update();
          counted_frames_ = frames_;
          counted_clock_ = clock_;
          counted_since_ = ros::WallTime::now();
        });
    reset_srv_ = pnh.advertiseService("reset", &HuskySimNode::onReset, this);
    pause_srv_ = pnh.advertiseService("pause", &HuskySimNode::onPause, this);

    // The geofence, for the planner to refuse goals outside it (hip_planner geofence_param).
    const auto& fence = sim_->world().spec().geofence;
    pnh.setParam("geofence", std::vector<double>(fence.begin(), fence.end()));
    // The world's frame rate, for the planner's frame-counted settings (hold_frames).
    pnh.setParam("frame_rate_hz", sim_->world().spec().sim.frame_rate_hz);
    const int episode_seed = pnh.param("episode_seed", 0);
    if (pnh.hasParam("start_x")) {
      sim_->reset(Eigen::Vector2d(pnh.param("start_x", 0.0), pnh.param("start_y", 0.0)),
                  pnh.param("start_yaw", 0.0), episode_seed);
    } else {
      sim_->reset(static_cast<std::uint64_t>(episode_seed));
    }
    credits_ = lockstep_frames_;  // the first frames make the clock valid
    // The sensor frames, unless a robot model publishes them (robot_state_publisher with
    // hip_bringup/urdf/husky.urdf, whose mounts test_urdf.py checks against these).
    if (pnh.param<bool>("publish_sensor_frames", true)) publishStaticFrames();
    publishGlobalMap(pnh.param("global_map_resolution", 0.25),
                     pnh.param("global_map_max_slope", 0.0));
    const auto s = sim_->state();
    ROS_INFO("husky_sim: world '%s' (layout %d, %zu objects), start (%.2f, %.2f), %s",
             sim_->world().spec().name.c_str(), layout_seed, sim_->world().objects().size(),
             s.pose.translation().x(), s.pose.translation().y(),
             lockstep_ ? "lockstep" : "free running");
  }

  void spin() {
    ros::WallTime next = ros::WallTime::now();
    ros::WallTime last_warning = ros::WallTime::now(), last_clock = ros::WallTime::now();
    while (ros::ok()) {
      ros::spinOnce();
      if (paused_ || (lockstep_ && credits_ <= 0)) {
        // Nodes that start while time stands still still need to learn the time.
        if ((ros::WallTime::now() - last_clock).toSec() > 0.1) {
          publishClock();
          last_clock = ros::WallTime::now();
        }
        if (lockstep_ && !paused_ && (ros::WallTime::now() - last_warning).toSec() > 10.0) {
          ROS_WARN("husky_sim: lockstep: waiting for cmd_vel to advance past t=%.2f s", clock_);
          last_warning = ros::WallTime::now();
        }
        ros::WallDuration(0.0005).sleep();
        next = ros::WallTime::now();
        continue;
      }
      last_warning = ros::WallTime::now();
      if (lockstep_) --credits_;
      stepOnce();
      if (!lockstep_ && real_time_factor_ > 0) {
        next += ros::WallDuration(sim_->frameDt() / real_time_factor_);
        const ros::WallDuration wait = next - ros::WallTime::now();
        if (wait.toSec() > 0) {
          wait.sleep();
        } else if (wait.toSec() < -1.0) {
          next = ros::WallTime::now();  // fell behind: do not try to catch up
        }
      }
    }
  }

 private:
  void onCmdVel(const geometry_msgs::Twist& msg) {
    if (!std::isfinite(msg.linear.x) || !std::isfinite(msg.angular.z)) {
      ROS_WARN_THROTTLE(5.0, "husky_sim: cmd_vel (%f, %f) is not finite: treated as a stop",
                        msg.linear.x, msg.angular.z);
    }
    v_ = std::isfinite(msg.linear.x) ? msg.linear.x : 0.0;
    w_ = std::isfinite(msg.angular.z) ? msg.angular.z : 0.0;
    last_cmd_ = clock_;
    if (lockstep_) credits_ = lockstep_frames_;
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& d) {
    using Level = diagnostic_msgs::DiagnosticStatus;
    const double wall = (ros::WallTime::now() - counted_since_).toSec();
    const double frames = wall > 0 ? (frames_ - counted_frames_) / wall : 0.0;
    const double factor = wall > 0 ? (clock_ - counted_clock_) / wall : 0.0;
    if (paused_) {
      d.summary(Level::WARN, "paused (~pause)");
    } else if (frames_ == counted_frames_) {
      d.summary(lockstep_ ? Level::WARN : Level::ERROR,
                lockstep_ ? "lockstep: waiting for cmd_vel" : "no frame in the last second");
    } else {
      d.summary(Level::OK, "running");
    }
    d.add("frames per wall second", frames);
    d.add("real-time factor", factor);
    d.add("simulated time (s)", clock_);
    d.add("lockstep", lockstep_);
    d.add("collision heuristics judging", sim_->judging());
  }

  void onGoal(const geometry_msgs::PoseStamped&) {
    sim_->restartHeuristics();
    goal_stamp_ = stamp_;
    ROS_INFO("husky_sim: new goal: collision heuristics restarted at t=%.2f s", clock_);
  }

  void onActionGoal(const move_base_msgs::MoveBaseActionGoal&) {
    onGoal(geometry_msgs::PoseStamped());
  }

  // An ended episode is not judged: the heuristics stop until the next goal. A status
  // stamped before the latest goal (an earlier goal's end, still queued) stops nothing.
  void onStatus(const hip_msgs::EpisodeStatus& msg) {
    using Status = hip_msgs::EpisodeStatus;
    if (msg.state == Status::ACTIVE || !sim_->judging() || msg.header.stamp < goal_stamp_) {
      return;
    }
    sim_->stopHeuristics();
    ROS_INFO("husky_sim: the episode ended (%s): collision heuristics stopped until the next goal",
             msg.state == Status::SUCCEEDED ? "succeeded"
             : msg.state == Status::FAILED  ? "failed"
                                            : "no goal");
  }

  bool onReset(hip_msgs::ResetEpisode::Request& req, hip_msgs::ResetEpisode::Response& res) {
    try {
      if (req.use_pose) {
        const Eigen::Vector2d p(req.x, req.y);
        if (!p.allFinite() || !std::isfinite(req.yaw))
          throw std::runtime_error("start pose is not finite");
        if (!sim_->world().insideGeofence(p))
          throw std::runtime_error("start is outside the geofence");
        if (sim_->world().rigidClearance(p) < 0.5)
          throw std::runtime_error("start is inside an obstacle");
        sim_->reset(p, req.yaw, req.seed);
      } else {
        sim_->reset(req.seed);
      }
    } catch (const std::exception& e) {
      res.success = false;
      res.message = e.what();
      ROS_WARN("husky_sim: reset refused: %s", e.what());
      return true;
    }
    v_ = w_ = 0.0;
    const auto s = sim_->state();
    res.success = true;
    res.x = s.pose.translation().x();
    res.y = s.pose.translation().y();
    res.yaw = s.yaw;
    std_msgs::Header episode;
    episode.stamp = stamp_;
    episode.frame_id = odom_frame_;
    episode_pub_.publish(episode);
    ROS_INFO("husky_sim: reset (seed %lu) at (%.2f, %.2f, %.2f)",
             static_cast<unsigned long>(req.seed), res.x, res.y, res.yaw);
    return true;
  }

  bool onPause(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
    paused_ = req.data;
    res.success = true;
    res.message = paused_ ? "paused" : "running";
    return true;
  }

  void stepOnce() {
    const bool stale = !lockstep_ && clock_ - last_cmd_ > cmd_timeout_;
    const husky_sim::FrameResult r = sim_->step(stale ? 0.0 : v_, stale ? 0.0 : w_);
    // The clock from the frame count, not a running sum: at 30 Hz every third frame
    // is then exactly a multiple of 0.1 s, so 10 Hz sim-time timers of the stack
    // fire on it (a sum of 1/30 s drifts below and a lockstep run would deadlock).
    ++frames_;
    stamp_.fromNSec(static_cast<std::uint64_t>(std::llround(
        static_cast<long double>(frames_) * 1e9L / sim_->world().spec().sim.frame_rate_hz)));
    clock_ = stamp_.toSec();
    publishClock();
    publishState();
    // The markers live in the map frame: sent once tf knows it, or rviz drops them.
    if (frames_ == 1) publishWorldMarkers();
    if (r.camera_due) publishCamera();
    if (r.lidar_due) publishLidar();
    for (const husky_sim::Event& e : r.events) {
      events_pub_.publish(husky_sim::collisionEventMsg(e, Stamp{stamp_, map_frame_}));
      if (e.type == EventType::SimFault) {
        ROS_ERROR(
            "husky_sim: simulator fault at t=%.2f s: %s at (%.2f, %.2f), %.2f m below "
            "the terrain; the robot is back at rest at its start",
            clock_, e.label.c_str(), e.position.x(), e.position.y(), e.value);
      } else {
        ROS_INFO("husky_sim: %s at t=%.2f s", husky_sim::toString(e.type), clock_);
      }
    }
  }

  void publishClock() {
    rosgraph_msgs::Clock clock;
    clock.clock = stamp_;
    clock_pub_.publish(clock);
  }

  void publishState() {
    const husky_sim::RobotState s = sim_->state();
    const husky_sim::Odometry o = sim_->odometry();
    const Eigen::Isometry3d odom_base = sim_->odomToBase(), map_odom = sim_->mapToOdom();

    std::vector<geometry_msgs::TransformStamped> tfs(2);
    tfs[0].header.stamp = tfs[1].header.stamp = stamp_;
    tfs[0].header.frame_id = map_frame_;
    tfs[0].child_frame_id = odom_frame_;
    tfs[0].transform = toTransform(map_odom);
    tfs[1].header.frame_id = odom_frame_;
    tfs[1].child_frame_id = base_frame_;
    tfs[1].transform = toTransform(odom_base);
    tf_.sendTransform(tfs);

    odom_pub_.publish(
        husky_sim::odometryMsg(odom_base, o, Stamp{stamp_, odom_frame_}, base_frame_));
    truth_pub_.publish(husky_sim::truthMsg(s, Stamp{stamp_, map_frame_}, base_frame_));
    imu_pub_.publish(husky_sim::imuMsg(sim_->imu(), Stamp{stamp_, base_frame_}));
  }

  void publishCamera() {
    // Rendering is the costliest part of a frame: skip it when nobody listens.
    if (rgb_pub_.getNumSubscribers() + depth_pub_.getNumSubscribers() +
            rgb_info_pub_.getNumSubscribers() + depth_info_pub_.getNumSubscribers() ==
        0) {
      return;
    }
    husky_sim::CameraFrame frame;
    sim_->renderCamera(frame);
    const Stamp stamp{stamp_, camera_frame_};
    const sensor_msgs::CameraInfo info = husky_sim::cameraInfo(sim_->camera(), stamp);
    rgb_pub_.publish(husky_sim::rgbImage(frame, stamp));
    depth_pub_.publish(husky_sim::depthImage(frame, stamp));
    rgb_info_pub_.publish(info);
    depth_info_pub_.publish(info);
  }

  void publishLidar() {
    if (cloud_pub_.getNumSubscribers() == 0) return;
    husky_sim::LidarScan scan;
    sim_->scanLidar(scan);
    cloud_pub_.publish(husky_sim::lidarCloud(scan, Stamp{stamp_, lidar_frame_}));
  }

  void publishStaticFrames() {
    std::vector<geometry_msgs::TransformStamped> tfs(2);
    tfs[0].header.stamp = tfs[1].header.stamp = ros::Time(0);
    tfs[0].header.frame_id = tfs[1].header.frame_id = base_frame_;
    tfs[0].child_frame_id = camera_frame_;
    tfs[0].transform = toTransform(sim_->camera().opticalInBase());
    tfs[1].child_frame_id = lidar_frame_;
    tfs[1].transform = toTransform(sim_->lidar().sensorInBase());
    static_tf_.sendTransform(tfs);
  }

  // max_slope: degrees of ground steeper than which is blocked too (the strong oracle).
  void publishGlobalMap(double resolution, double max_slope) {
    global_map_pub_.publish(husky_sim::occupancyGrid(sim_->world().globalMap(resolution, max_slope),
                                                     Stamp{ros::Time::now(), map_frame_}));
  }

  void publishWorldMarkers() {
    markers_pub_.publish(husky_sim::worldMarkers(sim_->world(), map_frame_));
  }

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<Simulator> sim_;
  bool lockstep_ = false, paused_ = false;
  int lockstep_frames_ = 3, credits_ = 0;
  double real_time_factor_ = 1.0, cmd_timeout_ = 0.5;
  double clock_ = 0.0, last_cmd_ = -1e9;
  std::uint64_t frames_ = 0;  // frames since the node started (the clock; resets do not rewind it)
  double v_ = 0.0, w_ = 0.0;
  ros::Time stamp_;
  std::string map_frame_, odom_frame_, base_frame_, camera_frame_, lidar_frame_;
  ros::Publisher global_map_pub_, episode_pub_;
  ros::Publisher clock_pub_, odom_pub_, truth_pub_, imu_pub_, rgb_pub_, rgb_info_pub_, depth_pub_,
      depth_info_pub_, cloud_pub_, markers_pub_, events_pub_;
  ros::Subscriber cmd_sub_, goal_sub_, action_goal_sub_, status_sub_;
  ros::Time goal_stamp_;  // the clock at the latest goal
  diagnostic_updater::Updater diagnostics_;
  ros::WallTimer diagnostics_timer_;
  std::uint64_t counted_frames_ = 0;  // at counted_since_ (the last diagnostics)
  double counted_clock_ = 0.0;
  ros::WallTime counted_since_ = ros::WallTime::now();
  ros::ServiceServer reset_srv_, pause_srv_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "husky_sim");
  ros::NodeHandle nh, pnh("~");
  try {
    HuskySimNode node(nh, pnh);
    node.spin();
  } catch (const std::exception& e) {
    // A bad world file or parameter: say which and stop (nothing to simulate).
    ROS_FATAL("husky_sim: %s", e.what());
    return 1;
  }
  return 0;
}
