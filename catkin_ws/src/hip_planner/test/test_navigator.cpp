#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "hip_planner/navigator.hpp"
#include "hip_planner/navigator_params.hpp"

using namespace hip_planner;

namespace {

// Arcs of 2 s at 1 m/s with yaw rates from -1 to 1 rad/s, 10 positions each.
TrajectoryLibrary arcs() {
  std::vector<Trajectory> ts;
  for (double w = -1.0; w <= 1.0 + 1e-9; w += 0.25) {
    Trajectory t;
    double x = 0, y = 0, yaw = 0;
    for (int k = 0; k < 10; ++k) {
      for (int s = 0; s < 20; ++s) {  // 0.01 s steps
        x += 0.01 * std::cos(yaw);
        y += 0.01 * std::sin(yaw);
        yaw += 0.01 * w;
      }
      t.positions.emplace_back(x, y);
    }
    ts.push_back(t);
  }
  return TrajectoryLibrary(ts);
}

// A unicycle that follows the commands exactly, at the 10 Hz control rate.
struct Unicycle {
  Pose2D pose;
  double time = 0;
  Command step(Navigator& nav, const Perception& perception) {
    const Command c = nav.update(time, pose, 0.1, perception);
    pose.x += 0.1 * c.v * std::cos(pose.yaw);
    pose.y += 0.1 * c.v * std::sin(pose.yaw);
    pose.yaw += 0.1 * c.w;
    time += 0.1;
    return c;
  }
  void run(Navigator& nav, const Perception& perception, double seconds) {
    for (int k = 0; k < seconds * 10 && nav.active(); ++k) step(nav, perception);
  }
};

NavigatorParams with(Method method) {
  NavigatorParams p;
  p.method = method;
  return p;
}

// A cost grid of open ground: every position costs 0.
Perception openGround() {
  Perception p;
  p.costmap = [](const std::vector<Eigen::Vector2d>& ps, std::vector<float>& out) {
    out.assign(ps.size(), 0.f);
  };
  return p;
}

// A lethal grid of 20 x 20 m at 0.1 m, centred on the odom origin, with nothing lethal.
std::shared_ptr<OccupancyGrid> emptyGrid() {
  auto g = std::make_shared<OccupancyGrid>();
  g->origin = {-10, -10};
  g->resolution = 0.1;
  g->width = g->height = 200;
  g->data.assign(g->cells(), 0);
  return g;
}

// An obstacle no sensor reports: the robot cannot pass x = 3 for |y| < 10 (a wall below
// the LiDAR's lowest beam; the caller stops the robot there). The grids say open ground.
Perception unseenWall() {
  Perception p = openGround();
  p.lethal = emptyGrid();
  return p;
}

}  // namespace

TEST(Navigator, StraightReachesTheGoalAndCountsItsReplans) {
  Navigator nav(with(Method::Straight), arcs());
  nav.setGoal({8, 3}, 0.0);
  Unicycle robot;
  robot.run(nav, {}, 60);
  const NavigatorStatus& s = nav.status();
  EXPECT_EQ(s.state, EpisodeState::Succeeded);
  EXPECT_LT(s.distance_to_goal, 1.0);
  EXPECT_NEAR(s.path_length, std::hypot(8, 3) - 1.0, 0.6);
  EXPECT_NEAR(s.replans, s.elapsed, 1.5);  // one per second
  EXPECT_TRUE(std::isnan(s.phi));          // no eq. 1
}

// Episodes skip perception no replan reads (hip_eval's grid updates) on this answer.
TEST(Navigator, ReplanDueSaysWhichUpdatesReplan) {
  for (Method method : {Method::Costmap, Method::Straight}) {
    Navigator nav(with(method), arcs());
    nav.setGoal({20, 0}, 0.0);
    Unicycle robot;
    int replans = 0, steps = 0;
    for (; steps < 150 && nav.active(); ++steps) {
      const bool due = nav.replanDue(robot.time);
      EXPECT_EQ(due, nav.replanDue(robot.time));  // asking changes nothing
      robot.step(nav, openGround());
      EXPECT_EQ(due, nav.replanned()) << toString(method) << " at " << robot.time;
      replans += nav.replanned();
    }
    EXPECT_GT(replans, 5);
    EXPECT_LT(replans, steps / 2);  // not at every step: the answer is not trivial
  }
}

