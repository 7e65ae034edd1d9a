#include "hip_costmap/grass_classifier.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace hip_costmap {

namespace {

// The file: a header line, then "key value" lines, then the trees.
//   hip_grass_classifier 1
//   features top occupied ... range      (cellFeatureNames(), in order)
//   range 8.0
//   threshold 0.05
//   baseline -0.71
//   trees 200
//   nodes 31                             (each tree: its node count, then a line a node:
//   feature split left right value       feature -1 for a leaf)
class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), in_(path) {
    if (!in_) fail("cannot open it");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("grass classifier " + path_ + ": " + what);
  }
  std::string word(const char* what) {
    std::string w;
    if (!(in_ >> w)) fail(std::string("ends before ") + what);
    return w;
  }
  void expect(const std::string& key) {
    const std::string w = word(key.c_str());
    if (w != key) fail("expected '" + key + "', found '" + w + "'");
  }
  template <typename T>
  T number(const char* what) {
    T v;
    if (!(in_ >> v)) fail(std::string("bad or missing ") + what);
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v)) fail(std::string(what) + " is not finite");
    }
    return v;
  }

 private:
  std::string path_;
  std::ifstream in_;
};

}  // namespace

std::shared_ptr<const GrassClassifier> GrassClassifier::load(const std::string& path) {
  Reader r(path);
  r.expect("hip_grass_classifier");
  if (r.number<int>("version") != 1) r.fail("version is not 1");
  r.expect("features");
  for (const char* name : cellFeatureNames()) {
    const std::string w = r.word("the feature names");
    if (w != name) r.fail("feature '" + w + "' where this costmap computes '" + name + "'");
  }
  auto c = std::make_shared<GrassClassifier>();
  r.expect("range");
  c->range_ = r.number<double>("range");
  r.expect("threshold");
  c->threshold_ = r.number<double>("threshold");
  r.expect("baseline");
  c->baseline_ = r.number<double>("baseline");
  if (c->range_ <= 0) r.fail("range must be positive");
  if (!(c->threshold_ >= 0 && c->threshold_ <= 1)) r.fail("threshold must be in [0, 1]");
  r.expect("trees");
  const int trees = r.number<int>("tree count");
  if (trees < 1 || trees > 100000) r.fail("tree count out of range");
  c->trees_.resize(trees);
  for (auto& tree : c->trees_) {
    r.expect("nodes");
    const int nodes = r.number<int>("node count");
    if (nodes < 1 || nodes > 1000000) r.fail("node count out of range");
    tree.resize(nodes);
    for (int k = 0; k < nodes; ++k) {
      Node& node = tree[k];
      node.feature = r.number<int>("feature");
      node.split = r.number<double>("split");
      node.left = r.number<int>("left");
      node.right = r.number<int>("right");
      node.value = r.number<double>("value");
      if (node.feature >= kCellFeatures || node.feature < -1) r.fail("feature index out of range");
      // Children come after their parent: every walk ends at a leaf.
      if (node.feature >= 0 &&
          (node.left <= k || node.right <= k || node.left >= nodes || node.right >= nodes))
        r.fail("a node's children must follow it within its tree");
    }
  }
  return c;
}

std::shared_ptr<const GrassClassifier> GrassClassifier::withThreshold(double threshold) const {
  if (!(threshold >= 0 && threshold <= 1))
    throw std::invalid_argument("grass classifier threshold must be in [0, 1], got " +
                                std::to_string(threshold));
  auto c = std::make_shared<GrassClassifier>(*this);
  c->threshold_ = threshold;
  return c;
}

double GrassClassifier::rigidProbability(const float* features) const {
  double raw = baseline_;
  for (const auto& tree : trees_) {
    int k = 0;
    while (tree[k].feature >= 0) {
      k = static_cast<double>(features[tree[k].feature]) <= tree[k].split ? tree[k].left
                                                                          : tree[k].right;
    }
    raw += tree[k].value;
  }
  return 1.0 / (1.0 + std::exp(-raw));
}

}  // namespace hip_costmap
