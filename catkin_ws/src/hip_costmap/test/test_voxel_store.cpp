#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <random>

#include "hip_costmap/voxel_store.hpp"

using hip_costmap::VoxelStore;

namespace {

octomap::OcTree tree() {
  octomap::OcTree t(0.1);
  t.setProbHit(0.7);
  t.setProbMiss(0.4);
  t.setClampingThresMin(0.12);
  t.setClampingThresMax(0.97);
  return t;
}

// Keys in a few clusters (as a scan's voxels are), so that leaves share ancestors.
octomap::OcTreeKey randomKey(std::mt19937& rng) {
  std::uniform_int_distribution<int> cluster(0, 3), offset(0, 40);
  const int c = cluster(rng);
  return octomap::OcTreeKey(static_cast<octomap::key_type>(32768 + 500 * c + offset(rng)),
                            static_cast<octomap::key_type>(32000 - 300 * c + offset(rng)),
                            static_cast<octomap::key_type>(32760 + offset(rng) / 4));
}

}  // namespace

TEST(VoxelStore, CodesRoundTrip) {
  const octomap::OcTreeKey k(1, 40000, 65535);
  EXPECT_EQ(VoxelStore::keyOf(VoxelStore::codeOf(k)), k);
  EXPECT_EQ(VoxelStore::codeOf(octomap::OcTreeKey(1, 0, 0)), 1u);
  EXPECT_EQ(VoxelStore::codeOf(octomap::OcTreeKey(0, 1, 0)), 2u);
  EXPECT_EQ(VoxelStore::codeOf(octomap::OcTreeKey(0, 0, 1)), 4u);
}

// The store must be the lazily updated octree to the bit: its values decide the
// costmap, and its node count decides when the costmap crops.
TEST(VoxelStore, IsTheLazilyUpdatedOctree) {
  octomap::OcTree reference = tree();
  const octomap::OcTree params = tree();
  VoxelStore store;
  std::mt19937 rng(7);
  std::bernoulli_distribution hit(0.7);
  for (int k = 0; k < 20000; ++k) {
    const octomap::OcTreeKey key = randomKey(rng);
    const bool h = hit(rng);
    const octomap::OcTreeNode* want = reference.updateNode(key, h, /*lazy_eval=*/true);
    const float got = store.update(params, VoxelStore::codeOf(key), h);
    ASSERT_EQ(got, want->getLogOdds()) << "update " << k;
  }
  EXPECT_EQ(store.leaves(), reference.getNumLeafNodes());
  EXPECT_EQ(store.nodes(), reference.size());
  EXPECT_GT(store.nodes(), store.leaves());
  std::size_t seen = 0;
  for (auto it = reference.begin_leafs(), end = reference.end_leafs(); it != end; ++it) {
    const float* log_odds = store.find(VoxelStore::codeOf(it.getKey()));
    ASSERT_NE(log_odds, nullptr);
    EXPECT_EQ(*log_odds, it->getLogOdds());
    ++seen;
  }
  EXPECT_EQ(seen, store.leaves());
  EXPECT_EQ(store.find(VoxelStore::codeOf(octomap::OcTreeKey(1, 2, 3))), nullptr);
}

TEST(VoxelStore, SetClampsAsTheTreeDoes) {
  octomap::OcTree reference = tree();
  const octomap::OcTree params = tree();
  VoxelStore store;
  const octomap::OcTreeKey a(32768, 32768, 32768), b(32769, 32768, 32768);
  for (const float v : {0.4f, 9.0f, -9.0f}) {
    reference.setNodeValue(a, v, /*lazy_eval=*/true);
    store.set(params, VoxelStore::codeOf(a), v);
    EXPECT_EQ(*store.find(VoxelStore::codeOf(a)), reference.search(a)->getLogOdds());
  }
  reference.setNodeValue(b, 1.0f, true);
  store.set(params, VoxelStore::codeOf(b), 1.0f);
  EXPECT_EQ(store.nodes(), reference.size());
  store.clear();
  EXPECT_EQ(store.nodes(), 0u);
  EXPECT_EQ(store.find(VoxelStore::codeOf(a)), nullptr);
}
