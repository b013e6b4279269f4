// A topic's recent messages by stamp, as the route follower node keeps them (odometry, walking
// status, grids).
#pragma once

#include <ros/time.h>

#include <deque>
#include <utility>

namespace route_follower {

// The last `capacity` messages of a topic by stamp: the follower takes each at its frame's
// stamp, so that a frame is decided on the same inputs live and from a bag.
template <typename T>
class StampedHistory {
 public:
  explicit StampedHistory(size_t capacity) : capacity_(capacity) {}
  // False (refused) for a message older than the newest while the clock (`now`) has not gone
  // back: a stale message, or a second publisher's, would take the newest one's place. The
  // clock gone back (a simulation reset, a bag looped) starts the history anew.
  bool add(const ros::Time& stamp, T value, const ros::Time& now) {
    if (!items_.empty() && stamp < items_.back().first) {
      if (now >= items_.back().first) return false;
      items_.clear();
    }
    items_.emplace_back(stamp, std::move(value));
    if (items_.size() > capacity_) items_.pop_front();
    return true;
  }
  // The newest at or before `stamp`, else nullptr.
  const T* at(const ros::Time& stamp) const {
    for (auto it = items_.rbegin(); it != items_.rend(); ++it)
      if (it->first <= stamp) return &it->second;
    return nullptr;
  }
  const T* latest() const { return items_.empty() ? nullptr : &items_.back().second; }
  const ros::Time* latestStamp() const { return items_.empty() ? nullptr : &items_.back().first; }
  const ros::Time* oldestStamp() const { return items_.empty() ? nullptr : &items_.front().first; }

 private:
  size_t capacity_;
  std::deque<std::pair<ros::Time, T>> items_;
};

}  // namespace route_follower
