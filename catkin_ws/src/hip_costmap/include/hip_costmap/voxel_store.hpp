// The costmap's voxels: the leaves of an OctoMap octree that is updated lazily and
// never pruned, kept by the Morton code of their key instead of in the tree.
//
// Such a tree holds a leaf for every voxel ever updated and an inner node for every
// distinct prefix of their keys, so that its size() (the costmap's memory budget) is
// known without the tree; each update is the tree's (octomap's updateNodeLogOdds,
// the same early return at the clamping bounds), on a node holding the voxel's
// log-odds. A voxel is its code and log-odds alone (16 bytes): the store is larger than
// the caches, and a voxel's 2 x 2 x 2 block then takes two cache lines, not three.
// What the octree would cost is a walk from the root per update, two for a new leaf.
#pragma once

#include <octomap/OcTree.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hip_costmap {

class VoxelStore {
 public:
  // The Morton code of a key (x in bit 0, y in bit 1, z in bit 2, ...) and back.
  static std::uint64_t codeOf(const octomap::OcTreeKey& key);
  static octomap::OcTreeKey keyOf(std::uint64_t code);

  // A hit or a miss (the tree's probabilities and clamping) on the voxel of `code`,
  // created at log-odds 0 when new: what tree.updateNode(key, hit, lazy) does. Returns
  // the voxel's log-odds after it.
  float update(const octomap::OcTree& tree, std::uint64_t code, bool hit);
  // The voxel at `log_odds` clamped as the tree clamps (new or not): setNodeValue's.
  void set(const octomap::OcTree& tree, std::uint64_t code, float log_odds);
  // The voxel's log-odds, or null.
  const float* find(std::uint64_t code) const;
  void clear();

  // As the octree's getNumLeafNodes() and size().
  std::size_t leaves() const { return leaves_; }
  std::size_t nodes() const { return leaves_ + inner_used_; }

  // fn(code, log_odds) for every voxel, in no particular order.
  template <typename Fn>
  void forEach(Fn&& fn) const {
    for (const Entry& e : entries_) {
      if (e.code != kEmpty) fn(e.code, e.log_odds);
    }
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  struct Entry {
    std::uint64_t code = kEmpty;
    float log_odds = 0.0f;
  };
  std::size_t slot(std::uint64_t code) const;
  Entry& insert(std::uint64_t code);  // a new voxel at log-odds 0
  void addInner(std::uint64_t code);  // the new leaf's inner nodes that are new
  std::size_t innerSlot(std::uint64_t prefix) const;

  std::vector<Entry> entries_;  // open addressing, at most half full
  std::size_t leaves_ = 0;
  std::vector<std::uint64_t> inner_;  // (depth << 56 | prefix) of the inner nodes, same
  std::size_t inner_used_ = 0;
};

// Sorts 48-bit codes (Morton codes of keys) as std::sort would, by bytes from the
// lowest (LSD radix sort), skipping the bytes all codes share: a scan's ~10^4
// codes lie in a few metres, so most of their high bytes are equal. `scratch` is
// working space, kept by the caller so that repeated sorts allocate nothing.
void sortCodes(std::vector<std::uint64_t>& codes, std::vector<std::uint64_t>& scratch);

}  // namespace hip_costmap