TEST(Navigator, HipFallsBackToTheCostmapWhileTheLearnerIsAwayAndSaysWhy) {
  Navigator nav(with(Method::Hip), arcs());
  nav.setGoal({20, 0}, 0.0);
  Unicycle robot;
  bool learner_up = false;
  Perception p = openGround();
  p.score = [&](const TrajectoryLibrary& l) {
    LearnerScores s;
    s.call_ms = 3.0;
    if (learner_up) {
      s.log_likelihoods = std::vector<double>(l.size(), 10.0);
    } else {
      s.why = "scoring service /x is not available";
    }
    return s;
  };
  robot.step(nav, p);
  EXPECT_TRUE(nav.replanned());
  EXPECT_FALSE(nav.status().learner_available);
  EXPECT_EQ(nav.status().message, "costmap only: scoring service /x is not available");
  EXPECT_DOUBLE_EQ(nav.status().phi, 1.0);
  EXPECT_DOUBLE_EQ(nav.status().learner_call_ms, 3.0);
  EXPECT_GE(nav.status().plan_cycle_ms, 0.0);
  learner_up = true;
  for (int k = 0; k < 10; ++k) robot.step(nav, p);  // the next replan, 1 s later
  EXPECT_TRUE(nav.status().learner_available);
  EXPECT_TRUE(nav.status().message.empty());
  EXPECT_DOUBLE_EQ(nav.status().phi, 0.75);
  EXPECT_DOUBLE_EQ(nav.lastPlan().costs[0].learned, -10.0);
  robot.run(nav, p, 60);
  EXPECT_EQ(nav.status().state, EpisodeState::Succeeded);
}

TEST(Navigator, ReconfiguredPhiAndSpeedTakeEffectAtTheNextReplanAndBadValuesChangeNothing) {
  Navigator nav(with(Method::Hip), arcs());
  nav.setGoal({20, 0}, 0.0);
  Unicycle robot;
  Perception p = openGround();
  p.score = [](const TrajectoryLibrary& l) {
    LearnerScores s;
    s.log_likelihoods = std::vector<double>(l.size(), 10.0);
    s.image_age = 0.25;
    s.note = "scored on the last good frame; 2 frames refused since, the last: x";
    return s;
  };
  robot.step(nav, p);
  EXPECT_DOUBLE_EQ(nav.status().phi, 0.75);
  EXPECT_DOUBLE_EQ(nav.status().image_age, 0.25);
  EXPECT_NE(nav.status().message.find("learner: scored on the last good frame"), std::string::npos);
  NavigatorParams changed = with(Method::Hip);
  changed.planner.phi = 0.4;
  changed.pid.max_speed = 0.5;
  changed.recovery.enabled = !nav.recovery().params().enabled;
  changed.recovery.max_attempts = 4;
  nav.reconfigure(changed);
  EXPECT_EQ(nav.recovery().params().enabled, changed.recovery.enabled);  // what recovery acts on
  EXPECT_EQ(nav.recovery().params().max_attempts, 4);
  for (int k = 0; k < 10; ++k) robot.step(nav, p);  // the next replan
  EXPECT_DOUBLE_EQ(nav.status().phi, 0.4);
  EXPECT_TRUE(nav.active());
  double fastest = 0;
  for (int k = 0; k < 20; ++k) fastest = std::max(fastest, robot.step(nav, p).v);
  EXPECT_LE(fastest, 0.5 + 1e-9);
  NavigatorParams bad = changed;
  bad.planner.unfamiliarity_low = 3.0;  // above unfamiliarity_high
  EXPECT_THROW(nav.reconfigure(bad), std::invalid_argument);
  NavigatorParams oracle = changed;
  oracle.method = Method::Oracle;  // not a library method: its map is not subscribed
  EXPECT_THROW(nav.reconfigure(oracle), std::invalid_argument);
  NavigatorParams costmap = changed;
  costmap.method = Method::Costmap;
  nav.reconfigure(costmap);
  EXPECT_DOUBLE_EQ(nav.params().planner.phi, 0.4);  // as given; the method forces 1
  EXPECT_DOUBLE_EQ(nav.status().phi, 1.0);
}

TEST(Navigator, LibraryMethodsWaitWhileNothingIsKnownThenPlan) {
  // The first tick of an episode: no cost grid yet and (for HIP and the Learner) no
  // camera frame to score. A plan now would be blind: each stands still and says why.
  for (const Method method : {Method::Costmap, Method::Hip, Method::Learner}) {
    Navigator nav(with(method), arcs());
    nav.setGoal({20, 0}, 0.0);
    Unicycle robot;
    Perception nothing;
    nothing.score = [](const TrajectoryLibrary&) {
      LearnerScores s;
      s.why = "no camera image yet";
      return s;
    };
    const Command c = robot.step(nav, nothing);
    EXPECT_EQ(c.v, 0.0) << toString(method);
    EXPECT_EQ(nav.status().replans, 0u) << toString(method);  // a wait, not a plan
    EXPECT_EQ(nav.status().message, method == Method::Costmap
                                        ? "waits: no cost grid yet"
                                        : "waits: no camera image yet; no cost grid yet")
        << toString(method);
    EXPECT_TRUE(nav.replanDue(robot.time)) << toString(method);  // tries at the next tick
    // The grid comes: it plans on that tick and drives.
    robot.step(nav, openGround());
    EXPECT_EQ(nav.status().replans, 1u) << toString(method);
    EXPECT_GT(robot.step(nav, openGround()).v, 0.0) << toString(method);
  }
}

