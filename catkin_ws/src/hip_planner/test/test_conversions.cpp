#include <gtest/gtest.h>
#include <tf2/LinearMath/Quaternion.h>

#include <cmath>

#include "hip_planner/conversions.hpp"

using namespace hip_planner;

namespace {

hip_msgs::CostGrid costGrid(int width, int height, std::size_t values) {
  hip_msgs::CostGrid msg;
  msg.info.width = width;
  msg.info.height = height;
  msg.info.resolution = 0.1f;
  msg.info.origin.position.x = -2.0;
  msg.info.origin.position.y = 1.0;
  msg.data.assign(values, 0.5f);
  msg.max_cost = 6.4f;
  msg.unknown_cost = 0.25f;
  return msg;
}

TrajectoryLibrary twoLines() {
  Trajectory ahead, left;
  for (int k = 1; k <= 10; ++k) {
    ahead.positions.emplace_back(0.2 * k, 0.0);
    left.positions.emplace_back(0.0, 0.2 * k);
  }
  return TrajectoryLibrary({ahead, left});
}

}  // namespace

TEST(Conversions, OdometryGivesThePlanarPose) {
  nav_msgs::Odometry odom;
  odom.pose.pose.position.x = 1.5;
  odom.pose.pose.position.y = -2.0;
  tf2::Quaternion q;
  q.setRPY(0.1, -0.2, 0.7);  // tilt does not change the heading
  odom.pose.pose.orientation.x = q.x();
  odom.pose.pose.orientation.y = q.y();
  odom.pose.pose.orientation.z = q.z();
  odom.pose.pose.orientation.w = q.w();
  const Pose2D p = poseOf(odom);
  EXPECT_DOUBLE_EQ(p.x, 1.5);
  EXPECT_DOUBLE_EQ(p.y, -2.0);
  EXPECT_NEAR(p.yaw, 0.7, 1e-9);
}

TEST(Conversions, AGlobalMapWhoseDataDoesNotMatchItsSizeIsRefused) {
  nav_msgs::OccupancyGrid map;
  map.info.width = 2;
  map.info.height = 2;
  map.info.resolution = 0.25f;
  map.data = {0, 100, -1};
  EXPECT_THROW(occupancyGridOf(map), MalformedGrid);
}

TEST(Conversions, TheCostGridsLethalCellsComeFromItsRawCost) {
  hip_msgs::CostGrid msg = costGrid(4, 3, 12);
  EXPECT_EQ(lethalCellsOf(msg), nullptr);  // no raw_cost: none known
  msg.raw_cost.assign(12, 0);
  msg.raw_cost[1 * 4 + 2] = 254;
  msg.raw_cost[0] = 253;
  msg.raw_cost[5] = 255;  // unknown: passable
  const auto lethal = lethalCellsOf(msg);
  ASSERT_NE(lethal, nullptr);
  EXPECT_EQ(lethal->width, 4);
  EXPECT_DOUBLE_EQ(lethal->origin.x(), msg.info.origin.position.x);
  EXPECT_TRUE(lethal->isBlocked(2, 1));
  EXPECT_TRUE(lethal->isBlocked(0, 0));
  EXPECT_FALSE(lethal->isBlocked(1, 1));
  msg.raw_cost.pop_back();
  EXPECT_THROW(lethalCellsOf(msg), MalformedGrid);
}

TEST(Conversions, TheGlobalMapIsBlockedFromFiftyAndUnknownIsFree) {
  nav_msgs::OccupancyGrid map;
  map.info.width = 2;
  map.info.height = 2;
  map.info.resolution = 0.25f;
  map.data = {0, 100, -1, 50};
  const OccupancyGrid grid = occupancyGridOf(map);
  EXPECT_EQ(grid.data, (std::vector<std::uint8_t>{0, 1, 0, 1}));
}

TEST(Conversions, ParameterValuesAreNumbersOrListsOfNumbers) {
  ParamValue out;
  XmlRpc::XmlRpcValue one(2), real(0.5), text("fast"), list;
  list.setSize(2);
  list[0] = 15;
  list[1] = 60.0;
  EXPECT_TRUE(paramValue(one, out));
  EXPECT_EQ(out, ParamValue{2.0});
  EXPECT_TRUE(paramValue(real, out));
  EXPECT_EQ(out, ParamValue{0.5});
  EXPECT_TRUE(paramValue(list, out));
  EXPECT_EQ(out, (ParamValue{15.0, 60.0}));
  EXPECT_FALSE(paramValue(text, out));
  XmlRpc::XmlRpcValue on(true);  // a switch as dynamic_reconfigure writes it
  EXPECT_TRUE(paramValue(on, out));
  EXPECT_EQ(out, ParamValue{1.0});
  list[1] = "sixty";
  EXPECT_FALSE(paramValue(list, out));
}

