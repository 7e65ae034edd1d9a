#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "husky_sim/simulator.hpp"

using namespace husky_sim;

namespace {

WorldSpec tiny() { return loadWorldSpec(std::string(HIP_WORLDS_DIR) + "/tiny.yaml"); }

// Drives (v, w) for `seconds`; returns the first event of `type` (time < 0 if none).
Event driveUntil(Simulator& sim, double v, double w, double seconds, EventType type) {
  const int frames = static_cast<int>(std::lround(seconds / sim.frameDt()));
  for (int k = 0; k < frames; ++k) {
    for (const Event& e : sim.step(v, w).events) {
      if (e.type == type) return e;
    }
  }
  return Event{type, -1.0, Eigen::Vector2d::Zero(), 0.0};
}

}  // namespace

TEST(Simulator, DrivesFiveMetresInFiveSecondsOnFlatGround) {
  Simulator sim(tiny(), 0);
  sim.reset(Eigen::Vector2d(-8.0, -8.0), 0.0);
  for (int k = 0; k < 150; ++k) {
    const FrameResult r = sim.step(1.0, 0.0);
    ASSERT_TRUE(r.events.empty());
  }
  const RobotState s = sim.state();
  EXPECT_NEAR(sim.time(), 5.0, 1e-9);
  // 1/3 s of acceleration at 3 m/s^2 costs 1/6 m.
  EXPECT_NEAR(s.pose.translation().x(), -8.0 + 5.0 - 1.0 / 6.0, 0.05);
  EXPECT_NEAR(s.pose.translation().y(), -8.0, 0.02);
  EXPECT_NEAR(s.forward_speed, 1.0, 0.01);
  EXPECT_NEAR(s.pose.translation().z(), 0.165, 0.01);    // base_link at axle height
  EXPECT_NEAR(sim.odometry().x, 5.0 - 1.0 / 6.0, 0.05);  // odometry starts at the origin
}

TEST(Simulator, TurnsInPlaceAtTheCommandedRate) {
  Simulator sim(tiny(), 0);
  sim.reset(Eigen::Vector2d(-8.0, 8.0), 0.0);
  for (int k = 0; k < 30; ++k) sim.step(0.0, 1.0);
  EXPECT_NEAR(sim.state().yaw_rate, 1.0, 0.02);
  EXPECT_LT((sim.state().pose.translation().head<2>() - Eigen::Vector2d(-8.0, 8.0)).norm(), 0.05);
}

TEST(Simulator, ANonFiniteCommandStopsTheRobotAndPoisonsNothing) {
  Simulator sim(tiny(), 0);
  sim.reset(Eigen::Vector2d(-8.0, -8.0), 0.0);
  for (int k = 0; k < 30; ++k) sim.step(1.0, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 30; ++k) {
    sim.step(k % 2 ? nan : inf, k % 3 ? -inf : nan);  // was an abort in the ray casts
    ASSERT_TRUE(std::isfinite(sim.odometry().x) && std::isfinite(sim.odometry().w));
  }
  const RobotState s = sim.state();
  EXPECT_TRUE(s.pose.matrix().allFinite());
  EXPECT_NEAR(s.forward_speed, 0.0, 0.01);  // braked to a stop within 1 s at 3 m/s^2
  // Driving on afterwards works: a finite command is obeyed again.
  for (int k = 0; k < 30; ++k) sim.step(1.0, 0.0);
  EXPECT_GT(sim.state().forward_speed, 0.9);
}

TEST(Simulator, ANonFiniteStartPoseIsRefusedAndTheOldEpisodeGoesOn) {
  Simulator sim(tiny(), 0);
  sim.reset(Eigen::Vector2d(-8.0, -8.0), 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(sim.reset(Eigen::Vector2d(nan, 0.0), 0.0), std::invalid_argument);
  EXPECT_THROW(sim.reset(Eigen::Vector2d(0.0, -8.0), inf), std::invalid_argument);
  try {
    sim.reset(Eigen::Vector2d(1.0, nan), 0.0);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos);
  }
  EXPECT_NEAR(sim.state().pose.translation().x(), -8.0, 1e-6);  // was an abort in the ray casts
  for (int k = 0; k < 30; ++k) sim.step(1.0, 0.0);
  EXPECT_TRUE(sim.state().pose.matrix().allFinite());
}

