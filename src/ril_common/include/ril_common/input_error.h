// What is wrong with an input file (URDF, mesh, SDF world, map, footstep set, config): the file
// (or the name of the text), then the element and the fault.
#pragma once

#include <stdexcept>
#include <string>

namespace ril_common {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& source, const std::string& reason)
      : std::runtime_error(source + ": " + reason), source_(source), reason_(reason) {}
  const std::string& source() const { return source_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string source_;
  std::string reason_;
};

}  // namespace ril_common
