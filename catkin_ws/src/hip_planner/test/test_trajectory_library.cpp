#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "hip_planner/trajectory_library.hpp"

using namespace hip_planner;

namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(TrajectoryLibrary, LoadsTheLearnersFormat) {
  const auto path =
      writeFile("lib.csv",
                "# hip-trajectory-library-v1\n# K=2 H=2 dt=0.2 frame=base_link units=m\n"
                "# from a test\n0.2,0.0,0.4,0.0\n0.2,0.1,0.3,0.3\n");
  const TrajectoryLibrary lib = TrajectoryLibrary::load(path);
  ASSERT_EQ(lib.size(), 2u);
  EXPECT_EQ(lib.horizon(), 2);
  EXPECT_DOUBLE_EQ(lib[1].positions[1].y(), 0.3);
  EXPECT_DOUBLE_EQ(lib[0].dt, 0.2);
}

TEST(TrajectoryLibrary, PlacingRotatesThenTranslates) {
  Trajectory t;
  t.positions = {{1.0, 0.0}, {2.0, 1.0}};
  const Trajectory w = t.placedAt({10.0, 5.0, M_PI / 2});
  EXPECT_NEAR(w.positions[0].x(), 10.0, 1e-12);
  EXPECT_NEAR(w.positions[0].y(), 6.0, 1e-12);
  EXPECT_NEAR(w.positions[1].x(), 9.0, 1e-12);
  EXPECT_NEAR(w.positions[1].y(), 7.0, 1e-12);
}

TEST(TrajectoryLibrary, BadFilesAreNamed) {
  auto message = [](const std::string& text) {
    try {
      TrajectoryLibrary::load(writeFile("bad.csv", text));
    } catch (const LibraryFileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("1,2\n").find("line 1 must be"), std::string::npos);
  EXPECT_NE(message("# hip-trajectory-library-v1\n1,2,3\n").find(":2: needs 2H numbers"),
            std::string::npos);
  EXPECT_NE(message("# hip-trajectory-library-v1\n1,x\n").find("'x' is not a number"),
            std::string::npos);
  EXPECT_NE(message("# hip-trajectory-library-v1\n1,2\n1,2,3,4\n").find("differ in length"),
            std::string::npos);
  EXPECT_THROW(TrajectoryLibrary::load("/nonexistent/lib.csv"), LibraryFileError);
}
