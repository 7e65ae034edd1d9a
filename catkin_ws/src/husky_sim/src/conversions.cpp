#include "husky_sim/conversions.hpp"

#include <cstring>

namespace husky_sim {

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

std_msgs::ColorRGBA toColor(const Eigen::Vector3f& rgb, float alpha) {
  std_msgs::ColorRGBA m;
  m.r = rgb.x();
  m.g = rgb.y();
  m.b = rgb.z();
  m.a = alpha;
  return m;
}

nav_msgs::Odometry odometryMsg(const Eigen::Isometry3d& odom_base, const Odometry& odometry,
                               const Stamp& stamp, const std::string& child_frame) {
  nav_msgs::Odometry odom;
  odom.header.stamp = stamp.time;
  odom.header.frame_id = stamp.frame;
  odom.child_frame_id = child_frame;
  odom.pose.pose = toPose(odom_base);
  odom.twist.twist.linear.x = odometry.v;
  odom.twist.twist.angular.z = odometry.w;
  return odom;
}

nav_msgs::Odometry truthMsg(const RobotState& state, const Stamp& stamp,
                            const std::string& child_frame) {
  nav_msgs::Odometry truth;
  truth.header.stamp = stamp.time;
  truth.header.frame_id = stamp.frame;
  truth.child_frame_id = child_frame;
  truth.pose.pose = toPose(state.pose);
  const Eigen::Vector3d v = state.pose.linear().transpose() * state.linear_velocity;
  const Eigen::Vector3d w = state.pose.linear().transpose() * state.angular_velocity;
  truth.twist.twist.linear.x = v.x();
  truth.twist.twist.linear.y = v.y();
  truth.twist.twist.linear.z = v.z();
  truth.twist.twist.angular.x = w.x();
  truth.twist.twist.angular.y = w.y();
  truth.twist.twist.angular.z = w.z();
  return truth;
}

sensor_msgs::Imu imuMsg(const ImuReading& i, const Stamp& stamp) {
  sensor_msgs::Imu imu;
  imu.header.stamp = stamp.time;
  imu.header.frame_id = stamp.frame;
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
  return imu;
}

namespace {

// An image of the frame's size whose pixels are `bytes_per_pixel` bytes of `pixels`.
sensor_msgs::Image image(const CameraFrame& frame, const Stamp& stamp, const char* encoding,
                         int bytes_per_pixel, const void* pixels) {
  sensor_msgs::Image out;
  out.header.stamp = stamp.time;
  out.header.frame_id = stamp.frame;
  out.width = frame.width;
  out.height = frame.height;
  out.encoding = encoding;
  out.step = bytes_per_pixel * frame.width;
  out.data.resize(static_cast<std::size_t>(out.step) * frame.height);
  std::memcpy(out.data.data(), pixels, out.data.size());
  return out;
}

}  // namespace

sensor_msgs::Image rgbImage(const CameraFrame& frame, const Stamp& stamp) {
  return image(frame, stamp, "rgb8", 3, frame.rgb.data());
}

sensor_msgs::Image depthImage(const CameraFrame& frame, const Stamp& stamp) {
  return image(frame, stamp, "32FC1", 4, frame.depth.data());
}

sensor_msgs::CameraInfo cameraInfo(const Camera& c, const Stamp& stamp) {
  sensor_msgs::CameraInfo info;
  info.header.stamp = stamp.time;
  info.header.frame_id = stamp.frame;
  info.width = c.spec().width;
  info.height = c.spec().height;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {c.fx(), 0, c.cx(), 0, c.fy(), c.cy(), 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {c.fx(), 0, c.cx(), 0, 0, c.fy(), c.cy(), 0, 0, 0, 1, 0};
  return info;
}

sensor_msgs::PointCloud2 lidarCloud(const LidarScan& scan, const Stamp& stamp) {
  sensor_msgs::PointCloud2 cloud;
  cloud.header.stamp = stamp.time;
  cloud.header.frame_id = stamp.frame;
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
  return cloud;
}

nav_msgs::OccupancyGrid occupancyGrid(const ObstacleMap& map, const Stamp& stamp) {
  nav_msgs::OccupancyGrid grid;
  grid.header.frame_id = stamp.frame;
  grid.header.stamp = stamp.time;
  grid.info.resolution = static_cast<float>(map.resolution);
  grid.info.width = map.width;
  grid.info.height = map.height;
  grid.info.origin.position.x = map.origin.x();
  grid.info.origin.position.y = map.origin.y();
  grid.info.origin.orientation.w = 1.0;
  grid.data.resize(map.data.size());
  for (std::size_t k = 0; k < map.data.size(); ++k) grid.data[k] = map.data[k] ? 100 : 0;
  return grid;
}

hip_msgs::CollisionEvent collisionEventMsg(const Event& event, const Stamp& stamp) {
  hip_msgs::CollisionEvent msg;
  msg.header.stamp = stamp.time;
  msg.header.frame_id = stamp.frame;
  msg.type = static_cast<std::uint8_t>(event.type);
  msg.position.x = event.position.x();
  msg.position.y = event.position.y();
  msg.value = static_cast<float>(event.value);
  msg.object_label = event.label;
  return msg;
}

visualization_msgs::MarkerArray worldMarkers(const World& world, const std::string& frame) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker terrain;
  terrain.header.frame_id = frame;
  terrain.ns = "terrain";
  terrain.type = visualization_msgs::Marker::TRIANGLE_LIST;
  terrain.pose.orientation.w = 1.0;
  terrain.frame_locked = true;
  terrain.scale.x = terrain.scale.y = terrain.scale.z = 1.0;
  terrain.color = toColor(world.spec().terrain.color);
  // Every other vertex keeps the marker small; the shape of the hills survives.
  const Terrain& t = world.terrain();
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
  for (const Primitive& p : world.primitives()) {
    const auto& cls = world.spec().classes[p.class_index];
    visualization_msgs::Marker m;
    m.header.frame_id = frame;
    m.ns = cls.name;
    m.id = id++;
    m.frame_locked = true;  // re-placed as tf changes (map -> odom moves at resets)
    m.color = toColor(cls.parts[p.part_index].color);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.translation() = p.base + Eigen::Vector3d(0, 0, 0.5 * p.height);
    m.pose = toPose(pose);
    switch (p.shape) {
      case Shape::Box:
        m.type = visualization_msgs::Marker::CUBE;
        m.scale.x = p.length;
        m.scale.y = p.width;
        break;
      case Shape::Sphere:
        m.type = visualization_msgs::Marker::SPHERE;
        m.scale.x = m.scale.y = 2 * p.radius;
        break;
      default:  // rviz has no cone: a cylinder of the cone's mean width stands in
        m.type = visualization_msgs::Marker::CYLINDER;
        m.scale.x = m.scale.y = p.shape == Shape::Cone ? p.radius : 2 * p.radius;
    }
    m.scale.z = p.height;
    array.markers.push_back(m);
  }
  return array;
}

}  // namespace husky_sim