TEST(Simulator, ABushInTheWayMakesItStuckAfterAboutFourSeconds) {
  Simulator sim(tiny(), 0);
  sim.reset(Eigen::Vector2d(1.5, 0.0), 0.0);  // bush at (4, 0), radius 0.5
  const Event contact = driveUntil(sim, 1.0, 0.0, 5.0, EventType::Contact);
  ASSERT_GT(contact.time, 0.0);
  EXPECT_EQ(contact.label, "rigid obstacle");  // the bush's class label
  ASSERT_GE(contact.part, 0);                  // and the bush itself
  const Primitive& bush = sim.world().primitives()[contact.part];
  EXPECT_NEAR(bush.base.x(), 4.0, 1e-9);
  EXPECT_NEAR(bush.base.y(), 0.0, 1e-9);
  const Event stuck = driveUntil(sim, 1.0, 0.0, 10.0, EventType::Stuck);
  ASSERT_GT(stuck.time, 0.0);
  EXPECT_EQ(stuck.label, "");  // heuristics touch nothing
  EXPECT_EQ(stuck.part, -1);
  EXPECT_NEAR(stuck.time - contact.time, 4.0, 0.5);
  // Stopped at the bush: the chassis front (0.49 m ahead) at its surface.
  EXPECT_NEAR(sim.state().pose.translation().x(), 4.0 - 0.5 - 0.49, 0.1);
}

TEST(Simulator, AnEndedEpisodeIsNotJudgedUntilTheNextGoal) {
  Simulator sim(tiny(), 0);
  sim.reset(Eigen::Vector2d(1.5, 0.0), 0.0);  // bush at (4, 0)
  sim.stopHeuristics();                       // the episode ended
  EXPECT_FALSE(sim.judging());
  const Event contact = driveUntil(sim, 1.0, 0.0, 5.0, EventType::Contact);
  EXPECT_GT(contact.time, 0.0);  // ground truth still comes
  EXPECT_LT(driveUntil(sim, 1.0, 0.0, 10.0, EventType::Stuck).time, 0.0);
  sim.restartHeuristics();  // a new goal: judged again
  EXPECT_TRUE(sim.judging());
  EXPECT_GT(driveUntil(sim, 1.0, 0.0, 10.0, EventType::Stuck).time, 0.0);
  sim.stopHeuristics();
  sim.reset(Eigen::Vector2d(1.5, 0.0), 0.0);  // a reset starts an episode too
  EXPECT_TRUE(sim.judging());
}

TEST(Simulator, RigidContactsCountEveryFrameOfATouchNotOnlyItsStart) {
  Simulator sim(tiny(), 0);
  sim.reset(Eigen::Vector2d(1.5, 0.0), 0.0);  // bush at (4, 0)
  int events = 0, touching = 0, before = -1;
  for (int k = 0; k < 120; ++k) {  // 4 s: reach the bush, then press against it
    const FrameResult r = sim.step(1.0, 0.0);
    for (const Event& e : r.events) events += e.type == EventType::Contact;
    touching += r.rigid_contacts > 0;
    if (before < 0 && r.rigid_contacts > 0) before = k;
  }
  EXPECT_EQ(events, 1);
  ASSERT_GT(before, 0);
  EXPECT_GT(touching, 120 - before - 10);  // pressed against it from then on
  // Free driving touches nothing.
  sim.reset(Eigen::Vector2d(-8.0, -8.0), 0.0);
  for (int k = 0; k < 60; ++k) EXPECT_EQ(sim.step(1.0, 0.0).rigid_contacts, 0);
}

