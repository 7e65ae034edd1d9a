#include "hip_costmap/voxel_store.hpp"

#include <algorithm>

namespace hip_costmap {

namespace {

// Bit interleaving for Morton codes of 16-bit keys.
std::uint64_t spreadBits(std::uint64_t v) {
  v &= 0xffff;
  v = (v | (v << 16)) & 0x0000ff0000ffull;
  v = (v | (v << 8)) & 0x00f00f00f00full;
  v = (v | (v << 4)) & 0x0c30c30c30c3ull;
  v = (v | (v << 2)) & 0x249249249249ull;
  return v;
}

std::uint64_t compactBits(std::uint64_t v) {
  v &= 0x249249249249ull;
  v = (v | (v >> 2)) & 0x0c30c30c30c3ull;
  v = (v | (v >> 4)) & 0x00f00f00f00full;
  v = (v | (v >> 8)) & 0x0000ff0000ffull;
  v = (v | (v >> 16)) & 0xffff;
  return v;
}

constexpr int kDepth = 16;  // octomap's tree depth: a key has 16 bits an axis

}  // namespace

std::uint64_t VoxelStore::codeOf(const octomap::OcTreeKey& k) {
  return spreadBits(k[0]) | (spreadBits(k[1]) << 1) | (spreadBits(k[2]) << 2);
}

octomap::OcTreeKey VoxelStore::keyOf(std::uint64_t code) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(compactBits(code)),
                            static_cast<octomap::key_type>(compactBits(code >> 1)),
                            static_cast<octomap::key_type>(compactBits(code >> 2)));
}

void VoxelStore::clear() {
  entries_.clear();
  leaves_ = 0;
  inner_.clear();
  inner_used_ = 0;
}

// The 8 voxels of a 2 x 2 x 2 block (codes that differ in the lowest 3 bits) take
// neighbouring slots, so that a scan's updates, taken in Morton order, share cache
// lines; the blocks themselves are spread by a multiplicative hash.
std::size_t VoxelStore::slot(std::uint64_t code) const {
  const std::size_t mask = entries_.size() - 1;
  std::size_t k =
      ((static_cast<std::size_t>(((code >> 3) * 0x9e3779b97f4a7c15ull) >> 20) << 3) | (code & 7)) &
      mask;
  while (entries_[k].code != code && entries_[k].code != kEmpty) k = (k + 1) & mask;
  return k;
}

const float* VoxelStore::find(std::uint64_t code) const {
  if (entries_.empty()) return nullptr;
  const Entry& e = entries_[slot(code)];
  return e.code == code ? &e.log_odds : nullptr;
}

VoxelStore::Entry& VoxelStore::insert(std::uint64_t code) {
  if (2 * (leaves_ + 1) > entries_.size()) {  // at most half full: short probes
    std::vector<Entry> old = std::move(entries_);
    entries_.assign(std::max<std::size_t>(1024, 2 * old.size()), Entry{});
    for (const Entry& e : old) {
      if (e.code != kEmpty) entries_[slot(e.code)] = e;
    }
  }
  Entry& e = entries_[slot(code)];
  e.code = code;
  e.log_odds = 0.0f;  // as octomap creates a node
  ++leaves_;
  addInner(code);
  return e;
}

std::size_t VoxelStore::innerSlot(std::uint64_t prefix) const {
  const std::size_t mask = inner_.size() - 1;
  std::size_t k = static_cast<std::size_t>((prefix * 0x9e3779b97f4a7c15ull) >> 20) & mask;
  while (inner_[k] != prefix && inner_[k] != kEmpty) k = (k + 1) & mask;
  return k;
}

// The tree would create the new leaf's missing ancestors, from its parent up to the
// first that exists (the root at depth 0 is the prefix of every code).
void VoxelStore::addInner(std::uint64_t code) {
  for (int depth = kDepth - 1; depth >= 0; --depth) {
    const std::uint64_t prefix =
        (static_cast<std::uint64_t>(depth) << 56) | (code >> (3 * (kDepth - depth)));
    if (2 * (inner_used_ + 1) > inner_.size()) {
      std::vector<std::uint64_t> old = std::move(inner_);
      inner_.assign(std::max<std::size_t>(1024, 2 * old.size()), kEmpty);
      for (const std::uint64_t p : old) {
        if (p != kEmpty) inner_[innerSlot(p)] = p;
      }
    }
    std::uint64_t& s = inner_[innerSlot(prefix)];
    if (s == prefix) return;  // it and all above it exist
    s = prefix;
    ++inner_used_;
  }
}

float VoxelStore::update(const octomap::OcTree& tree, std::uint64_t code, bool hit) {
  const float change = hit ? tree.getProbHitLog() : tree.getProbMissLog();
  Entry* e = entries_.empty() ? nullptr : &entries_[slot(code)];
  if (!e || e->code != code) {
    e = &insert(code);
  } else {
    // updateNode's early return: nothing at the clamping bound the update pushes towards.
    const float value = e->log_odds;
    if ((change >= 0 && value >= tree.getClampingThresMaxLog()) ||
        (change <= 0 && value <= tree.getClampingThresMinLog())) {
      return value;
    }
  }
  octomap::OcTreeNode node;
  node.setLogOdds(e->log_odds);
  tree.updateNodeLogOdds(&node, change);
  e->log_odds = node.getLogOdds();
  return e->log_odds;
}

void VoxelStore::set(const octomap::OcTree& tree, std::uint64_t code, float log_odds) {
  Entry* e = entries_.empty() ? nullptr : &entries_[slot(code)];
  if (!e || e->code != code) e = &insert(code);
  e->log_odds =
      std::min(std::max(log_odds, tree.getClampingThresMinLog()), tree.getClampingThresMaxLog());
}

void sortCodes(std::vector<std::uint64_t>& codes, std::vector<std::uint64_t>& scratch) {
  constexpr int kBytes = 6;
  if (codes.size() < 64) {
    std::sort(codes.begin(), codes.end());
    return;
  }
  std::size_t count[kBytes][256] = {};
  for (const std::uint64_t c : codes) {
    for (int b = 0; b < kBytes; ++b) ++count[b][(c >> (8 * b)) & 0xff];
  }
  scratch.resize(codes.size());
  for (int b = 0; b < kBytes; ++b) {
    if (count[b][(codes[0] >> (8 * b)) & 0xff] == codes.size()) continue;  // all equal
    std::size_t offset[256];
    std::size_t sum = 0;
    for (int d = 0; d < 256; ++d) {
      offset[d] = sum;
      sum += count[b][d];
    }
    for (const std::uint64_t c : codes) scratch[offset[(c >> (8 * b)) & 0xff]++] = c;
    codes.swap(scratch);
  }
}

}  // namespace hip_costmap