TEST(Navigator, OracleWaitsForItsMapThenGoesAroundTheWall) {
  Navigator nav(with(Method::Oracle), arcs());
  // 20 x 20 m; a wall across x = 10 from y = 0 to 15.
  OccupancyGrid g;
  g.resolution = 0.25;
  g.width = g.height = 80;
  g.data.assign(80 * 80, 0);
  for (int j = 0; j < 60; ++j) {
    for (int i = 39; i < 41; ++i) g.cell(i, j) = 1;
  }
  // The odom frame starts at (5, 5) of the map, turned by 90 degrees.
  Eigen::Isometry2d map_from_odom = Eigen::Isometry2d::Identity();
  map_from_odom.translation() << 5, 5;
  map_from_odom.linear() = Eigen::Rotation2Dd(M_PI / 2).toRotationMatrix();
  const Eigen::Vector2d goal_odom = map_from_odom.inverse() * Eigen::Vector2d(15, 5);
  nav.setGoal(goal_odom, 0.0);
  Unicycle robot;
  robot.pose.yaw = -M_PI / 2;  // facing +x of the map
  Perception p;
  p.map_from_odom = map_from_odom;
  const Command waiting = robot.step(nav, p);
  EXPECT_EQ(waiting.v, 0.0);
  EXPECT_EQ(nav.status().message, "oracle waits: no global map yet");
  nav.setGlobalMap(g);
  // The first tick after the map replans: waiting did not use up the replan slot.
  robot.step(nav, p);
  EXPECT_TRUE(nav.replanned());
  EXPECT_EQ(nav.status().message, "");
  double top = 0;
  for (int k = 0; k < 900 && nav.active(); ++k) {
    robot.step(nav, p);
    const Eigen::Vector2d in_map = map_from_odom * Eigen::Vector2d(robot.pose.x, robot.pose.y);
    top = std::max(top, in_map.y());
    if (in_map.y() < 15.0) {
      EXPECT_TRUE(std::abs(in_map.x() - 10.0) > 0.5) << in_map.transpose();
    }
  }
  EXPECT_EQ(nav.status().state, EpisodeState::Succeeded) << nav.status().message;
  EXPECT_GT(top, 15.0);  // over the wall's end
}

TEST(Navigator, TheEpisodeClockStartsAtTheFirstPoseAfterTheGoal) {
  // A goal from a launch parameter comes before any odometry (and, in lockstep,
  // before the simulated clock runs): its time counts from the first pose.
  Navigator nav(with(Method::Straight), arcs());
  nav.setGoal({8, 0}, 0.0);
  Unicycle robot;
  robot.time = 0.3;
  robot.step(nav, {});
  EXPECT_NEAR(nav.status().elapsed, 0.0, 1e-9);
  robot.step(nav, {});
  EXPECT_NEAR(nav.status().elapsed, 0.1, 1e-9);
  // A goal once the robot is known counts from when it came.
  nav.setGoal({0, 8}, 1.0);
  robot.time = 1.5;
  robot.step(nav, {});
  EXPECT_NEAR(nav.status().elapsed, 0.5, 1e-9);
}

TEST(Navigator, OracleWithoutAPathFailsUnreachable) {
  Navigator nav(with(Method::Oracle), arcs());
  OccupancyGrid g;
  g.width = g.height = 40;
  g.data.assign(40 * 40, 0);
  for (int j = 0; j < 40; ++j) g.cell(20, j) = 1;  // a wall across the whole map
  nav.setGlobalMap(g);
  nav.setGoal({8, 2}, 0.0);
  Unicycle robot;
  robot.pose = {2, 2, 0};
  Perception p;
  p.map_from_odom = Eigen::Isometry2d::Identity();
  robot.step(nav, p);
  EXPECT_EQ(nav.status().state, EpisodeState::Failed);
  EXPECT_EQ(nav.status().failure, Failure::Unreachable);
}

