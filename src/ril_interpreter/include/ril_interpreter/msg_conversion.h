// Translation between the interpreter's core types and ril_msgs (the only ROS-aware code
// besides the node mains).
#pragma once

#include <ril_msgs/ConvertSketch.h>
#include <ril_msgs/SymbolicRoute.h>
#include <ril_msgs/TopologicalMap.h>

#include "ril_interpreter/interpreter.h"
#include "ril_interpreter/lexicon.h"
#include "ril_interpreter/route.h"
#include "ril_interpreter/sketch.h"
#include "ril_interpreter/topological_map.h"

namespace ril_interpreter {

ril_msgs::SymbolicRoute toMsg(const SymbolicRoute& route, const Lexicon& lexicon);
ril_msgs::TopologicalMap toMsg(const TopologicalMap& map, const SymbolicRoute& route,
                               const Lexicon& lexicon);
// Interprets `text` and fills both messages, stamped alike so that they can be paired.
void interpretToMsgs(const Interpreter& interpreter, const std::string& text, Language language,
                     const ros::Time& stamp, ril_msgs::SymbolicRoute* route,
                     ril_msgs::TopologicalMap* map);
// Reads a sketch (JSON) into RIL and interprets it: the ConvertSketch service's answer.
void convertSketchToMsgs(const Interpreter& interpreter, const std::string& sketch_json,
                         const ros::Time& stamp, ril_msgs::ConvertSketch::Response* response);
// The map's graph (nodes, edges, labels) back in core form, e.g. to write DOT.
TopologicalMap fromMsg(const ril_msgs::TopologicalMap& msg);

}  // namespace ril_interpreter
