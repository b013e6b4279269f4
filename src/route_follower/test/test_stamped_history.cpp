#include "route_follower/stamped_history.h"

#include <gtest/gtest.h>

namespace route_follower {
namespace {

TEST(StampedHistory, TakesTheNewestAtOrBeforeAStamp) {
  StampedHistory<int> h(3);
  EXPECT_TRUE(h.add(ros::Time(1.0), 1, ros::Time(1.0)));
  EXPECT_TRUE(h.add(ros::Time(2.0), 2, ros::Time(2.0)));
  EXPECT_TRUE(h.add(ros::Time(3.0), 3, ros::Time(3.0)));
  EXPECT_EQ(*h.at(ros::Time(2.5)), 2);
  EXPECT_EQ(h.at(ros::Time(0.5)), nullptr);
  EXPECT_TRUE(h.add(ros::Time(4.0), 4, ros::Time(4.0)));  // capacity 3: the oldest goes
  EXPECT_EQ(*h.oldestStamp(), ros::Time(2.0));
}

TEST(StampedHistory, AnOlderMessageIsRefusedWhileTheClockHasNotGoneBack) {
  StampedHistory<int> h(10);
  h.add(ros::Time(5.0), 5, ros::Time(5.0));
  h.add(ros::Time(6.0), 6, ros::Time(6.0));
  // A stale message (a second publisher's, the first sample again): the newest stays.
  EXPECT_FALSE(h.add(ros::Time(1.0), 1, ros::Time(6.1)));
  EXPECT_EQ(*h.latestStamp(), ros::Time(6.0));
  EXPECT_EQ(*h.at(ros::Time(5.5)), 5);
}

TEST(StampedHistory, TheClockGoneBackStartsTheHistoryAnew) {
  StampedHistory<int> h(10);
  h.add(ros::Time(5.0), 5, ros::Time(5.0));
  h.add(ros::Time(6.0), 6, ros::Time(6.0));
  EXPECT_TRUE(h.add(ros::Time(0.1), 7, ros::Time(0.1)));  // a simulation reset, a bag looped
  EXPECT_EQ(*h.latestStamp(), ros::Time(0.1));
  EXPECT_EQ(*h.oldestStamp(), ros::Time(0.1));
  EXPECT_EQ(h.at(ros::Time(5.5)), h.latest());
}

}  // namespace
}  // namespace route_follower
