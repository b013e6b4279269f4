#include "ril_common/frame_drops.h"

namespace ril_common {

uint64_t FrameDrops::processed(uint32_t seq) {
  const uint64_t skipped = started_ && seq > last_ ? seq - last_ - 1 : 0;
  started_ = true;
  last_ = seq;
  ++processed_;
  dropped_ += skipped;
  return skipped;
}

}  // namespace ril_common
