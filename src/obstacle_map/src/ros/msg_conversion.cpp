#include "obstacle_map/msg_conversion.h"

namespace obstacle_map {

ril_msgs::Octomap toMsg(const ObstacleMap& map, const std::string& frame, const ros::Time& stamp) {
  ril_msgs::Octomap m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.binary = true;
  m.id = map.tree().getTreeType();
  m.resolution = map.tree().getResolution();
  m.data = map.binaryData();
  return m;
}

}  // namespace obstacle_map
