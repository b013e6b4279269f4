// ril_interpreter_node: reads routes, publishes their symbolic script and topological map
// (topics, service and parameters: the package README).
#include <ros/package.h>
#include <ros/ros.h>
#include <ril_msgs/ConvertSketch.h>
#include <ril_msgs/ParseRoute.h>
#include <std_msgs/String.h>

#include "ril_interpreter/msg_conversion.h"

using namespace ril_interpreter;

int main(int argc, char** argv) {
  ros::init(argc, argv, "ril_interpreter_node");
  ros::NodeHandle nh, pnh("~");
  const std::string lexicon_path = pnh.param<std::string>(
      "lexicon", ros::package::getPath("ril_interpreter") + "/config/lexicon.yaml");
  const int max_bytes = pnh.param("max_route_bytes", 64 * 1024);
  const auto language = languageFromString(pnh.param<std::string>("language", "auto"));
  if (max_bytes <= 0 || !language) {
    ROS_FATAL("~max_route_bytes must be > 0 and ~language one of auto, ril, en");
    return 1;
  }
  std::unique_ptr<Interpreter> interpreter;
  try {
    interpreter = std::make_unique<Interpreter>(Lexicon::fromFile(lexicon_path),
                                                InterpreterOptions{static_cast<size_t>(max_bytes)});
  } catch (const LexiconError& e) {
    ROS_FATAL("cannot load the lexicon: %s", e.what());
    return 1;
  }
  ros::Publisher route_pub = nh.advertise<ril_msgs::SymbolicRoute>("symbolic_route", 1, true);
  ros::Publisher map_pub = nh.advertise<ril_msgs::TopologicalMap>("topological_map", 1, true);
  const auto on_route = [&](const std_msgs::String::ConstPtr& msg) {
    ril_msgs::SymbolicRoute route;
    ril_msgs::TopologicalMap map;
    interpretToMsgs(*interpreter, msg->data, *language, ros::Time::now(), &route, &map);
    // Each in its answer; a burst of routes logged once a second.
    if (!route.executable) ROS_WARN_THROTTLE(1.0, "route refused: %s", route.diagnostics.back().message.c_str());
    route_pub.publish(route);
    map_pub.publish(map);
  };
  ros::Subscriber sub = nh.subscribe<std_msgs::String>("route", 10, on_route, ros::VoidConstPtr(),
                                                       ros::TransportHints().tcpNoDelay());
  using Service = ril_msgs::ParseRoute;
  ros::ServiceServer service = nh.advertiseService<Service::Request, Service::Response>(
      "parse_route", [&](Service::Request& req, Service::Response& res) {
        const auto lang = req.language.empty() ? language : languageFromString(req.language);
        if (!lang) {  // answered, not failed: the caller learns which field is wrong
          res.route.diagnostics.resize(1);
          res.route.diagnostics[0].severity = ril_msgs::Diagnostic::ERROR;
          res.route.diagnostics[0].message = "request field 'language' is '" + req.language + "'";
          res.route.diagnostics[0].expected = "auto, ril, en or empty";
          return true;
        }
        interpretToMsgs(*interpreter, req.text, *lang, ros::Time::now(), &res.route, &res.map);
        return true;
      });
  using Sketch = ril_msgs::ConvertSketch;
  ros::ServiceServer sketch_service = nh.advertiseService<Sketch::Request, Sketch::Response>(
      "convert_sketch", [&](Sketch::Request& req, Sketch::Response& res) {
        convertSketchToMsgs(*interpreter, req.sketch, ros::Time::now(), &res);
        return true;
      });
  ROS_INFO("ril_interpreter_node ready (lexicon %s)", lexicon_path.c_str());
  ros::spin();
  return 0;
}
