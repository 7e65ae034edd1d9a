// husky_sim_node: runs husky_sim::Simulator under ROS. Everything it does is
// message conversion and timing; the simulation is the core library's.
//
// Publishes /clock, odom (wheel odometry), ground_truth/odom, imu/data,
// camera/rgb/{image_raw,camera_info}, camera/depth/{image_raw,camera_info},
// lidar/points, tf (map -> odom -> base_link, static sensor frames),
// ~world_markers and ~global_map (latched; the Oracle's map: nav_msgs/OccupancyGrid in
// the map frame, 100 where a rigid part blocks the robot or outside the geofence) and
// ~collision_events. Subscribes cmd_vel and ~goal_topic (/move_base_simple/goal;
// "" for none): each goal restarts the collision heuristics' windows, so a goal
// sent after a long drive is not judged stuck or trapped on what came before it.
// Services ~reset (hip_msgs/ResetEpisode) and ~pause (std_srvs/SetBool); each
// reset is announced on ~episode_start (std_msgs/Header, the odom frame restarted:
// the costmap forgets its map).
//
// Lockstep mode (~lockstep true): each cmd_vel message allows ~lockstep_frames
// more frames, so simulated time only advances when the stack has answered and
// a seeded episode replays identically, however slow the stack is.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <hip_msgs/CollisionEvent.h>
#include <hip_msgs/ResetEpisode.h>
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

#include "husky_sim/simulator.hpp"

namespace {

using husky_sim::Simulator;

// The core's event codes are the message's: a change to either fails the build.
using Event = hip_msgs::CollisionEvent;
using husky_sim::EventType;
static_assert(static_cast<int>(EventType::Stuck) == Event::STUCK &&
              static_cast<int>(EventType::Trapped) == Event::TRAPPED &&
              static_cast<int>(EventType::Capsized) == Event::CAPSIZED &&
              static_cast<int>(EventType::Contact) == Event::CONTACT);

geometry_msgs::Transform toTransform(const Eigen::Isometry3d& t) {
  geometry_msgs::Transform m;
  m.translation.x = t.translation().x();
  m.translation.y = t.translation().y();
  m.translation.z = t.translation().z();
  const Eigen::Quaterniond q(t.linear());
  m.rotation.x = q.x();
  m.rotation.y = q.y();
  m.rotation.z = q.z();
  m.rotation.w = q.w();
  return m;
}

geometry_msgs::Pose toPose(const Eigen::Isometry3d& t) {
  const geometry_msgs::Transform tf = toTransform(t);
  geometry_msgs::Pose p;
  p.position.x = tf.translation.x;
  p.position.y = tf.translation.y;
  p.position.z = tf.translation.z;
  p.orientation = tf.rotation;
  return p;
}

std_msgs::ColorRGBA color(const Eigen::Vector3f& c, float alpha = 1.f) {
  std_msgs::ColorRGBA m;
  m.r = c.x();
  m.g = c.y();
  m.b = c.z();
  m.a = alpha;
  return m;
}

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
    reset_srv_ = pnh.advertiseService("reset", &HuskySimNode::onReset, this);
    pause_srv_ = pnh.advertiseService("pause", &HuskySimNode::onPause, this);

    // The geofence, for the planner to refuse goals outside it (hip_planner geofence_param).
    const auto& fence = sim_->world().spec().geofence;
    pnh.setParam("geofence", std::vector<double>(fence.begin(), fence.end()));
    const int episode_seed = pnh.param("episode_seed", 0);
    if (pnh.hasParam("start_x")) {
      sim_->reset(Eigen::Vector2d(pnh.param("start_x", 0.0), pnh.param("start_y", 0.0)),
                  pnh.param("start_yaw", 0.0), episode_seed);
    } else {
      sim_->reset(static_cast<std::uint64_t>(episode_seed));
    }
    credits_ = lockstep_frames_;  // the first frames make the clock valid
    publishStaticFrames();
    publishGlobalMap(pnh.param("global_map_resolution", 0.25));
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