TEST(Conversions, ThePathIsStampedWhenTheRobotShouldBeThere) {
  Trajectory plan;
  plan.dt = 0.2;
  plan.positions = {{1.0, 0.0}, {2.0, 0.5}};
  const nav_msgs::Path path = pathOf(plan, ros::Time(10.0), "odom");
  ASSERT_EQ(path.poses.size(), 2u);
  EXPECT_EQ(path.header.frame_id, "odom");
  EXPECT_DOUBLE_EQ(path.poses[1].header.stamp.toSec(), 10.4);
  EXPECT_DOUBLE_EQ(path.poses[1].pose.position.y, 0.5);
}

TEST(Conversions, LibraryMarkersStartAtTheRobotAndHighlightTheChoice) {
  const TrajectoryLibrary library = twoLines();
  Plan last;
  last.index = 1;
  last.costs.resize(2);
  last.costs[0].total = 10.0;
  last.costs[1].total = 2.0;
  const Pose2D robot{3.0, 4.0, M_PI / 2};
  last.costs[0].learned = -5.0;  // the learner prefers the one the total does not
  last.costs[1].learned = 5.0;
  last.aim = Eigen::Vector2d(2.0, 7.0);
  const auto markers = libraryMarkers(library, last, robot, 1.2, ros::Time(1.0), "odom");
  // Five colourings of the two trajectories, the aim and the text.
  ASSERT_EQ(markers.markers.size(), 2u * 5 + 2);
  const auto& chosen = markers.markers[1];
  EXPECT_EQ(chosen.ns, "library");
  EXPECT_GT(chosen.scale.x, markers.markers[0].scale.x);
  EXPECT_FLOAT_EQ(chosen.color.g, 1.0f);
  EXPECT_FLOAT_EQ(markers.markers[0].color.r, 1.0f);  // the costliest is red
  EXPECT_EQ(markers.markers[2].ns, "library/learned");
  EXPECT_FLOAT_EQ(markers.markers[2].color.r, 0.0f);  // by the learned term: the cheapest
  EXPECT_EQ(markers.markers[10].ns, "aim");
  EXPECT_DOUBLE_EQ(markers.markers[10].pose.position.y, 7.0);
  EXPECT_EQ(markers.markers[11].text.rfind("phi ", 0), 0u);
  ASSERT_EQ(chosen.points.size(), 11u);
  EXPECT_DOUBLE_EQ(chosen.points[0].x, 3.0);
  // "Left" in the robot frame is -x in the world when the robot faces +y.
  EXPECT_NEAR(chosen.points[10].x, 1.0, 1e-9);
  EXPECT_NEAR(chosen.points[10].y, 4.0, 1e-9);
  EXPECT_DOUBLE_EQ(chosen.points[10].z, 1.2);
  last.costs.resize(1);  // costs of another library: nothing to draw
  EXPECT_TRUE(libraryMarkers(library, last, robot, 1.2, ros::Time(1.0), "odom").markers.empty());
}

TEST(Conversions, TheCostToGoLayerRanksReachableCellsAndMarksTheRest) {
  OccupancyGrid g;
  g.resolution = 1.0;
  g.width = 4;
  g.height = 1;
  g.data = {0, 0, 1, 0};  // the goal's side is cut off by cell 2
  const CostToGo c(g, {0.5, 0.5});
  const nav_msgs::OccupancyGrid layer = costToGoGrid(c, ros::Time(2.0), "odom");
  EXPECT_EQ(layer.info.width, 4u);
  EXPECT_EQ(layer.data, (std::vector<std::int8_t>{0, 99, 100, -1}));
}

TEST(Conversions, TheStatusCarriesTheNavigatorsState) {
  NavigatorParams params;
  params.method = Method::Straight;
  Navigator nav(params, twoLines());
  nav.setGoal(Eigen::Vector2d(NAN, 0.0), 0.0);  // refused at once
  const hip_msgs::EpisodeStatus s =
      statusOf(nav, Method::Straight, Pose2D{1.0, 2.0, 0.0}, ros::Time(5.0), "odom");
  EXPECT_EQ(s.state, hip_msgs::EpisodeStatus::FAILED);
  EXPECT_EQ(s.failure, hip_msgs::EpisodeStatus::UNREACHABLE);
  EXPECT_EQ(s.method, "straight");
  EXPECT_DOUBLE_EQ(s.position.y, 2.0);
  EXPECT_EQ(s.header.frame_id, "odom");
  EXPECT_FALSE(s.message.empty());
}

