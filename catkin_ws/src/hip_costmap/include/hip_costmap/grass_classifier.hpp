// Tells tall grass from rigid parts among the obstacle cells near the robot: the
// height band marks both (the paper's dilemma), but their shape in the map differs
// (thin tufts that rays pass between against solid bushes and rocks). Gradient-boosted
// trees over a cell's features (cell_features.hpp), trained offline on labels the
// robot gathered itself (hip_costmap.grass_model), read from a text file. Cells it
// calls passable leave the obstacle layer (TraversabilityMap::setGrassClassifier).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hip_costmap/cell_features.hpp"

namespace hip_costmap {

class GrassClassifier {
 public:
  // Reads a model that hip_costmap.grass_model wrote; throws std::runtime_error naming
  // the file and what is wrong with it.
  static std::shared_ptr<const GrassClassifier> load(const std::string& path);

  // P(rigid) of one cell's kCellFeatures features.
  double rigidProbability(const float* features) const;
  // A cell is passable where P(rigid) is below this (chosen at training).
  double threshold() const { return threshold_; }
  // m from the robot: only obstacle cells this near are classified (the training's).
  double range() const { return range_; }
  // The same trees with another threshold (in [0, 1]; throws std::invalid_argument).
  std::shared_ptr<const GrassClassifier> withThreshold(double threshold) const;

 private:
  struct Node {
    int feature;   // -1: a leaf
    double split;  // features[feature] <= split: left
    int left, right;
    double value;  // a leaf's raw score
  };
  std::vector<std::vector<Node>> trees_;
  double baseline_ = 0.0, threshold_ = 0.5, range_ = 0.0;
};

}  // namespace hip_costmap
