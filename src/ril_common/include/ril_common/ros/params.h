// Reading a node's private parameters that must be positive or at least 0 (rates, timeouts,
// counts, margins): the checks every node shares, for the parameters that belong to the node
// rather than to a core's options (those the core checks itself).
#pragma once

#include <ros/node_handle.h>

#include <stdexcept>
#include <string>

namespace ril_common {

// ~name, or `fallback` when unset; std::runtime_error "~name must be <bound> (got v)" unless
// `holds` says the value is in range.
template <typename T, typename Check>
T checkedParam(const ros::NodeHandle& pnh, const std::string& name, T fallback, Check holds, const char* bound) {
  const T value = pnh.param(name, fallback);
  if (!holds(value)) throw std::runtime_error("~" + name + " must be " + bound + " (got " + std::to_string(value) + ")");
  return value;
}

// ~name, or `fallback` when unset; std::runtime_error "~name must be > 0 (got v)" otherwise.
template <typename T>
T positiveParam(const ros::NodeHandle& pnh, const std::string& name, T fallback) {
  return checkedParam(pnh, name, fallback, [](T v) { return v > 0; }, "> 0");
}

// ~name, or `fallback` when unset; std::runtime_error "~name must be >= 0 (got v)" otherwise.
template <typename T>
T nonNegativeParam(const ros::NodeHandle& pnh, const std::string& name, T fallback) {
  return checkedParam(pnh, name, fallback, [](T v) { return v >= 0; }, ">= 0");
}

}  // namespace ril_common
