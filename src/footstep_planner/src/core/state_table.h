// The footstep search's discretised states (private to the library): the state lattice (the
// state grid and the set's steps snapped to it) and the table of one search's states (their
// nodes, hashed by lattice state). Shared by the search (footstep_search.cpp) and its heuristic
// (footstep_heuristic.h), whose bounds are built from the lattice's steps.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "footstep_planner/footstep_set.h"
#include "ril_common/footsteps.h"

namespace footstep_planner {
namespace detail {

using ril_common::Foot;
using ril_common::Pose2;

constexpr double kInf = std::numeric_limits<double>::infinity();

// The sole of `foot` standing side by side with the other at body pose `body`.
Pose2 standingSoleOf(const FootstepPlannerOptions& o, const Pose2& body, Foot foot);

// A step of the set on the lattice: the swing sole's cell and bin relative to the stance's.
struct Successor {
  int dix, diy, dbin;
  double cost;
  int bin;  // the swing sole's bin (the stance's + dbin, wrapped): no division at each expansion
};

// The state grid: cells of accuracy/cell_size (origin at the map's), num_angle_bins headings,
// and each stance's steps snapped to it (precomputed: a stance's steps depend only on its bin).
class StateLattice {
 public:
  explicit StateLattice(const FootstepPlannerOptions& o);

  double binWidth() const { return bin_width_; }
  int wrapBin(int b) const { return ((b % o_.num_angle_bins) + o_.num_angle_bins) % o_.num_angle_bins; }
  Pose2 cellPose(int ix, int iy, int bin) const {
    const double yaw = bin >= 0 && bin < o_.num_angle_bins ? heading_[bin].yaw : ril_common::wrapAngle(bin * bin_width_);
    return {(ix + 0.5) * o_.cell_size, (iy + 0.5) * o_.cell_size, yaw};
  }
  // A bin's heading (wrapAngle(bin * bin width), as cellPose's) and its cos and sin, tabled: the
  // search needs them for every state it creates (collision check, heuristic).
  struct Heading {
    double yaw, c, s;
  };
  const Heading& heading(int bin) const { return heading_[bin]; }
  // The set's step d from `stance` for the swing foot, snapped to the grid (false: none fits).
  bool snap(const Pose2& stance, Foot swing, const StepDisplacement& d, int* ix, int* iy, int* bin) const;
  // The set's steps from a stance `foot` at heading bin `bin`, in cells.
  const std::vector<Successor>& steps(Foot stance, int bin) const { return table_[int(stance)][bin]; }

 private:
  const FootstepPlannerOptions& o_;
  double bin_width_;
  std::vector<Heading> heading_;                  // [bin]
  std::vector<std::vector<Successor>> table_[2];  // [stance foot][bin]
};

// 24 bytes: the search's memory is mostly these (and 4-byte slots of the state index, 16-byte
// open list entries).
struct Node {
  enum Flag : uint8_t { kRight = 1, kFree = 2, kOpen = 4, kClosed = 8, kIncons = 16 };
  double g = kInf;
  float h = std::numeric_limits<float>::infinity();
  int32_t parent = -1;
  uint16_t ix = 0, iy = 0, bin = 0;
  int8_t start = -1;  // >= 0: a start state (its pose is the request's sole, not a cell centre)
  // kRight: the foot this state placed last (the stance of the next step) is the right one;
  // kFree: not a colliding placement (those are kept so that they are not checked again);
  // kOpen: in OPEN; kClosed: expanded in this iteration; kIncons: improved after that (INCONS).
  uint8_t flags = 0;

  Foot foot() const { return flags & kRight ? Foot::kRight : Foot::kLeft; }
  bool is(Flag f) const { return flags & f; }
  void set(Flag f, bool on) { flags = on ? uint8_t(flags | f) : uint8_t(flags & ~f); }
};
static_assert(sizeof(Node) == 24, "Node grew");

inline uint64_t stateKey(int ix, int iy, int bin, Foot foot) {
  return (uint64_t(ix) << 29) | (uint64_t(iy) << 13) | (uint64_t(bin) << 1) | uint64_t(foot);
}

// One search's states: the nodes in order of creation, the start states (at the request's soles)
// and the lattice states, the latter found by an open addressing map from a state's key to its
// node that holds only the node's index (the key is the node's own: comparing it touches the
// node, which the caller reads next). The look-ups are inline: several per expansion.
class StateTable {
 public:
  explicit StateTable(const StateLattice& lattice) : lattice_(lattice) {}

  // Empties the table for a search on a map with origin (x, y), with room for `capacity` nodes
  // (reserved, so that the node vector never has a reallocation peak).
  void clear(double origin_x, double origin_y, size_t capacity);
  // A start state of stance foot `stance` at the request's sole: reached (g 0), free.
  int addStart(const Pose2& sole, Foot stance, float h);

  // The node of lattice state (ix, iy, bin, foot), -1 off the 16-bit grid (655 m at 1 cm: not
  // planned). Created on first sight (*fresh; its collision check and heuristic are the caller's).
  int find(int ix, int iy, int bin, Foot foot, bool* fresh) {
    *fresh = false;
    if (ix < 0 || iy < 0 || ix > 0xFFFF || iy > 0xFFFF) return -1;
    const uint64_t key = stateKey(ix, iy, bin, foot);
    if (2 * (size_ + 1) > slots_.size()) grow();
    size_t i = slot(key);
    while (slots_[i] >= 0 && keyOf(slots_[i]) != key) i = (i + 1) & (slots_.size() - 1);
    if (slots_[i] < 0) {
      ++size_;
      *fresh = true;
      slots_[i] = int32_t(nodes_.size());
      Node n;
      n.ix = uint16_t(ix), n.iy = uint16_t(iy), n.bin = uint16_t(bin);
      n.set(Node::kRight, foot == Foot::kRight);
      nodes_.push_back(n);
    }
    return slots_[i];
  }

  // Cache hints ahead of find(): the slot of `key`, then the node it holds (if it is filled by
  // then). The search asks for a state's 10-20 successors at once: their lookups, each a cache
  // miss into tables of megabytes, overlap instead of waiting for each other.
  void prefetchSlot(uint64_t key) const { __builtin_prefetch(&slots_[slot(key)]); }
  void prefetchNode(uint64_t key) const {
    const int32_t v = slots_[slot(key)];
    if (v >= 0) __builtin_prefetch(nodes_.data() + v);
  }

  // The sole pose of a node in the map's frame.
  Pose2 pose(const Node& n) const {
    if (n.start >= 0) return start_poses_[n.start];
    Pose2 p = lattice_.cellPose(n.ix, n.iy, n.bin);
    p.x += origin_x_, p.y += origin_y_;
    return p;
  }
  Node& operator[](int i) { return nodes_[i]; }
  const Node& operator[](int i) const { return nodes_[i]; }
  size_t size() const { return nodes_.size(); }

 private:
  size_t slot(uint64_t key) const { return (key * 0x9E3779B97F4A7C15ull >> 20) & (slots_.size() - 1); }
  uint64_t keyOf(int32_t i) const {
    const Node& n = nodes_[i];
    return stateKey(n.ix, n.iy, n.bin, n.foot());
  }
  void grow();

  const StateLattice& lattice_;
  double origin_x_ = 0, origin_y_ = 0;
  std::vector<Node> nodes_;
  std::vector<Pose2> start_poses_;
  std::vector<int32_t> slots_;  // node index, or -1: empty; a power of two, at most half full
  size_t size_ = 0;             // filled slots
};

}  // namespace detail
}  // namespace footstep_planner
