// Message <-> core conversions of hip_planner_node, ROS-message types only (no master,
// no node handle), so that gtests can feed them anything a topic can.
#pragma once

#include <XmlRpcValue.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <hip_msgs/CostGrid.h>
#include <hip_msgs/EpisodeStatus.h>
#include <hip_msgs/PredictControl.h>
#include <hip_msgs/ScoreTrajectories.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/time.h>
#include <std_msgs/ColorRGBA.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "hip_costmap/conversions.hpp"
#include "hip_costmap/cost_grid.hpp"
#include "hip_planner/navigator.hpp"
#include "hip_planner/navigator_params.hpp"

namespace hip_planner {

// A grid message that cannot be read as it says it is laid out (hip_costmap's, which
// also reads and writes the CostGrid message: hip_costmap::costGridOf).
using hip_costmap::MalformedGrid;

double yawOf(const geometry_msgs::Quaternion& q);
Pose2D poseOf(const nav_msgs::Odometry& odom);  // the planar pose of odom's pose
// A transform seen from above: its translation's x, y and its heading (tilt dropped).
Eigen::Isometry2d planarOf(const geometry_msgs::Transform& t);
// The base's planar pose as a PoseStamped (move_base's action feedback).
geometry_msgs::PoseStamped poseStampedOf(const Pose2D& pose, const ros::Time& stamp,
                                         const std::string& frame);
// Why a goal message cannot be taken before any transform (no frame, a position or
// orientation that is not finite), or nothing: a NaN must never reach the navigator.
std::optional<std::string> goalRefusal(const geometry_msgs::PoseStamped& goal);

// A geofence parameter, [x_min, x_max, y_min, y_max] (numbers, min < max); nullopt for
// anything else.
std::optional<Geofence> geofenceOf(const XmlRpc::XmlRpcValue& value);

// The learner's services. The library in the robot frame ("base_link"), x, y of each
// position, trajectory after trajectory (as hip_learner.scoring reads them).
hip_msgs::ScoreTrajectories::Request scoreRequest(const TrajectoryLibrary& library,
                                                  const ros::Time& stamp);
// A successful answer's log-likelihoods and unfamiliarity (call_ms is the caller's).
LearnerScores scoresOf(const hip_msgs::ScoreTrajectories::Response& response);
hip_msgs::PredictControl::Request controlRequest(const Eigen::Vector2d& goal_in_robot,
                                                 const ros::Time& stamp);
Command commandOf(const hip_msgs::PredictControl::Response& response);

// The cells of the message's raw_cost the robot cannot enter (cost_to_go.hpp's
// lethalCells); null when the message carries no raw_cost. Throws MalformedGrid
// when raw_cost does not fit the layout.
std::shared_ptr<const OccupancyGrid> lethalCellsOf(const hip_msgs::CostGrid& msg);
// The Oracle's global map: blocked where the occupancy is >= 50 (unknown, -1, is free).
// Throws MalformedGrid as hip_costmap::checkLayout.
OccupancyGrid occupancyGridOf(const nav_msgs::OccupancyGrid& msg);

// A parameter as navigator_params.hpp takes it: a number or a list of numbers;
// false for anything else (text, a dict, a list holding text).
bool paramValue(const XmlRpc::XmlRpcValue& value, ParamValue& out);

// The plan in `frame`, each pose stamped when the robot should be there.
nav_msgs::Path pathOf(const Trajectory& plan, const ros::Time& stamp, const std::string& frame);

// Blue (cheap) to red (costly) for t in [0, 1].
std_msgs::ColorRGBA costColor(double t);
// The library placed at `pose`, one line strip per trajectory coloured by its total cost
// at the last replan (namespace "library"), and again by each term alone ("library/learned",
// "library/costmap", "library/directive", "library/cost_to_go": rviz shows one at a time),
// the chosen one green and thicker, `height` above the odom plane; a sphere where the
// directive region aimed ("aim") and a text of phi and the learner's unfamiliarity ("phi").
visualization_msgs::MarkerArray libraryMarkers(const TrajectoryLibrary& library, const Plan& last,
                                               const Pose2D& pose, double height,
                                               const ros::Time& stamp, const std::string& frame);

// Recovery in rviz: an orange disc per place recovery marked blocked (namespace
// "recovery/blocked") and, while an attempt backs up, a text above the robot ("recovery":
// "recovery k of N"; deleted otherwise), `height` above the odom plane.
visualization_msgs::MarkerArray recoveryMarkers(const Navigator& navigator, const Pose2D& pose,
                                                double height, const ros::Time& stamp,
                                                const std::string& frame);

// The cost-to-go as a grid layer: 0..99 from the nearest to the farthest reachable cell,
// 100 where the robot cannot enter, -1 where the goal cannot be reached from.
nav_msgs::OccupancyGrid costToGoGrid(const CostToGo& cost_to_go, const ros::Time& stamp,
                                     const std::string& frame);

// What hip_msgs/EpisodeStatus says of the navigator now (the stamp and frame given).
hip_msgs::EpisodeStatus statusOf(const Navigator& navigator, Method method, const Pose2D& pose,
                                 const ros::Time& stamp, const std::string& frame);

}  // namespace hip_planner
