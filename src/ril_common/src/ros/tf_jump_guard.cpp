#include "ril_common/ros/tf_jump_guard.h"

namespace ril_common {

TfJumpGuard::TfJumpGuard(ros::NodeHandle& nh, tf2_ros::Buffer* buffer) : buffer_(buffer) {
  static_sub_ = nh.subscribe("/tf_static", 100, &TfJumpGuard::onStatic, this);
}

void TfJumpGuard::onStatic(const tf2_msgs::TFMessage::ConstPtr& msg) {
  for (const geometry_msgs::TransformStamped& t : msg->transforms) statics_[t.child_frame_id] = t;
}

bool TfJumpGuard::clockWentBack() {
  const ros::Time now = ros::Time::now();
  const bool back = now < last_;
  last_ = now;
  if (!back) return false;
  jumped_ = true;
  buffer_->clear();
  for (const auto& kv : statics_) buffer_->setTransform(kv.second, "tf_jump_guard", true);
  return true;
}

bool TfJumpGuard::fromBeforeTheJump(const ros::Time& stamp) {
  if (!jumped_) return false;
  if (stamp > ros::Time::now() + ros::Duration(1.0)) return true;
  jumped_ = false;
  return false;
}

}  // namespace ril_common
