#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "hip_costmap/grass_classifier.hpp"

using namespace hip_costmap;

namespace {

std::string featureLine() {
  std::string line = "features";
  for (const char* name : cellFeatureNames()) line += std::string(" ") + name;
  return line;
}

// A model file of `body` (after the header and feature names) in a temporary file.
std::string modelFile(const std::string& body, const std::string& features = featureLine()) {
  const std::string path = ::testing::TempDir() + "grass_model_test.txt";
  std::ofstream(path) << "hip_grass_classifier 1\n" << features << "\n" << body;
  return path;
}

// One stump on the blob's area (feature 17): small blobs score -2, large ones +3.
const char* kStump =
    "range 6.0\nthreshold 0.2\nbaseline 0.5\ntrees 1\nnodes 3\n"
    "17 40.0 1 2 0\n-1 0 0 0 -2.0\n-1 0 0 0 3.0\n";

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace

TEST(GrassClassifier, WalksTheTreesToTheSigmoidOfTheirSum) {
  const auto c = GrassClassifier::load(modelFile(kStump));
  float features[kCellFeatures] = {};
  features[17] = 12.0f;  // a tuft's blob
  EXPECT_NEAR(c->rigidProbability(features), sigmoid(0.5 - 2.0), 1e-12);
  features[17] = 40.0f;  // at the split: left
  EXPECT_NEAR(c->rigidProbability(features), sigmoid(0.5 - 2.0), 1e-12);
  features[17] = 80.0f;  // a bush's
  EXPECT_NEAR(c->rigidProbability(features), sigmoid(0.5 + 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(c->range(), 6.0);
  EXPECT_DOUBLE_EQ(c->threshold(), 0.2);
}

TEST(GrassClassifier, RefusesAFileItCannotTrustNamingWhy) {
  auto message = [](const std::string& path) {
    try {
      GrassClassifier::load(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  EXPECT_NE(message("/nonexistent/grass.txt").find("cannot open"), std::string::npos);
  // Features in another order than this costmap computes them.
  EXPECT_NE(message(modelFile(kStump, "features range top")).find("feature 'range'"),
            std::string::npos);
  // A child before its parent: a walk could loop.
  const std::string loop =
      "range 6.0\nthreshold 0.2\nbaseline 0\ntrees 1\nnodes 3\n17 40 0 2 0\n-1 0 0 0 1\n"
      "-1 0 0 0 1\n";
  EXPECT_NE(message(modelFile(loop)).find("children"), std::string::npos);
  // Cut short.
  const std::string cut = "range 6.0\nthreshold 0.2\nbaseline 0\ntrees 2\nnodes 1\n-1 0 0 0 1\n";
  EXPECT_NE(message(modelFile(cut)).find("ends before"), std::string::npos);
  const std::string bad_threshold = "range 6.0\nthreshold 1.5\nbaseline 0\ntrees 1\nnodes 1\n";
  EXPECT_NE(message(modelFile(bad_threshold)).find("threshold"), std::string::npos);
}

TEST(GrassClassifier, AnotherThresholdKeepsTheTrees) {
  const auto c = GrassClassifier::load(modelFile(kStump));
  const auto loose = c->withThreshold(0.9);
  float features[kCellFeatures] = {};
  features[17] = 80.0f;
  EXPECT_DOUBLE_EQ(loose->rigidProbability(features), c->rigidProbability(features));
  EXPECT_DOUBLE_EQ(loose->threshold(), 0.9);
  EXPECT_DOUBLE_EQ(c->threshold(), 0.2);
  EXPECT_THROW(c->withThreshold(1.5), std::invalid_argument);
}
