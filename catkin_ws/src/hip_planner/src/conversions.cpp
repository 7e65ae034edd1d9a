#include "hip_planner/conversions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hip_planner {

namespace {

bool number(const XmlRpc::XmlRpcValue& x, double& d) {
  auto& v = const_cast<XmlRpc::XmlRpcValue&>(x);  // XmlRpc's conversions are not const
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    d = static_cast<double>(v);
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    d = static_cast<int>(v);
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeBoolean) {
    d = static_cast<bool>(v) ? 1.0 : 0.0;  // a switch (adaptive_phi: true, as rqt writes it)
  } else {
    return false;
  }
  return true;
}

}  // namespace

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
}

Eigen::Isometry2d planarOf(const geometry_msgs::Transform& t) {
  Eigen::Isometry2d m = Eigen::Isometry2d::Identity();
  m.translation() << t.translation.x, t.translation.y;
  m.linear() = Eigen::Rotation2Dd(yawOf(t.rotation)).toRotationMatrix();
  return m;
}

std::optional<Geofence> geofenceOf(const XmlRpc::XmlRpcValue& value) {
  if (value.getType() != XmlRpc::XmlRpcValue::TypeArray) return std::nullopt;
  auto& list = const_cast<XmlRpc::XmlRpcValue&>(value);  // XmlRpc's access is not const
  if (list.size() != 4) return std::nullopt;
  double b[4];
  for (int i = 0; i < 4; ++i) {
    if (!number(list[i], b[i])) return std::nullopt;
  }
  if (!(b[0] < b[1] && b[2] < b[3])) return std::nullopt;
  return Geofence{b[0], b[1], b[2], b[3]};
}

hip_msgs::ScoreTrajectories::Request scoreRequest(const TrajectoryLibrary& library,
                                                  const ros::Time& stamp) {
  hip_msgs::ScoreTrajectories::Request r;
  r.header.stamp = stamp;
  r.header.frame_id = "base_link";
  r.num_trajectories = library.size();
  r.horizon = library.horizon();
  r.positions.reserve(library.size() * library.horizon() * 2);
  for (const Trajectory& t : library.trajectories()) {
    for (const Eigen::Vector2d& p : t.positions) {
      r.positions.push_back(static_cast<float>(p.x()));
      r.positions.push_back(static_cast<float>(p.y()));
    }
  }
  return r;
}

LearnerScores scoresOf(const hip_msgs::ScoreTrajectories::Response& response) {
  LearnerScores out;
  out.log_likelihoods =
      std::vector<double>(response.log_likelihoods.begin(), response.log_likelihoods.end());
  out.unfamiliarity = response.unfamiliarity;
  out.image_age = response.image_age;
  out.note = response.message;
  return out;
}

hip_msgs::PredictControl::Request controlRequest(const Eigen::Vector2d& goal_in_robot,
                                                 const ros::Time& stamp) {
  hip_msgs::PredictControl::Request r;
  r.header.stamp = stamp;
  r.header.frame_id = "base_link";
  r.goal_x = goal_in_robot.x();
  r.goal_y = goal_in_robot.y();
  return r;
}

Command commandOf(const hip_msgs::PredictControl::Response& response) {
  return Command{response.linear, response.angular};
}

Pose2D poseOf(const nav_msgs::Odometry& odom) {
  return Pose2D{odom.pose.pose.position.x, odom.pose.pose.position.y,
                yawOf(odom.pose.pose.orientation)};
}

std::shared_ptr<const OccupancyGrid> lethalCellsOf(const hip_msgs::CostGrid& msg) {
  const std::vector<std::uint8_t>& raw = hip_costmap::rawCostOf(msg);
  if (raw.empty()) return nullptr;
  return std::make_shared<const OccupancyGrid>(
      lethalCells(raw, static_cast<int>(msg.info.width), static_cast<int>(msg.info.height),
                  Eigen::Vector2d(msg.info.origin.position.x, msg.info.origin.position.y),
                  msg.info.resolution));
}