TEST(Conversions, ARefusedGoalIsInTheStatusAndLeavesTheEpisodeAsItWas) {
  NavigatorParams params;
  params.method = Method::Straight;
  Navigator nav(params, twoLines());
  nav.setGoal(Eigen::Vector2d(5.0, 0.0), 0.0);
  nav.refuseGoal("the goal's position (0, nan, 0) is not finite");
  hip_msgs::EpisodeStatus s = statusOf(nav, Method::Straight, Pose2D{}, ros::Time(1.0), "odom");
  EXPECT_EQ(s.state, hip_msgs::EpisodeStatus::ACTIVE);
  EXPECT_DOUBLE_EQ(s.goal.x, 5.0);
  EXPECT_EQ(s.goal_refused, "the goal's position (0, nan, 0) is not finite");
  nav.cancel("goal cancelled by its action client");
  s = statusOf(nav, Method::Straight, Pose2D{}, ros::Time(2.0), "odom");
  EXPECT_EQ(s.state, hip_msgs::EpisodeStatus::IDLE);
  EXPECT_EQ(s.message, "goal cancelled by its action client");
  nav.setGoal(Eigen::Vector2d(1.0, 0.0), 3.0);  // a goal taken clears the refusal
  EXPECT_TRUE(
      statusOf(nav, Method::Straight, Pose2D{}, ros::Time(3.0), "odom").goal_refused.empty());
}

TEST(Conversions, GoalsThatAreNotFiniteOrHaveNoFrameAreRefusedByName) {
  geometry_msgs::PoseStamped goal;
  goal.header.frame_id = "map";
  goal.pose.position.x = 3.0;
  goal.pose.orientation.w = 1.0;
  EXPECT_FALSE(goalRefusal(goal));
  goal.pose.position.y = NAN;
  ASSERT_TRUE(goalRefusal(goal));
  EXPECT_NE(goalRefusal(goal)->find("position (3.000000, nan"), std::string::npos);
  goal.pose.position.y = 0.0;
  goal.pose.orientation.z = INFINITY;
  EXPECT_NE(goalRefusal(goal)->find("orientation"), std::string::npos);
  goal.pose.orientation.z = 0.0;
  goal.header.frame_id.clear();
  EXPECT_EQ(*goalRefusal(goal), "the goal has no frame_id");
}

TEST(Conversions, TheFeedbackPoseKeepsTheHeading) {
  const geometry_msgs::PoseStamped p =
      poseStampedOf(Pose2D{1.0, -2.0, 2.5}, ros::Time(4.0), "odom");
  EXPECT_EQ(p.header.frame_id, "odom");
  EXPECT_DOUBLE_EQ(p.pose.position.y, -2.0);
  EXPECT_NEAR(yawOf(p.pose.orientation), 2.5, 1e-9);
}

TEST(Conversions, RecoveryIsInTheStatusAndInRviz) {
  // Costmap-only pushing against what no grid shows: a stall, then recovery backs up.
  NavigatorParams params;
  params.method = Method::Costmap;
  params.recovery.enabled = true;
  Navigator nav(params, twoLines());
  nav.setGoal({10, 0}, 0.0);
  Perception p;
  p.costmap = [](const std::vector<Eigen::Vector2d>& ps, std::vector<float>& out) {
    out.assign(ps.size(), 0.f);
  };
  const Pose2D wedged{0, 0, 0};
  double t = 0;
  while (!nav.status().recovering && t < 5) nav.update(t += 0.1, wedged, 0.1, p);
  ASSERT_TRUE(nav.status().recovering);
  const hip_msgs::EpisodeStatus s = statusOf(nav, Method::Costmap, wedged, ros::Time(t), "map");
  EXPECT_EQ(s.recoveries, 1u);
  EXPECT_TRUE(s.recovering);
  EXPECT_EQ(s.message.rfind("recovery 1 of 3 (stalled", 0), 0u) << s.message;
  const visualization_msgs::MarkerArray m = recoveryMarkers(nav, wedged, 1.2, ros::Time(t), "odom");
  ASSERT_EQ(m.markers.size(), 3u);  // clear the last goal's, one disc, the text
  EXPECT_EQ(m.markers[0].action, visualization_msgs::Marker::DELETEALL);
  EXPECT_EQ(m.markers[1].ns, "recovery/blocked");
  EXPECT_NEAR(m.markers[1].pose.position.x, params.recovery.blocked_ahead, 1e-6);
  EXPECT_DOUBLE_EQ(m.markers[1].scale.x, 2 * params.recovery.blocked_radius);
  EXPECT_EQ(m.markers[2].text, "recovery 1 of 3");
  // A new goal forgets the discs, and the text goes.
  nav.setGoal({-10, 0}, t);
  const visualization_msgs::MarkerArray after =
      recoveryMarkers(nav, wedged, 1.2, ros::Time(t), "odom");
  ASSERT_EQ(after.markers.size(), 2u);
  EXPECT_EQ(after.markers[1].action, visualization_msgs::Marker::DELETE);
}

