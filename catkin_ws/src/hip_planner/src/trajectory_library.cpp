#include "hip_planner/trajectory_library.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace hip_planner {

Trajectory Trajectory::placedAt(const Pose2D& pose) const {
  Trajectory out;
  out.dt = dt;
  out.positions.reserve(positions.size());
  for (const Eigen::Vector2d& p : positions) out.positions.push_back(pose.toWorld(p));
  return out;
}

TrajectoryLibrary::TrajectoryLibrary(std::vector<Trajectory> trajectories)
    : trajectories_(std::move(trajectories)) {
  if (trajectories_.empty()) throw LibraryFileError("trajectory library is empty");
  horizon_ = static_cast<int>(trajectories_[0].positions.size());
  for (const Trajectory& t : trajectories_) {
    if (static_cast<int>(t.positions.size()) != horizon_) {
      throw LibraryFileError("trajectory library: trajectories differ in length");
    }
  }
}

TrajectoryLibrary TrajectoryLibrary::load(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw LibraryFileError("trajectory library " + path + " cannot be opened");
  std::string line;
  std::getline(file, line);
  if (line != "# hip-trajectory-library-v1") {
    throw LibraryFileError(path + ": line 1 must be '# hip-trajectory-library-v1'");
  }
  double dt = 0.2;
  std::vector<Trajectory> trajectories;
  int number = 1;
  while (std::getline(file, line)) {
    ++number;
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto at = line.find("dt=");
      if (at != std::string::npos) dt = std::stod(line.substr(at + 3));
      continue;
    }
    std::vector<double> values;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) {
      try {
        values.push_back(std::stod(cell));
      } catch (const std::exception&) {
        throw LibraryFileError(path + ":" + std::to_string(number) + ": '" + cell +
                               "' is not a number");
      }
      if (!std::isfinite(values.back())) {
        throw LibraryFileError(path + ":" + std::to_string(number) + ": non-finite value");
      }
    }
    if (values.empty() || values.size() % 2) {
      throw LibraryFileError(path + ":" + std::to_string(number) + ": needs 2H numbers, got " +
                             std::to_string(values.size()));
    }
    Trajectory t;
    t.dt = dt;
    for (std::size_t i = 0; i < values.size(); i += 2)
      t.positions.emplace_back(values[i], values[i + 1]);
    trajectories.push_back(std::move(t));
  }
  try {
    return TrajectoryLibrary(std::move(trajectories));
  } catch (const LibraryFileError& e) {
    throw LibraryFileError(path + ": " + e.what());
  }
}

}  // namespace hip_planner