OccupancyGrid occupancyGridOf(const nav_msgs::OccupancyGrid& msg) {
  hip_costmap::checkLayout(msg.info, msg.data.size(), "global map");
  OccupancyGrid grid;
  grid.origin = Eigen::Vector2d(msg.info.origin.position.x, msg.info.origin.position.y);
  grid.resolution = msg.info.resolution;
  grid.width = static_cast<int>(msg.info.width);
  grid.height = static_cast<int>(msg.info.height);
  grid.data.resize(msg.data.size());
  for (std::size_t k = 0; k < msg.data.size(); ++k) grid.data[k] = msg.data[k] >= 50;
  return grid;
}

bool paramValue(const XmlRpc::XmlRpcValue& value, ParamValue& out) {
  out.clear();
  double d = 0.0;
  if (number(value, d)) {
    out.push_back(d);
    return true;
  }
  if (value.getType() != XmlRpc::XmlRpcValue::TypeArray) return false;
  auto& list = const_cast<XmlRpc::XmlRpcValue&>(value);
  for (int i = 0; i < list.size(); ++i) {
    if (!number(list[i], d)) return false;
    out.push_back(d);
  }
  return true;
}

geometry_msgs::PoseStamped poseStampedOf(const Pose2D& pose, const ros::Time& stamp,
                                         const std::string& frame) {
  geometry_msgs::PoseStamped p;
  p.header.stamp = stamp;
  p.header.frame_id = frame;
  p.pose.position.x = pose.x;
  p.pose.position.y = pose.y;
  p.pose.orientation.z = std::sin(0.5 * pose.yaw);
  p.pose.orientation.w = std::cos(0.5 * pose.yaw);
  return p;
}

std::optional<std::string> goalRefusal(const geometry_msgs::PoseStamped& goal) {
  const auto& p = goal.pose.position;
  const auto& q = goal.pose.orientation;
  auto text = [](double v) { return std::to_string(v); };
  if (goal.header.frame_id.empty()) return std::string("the goal has no frame_id");
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
    return "the goal's position (" + text(p.x) + ", " + text(p.y) + ", " + text(p.z) +
           ") is not finite";
  }
  if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w)) {
    return std::string("the goal's orientation is not finite");
  }
  return std::nullopt;
}

nav_msgs::Path pathOf(const Trajectory& plan, const ros::Time& stamp, const std::string& frame) {
  nav_msgs::Path path;
  path.header.stamp = stamp;
  path.header.frame_id = frame;
  for (std::size_t k = 0; k < plan.positions.size(); ++k) {
    geometry_msgs::PoseStamped p;
    p.header.stamp = stamp + ros::Duration(plan.dt * (k + 1));
    p.header.frame_id = frame;
    p.pose.position.x = plan.positions[k].x();
    p.pose.position.y = plan.positions[k].y();
    p.pose.orientation.w = 1.0;
    path.poses.push_back(p);
  }
  return path;
}

std_msgs::ColorRGBA costColor(double t) {
  std_msgs::ColorRGBA c;
  t = std::clamp(t, 0.0, 1.0);
  c.r = static_cast<float>(t);
  c.g = static_cast<float>(0.2 * (1 - t));
  c.b = static_cast<float>(1 - t);
  c.a = 0.6f;
  return c;
}

namespace {

// Trajectory k's value of one term (TrajectoryCost's fields, by name).
double termOf(const TrajectoryCost& c, const std::string& term) {
  if (term == "learned") return c.learned;
  if (term == "costmap") return c.costmap;
  if (term == "directive") return c.directive;
  if (term == "cost_to_go") return c.cost_to_go;
  return c.total;
}

// A marker with the fields every one of ours sets: header, namespace, id, type, and an
// identity orientation.
visualization_msgs::Marker marker(const ros::Time& stamp, const std::string& frame,
                                  const std::string& ns, int type, int id = 0) {
  visualization_msgs::Marker m;
  m.header.stamp = stamp;
  m.header.frame_id = frame;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.pose.orientation.w = 1.0;
  return m;
}

}  // namespace