TEST(Conversions, ATransformSeenFromAboveKeepsItsHeadingAndDropsItsTilt) {
  geometry_msgs::Transform t;
  t.translation.x = 3.0;
  t.translation.y = -1.0;
  t.translation.z = 7.0;
  tf2::Quaternion q;
  q.setRPY(0.2, 0.1, 1.2);
  t.rotation.x = q.x();
  t.rotation.y = q.y();
  t.rotation.z = q.z();
  t.rotation.w = q.w();
  const Eigen::Isometry2d m = planarOf(t);
  EXPECT_DOUBLE_EQ(m.translation().x(), 3.0);
  EXPECT_NEAR(Eigen::Rotation2Dd(m.linear()).angle(), 1.2, 1e-9);
}

TEST(Conversions, AGeofenceIsFourOrderedNumbersOrNone) {
  XmlRpc::XmlRpcValue v;
  v[0] = -10.0;
  v[1] = 10;  // an int is a number too
  v[2] = -5.0;
  v[3] = 5.0;
  const std::optional<Geofence> fence = geofenceOf(v);
  ASSERT_TRUE(fence);
  EXPECT_DOUBLE_EQ(fence->x_max, 10.0);
  EXPECT_TRUE(fence->contains(Eigen::Vector2d(9.0, -4.0)));
  XmlRpc::XmlRpcValue reversed = v;
  reversed[0] = 20.0;  // x_min > x_max
  EXPECT_FALSE(geofenceOf(reversed));
  XmlRpc::XmlRpcValue text = v;
  text[2] = std::string("south");
  EXPECT_FALSE(geofenceOf(text));
  XmlRpc::XmlRpcValue three;
  three[0] = 0.0;
  three[1] = 1.0;
  three[2] = 2.0;
  EXPECT_FALSE(geofenceOf(three));
  EXPECT_FALSE(geofenceOf(XmlRpc::XmlRpcValue(4.0)));
}

TEST(Conversions, TheScoreRequestListsEachTrajectorysPositionsInTurn) {
  const TrajectoryLibrary library = twoLines();
  const auto r = scoreRequest(library, ros::Time(5.0));
  EXPECT_EQ(r.header.frame_id, "base_link");
  EXPECT_EQ(r.num_trajectories, 2u);
  EXPECT_EQ(r.horizon, 10u);
  ASSERT_EQ(r.positions.size(), 2u * 10 * 2);
  EXPECT_FLOAT_EQ(r.positions[2 * 3], 0.2f * 4);       // ahead, 4th position: x
  EXPECT_FLOAT_EQ(r.positions[20 + 2 * 3 + 1], 0.8f);  // left, 4th position: y
  hip_msgs::ScoreTrajectories::Response answer;
  answer.success = true;
  answer.log_likelihoods = {-1.5f, 2.0f};
  answer.unfamiliarity = 1.25f;
  const LearnerScores scores = scoresOf(answer);
  ASSERT_TRUE(scores.log_likelihoods);
  EXPECT_EQ(*scores.log_likelihoods, (std::vector<double>{-1.5, 2.0}));
  EXPECT_DOUBLE_EQ(scores.unfamiliarity, 1.25);
  const auto c = controlRequest(Eigen::Vector2d(1.5, -0.5), ros::Time(5.0));
  EXPECT_DOUBLE_EQ(c.goal_y, -0.5);
  hip_msgs::PredictControl::Response control;
  control.linear = 0.75;
  control.angular = -1.5;
  EXPECT_DOUBLE_EQ(commandOf(control).w, -1.5);
}
