// A set of octomap voxel keys for one insertion: open addressing in one flat array, the keys
// kept in the order they came. octomap's KeySet (an unordered_set) allocates a node per key,
// and a frame's rays hold hundreds of thousands of them: in a route run the allocations and
// the hashing were half of the obstacle map's time.
#pragma once

#include <octomap/OcTreeKey.h>

#include <cstdint>
#include <vector>

namespace obstacle_map {

class VoxelKeySet {
 public:
  // Inserts `key`; false if it was in the set already.
  bool insert(const octomap::OcTreeKey& key) {
    if (2 * (keys_.size() + 1) > slots_.size()) grow();
    const uint64_t packed = pack(key);
    for (size_t i = slotOf(packed);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i] == kEmpty) {
        slots_[i] = packed;
        keys_.push_back(key);
        return true;
      }
      if (slots_[i] == packed) return false;
    }
  }
  bool contains(const octomap::OcTreeKey& key) const {
    if (slots_.empty()) return false;
    const uint64_t packed = pack(key);
    for (size_t i = slotOf(packed);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i] == kEmpty) return false;
      if (slots_[i] == packed) return true;
    }
  }
  // Empties the set, keeping its memory for the next insertion.
  void clear() {
    for (const octomap::OcTreeKey& k : keys_) slots_[find(pack(k))] = kEmpty;
    keys_.clear();
  }
  const std::vector<octomap::OcTreeKey>& keys() const { return keys_; }  // in insertion order
  size_t size() const { return keys_.size(); }

 private:
  static constexpr uint64_t kEmpty = ~uint64_t{0};  // no key packs to it (the top 16 bits are 0)

  static uint64_t pack(const octomap::OcTreeKey& k) {
    return uint64_t{k[0]} | uint64_t{k[1]} << 16 | uint64_t{k[2]} << 32;
  }
  size_t slotOf(uint64_t packed) const {
    return static_cast<size_t>((packed * 0x9E3779B97F4A7C15ull) >> 20) & (slots_.size() - 1);
  }
  size_t find(uint64_t packed) const {
    size_t i = slotOf(packed);
    while (slots_[i] != packed) i = (i + 1) & (slots_.size() - 1);
    return i;
  }
  void grow() {
    slots_.assign(slots_.empty() ? 1024 : 2 * slots_.size(), kEmpty);
    for (const octomap::OcTreeKey& k : keys_) {
      size_t i = slotOf(pack(k));
      while (slots_[i] != kEmpty) i = (i + 1) & (slots_.size() - 1);
      slots_[i] = pack(k);
    }
  }

  std::vector<uint64_t> slots_;  // a power of two of them, at most half full
  std::vector<octomap::OcTreeKey> keys_;
};

}  // namespace obstacle_map