TEST(Simulator, ASteepSlopeCapsizes) {
  Simulator sim(tiny(), 0);
  sim.reset(Eigen::Vector2d(3.0, -7.0), 0.0);  // heading up the knoll at (7, -7)
  const Event e = driveUntil(sim, 1.0, 0.0, 10.0, EventType::Capsized);
  ASSERT_GT(e.time, 0.0);
  EXPECT_GT(e.value, sim.options().heuristics.capsize_angle);
}

TEST(Simulator, ABodyBelowTheTerrainOrNotFiniteIsAFault) {
  Simulator sim(tiny(), 0);
  const Terrain& terrain = sim.world().terrain();
  RobotState s = sim.state();
  EXPECT_FALSE(bodyFault(s, terrain, 1.0));  // standing on the ground
  const Eigen::Vector3d ground = s.pose.translation();
  s.pose.translation().z() = terrain.height(ground.x(), ground.y()) - 1.5;
  const auto below = bodyFault(s, terrain, 1.0);
  ASSERT_TRUE(below);
  EXPECT_EQ(below->reason, "below_terrain");
  EXPECT_NEAR(below->depth, 1.5, 1e-9);
  EXPECT_FALSE(bodyFault(s, terrain, 2.0));  // within a wider margin
  s = sim.state();
  s.linear_velocity.x() = std::numeric_limits<double>::quiet_NaN();
  const auto diverged = bodyFault(s, terrain, 1.0);
  ASSERT_TRUE(diverged);
  EXPECT_EQ(diverged->reason, "non_finite_state");
}

TEST(Simulator, ARobotThatFallsOffTheTerrainIsPutBackAndTheEpisodeFails) {
  // tiny.yaml's terrain ends at x = 12: driving off its edge, Bullet lets the body
  // fall (as a body tunnelling through the heightfield does).
  Simulator sim(tiny(), 0);
  sim.reset(Eigen::Vector2d(10.5, 0.0), 0.0);
  Event fault{EventType::SimFault, -1.0, Eigen::Vector2d::Zero(), 0.0};
  int faults = 0;
  double lowest = 0;
  for (int k = 0; k < 300; ++k) {
    for (const Event& e : sim.step(1.0, 0.0).events) {
      if (e.type == EventType::SimFault && faults++ == 0) fault = e;
    }
    lowest = std::min(lowest, sim.state().pose.translation().z());
    if (faults > 0) break;
  }
  ASSERT_EQ(faults, 1);
  EXPECT_EQ(fault.label, "below_terrain");
  EXPECT_GT(fault.value, sim.options().fall_margin);
  EXPECT_FALSE(sim.judging());
  EXPECT_GT(fault.position.x(), 12.0);  // where it was lost: past the edge
  // Back at rest on the ground at its start, not 1,588 m down.
  const RobotState s = sim.state();
  EXPECT_GT(lowest, -1.5);
  EXPECT_NEAR(s.pose.translation().x(), 10.5, 1e-6);
  EXPECT_NEAR(s.pose.translation().y(), 0.0, 1e-6);
  EXPECT_NEAR(s.linear_velocity.norm(), 0.0, 1e-6);
  const double ground = sim.world().terrain().height(s.pose.translation().x(), 0.0);
  EXPECT_FALSE(bodyFault(s, sim.world().terrain(), sim.options().fall_margin));
  EXPECT_GT(s.pose.translation().z(), ground - 0.5);
  // Nothing more is judged (it tipped over the edge first: capsized fired before).
  for (int k = 0; k < 300; ++k) EXPECT_TRUE(sim.step(0.0, 0.0).events.empty());
  // A new episode is judged again.
  sim.reset(Eigen::Vector2d(-8.0, -8.0), 0.0);
  EXPECT_TRUE(sim.judging());
}

