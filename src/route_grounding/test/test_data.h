// The city and the shipped interpreter, loaded once, for route_grounding's tests.
#pragma once

#include "ode_humanoid_sim/world_model.h"
#include "ril_interpreter/interpreter.h"

namespace route_grounding {

inline const ode_humanoid_sim::WorldModel& city() {
  static const ode_humanoid_sim::WorldModel w = ode_humanoid_sim::WorldModel::fromSdfFile(CITY_WORLD);
  return w;
}

inline const ril_interpreter::Interpreter& interpreter() {
  static const ril_interpreter::Interpreter i(ril_interpreter::Lexicon::fromFile(RIL_LEXICON));
  return i;
}

}  // namespace route_grounding