visualization_msgs::MarkerArray libraryMarkers(const TrajectoryLibrary& library, const Plan& last,
                                               const Pose2D& pose, double height,
                                               const ros::Time& stamp, const std::string& frame) {
  visualization_msgs::MarkerArray array;
  if (last.costs.size() != library.size()) return array;
  std::vector<Trajectory> placed;
  for (std::size_t k = 0; k < library.size(); ++k) placed.push_back(library[k].placedAt(pose));
  for (const std::string term : {"total", "learned", "costmap", "directive", "cost_to_go"}) {
    double lo = INFINITY, hi = -INFINITY;
    for (const TrajectoryCost& c : last.costs) {
      const double v = termOf(c, term);
      if (!std::isfinite(v)) continue;  // the learned term without the learner
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    for (std::size_t k = 0; k < library.size(); ++k) {
      visualization_msgs::Marker m =
          marker(stamp, frame, term == "total" ? std::string("library") : "library/" + term,
                 visualization_msgs::Marker::LINE_STRIP, static_cast<int>(k));
      m.scale.x = k == last.index ? 0.08 : 0.02;
      const double v = termOf(last.costs[k], term);
      m.color = costColor(hi > lo && std::isfinite(v) ? (v - lo) / (hi - lo) : 0.0);
      if (k == last.index) m.color.g = 1.0f, m.color.r = m.color.b = 0.f, m.color.a = 1.f;
      geometry_msgs::Point start;
      start.x = pose.x;
      start.y = pose.y;
      start.z = height;
      m.points.push_back(start);
      for (const Eigen::Vector2d& p : placed[k].positions) {
        geometry_msgs::Point q;
        q.x = p.x();
        q.y = p.y();
        q.z = height;
        m.points.push_back(q);
      }
      array.markers.push_back(m);
    }
  }
  visualization_msgs::Marker aim = marker(stamp, frame, "aim", visualization_msgs::Marker::SPHERE);
  aim.pose.position.x = last.aim.x();
  aim.pose.position.y = last.aim.y();
  aim.pose.position.z = height;
  aim.scale.x = aim.scale.y = aim.scale.z = 0.3;
  aim.color.r = aim.color.g = 1.0f;
  aim.color.a = 0.9f;
  array.markers.push_back(aim);
  visualization_msgs::Marker text = aim;
  text.ns = "phi";
  text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  text.pose.position.x = pose.x;
  text.pose.position.y = pose.y;
  text.pose.position.z = height + 0.8;
  text.scale.x = text.scale.y = 0.0;
  text.scale.z = 0.35;
  text.color.b = 1.0f;
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "phi %.2f  unfamiliarity %.2f", last.phi,
                last.unfamiliarity);
  text.text = buffer;
  array.markers.push_back(text);
  return array;
}

visualization_msgs::MarkerArray recoveryMarkers(const Navigator& navigator, const Pose2D& pose,
                                                double height, const ros::Time& stamp,
                                                const std::string& frame) {
  visualization_msgs::MarkerArray array;
  // The previous goal's discs go.
  visualization_msgs::Marker clear = marker(stamp, frame, "recovery/blocked", 0);
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  const std::vector<BlockedDisc>& discs = navigator.recovery().blocked();
  for (std::size_t k = 0; k < discs.size(); ++k) {
    visualization_msgs::Marker m =
        marker(stamp, frame, "recovery/blocked", visualization_msgs::Marker::CYLINDER,
               static_cast<int>(k));
    m.pose.position.x = discs[k].centre.x();
    m.pose.position.y = discs[k].centre.y();
    m.pose.position.z = height / 2;
    m.scale.x = m.scale.y = 2 * discs[k].radius;
    m.scale.z = height;
    m.color.r = 1.0f;
    m.color.g = 0.5f;
    m.color.a = 0.6f;
    array.markers.push_back(m);
  }
  visualization_msgs::Marker text =
      marker(stamp, frame, "recovery", visualization_msgs::Marker::TEXT_VIEW_FACING);
  const NavigatorStatus& s = navigator.status();
  if (s.recovering) {
    text.pose.position.x = pose.x;
    text.pose.position.y = pose.y;
    text.pose.position.z = height + 1.3;
    text.scale.z = 0.35;
    text.color.r = 1.0f;
    text.color.g = 0.5f;
    text.color.a = 1.0f;
    text.text = "recovery " + std::to_string(s.recoveries) + " of " +
                std::to_string(navigator.params().recovery.max_attempts);
  } else {
    text.action = visualization_msgs::Marker::DELETE;
  }
  array.markers.push_back(text);
  return array;
}

