// route_client_node: publishes a route file on `route` as `rostopic pub -l` does, waits for
// its symbolic route and topological map, prints the script and writes the map as DOT, PNG
// and SVG into ~output_dir, with result.txt saying whether the route is executable (then the
// exit code is 0).
#include <ros/ros.h>
#include <ril_msgs/SymbolicRoute.h>
#include <ril_msgs/TopologicalMap.h>
#include <std_msgs/String.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "ril_interpreter/format.h"
#include "ril_interpreter/graph_render.h"
#include "ril_interpreter/msg_conversion.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "route_client");
  ros::NodeHandle nh, pnh("~");
  const std::string route_file = pnh.param<std::string>("route_file", "");
  const std::string output_dir = pnh.param<std::string>("output_dir", ".");
  const double timeout = pnh.param("timeout", 20.0);  // s, wall time
  std::ifstream in(route_file, std::ios::binary);
  if (!in) {
    ROS_FATAL("~route_file '%s' cannot be read", route_file.c_str());
    return 2;
  }
  std::stringstream text;
  text << in.rdbuf();
  ril_msgs::SymbolicRoute::ConstPtr route;
  ril_msgs::TopologicalMap::ConstPtr map;
  ros::Subscriber route_sub = nh.subscribe<ril_msgs::SymbolicRoute>(
      "symbolic_route", 1, [&](const ril_msgs::SymbolicRoute::ConstPtr& m) {
        if (m->text == text.str()) route = m;  // not a stale latched answer
      });
  ros::Subscriber map_sub = nh.subscribe<ril_msgs::TopologicalMap>(
      "topological_map", 1, [&](const ril_msgs::TopologicalMap::ConstPtr& m) { map = m; });
  ros::Publisher pub = nh.advertise<std_msgs::String>("route", 1, true);
  std_msgs::String msg;
  msg.data = text.str();
  pub.publish(msg);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && ros::WallTime::now() < deadline &&
         !(route && map && map->header.stamp == route->header.stamp))
    ros::WallDuration(0.01).sleep(), ros::spinOnce();
  if (!route || !map) {
    ROS_ERROR("no symbolic route for %s within %.1f s", route_file.c_str(), timeout);
    return 3;
  }
  std::cout << route->script << std::flush;
  for (const auto& d : route->diagnostics)
    std::cerr << route_file << ":" << d.line << ":" << d.column << ": " << d.message << "\n";
  std::filesystem::create_directories(output_dir);
  const std::string dot = ril_interpreter::mapToDot(ril_interpreter::fromMsg(*map));
  std::ofstream(output_dir + "/result.txt") << "executable: " << (route->executable ? "true" : "false") << "\n";
  std::ofstream(output_dir + "/topological_map.dot") << dot;
  std::ofstream(output_dir + "/symbolic_route.txt") << route->script;
  std::string error;
  for (const char* format : {"png", "svg"}) {
    if (!ril_interpreter::renderDot(dot, format, output_dir + "/topological_map." + format, &error))
      ROS_ERROR("%s", error.c_str());
  }
  ROS_INFO("wrote %s/topological_map.{dot,png,svg}", output_dir.c_str());
  return route->executable ? 0 : 1;
}
