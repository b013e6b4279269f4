#include "ril_common/frame_drops.h"

#include <gtest/gtest.h>

namespace ril_common {
namespace {

TEST(FrameDrops, CountsTheNumbersSkippedBetweenProcessedFrames) {
  FrameDrops drops;
  EXPECT_EQ(drops.processed(7), 0u);  // the first frame seen: whatever came before is not known
  EXPECT_EQ(drops.processed(8), 0u);
  EXPECT_EQ(drops.processed(11), 2u);  // 9 and 10 came while busy
  EXPECT_EQ(drops.processed(15), 3u);
  EXPECT_EQ(drops.processed(), 4u);
  EXPECT_EQ(drops.dropped(), 5u);
}

TEST(FrameDrops, ANumberNotAfterTheLastStartsTheCountAnew) {
  FrameDrops drops;
  drops.processed(100);
  EXPECT_EQ(drops.processed(3), 0u);  // a looped bag: from its first frame again
  EXPECT_EQ(drops.processed(3), 0u);  // the same frame twice
  EXPECT_EQ(drops.processed(6), 2u);
  EXPECT_EQ(drops.dropped(), 2u);
  EXPECT_EQ(drops.processed(), 4u);
}

}  // namespace
}  // namespace ril_common