  void onGoal(const geometry_msgs::PoseStamped&) {
    sim_->restartHeuristics();
    ROS_INFO("husky_sim: new goal: collision heuristics restarted at t=%.2f s", clock_);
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
    std::size_t contact = 0;
    for (const husky_sim::Event& e : r.events) {
      hip_msgs::CollisionEvent msg;
      msg.header.stamp = stamp_;
      msg.header.frame_id = map_frame_;
      msg.type = static_cast<std::uint8_t>(e.type);
      msg.position.x = e.position.x();
      msg.position.y = e.position.y();
      msg.value = static_cast<float>(e.value);
      if (e.type == husky_sim::EventType::Contact) msg.object_label = r.contact_labels[contact++];
      events_pub_.publish(msg);
      ROS_INFO("husky_sim: %s at t=%.2f s", husky_sim::toString(e.type), clock_);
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
    // odom -> base_link: wheel odometry in the plane; height and tilt as an IMU-aided
    // estimator would give them. map -> odom closes the loop to the true pose.
    Eigen::Isometry3d odom_base = Eigen::Isometry3d::Identity();
    odom_base.linear() = (Eigen::AngleAxisd(o.yaw, Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(s.pitch, Eigen::Vector3d::UnitY()) *
                          Eigen::AngleAxisd(s.roll, Eigen::Vector3d::UnitX()))
                             .toRotationMatrix();
    odom_base.translation() = Eigen::Vector3d(o.x, o.y, s.pose.translation().z());
    const Eigen::Isometry3d map_odom = s.pose * odom_base.inverse();

    std::vector<geometry_msgs::TransformStamped> tfs(2);
    tfs[0].header.stamp = tfs[1].header.stamp = stamp_;
    tfs[0].header.frame_id = map_frame_;
    tfs[0].child_frame_id = odom_frame_;
    tfs[0].transform = toTransform(map_odom);
    tfs[1].header.frame_id = odom_frame_;
    tfs[1].child_frame_id = base_frame_;
    tfs[1].transform = toTransform(odom_base);
    tf_.sendTransform(tfs);

    nav_msgs::Odometry odom;
    odom.header.stamp = stamp_;
    odom.header.frame_id = odom_frame_;
    odom.child_frame_id = base_frame_;
    odom.pose.pose = toPose(odom_base);
    odom.twist.twist.linear.x = o.v;
    odom.twist.twist.angular.z = o.w;
    odom_pub_.publish(odom);

    nav_msgs::Odometry truth;
    truth.header.stamp = stamp_;
    truth.header.frame_id = map_frame_;
    truth.child_frame_id = base_frame_;
    truth.pose.pose = toPose(s.pose);
    const Eigen::Vector3d v_body = s.pose.linear().transpose() * s.linear_velocity;
    const Eigen::Vector3d w_body = s.pose.linear().transpose() * s.angular_velocity;
    truth.twist.twist.linear.x = v_body.x();
    truth.twist.twist.linear.y = v_body.y();
    truth.twist.twist.linear.z = v_body.z();
    truth.twist.twist.angular.x = w_body.x();
    truth.twist.twist.angular.y = w_body.y();
    truth.twist.twist.angular.z = w_body.z();
    truth_pub_.publish(truth);

    const husky_sim::ImuReading i = sim_->imu();
    sensor_msgs::Imu imu;
    imu.header.stamp = stamp_;
    imu.header.frame_id = base_frame_;
    imu.orientation.x = i.orientation.x();
    imu.orientation.y = i.orientation.y();
    imu.orientation.z = i.orientation.z();
    imu.orientation.w = i.orientation.w();
    imu.angular_velocity.x = i.angular_velocity.x();
    imu.angular_velocity.y = i.angular_velocity.y();
    imu.angular_velocity.z = i.angular_velocity.z();
    imu.linear_acceleration.x = i.linear_acceleration.x();
    imu.linear_acceleration.y = i.linear_acceleration.y();
    imu.linear_acceleration.z = i.linear_acceleration.z();
    imu_pub_.publish(imu);
  }

  sensor_msgs::CameraInfo cameraInfo() const {
    const husky_sim::Camera& c = sim_->camera();
    sensor_msgs::CameraInfo info;
    info.header.stamp = stamp_;
    info.header.frame_id = camera_frame_;
    info.width = c.spec().width;
    info.height = c.spec().height;
    info.distortion_model = "plumb_bob";
    info.D.assign(5, 0.0);
    info.K = {c.fx(), 0, c.cx(), 0, c.fy(), c.cy(), 0, 0, 1};
    info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    info.P = {c.fx(), 0, c.cx(), 0, 0, c.fy(), c.cy(), 0, 0, 0, 1, 0};
    return info;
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
    sensor_msgs::Image rgb;
    rgb.header.stamp = stamp_;
    rgb.header.frame_id = camera_frame_;
    rgb.width = frame.width;
    rgb.height = frame.height;
    rgb.encoding = "rgb8";
    rgb.step = 3 * frame.width;
    rgb.data = frame.rgb;
    sensor_msgs::Image depth = rgb;
    depth.encoding = "32FC1";
    depth.step = 4 * frame.width;
    depth.data.resize(frame.depth.size() * 4);
    std::memcpy(depth.data.data(), frame.depth.data(), depth.data.size());
    const sensor_msgs::CameraInfo info = cameraInfo();
    rgb_pub_.publish(rgb);
    depth_pub_.publish(depth);
    rgb_info_pub_.publish(info);
    depth_info_pub_.publish(info);
  }

  void publishLidar() {
    if (cloud_pub_.getNumSubscribers() == 0) return;
    husky_sim::LidarScan scan;
    sim_->scanLidar(scan);
    sensor_msgs::PointCloud2 cloud;
    cloud.header.stamp = stamp_;
    cloud.header.frame_id = lidar_frame_;
    cloud.height = 1;
    cloud.width = static_cast<std::uint32_t>(scan.points.size());
    auto field = [](const char* name, std::uint32_t offset, std::uint8_t type) {
      sensor_msgs::PointField f;
      f.name = name;
      f.offset = offset;
      f.datatype = type;
      f.count = 1;
      return f;
    };
    cloud.fields = {field("x", 0, sensor_msgs::PointField::FLOAT32),
                    field("y", 4, sensor_msgs::PointField::FLOAT32),
                    field("z", 8, sensor_msgs::PointField::FLOAT32),
                    field("ring", 12, sensor_msgs::PointField::UINT16)};
    cloud.point_step = 16;
    cloud.row_step = cloud.point_step * cloud.width;
    cloud.is_dense = true;
    cloud.is_bigendian = false;
    cloud.data.assign(cloud.row_step, 0);
    for (std::size_t k = 0; k < scan.points.size(); ++k) {
      std::memcpy(&cloud.data[k * 16], scan.points[k].data(), 12);
      std::memcpy(&cloud.data[k * 16 + 12], &scan.ring[k], 2);
    }
    cloud_pub_.publish(cloud);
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

  void publishGlobalMap(double resolution) {
    const husky_sim::World& world = sim_->world();
    const husky_sim::ObstacleMap obstacles = world.obstacleMap(resolution);
    nav_msgs::OccupancyGrid grid;
    grid.header.frame_id = map_frame_;
    grid.header.stamp = ros::Time::now();
    grid.info.resolution = static_cast<float>(resolution);
    grid.info.width = obstacles.width;
    grid.info.height = obstacles.height;
    grid.info.origin.position.x = obstacles.origin.x();
    grid.info.origin.position.y = obstacles.origin.y();
    grid.info.origin.orientation.w = 1.0;
    grid.data.resize(obstacles.data.size());
    for (int j = 0; j < obstacles.height; ++j) {
      for (int i = 0; i < obstacles.width; ++i) {
        const std::size_t k = static_cast<std::size_t>(j) * obstacles.width + i;
        const Eigen::Vector2d centre =
            obstacles.origin + resolution * Eigen::Vector2d(i + 0.5, j + 0.5);
        grid.data[k] = obstacles.data[k] || !world.insideGeofence(centre) ? 100 : 0;
      }
    }
    global_map_pub_.publish(grid);
  }

  void publishWorldMarkers() {
    const husky_sim::World& world = sim_->world();
    visualization_msgs::MarkerArray array;
    visualization_msgs::Marker terrain;
    terrain.header.frame_id = map_frame_;
    terrain.ns = "terrain";
    terrain.type = visualization_msgs::Marker::TRIANGLE_LIST;
    terrain.pose.orientation.w = 1.0;
    terrain.frame_locked = true;
    terrain.scale.x = terrain.scale.y = terrain.scale.z = 1.0;
    terrain.color = color(world.spec().terrain.color);
    // Every other vertex keeps the marker small; the shape of the hills survives.
    const husky_sim::Terrain& t = world.terrain();
    const int stride = 2;
    auto vertex = [&](int i, int j) {
      geometry_msgs::Point p;
      p.x = t.origin().x() + i * t.resolution();
      p.y = t.origin().y() + j * t.resolution();
      p.z = t.heights()[j * t.samplesX() + i];
      return p;
    };
    for (int j = 0; j + stride < t.samplesY(); j += stride) {
      for (int i = 0; i + stride < t.samplesX(); i += stride) {
        const auto a = vertex(i, j), b = vertex(i + stride, j), c = vertex(i, j + stride),
                   d = vertex(i + stride, j + stride);
        terrain.points.insert(terrain.points.end(), {a, b, c, b, d, c});
      }
    }
    array.markers.push_back(terrain);
    int id = 0;
    for (const husky_sim::Primitive& p : world.primitives()) {
      const auto& cls = world.spec().classes[p.class_index];
      visualization_msgs::Marker m;
      m.header.frame_id = map_frame_;
      m.ns = cls.name;
      m.id = id++;
      m.frame_locked = true;  // re-placed as tf changes (map -> odom moves at resets)
      m.color = color(cls.parts[p.part_index].color);
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      pose.translation() = p.base + Eigen::Vector3d(0, 0, 0.5 * p.height);
      m.pose = toPose(pose);
      switch (p.shape) {
        case husky_sim::Shape::Box:
          m.type = visualization_msgs::Marker::CUBE;
          m.scale.x = p.length;
          m.scale.y = p.width;
          break;
        case husky_sim::Shape::Sphere:
          m.type = visualization_msgs::Marker::SPHERE;
          m.scale.x = m.scale.y = 2 * p.radius;
          break;
        default:  // rviz has no cone: a cylinder of the cone's mean width stands in
          m.type = visualization_msgs::Marker::CYLINDER;
          m.scale.x = m.scale.y = p.shape == husky_sim::Shape::Cone ? p.radius : 2 * p.radius;
      }
      m.scale.z = p.height;
      array.markers.push_back(m);
    }
    markers_pub_.publish(array);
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
  ros::Subscriber cmd_sub_, goal_sub_;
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
