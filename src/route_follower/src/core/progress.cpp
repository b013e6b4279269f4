// RouteFollower::saveProgress / resume: the follower's state as JSON, so that a follower made
// anew for the same route (its node respawned) goes on where the last one stopped. The tasks
// themselves are not saved: they are compiled from the route, and the plan they make is the
// check that the progress belongs to it.
#include <nlohmann/json.hpp>

#include <stdexcept>

#include "route_follower/route_follower.h"

namespace route_follower {

namespace {

using nlohmann::json;

json poseJson(const std::optional<Pose2>& p) { return p ? json::array({p->x, p->y, p->yaw}) : json(nullptr); }

json optionalJson(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

// Reads field `name` of `j` as T, or throws std::invalid_argument naming it.
template <typename T>
T field(const json& j, const char* name) {
  const auto it = j.find(name);
  if (it == j.end()) throw std::invalid_argument(std::string("progress: no field '") + name + "'");
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    throw std::invalid_argument(std::string("progress: field '") + name + "' has the wrong type (got " + it->dump() + ")");
  }
}

bool isNull(const json& j, const char* name) { return j.contains(name) && j[name].is_null(); }

std::optional<Pose2> poseField(const json& j, const char* name) {
  if (isNull(j, name)) return std::nullopt;
  const auto v = field<std::array<double, 3>>(j, name);
  return Pose2{v[0], v[1], v[2]};
}

}  // namespace

std::string RouteFollower::saveProgress() const {
  json views = json::array();
  for (const ViewOutcome& v : views_) views.push_back({v.confirmed, v.confidence});
  const json j = {
      {"plan", plan()},
      {"started", started_},
      {"finished", finished_},
      {"current", current_},
      {"task_started", task_started_},
      {"task_start_time", task_start_time_},
      {"walk_start_along", walk_start_along_},
      {"start_at_crossroads", start_at_crossroads_},
      {"crossing", poseJson(crossing_)},
      {"street_entry", poseJson(street_entry_)},
      {"line", {line_.x, line_.y, line_.ux, line_.uy}},
      {"sent", poseJson(sent_)},
      {"sent_is_end", sent_is_end_},
      {"planner_failures", planner_failures_},
      {"resends", resends_},
      {"retry", retry_},
      {"carrot_extra", carrot_extra_},
      {"fallback_noted", fallback_noted_},
      {"centred_by", centred_by_},
      {"last_crossroads", poseJson(last_crossroads_)},
      {"measured_block", optionalJson(measured_block_)},
      {"segments_done", segments_done_},
      {"state", state_},
      {"log", log_},
      {"views", views},
  };
  return j.dump();
}

void RouteFollower::resume(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(std::string("progress: not JSON: ") + e.what());
  }
  if (!j.is_object()) throw std::invalid_argument("progress: not a JSON object");
  if (field<std::vector<std::string>>(j, "plan") != plan())
    throw std::invalid_argument("progress: it is another route's (its plan differs)");
  RouteFollower next = *this;  // all or nothing
  next.started_ = field<bool>(j, "started");
  next.finished_ = field<bool>(j, "finished");
  next.current_ = field<size_t>(j, "current");
  if (next.current_ > tasks_.size()) throw std::invalid_argument("progress: field 'current' is past the route's tasks");
  next.task_started_ = field<bool>(j, "task_started");
  next.task_start_time_ = field<double>(j, "task_start_time");
  next.walk_start_along_ = field<double>(j, "walk_start_along");
  next.start_at_crossroads_ = field<bool>(j, "start_at_crossroads");
  next.crossing_ = poseField(j, "crossing");
  next.street_entry_ = poseField(j, "street_entry");
  const auto line = field<std::array<double, 4>>(j, "line");
  next.line_ = {line[0], line[1], line[2], line[3]};
  next.sent_ = poseField(j, "sent");
  next.sent_is_end_ = field<bool>(j, "sent_is_end");
  next.planner_failures_ = field<int>(j, "planner_failures");
  next.resends_ = field<int>(j, "resends");
  next.retry_ = field<bool>(j, "retry");
  next.carrot_extra_ = field<double>(j, "carrot_extra");
  next.fallback_noted_ = field<bool>(j, "fallback_noted");
  next.centred_by_ = field<std::array<int, 4>>(j, "centred_by");
  next.last_crossroads_ = poseField(j, "last_crossroads");
  next.measured_block_ = isNull(j, "measured_block") ? std::nullopt : std::optional<double>(field<double>(j, "measured_block"));
  next.segments_done_ = field<int>(j, "segments_done");
  next.state_ = field<std::string>(j, "state");
  next.log_ = field<std::vector<std::string>>(j, "log");
  const auto views = field<std::vector<std::pair<bool, double>>>(j, "views");
  if (views.size() != views_.size()) throw std::invalid_argument("progress: field 'views' does not hold the route's expectations");
  for (size_t i = 0; i < views.size(); ++i) std::tie(next.views_[i].confirmed, next.views_[i].confidence) = views[i];
  next.note("resumed at segment " + std::to_string(next.segment()) + " (" + next.state_ + ")");
  *this = std::move(next);
}

}  // namespace route_follower
