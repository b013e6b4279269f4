// The frames a consumer never processed, from their sequence numbers (a camera numbers its
// frames: header.seq; sim_node counts from 1). A consumer that takes the newest frame only
// (subscriber queue 1, free-running) loses those that come while it is busy; this says how many.
#pragma once

#include <cstdint>

namespace ril_common {

class FrameDrops {
 public:
  // The frame numbered `seq` processed; returns how many were skipped since the last one. A
  // number not after the last (a bag looped, a camera restarted) starts the numbering anew:
  // nothing counts as skipped then.
  uint64_t processed(uint32_t seq);
  uint64_t processed() const { return processed_; }
  uint64_t dropped() const { return dropped_; }

 private:
  bool started_ = false;
  uint32_t last_ = 0;
  uint64_t processed_ = 0;
  uint64_t dropped_ = 0;
};

}  // namespace ril_common