TEST(Simulator, DrivesThroughGrassSlowedDown) {
  Simulator sim(tiny(), 0);
  sim.reset(Eigen::Vector2d(-7.0, 0.0), 0.0);  // grass patch at x in [-4, -2.8]
  double sum = 0;
  int n = 0;
  for (int k = 0; k < 240; ++k) {
    const FrameResult r = sim.step(1.0, 0.0);
    ASSERT_TRUE(r.events.empty()) << toString(r.events[0].type);
    const double x = sim.state().pose.translation().x();
    if (x > -3.8 && x < -3.0) {
      sum += sim.state().forward_speed;
      ++n;
    }
  }
  EXPECT_GT(sim.state().pose.translation().x(), -1.0);  // came out the other side
  ASSERT_GT(n, 0);
  EXPECT_NEAR(sum / n, 0.7, 0.03);  // speed_factor 0.7 of tiny.yaml's grass
}

TEST(Simulator, TheSameSeedReplaysBitForBit) {
  auto run = [](Simulator& sim, std::uint64_t seed) {
    sim.reset(seed);
    std::vector<double> trace;
    for (int k = 0; k < 300; ++k) {
      sim.step(0.8 * std::sin(0.05 * k), 1.5 * std::cos(0.031 * k));
      const RobotState s = sim.state();
      for (int i = 0; i < 3; ++i) trace.push_back(s.pose.translation()[i]);
      trace.push_back(s.yaw);
      trace.push_back(sim.odometry().x);
    }
    return trace;
  };
  SimulatorOptions options;
  options.odometry_noise = 0.05;
  const WorldSpec spec = loadWorldSpec(std::string(HIP_WORLDS_DIR) + "/in_distribution.yaml");
  Simulator a(spec, 4, options), b(spec, 4, options);
  const auto first = run(a, 9);
  run(a, 10);  // a different episode in between must not leak into the replay
  const auto again = run(a, 9);
  const auto other = run(b, 9);
  ASSERT_EQ(first.size(), again.size());
  EXPECT_EQ(0, std::memcmp(first.data(), again.data(), first.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(first.data(), other.data(), first.size() * sizeof(double)));
  EXPECT_NE(first, run(a, 10));
}

TEST(Simulator, SensorsFireAtTheirRates) {
  Simulator sim(tiny(), 0);
  sim.reset(Eigen::Vector2d(0.0, 0.0), 0.0);
  int camera = 0, lidar = 0;
  for (int k = 0; k < 90; ++k) {  // 3 s
    const FrameResult r = sim.step(0.0, 0.0);
    camera += r.camera_due;
    lidar += r.lidar_due;
  }
  EXPECT_EQ(camera, 15);  // 5 Hz
  EXPECT_EQ(lidar, 30);   // 10 Hz
}

TEST(Simulator, TheOdomFrameIsLevelAndOdomToBaseFollowsOdometry) {
  // map -> odom is a turn about z and a shift in the plane, even with the robot tilted
  // on the knoll (odom -> base carries the true roll, pitch and height).
  Simulator sim(tiny(), 0);
  sim.reset(Eigen::Vector2d(3.0, -7.0), 0.0, 7);  // heading up the knoll at (7, -7)
  for (int k = 0; k < 60; ++k) sim.step(0.6, 0.1);
  ASSERT_GT(std::abs(sim.state().pitch), 0.05);  // on the slope
  const Eigen::Isometry3d odom_base = sim.odomToBase(), map_odom = sim.mapToOdom();
  EXPECT_NEAR(odom_base.translation().x(), sim.odometry().x, 1e-12);
  EXPECT_NEAR(odom_base.translation().y(), sim.odometry().y, 1e-12);
  EXPECT_NEAR(odom_base.translation().z(), sim.state().pose.translation().z(), 1e-12);
  EXPECT_NEAR(map_odom.linear()(2, 2), 1.0, 1e-9);
  EXPECT_NEAR(map_odom.translation().z(), 0.0, 1e-9);
  EXPECT_TRUE((map_odom * odom_base).matrix().isApprox(sim.state().pose.matrix(), 1e-9));
}