TEST(Navigator, BcDrivesTheAnsweredControlAtItsRateAndStopsWithoutIt) {
  Navigator nav(with(Method::Bc), arcs());
  nav.setGoal({0, 10}, 0.0);  // on the left
  Unicycle robot;
  int calls = 0;
  Eigen::Vector2d asked;
  bool up = true;
  Perception p;
  p.control = [&](const Eigen::Vector2d& goal) {
    ++calls;
    asked = goal;
    LearnerControl c;
    if (up) {
      c.command = Command{0.5, 0.75};
    } else {
      c.why = "control service refused: stale observation";
    }
    return c;
  };
  const Command first = robot.step(nav, p);
  EXPECT_DOUBLE_EQ(first.v, 0.5);
  EXPECT_DOUBLE_EQ(first.w, 0.75);
  EXPECT_NEAR(asked.x(), 0.0, 1e-9);  // the goal in the robot frame: on its left
  EXPECT_NEAR(asked.y(), 10.0, 1e-9);
  for (int k = 0; k < 9; ++k) robot.step(nav, p);
  EXPECT_EQ(calls, 5);  // 5 Hz over 1 s
  up = false;
  Command c;
  for (int k = 0; k < 2; ++k) c = robot.step(nav, p);
  EXPECT_EQ(c.v, 0.0);
  EXPECT_FALSE(nav.status().learner_available);
  EXPECT_EQ(nav.status().message, "BC stands still: control service refused: stale observation");
}

TEST(Navigator, TimeLimitAndOutsideFailuresEndTheEpisode) {
  NavigatorParams params = with(Method::Random);
  params.time_limit = 3.0;
  Navigator nav(params, arcs());
  nav.setGoal({50, 0}, 0.0);
  Unicycle robot;
  robot.run(nav, {}, 10);
  EXPECT_EQ(nav.status().state, EpisodeState::Failed);
  EXPECT_EQ(nav.status().failure, Failure::Timeout);
  EXPECT_EQ(robot.step(nav, {}).v, 0.0);  // stopped
  nav.setGoal({50, 0}, robot.time);
  EXPECT_TRUE(nav.active());
  nav.fail(Failure::Trapped, "collision heuristic fired");
  EXPECT_EQ(nav.status().failure, Failure::Trapped);
  EXPECT_EQ(nav.status().message, "collision heuristic fired");
}

TEST(Navigator, NonFiniteAndFarGoalsFailAtOnceAsUnreachable) {
  Navigator nav(with(Method::Straight), arcs());
  Unicycle robot;
  nav.setGoal({NAN, NAN}, 0.0);  // was driven blind out of the geofence
  EXPECT_EQ(nav.status().state, EpisodeState::Failed);
  EXPECT_EQ(nav.status().failure, Failure::Unreachable);
  EXPECT_NE(nav.status().message.find("not finite"), std::string::npos);
  EXPECT_EQ(robot.step(nav, {}).v, 0.0);
  nav.setGoal({1000, 0}, robot.time);  // 1 km: beyond max_goal_distance (100 m)
  EXPECT_EQ(robot.step(nav, {}).v, 0.0);
  EXPECT_EQ(nav.status().failure, Failure::Unreachable);
  EXPECT_NE(nav.status().message.find("max_goal_distance"), std::string::npos);
  nav.setGoal({6, 0}, robot.time);  // a reachable goal afterwards is driven to
  robot.run(nav, {}, 20);
  EXPECT_EQ(nav.status().state, EpisodeState::Succeeded);
}

TEST(Navigator, AGoalOutsideTheGeofenceFailsUnreachableOnceTheMapFrameIsKnown) {
  Navigator nav(with(Method::Straight), arcs());
  nav.setGeofence(Geofence{-10, 10, -10, 10});
  Eigen::Isometry2d map_from_odom = Eigen::Isometry2d::Identity();
  map_from_odom.translation() << 5, 0;  // the robot started at (5, 0) of the map
  Unicycle robot;
  Perception p;
  nav.setGoal({4, 0}, 0.0);  // map (9, 0): inside
  EXPECT_TRUE(nav.needsMapFromOdom());
  robot.step(nav, p);  // no transform yet: not judged
  EXPECT_TRUE(nav.active());
  p.map_from_odom = map_from_odom;
  robot.step(nav, p);
  EXPECT_TRUE(nav.active());
  EXPECT_FALSE(nav.needsMapFromOdom());  // judged once per goal
  nav.setGoal({6, 0}, robot.time);       // map (11, 0): outside
  robot.step(nav, p);
  EXPECT_EQ(nav.status().state, EpisodeState::Failed);
  EXPECT_EQ(nav.status().failure, Failure::Unreachable);
  EXPECT_NE(nav.status().message.find("outside the geofence [-10.00, 10.00]"), std::string::npos)
      << nav.status().message;
}