nav_msgs::OccupancyGrid costToGoGrid(const CostToGo& cost_to_go, const ros::Time& stamp,
                                     const std::string& frame) {
  const OccupancyGrid& g = cost_to_go.grid();
  nav_msgs::OccupancyGrid out;
  out.header.stamp = stamp;
  out.header.frame_id = frame;
  out.info.resolution = static_cast<float>(g.resolution);
  out.info.width = static_cast<std::uint32_t>(g.width);
  out.info.height = static_cast<std::uint32_t>(g.height);
  out.info.origin.position.x = g.origin.x();
  out.info.origin.position.y = g.origin.y();
  out.info.origin.orientation.w = 1.0;
  const std::vector<float>& d = cost_to_go.distances();
  float lo = INFINITY, hi = -INFINITY;
  for (const float v : d) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  out.data.resize(d.size());
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (g.data[k]) {
      out.data[k] = 100;
    } else if (!std::isfinite(d[k])) {
      out.data[k] = -1;
    } else {
      out.data[k] =
          static_cast<std::int8_t>(hi > lo ? std::lround(99.0 * (d[k] - lo) / (hi - lo)) : 0);
    }
  }
  return out;
}

hip_msgs::EpisodeStatus statusOf(const Navigator& navigator, Method method, const Pose2D& pose,
                                 const ros::Time& stamp, const std::string& frame) {
  const NavigatorStatus& n = navigator.status();
  hip_msgs::EpisodeStatus s;
  s.header.stamp = stamp;
  s.header.frame_id = frame;
  s.state = static_cast<std::uint8_t>(n.state);
  s.failure = static_cast<std::uint8_t>(n.failure);
  s.method = toString(method);
  s.phi = static_cast<float>(n.phi);
  s.unfamiliarity = static_cast<float>(n.unfamiliarity);
  s.image_age = static_cast<float>(n.image_age);
  s.learner_available = n.learner_available;
  s.goal.x = navigator.goal().x();
  s.goal.y = navigator.goal().y();
  s.position.x = pose.x;
  s.position.y = pose.y;
  s.distance_to_goal = static_cast<float>(n.distance_to_goal);
  s.elapsed = static_cast<float>(n.elapsed);
  s.path_length = static_cast<float>(n.path_length);
  s.replans = n.replans;
  s.recoveries = n.recoveries;
  s.recovering = n.recovering;
  s.plan_cycle_ms = static_cast<float>(n.plan_cycle_ms);
  s.learner_call_ms = static_cast<float>(n.learner_call_ms);
  const Plan& last = navigator.lastPlan();
  if (!last.costs.empty()) {
    const TrajectoryCost& c = last.costs[last.index];
    s.chosen.index = static_cast<std::uint32_t>(last.index);
    s.chosen.directive = static_cast<float>(c.directive);
    s.chosen.learned = static_cast<float>(c.learned);
    s.chosen.costmap = static_cast<float>(c.costmap);
    s.chosen.total = static_cast<float>(c.total);
  }
  s.message = n.message;
  s.goal_refused = n.goal_refused;
  return s;
}

}  // namespace hip_planner