TEST(Navigator, AStaleOrMissingCostGridIsSaidInTheStatus) {
  Navigator nav(with(Method::Costmap), arcs());
  nav.setGoal({20, 0}, 0.0);
  Unicycle robot;
  Perception fresh;
  fresh.costmap = [](const std::vector<Eigen::Vector2d>& p, std::vector<float>& out) {
    out.assign(p.size(), 0.f);
  };
  fresh.costmap_age = 0.5;
  robot.step(nav, fresh);
  EXPECT_EQ(nav.status().message, "");
  Perception stale = fresh;
  stale.costmap_age = 12.0;  // a dead costmap node: was never noticed
  robot.run(nav, stale, 1.05);
  EXPECT_NE(nav.status().message.find("cost grid stale: 12"), std::string::npos)
      << nav.status().message;
  EXPECT_TRUE(nav.active());  // the last grid is still used: the robot drives on
  stale.costmap_age = INFINITY;
  robot.run(nav, stale, 1.05);
  EXPECT_EQ(nav.status().message, "no cost grid yet");
  robot.run(nav, fresh, 1.05);
  EXPECT_EQ(nav.status().message, "");
}

TEST(Navigator, RandomIsSeeded) {
  NavigatorParams params = with(Method::Random);
  params.seed = 3;
  Navigator a(params, arcs()), b(params, arcs());
  a.setGoal({50, 0}, 0.0);
  b.setGoal({50, 0}, 0.0);
  Unicycle ra, rb;
  for (int k = 0; k < 100; ++k) {
    const Command x = ra.step(a, {}), y = rb.step(b, {});
    ASSERT_EQ(x.v, y.v);
    ASSERT_EQ(x.w, y.w);
  }
}

TEST(Failure, EveryCodeHasItsOwnName) {
  std::set<std::string> names;
  for (int code = 0; code < kFailureCount; ++code) {
    const std::string name = toString(static_cast<Failure>(code));
    EXPECT_NE(name, "unknown") << code;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kFailureCount));
  EXPECT_STREQ(toString(Failure::Trapped), "trapped");
  EXPECT_STREQ(toString(EpisodeState::Succeeded), "succeeded");
}

TEST(NavigatorParams, KeysOfTheYamlSetTheirFields) {
  const NavigatorParams p = navigatorParamsFrom({{"phi", {0.5}},
                                                 {"replan_rate", {2.0}},
                                                 {"directive_width", {3.0}},
                                                 {"speeds", {0.5, 1.0}},
                                                 {"hold_frames", {10, 40}},
                                                 {"frame_rate_hz", {20.0}},
                                                 {"seed", {7}}},
                                                "costmap");
  EXPECT_EQ(p.method, Method::Costmap);
  EXPECT_DOUBLE_EQ(p.planner.phi, 0.5);
  EXPECT_DOUBLE_EQ(p.replan_period, 0.5);
  EXPECT_DOUBLE_EQ(p.planner.directive.width, 3.0);
  EXPECT_EQ(p.speeds, (std::vector<double>{0.5, 1.0}));
  EXPECT_DOUBLE_EQ(p.hold_min, 0.5);  // frames of the given frame rate
  EXPECT_DOUBLE_EQ(p.hold_max, 2.0);
  EXPECT_EQ(p.seed, 7u);
  // Defaults: 15..60 frames at 30 Hz.
  const NavigatorParams d = navigatorParamsFrom({});
  EXPECT_DOUBLE_EQ(d.hold_min, 0.5);
  EXPECT_DOUBLE_EQ(d.hold_max, 2.0);
}

TEST(NavigatorParams, UnknownKeysAndWrongShapesAreRefusedByName) {
  auto message = [](const std::map<std::string, ParamValue>& values) {
    try {
      navigatorParamsFrom(values);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({{"directive_widht", {2.0}}}).find("'directive_widht': unknown"),
            std::string::npos);
  EXPECT_NE(message({{"phi", {0.5, 0.6}}}).find("'phi'"), std::string::npos);
  EXPECT_NE(message({{"hold_frames", {15}}}).find("'hold_frames'"), std::string::npos);
  EXPECT_NE(message({{"hold_frames", {60, 15}}}).find("0 < min <= max"), std::string::npos);
  EXPECT_NE(message({{"hold_frames", {0, 15}}}).find("0 < min <= max"), std::string::npos);
  EXPECT_NE(message({{"replan_rate", {0.0}}}).find("'replan_rate'"), std::string::npos);
  // Every name the table lists is one it accepts (method aside: it is given by name).
  for (const std::string& name : navigatorParamNames()) {
    if (name == "method") continue;
    const ParamValue value = name == "hold_frames" ? ParamValue{15, 60} : ParamValue{1.0};
    EXPECT_EQ(message({{name, value}}), "accepted") << name;
  }
}

TEST(Navigator, CostmapAndHipRouteAroundAWallTheLearnerDoesNotSee) {
  // A wall across the way at x = 3 m, y in [-3, 3], in a 20 m grid.
  auto wall = emptyGrid();
  for (int j = 70; j < 130; ++j) wall->cell(130, j) = 1;
  Perception perception = openGround();
  perception.lethal = wall;
  perception.score = [](const TrajectoryLibrary& l) {
    LearnerScores s;
    s.log_likelihoods = std::vector<double>(l.size(), 0.0);
    s.unfamiliarity = 1.5;
    return s;
  };
  for (const Method method : {Method::Costmap, Method::Hip, Method::Learner}) {
    NavigatorParams p = with(method);
    p.planner.cost_to_go_lookahead = 4.5;
    p.planner.adaptive_phi = true;
    p.planner.phi = 0.5;
    p.planner.phi_unfamiliar = 0.9;
    Navigator nav(p, arcs());
    nav.setGoal({6, 0}, 0.0);
    nav.update(0.0, Pose2D{0, 0, 0}, 0.1, perception);
    const bool geometric = method != Method::Learner;
    EXPECT_EQ(nav.lastCostToGo().has_value(), geometric) << toString(method);
    EXPECT_EQ(std::abs(nav.lastPlan().aim.y()) > 1.0, geometric) << toString(method);
    // Adaptive phi moves only HIP's: halfway from 0.5 to 0.9 at u = 1.5.
    const double phi = method == Method::Hip ? 0.7 : (method == Method::Costmap ? 1.0 : 0.0);
    EXPECT_NEAR(nav.status().phi, phi, 1e-9) << toString(method);
  }
}

TEST(Navigator, RecoveryBacksUpFromWhatItCannotSeeMarksItThenGivesUp) {
  const Perception p = unseenWall();
  for (const bool enabled : {false, true}) {
    NavigatorParams params = with(Method::Costmap);
    params.planner.cost_to_go_lookahead = 4.5;
    params.recovery.enabled = enabled;
    params.recovery.max_attempts = 2;
    Navigator nav(params, arcs());
    nav.setGoal({8, 0}, 0.0);
    Unicycle robot;
    bool saw_recovering = false, backed_up = false;
    std::size_t discs_in_cost_to_go = 0;
    for (int k = 0; k < 600 && nav.active(); ++k) {
      const Pose2D before = robot.pose;
      const Command c = robot.step(nav, p);
      if (robot.pose.x > 2.5) robot.pose = before;  // the wall stops it
      if (nav.status().recovering) {
        saw_recovering = true;
        backed_up = backed_up || c.v < 0;
        EXPECT_NE(nav.status().message.find("recovery"), std::string::npos);
      }
      if (nav.lastCostToGo() && nav.status().recoveries > 0) {
        std::size_t blocked = 0;
        for (std::uint8_t v : nav.lastCostToGo()->grid().data) blocked += v != 0;
        discs_in_cost_to_go = std::max(discs_in_cost_to_go, blocked);
      }
    }
    if (!enabled) {
      EXPECT_FALSE(saw_recovering);
      EXPECT_EQ(nav.status().recoveries, 0u);
      EXPECT_TRUE(nav.active() || nav.status().failure == Failure::Timeout);
      continue;
    }
    EXPECT_TRUE(saw_recovering);
    EXPECT_TRUE(backed_up);
    EXPECT_GT(discs_in_cost_to_go, 0u);  // the cost-to-go routes around what it marked
    EXPECT_EQ(nav.status().state, EpisodeState::Failed);
    EXPECT_EQ(nav.status().failure, Failure::NoProgress);
    EXPECT_EQ(nav.status().recoveries, 2u);
    EXPECT_NE(nav.status().message.find("after 2 recovery attempts"), std::string::npos)
        << nav.status().message;
    EXPECT_EQ(nav.recovery().blocked().size(), 2u);
  }
}

TEST(Navigator, HipBoxedInBacksOutAlongItsPathInsteadOfDrivingTheLeastLethal) {
  // A pocket of lethal cells open behind the robot: across the way at x in [1.2, 1.4],
  // and along both sides at |y| in [1.2, 1.4] back to x = -4. The robot drives in from
  // x = -1.5 (a path to back along); near the end every arc touches the pocket.
  auto wall = emptyGrid();
  int i, j;
  for (double x = -4; x <= 1.4; x += 0.05) {
    for (double y = -1.4; y <= 1.4; y += 0.05) {
      const bool side = std::abs(y) >= 1.2, front = x >= 1.2;
      if ((side || front) && wall->cellOf({x, y}, i, j)) wall->cell(i, j) = 1;
    }
  }
  Perception p = openGround();
  p.lethal = wall;
  p.score = [](const TrajectoryLibrary& l) {
    LearnerScores s;
    s.log_likelihoods = std::vector<double>(l.size(), -5.0);
    return s;
  };
  for (const int boxed_replans : {0, 2}) {
    NavigatorParams params = with(Method::Hip);
    params.planner.phi = 0.25;
    params.planner.admissible_quantile = 0.5;
    params.planner.footprint_length = 1.19;
    params.planner.footprint_width = 0.87;
    params.recovery.enabled = true;
    params.recovery.boxed_replans = boxed_replans;
    params.recovery.boxed_max_attempts = 2;
    Navigator nav(params, arcs());
    nav.setGoal({8, 0}, 0.0);
    Unicycle robot;
    robot.pose = Pose2D{-1.5, 0, 0};
    bool said = false, reversed = false, boxed = false;
    for (int k = 0; k < 150 && nav.active(); ++k) {
      const Pose2D before = robot.pose;
      const Command c = robot.step(nav, p);
      if (robot.pose.x > 0.6) robot.pose = before;  // the wall stops the body
      boxed = boxed || (nav.status().replans > 0 && !nav.lastPlan().clear);
      said = said || nav.status().message.find("boxed in") != std::string::npos;
      reversed = reversed ||
                 (c.v < 0 && nav.recovery().boxedAttempts() > 0 && nav.recovery().attempts() == 0);
    }
    EXPECT_TRUE(boxed);
    if (boxed_replans == 0) {
      EXPECT_FALSE(said);
      EXPECT_EQ(nav.recovery().boxedAttempts(), 0);
      continue;
    }
    EXPECT_TRUE(said);
    EXPECT_TRUE(reversed);                         // backed up before any stall
    EXPECT_EQ(nav.recovery().boxedAttempts(), 2);  // then spent: it drives the least lethal
    EXPECT_TRUE(nav.active() || nav.status().failure != Failure::None);
  }
}

TEST(Navigator, MayReplanAtForeseesTheReplansOfRecoveryThatReplanDueDoesNot) {
  // The unseen wall of the test above, with no stalls (backing up takes longer than a
  // replan period): an attempt after no progress replans at once, between the replans
  // due once a second.
  const Perception p = unseenWall();
  NavigatorParams params = with(Method::Costmap);
  params.recovery.enabled = true;
  params.recovery.stall_command = 100.0;  // m/s: never stalled
  Navigator nav(params, arcs());
  nav.setGoal({8, 0}, 0.0);
  Unicycle robot;
  int unforeseen_by_due = 0, quiet = 0, steps = 0;
  for (; steps < 600 && nav.active(); ++steps) {
    const bool may = nav.mayReplanAt(robot.time, robot.pose);
    EXPECT_EQ(may, nav.mayReplanAt(robot.time, robot.pose));  // asking changes nothing
    const bool due = nav.replanDue(robot.time);
    const Pose2D before = robot.pose;
    robot.step(nav, p);
    if (robot.pose.x > 2.5) robot.pose = before;  // the wall stops it
    if (nav.replanned()) {
      EXPECT_TRUE(may) << "an unforeseen replan at " << robot.time;
    }
    unforeseen_by_due += nav.replanned() && !due;
    quiet += !may;
  }
  EXPECT_GT(nav.status().recoveries, 0u);
  EXPECT_GT(unforeseen_by_due, 0);  // the replans the harness used to miss
  EXPECT_GT(quiet, steps / 2);      // not at every step: the answer is not trivial
}

TEST(Navigator, TheGlobalCostToGoRemembersAWallThatLeftTheWindow) {
  // A wall across y = 0 for x in [-5, 5]: the robot saw it from near the origin, then
  // the window (40 x 40 m around the robot, as the costmap's) moved 20 m north, where
  // the wall is out of it.
  auto seen = [](double centre_y, bool wall) {
    auto g = std::make_shared<OccupancyGrid>();
    g->resolution = 0.1;
    g->origin = {-20, centre_y - 20};
    g->width = g->height = 400;
    g->data.assign(g->cells(), 0);
    int i, j;
    for (double x = -5; x <= 5; x += 0.05)
      if (wall && g->cellOf({x, 0.0}, i, j)) g->cell(i, j) = 1;
    return g;
  };
  for (const bool global : {false, true}) {
    NavigatorParams params = with(Method::Costmap);
    params.planner.cost_to_go_lookahead = 4.5;
    params.global_cost_to_go = global;
    Navigator nav(params, arcs());
    nav.setGoal({0, -8}, 0.0);  // beyond the wall, seen from its north side
    Perception p = openGround();
    p.lethal = seen(2.0, true);
    nav.update(0.0, Pose2D{0, 2, 0}, 0.1, p);
    p.lethal = seen(22.0, false);  // the window no longer holds the wall
    nav.update(2.0, Pose2D{0, 22, 0}, 0.1, p);
    ASSERT_TRUE(nav.lastCostToGo());
    // From just north of the wall's middle: 10.5 m straight, 15 m around its end.
    const double north_of_wall = nav.lastCostToGo()->at({0, 2.5});
    EXPECT_EQ(north_of_wall > 12.5, global) << north_of_wall;
    EXPECT_LT(north_of_wall, 17.0);  // 8-connected steps: ~8 % over the Euclidean
  }
}

TEST(Navigator, RecoverysDiscsCostAsLethalCellsWhenTheGridSaysWhatThatIs) {
  // The robot stalls at the origin facing the goal, backs up (it cannot: the attempt
  // times out) and replans. The straight arc runs through the disc it marked ahead.
  for (const double lethal_cost : {static_cast<double>(NAN), 6.4}) {
    NavigatorParams params = with(Method::Costmap);
    params.recovery.enabled = true;
    Navigator nav(params, arcs());
    nav.setGoal({8, 0}, 0.0);
    Perception p = openGround();
    p.lethal_cost = lethal_cost;
    const Pose2D stuck{0, 0, 0};
    double t = 0;
    while (nav.status().recoveries == 0 && t < 5) nav.update(t += 0.1, stuck, 0.1, p);
    ASSERT_EQ(nav.status().recoveries, 1u);
    while (nav.status().recovering && t < 10) nav.update(t += 0.1, stuck, 0.1, p);
    ASSERT_TRUE(nav.replanned());    // on the tick the attempt ended
    const std::size_t straight = 4;  // yaw rate 0 (arcs(): -1 to 1 in steps of 0.25)
    const TrajectoryCost& c = nav.lastPlan().costs[straight];
    if (std::isnan(lethal_cost)) {
      EXPECT_EQ(c.costmap, 0.0);
      EXPECT_EQ(nav.lastPlan().index, straight);
    } else {
      EXPECT_GE(c.costmap, 4 * lethal_cost);  // its positions 0.4 to 1.2 m ahead
    }
  }
}

TEST(Navigator, TheLearnersCostToGoFreesTheCellsItLetsATrajectoryThrough) {
  // A band of lethal cells (tall grass, to the LiDAR) across the way for x in [1, 2.5],
  // |y| <= 6; the goal beyond it. The learner likes the straight arc, through the band,
  // more than any other: the rule lets it pass, and with learned_cost_to_go its cells
  // are free for the cost-to-go from the next replan on.
  auto band = emptyGrid();
  int i, j;
  for (double x = 1.0; x <= 2.5; x += 0.05) {
    for (double y = -6; y <= 6; y += 0.05)
      if (band->cellOf({x, y}, i, j)) band->cell(i, j) = 1;
  }
  const std::size_t straight = 4;  // yaw rate 0 (arcs(): -1 to 1 in steps of 0.25)
  Perception p = openGround();
  p.lethal = band;
  p.score = [](const TrajectoryLibrary& l) {
    LearnerScores s;
    s.log_likelihoods = std::vector<double>(l.size(), -10.0);
    (*s.log_likelihoods)[straight] = 0.0;
    return s;
  };
  double to_go[2];
  for (const bool learned : {false, true}) {
    NavigatorParams params = with(Method::Hip);
    params.planner.phi = 0.25;
    params.planner.admissible_quantile = 0.5;
    params.planner.cost_to_go_lookahead = 4.5;
    params.planner.cost_to_go_blocked_cost = 4.0;
    params.learned_cost_to_go = learned;
    Navigator nav(params, arcs());
    nav.setGoal({8, 0}, 0.0);
    nav.update(0.0, Pose2D{0, 0, 0}, 0.1, p);
    ASSERT_TRUE(nav.lastPlan().costs[straight].admissible);
    ASSERT_GT(nav.lastPlan().costs[straight].lethal, 0);
    EXPECT_EQ(nav.learnedFreeCells() > 0, learned);
    nav.update(1.0, Pose2D{0, 0, 0}, 0.1, p);  // the next replan
    ASSERT_TRUE(nav.lastCostToGo());
    to_go[learned] = nav.lastCostToGo()->at({0.5, 0});
  }
  // The straight arc freed the band from x = 1 to its end at 2: a metre less through
  // it, 4 m less to go (the Dijkstra's 8-connected steps add a little either way).
  EXPECT_NEAR(to_go[0] - to_go[1], 4.0, 0.8) << to_go[0] << " " << to_go[1];
}
