#include "route_follower/route_follower.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace route_follower {

namespace {

bool isCrossroads(const RouteLandmark& l) { return l.name == "CrossRoads"; }
bool isSide(const std::string& region) { return region == "LEFT" || region == "RIGHT"; }

double turnOf(const std::string& region) {
  if (region == "LEFT") return M_PI / 2;
  if (region == "RIGHT") return -M_PI / 2;
  if (region == "BACKWARD") return M_PI;
  return 0.0;
}

template <typename... Args>
std::string format(const char* fmt, Args... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

std::string turnName(double turn) {
  if (std::abs(turn) < 1e-9) return "keep the heading";
  if (std::abs(std::abs(turn) - M_PI) < 1e-9) return "turn around";
  return turn > 0 ? "turn left" : "turn right";
}

}  // namespace

std::string ViewOutcome::text() const {
  char buf[32];
  std::snprintf(buf, sizeof buf, " %.2f", confidence);
  return symbol + " " + name + " " + (side.empty() ? "NEAR" : side) + (confirmed ? " confirmed" + std::string(buf) : " not confirmed");
}

double RouteFollower::Line::heading() const { return std::atan2(uy, ux); }

void checkOptions(const FollowerOptions& o) {
  const auto positive = [](double value, const char* name) {
    if (!(value > 0)) throw std::invalid_argument(std::string(name) + " must be > 0 (got " + std::to_string(value) + ")");
  };
  positive(o.street_width, "street_width");
  positive(o.lookahead, "lookahead");
  positive(o.renew_within, "renew_within");
  positive(o.arrive_xy, "arrive_xy");
  positive(o.arrive_yaw, "arrive_yaw");
  positive(o.goal_shift, "goal_shift");
  positive(o.block_length, "block_length");
  positive(o.at_crossroads, "at_crossroads");
  positive(o.across_beyond, "across_beyond");
  positive(o.fallback_margin, "fallback_margin");
  positive(o.segment_timeout, "segment_timeout");
  positive(o.walk_limit, "walk_limit");
  positive(o.crossroads_range, "crossroads_range");
  positive(o.kerb_search, "kerb_search");
  positive(o.kerb_min_length, "kerb_min_length");
  positive(o.kerb_max_shift, "kerb_max_shift");
  positive(o.kerb_gap_min, "kerb_gap_min");
  positive(o.kerb_gap_max, "kerb_gap_max");
  if (o.kerb_gap_max < o.kerb_gap_min) throw std::invalid_argument("kerb_gap_max must be >= kerb_gap_min");
  if (!(o.kerb_align_gain >= 0 && o.kerb_align_gain <= 1)) throw std::invalid_argument("kerb_align_gain must be in [0, 1]");
  positive(o.kerb_fit_span, "kerb_fit_span");
  positive(o.goal_clearance, "goal_clearance");
  positive(o.goal_sidestep, "goal_sidestep");
  if (o.max_planner_failures < 1) throw std::invalid_argument("max_planner_failures must be >= 1");
  if (o.max_resends < 0) throw std::invalid_argument("max_resends must be >= 0");
}

RouteFollower::RouteFollower(std::vector<RouteAction> actions, FollowerOptions options)
    : actions_(std::move(actions)), options_(options) {
  checkOptions(options_);
  for (const RouteAction& a : actions_) segment_count_ = std::max(segment_count_, a.segment);
  compile();
}

// The walk of `segment` that later actions of the segment refine: the last task if it is a
// walk of this segment, else a new one.
RouteFollower::Task& RouteFollower::walkFor(int segment, size_t action) {
  if (tasks_.empty() || tasks_.back().kind != Kind::kWalk || tasks_.back().segment != segment) {
    Task walk;
    walk.action = action;
    walk.segment = segment;
    tasks_.push_back(walk);
  }
  return tasks_.back();
}

// The same, but a crossing ($CROSS) is an open walk that goes on beyond the crossroads: what
// follows it in its segment (a PASS, where the walk ends) belongs to the walk on from there.
RouteFollower::Task& RouteFollower::walkOnFor(int segment, size_t action) {
  Task& walk = walkFor(segment, action);
  if (walk.end != End::kAcross) return walk;
  Task on;
  on.action = action;
  on.segment = segment;
  tasks_.push_back(on);
  return tasks_.back();
}

void RouteFollower::compile() {
  size_t last_be_at = actions_.size();
  for (size_t i = 0; i < actions_.size(); ++i)
    if (actions_[i].primitive == "BE_AT") last_be_at = i;

  for (size_t i = 0; i < actions_.size(); ++i) {
    const RouteAction& a = actions_[i];
    const RouteRelation* first = a.relations.empty() ? nullptr : &a.relations.front();
    const RouteLandmark* lm = first && !first->landmarks.empty() ? &first->landmarks.front() : nullptr;
    // A position's landmarks, each an expectation (BETWEEN A AND B: both, on no side named).
    const auto expect = [&](std::vector<size_t>* into) {
      for (const RouteLandmark& l : first->landmarks) {
        views_.push_back({i, l.symbol, l.name, isSide(first->region) ? first->region : "", false, 0});
        into->push_back(views_.size() - 1);
      }
    };
    if (a.primitive == "BE_AT" && a.command == "START") {
      // Where the robot starts: an expectation, not a motion.
      if (lm) expect(&start_views_);
      continue;
    }
    if (a.primitive == "GO") {
      // Where the robot will stand when this motion starts: at a crossroads if the task before
      // it is a walk that ends at one, or a turn (made at one).
      const bool at_crossroads = !tasks_.empty() && ((tasks_.back().kind == Kind::kWalk && tasks_.back().end == End::kCrossroads) ||
                                                     tasks_.back().kind == Kind::kTurn);
      Task& walk = walkFor(a.segment, i);
      walk.action = i;
      for (const RouteRelation& r : a.relations) {
        const RouteLandmark* l = r.landmarks.empty() ? nullptr : &r.landmarks.front();
        if (r.relation == "VIA" && r.region == "ACROSS") {
          walk.end = End::kAcross;
          walk.from_crossroads = at_crossroads;
        } else if (r.relation == "VIA" && l) {  // PAST a landmark: seen on the way
          views_.push_back({i, l->symbol, l->name, "", false, 0});
          walk.views.push_back(views_.size() - 1);
        } else if (r.relation == "TO" && l && isCrossroads(*l)) {
          walk.end = End::kCrossroads;
          walk.count = std::max(1, r.count);
        } else if (r.relation == "TO" && l) {
          walk.end = End::kLandmark;
          walk.landmark = *l;
          walk.side = isSide(r.region) ? r.region : "";
        } else if (r.relation == "TO" && isSide(r.region)) {
          // "take the n-th right": to that crossroads, turn, and walk on.
          walk.end = End::kCrossroads;
          walk.count = std::max(1, r.count);
          Task turn;
          turn.kind = Kind::kTurn;
          turn.action = i;
          turn.segment = a.segment;
          turn.turn = turnOf(r.region);
          tasks_.push_back(turn);
          walkFor(a.segment, i);  // the walk on, in the new street
          break;
        } else if (r.relation == "LOC" && isSide(r.region)) {
          // "$GO(LEFT)": turn into the street on that side at the crossroads the robot stands at
          // (else at the next one it walks to) and walk on along it (an open walk).
          Task turn;
          turn.kind = Kind::kTurn;
          turn.action = i;
          turn.segment = a.segment;
          turn.turn = turnOf(r.region);
          if (at_crossroads && walk.end == End::kUnset && walk.views.empty()) {
            tasks_.back() = turn;  // no walk before the turn: the robot is there
          } else {
            walk.end = End::kCrossroads;
            walk.count = 1;
            tasks_.push_back(turn);
          }
          walkFor(a.segment, i);  // the walk on, in the new street
          break;
        }
      }
    } else if (a.primitive == "BE_AT") {
      Task& walk = walkOnFor(a.segment, i);
      if (lm && isCrossroads(*lm)) {
        if (walk.end == End::kUnset) walk.end = End::kCrossroads;
      } else if (lm) {
        walk.end = End::kLandmark;
        walk.landmark = *lm;
        walk.side = isSide(first->region) ? first->region : "";
      }
      if (i == last_be_at) walk.destination = true;
    } else if (a.primitive == "VIEW" && lm) {
      expect(&walkOnFor(a.segment, i).views);
    } else if (a.primitive == "CH_ORIENT") {
      std::string region;
      int count = 0;
      for (const RouteRelation& r : a.relations)
        if (r.relation == "TO" && (isSide(r.region) || r.region == "BACKWARD")) region = r.region, count = r.count;
      // A turn happens at a crossroads: walk to it first unless the robot is there already.
      const bool at_crossroads = !tasks_.empty() && tasks_.back().kind == Kind::kWalk &&
                                 (tasks_.back().end == End::kCrossroads || tasks_.back().end == End::kUnset);
      if (!at_crossroads || count > 1) {
        Task walk;
        walk.action = i;
        walk.segment = a.segment;
        walk.end = End::kCrossroads;
        walk.count = std::max(1, count);
        tasks_.push_back(walk);
      }
      Task turn;
      turn.kind = Kind::kTurn;
      turn.action = i;
      turn.segment = a.segment;
      turn.turn = turnOf(region.empty() ? "FORWARD" : region);
      tasks_.push_back(turn);
    }
  }
  // A walk left without an end that the next segment's walk follows (the walk on after "take
  // the second right", then "go forward ... stop at X"): one walk along the new street.
  for (size_t k = 0; k + 1 < tasks_.size();) {
    if (tasks_[k].kind == Kind::kWalk && tasks_[k].end == End::kUnset && tasks_[k + 1].kind == Kind::kWalk) {
      tasks_[k + 1].views.insert(tasks_[k + 1].views.begin(), tasks_[k].views.begin(), tasks_[k].views.end());
      tasks_[k + 1].from_crossroads = false;  // the walk on leaves the crossroads first
      tasks_.erase(tasks_.begin() + long(k));
    } else {
      ++k;
    }
  }
  for (Task& t : tasks_)
    if (t.kind == Kind::kWalk && t.end == End::kUnset) t.end = End::kCrossroads;
  if (!tasks_.empty() && tasks_.back().kind == Kind::kWalk && tasks_.back().end == End::kLandmark)
    tasks_.back().destination = true;
}

std::vector<std::string> RouteFollower::plan() const {
  std::vector<std::string> out;
  for (const Task& t : tasks_) {
    std::string line = "segment " + std::to_string(t.segment) + ": ";
    if (t.kind == Kind::kTurn) {
      line += turnName(t.turn);
    } else if (t.end == End::kCrossroads) {
      line += "walk to crossroads #" + std::to_string(t.count);
    } else if (t.end == End::kAcross) {
      line += "walk across the crossroads";
    } else {
      line += "walk until " + t.landmark.name + (t.side.empty() ? "" : " on the " + t.side);
    }
    if (t.destination) line += " (destination)";
    for (size_t v : t.views) line += "; expect " + views_[v].name + (views_[v].side.empty() ? "" : " " + views_[v].side);
    out.push_back(line);
  }
  return out;
}

int RouteFollower::segment() const {
  if (tasks_.empty()) return segment_count_;
  return tasks_[std::min(current_, tasks_.size() - 1)].segment;
}

int RouteFollower::segmentsDone() const { return segments_done_; }

std::string RouteFollower::actionScript() const {
  if (tasks_.empty()) return "";
  return actions_[tasks_[std::min(current_, tasks_.size() - 1)].action].script;
}

double RouteFollower::progress() const {
  if (tasks_.empty()) return finished_ ? 1.0 : 0.0;
  return std::min(1.0, double(current_) / tasks_.size());
}

void RouteFollower::note(const std::string& line) { log_.push_back(line); }

void RouteFollower::finish(FollowerOutput* out, bool success, const std::string& reason) {
  finished_ = true;
  out->finished = true;
  out->success = success;
  out->reason = reason;
  state_ = success ? "arrived" : "stopped: " + reason;
  note(reason);
}

bool RouteFollower::send(const ril_common::Pose2& goal, FollowerOutput* out) {
  const bool same = sent_ && std::hypot(goal.x - sent_->x, goal.y - sent_->y) <= options_.goal_shift &&
                    std::abs(ril_common::wrapAngle(goal.yaw - sent_->yaw)) <= options_.arrive_yaw / 2;
  if (same && !retry_) return false;
  retry_ = false;
  sent_ = goal;
  out->goal = goal;
  return true;
}

// The robot stands, its plan done, but not at the goal (its steps fell short: a turn on the
// spot turns a little less than planned): the goal again, ~max_resends times; false once they
// are used up, and the robot counts as there.
bool RouteFollower::resend(const FollowerInput& in, FollowerOutput* out) {
  if (resends_ >= options_.max_resends) {
    note(format("%.2f m and %.0f deg from the goal after %d more plans: taken as reached",
                std::hypot(in.robot.x - sent_->x, in.robot.y - sent_->y),
                std::abs(ril_common::wrapAngle(in.robot.yaw - sent_->yaw)) * 180 / M_PI, resends_));
    return false;
  }
  ++resends_;
  retry_ = true;
  send(*sent_, out);
  return true;
}

bool RouteFollower::reached(const FollowerInput& in, const ril_common::Pose2& goal, bool with_yaw) const {
  return in.standing && std::hypot(in.robot.x - goal.x, in.robot.y - goal.y) <= options_.arrive_xy &&
         (!with_yaw || std::abs(ril_common::wrapAngle(in.robot.yaw - goal.yaw)) <= options_.arrive_yaw);
}

// Crossroads anchored on the current street, ahead of where this walk began, nearest first.
std::vector<SeenLandmark> RouteFollower::crossroadsAhead(const FollowerInput& in) const {
  std::vector<SeenLandmark> out;
  for (const SeenLandmark& l : in.landmarks)
    if (l.name == "CrossRoads" && std::abs(line_.lateral(l.x, l.y)) <= 0.75 * options_.street_width &&
        line_.along(l.x, l.y) > walk_start_along_ + options_.at_crossroads)
      out.push_back(l);
  std::sort(out.begin(), out.end(),
            [&](const SeenLandmark& a, const SeenLandmark& b) { return line_.along(a.x, a.y) < line_.along(b.x, b.y); });
  return out;
}

const SeenLandmark* RouteFollower::findLandmark(const FollowerInput& in, const Task& task) const {
  const SeenLandmark* best = nullptr;
  for (const SeenLandmark& l : in.landmarks) {
    const bool same = (!task.landmark.symbol.empty() && l.symbol == task.landmark.symbol) ||
                      (task.landmark.definite && l.name == task.landmark.name);
    if (!same) continue;
    const double lateral = line_.lateral(l.x, l.y);
    if ((task.side == "LEFT" && lateral <= 0) || (task.side == "RIGHT" && lateral >= 0)) continue;
    if (line_.along(l.x, l.y) < walk_start_along_ - options_.at_crossroads) continue;  // behind the walk
    if (!best || l.confidence > best->confidence) best = &l;
  }
  return best;
}

void RouteFollower::checkViews(const FollowerInput& in, const std::vector<size_t>& which) {
  for (size_t v : which) {
    ViewOutcome& view = views_[v];
    for (const SeenLandmark& l : in.landmarks) {
      const bool same = (!view.symbol.empty() && l.symbol == view.symbol) || (l.name == view.name && l.definite);
      if (!same) continue;
      const double lateral = line_.lateral(l.x, l.y);
      const bool side_ok = view.side.empty() || (view.side == "LEFT") == (lateral > 0);
      if (side_ok && (!view.confirmed || l.confidence > view.confidence)) {
        if (!view.confirmed) note("seen " + view.name + (view.side.empty() ? "" : " on the " + view.side));
        view.confirmed = true;
        view.confidence = l.confidence;
      }
    }
  }
}

bool RouteFollower::centreOnFronts(const FollowerInput& in) {
  const ril_common::OccupancyGrid* g = in.obstacles;
  if (!g || g->width == 0) return false;
  const auto occupied = [&](double x, double y) {
    int ix, iy;
    return g->cellOf(x, y, &ix, &iy) && g->at(ix, iy) == ril_common::OccupancyGrid::kOccupied;
  };
  // Distance from the line's point at `along` to the first obstacle on one side (+1 left).
  const auto front = [&](double along, int side) {
    const double px = line_.x + along * line_.ux, py = line_.y + along * line_.uy;
    for (double d = 0; d <= options_.front_search; d += g->resolution)
      if (occupied(px - side * d * line_.uy, py + side * d * line_.ux)) return d;
    return -1.0;
  };
  std::vector<double> offsets;
  const double here = line_.along(in.robot.x, in.robot.y);
  for (double a = here + options_.centre_from; a <= here + options_.centre_to + 1e-9; a += 0.2) {
    const double left = front(a, 1), right = front(a, -1);
    if (left < 0 || right < 0 || left + right < options_.front_gap_min || left + right > options_.front_gap_max) continue;
    offsets.push_back((left - right) / 2);  // the middle, left of the line positive
  }
  if (offsets.size() < 3) return false;
  std::sort(offsets.begin(), offsets.end());
  if (offsets.back() - offsets.front() > 0.1) return false;  // not one straight street
  shiftLine(offsets[offsets.size() / 2]);
  return true;
}

bool RouteFollower::centreOnKerbs(const FollowerInput& in) {
  const ril_common::OccupancyGrid* g = in.markings;
  if (!g || g->width == 0) return false;
  // Which 0.1 m stretches ahead hold a marking, per lateral bin of one cell.
  const double r = g->resolution, here = line_.along(in.robot.x, in.robot.y);
  const int half = static_cast<int>(std::ceil(options_.kerb_search / r)), slots = static_cast<int>(std::ceil((options_.centre_to - options_.centre_from) / 0.1)) + 1;
  std::vector<std::vector<bool>> seen(2 * half + 1, std::vector<bool>(slots, false));
  std::vector<std::vector<double>> marked_at(2 * half + 1);  // per bin: how far ahead its marked samples lie
  for (double a = options_.centre_from; a <= options_.centre_to + 1e-9; a += r)
    for (int b = -half; b <= half; ++b) {
      const double px = line_.x + (here + a) * line_.ux - b * r * line_.uy, py = line_.y + (here + a) * line_.uy + b * r * line_.ux;
      int ix, iy;
      if (g->cellOf(px, py, &ix, &iy) && g->at(ix, iy) == ril_common::OccupancyGrid::kOccupied) {
        seen[b + half][static_cast<int>((a - options_.centre_from) / 0.1)] = true;
        marked_at[b + half].push_back(a);
      }
    }
  // A line: three neighbouring bins (a line a degree or two off the street line's direction
  // drifts across them) together long enough, the best of those overlapping.
  struct Kerb {
    double left, length;  // m
  };
  std::vector<int> hits(seen.size(), 0);  // stretches seen, per bin
  for (size_t b = 0; b < seen.size(); ++b) hits[b] = static_cast<int>(std::count(seen[b].begin(), seen[b].end(), true));
  std::vector<Kerb> kerbs;
  for (int b = 1; b + 1 < int(seen.size()); ++b) {
    int covered = 0;
    for (int s = 0; s < slots; ++s) covered += seen[b - 1][s] || seen[b][s] || seen[b + 1][s];
    const double length = covered * 0.1;
    if (length < options_.kerb_min_length) continue;
    int count = 0;
    double sum = 0;
    for (int k = -1; k <= 1; ++k) count += hits[b + k], sum += hits[b + k] * (b + k - half) * r;
    const Kerb k{sum / count, length};
    if (!kerbs.empty() && k.left - kerbs.back().left < 2 * r) {
      if (k.length > kerbs.back().length) kerbs.back() = k;
    } else {
      kerbs.push_back(k);
    }
  }
  // The pair the right width apart nearest the line.
  std::optional<double> middle;
  std::pair<double, double> pair;  // the two kerbs' offsets (m, left positive)
  for (size_t i = 0; i < kerbs.size(); ++i)
    for (size_t j = i + 1; j < kerbs.size(); ++j) {
      const double gap = kerbs[j].left - kerbs[i].left, m = (kerbs[i].left + kerbs[j].left) / 2;
      if (gap < options_.kerb_gap_min || gap > options_.kerb_gap_max || std::abs(m) > options_.kerb_max_shift) continue;
      if (!middle || std::abs(m) < std::abs(*middle)) middle = m, pair = {kerbs[i].left, kerbs[j].left};
    }
  if (!middle) return false;
  // The pair's direction against the line: a common slope of the offset along the stretch,
  // each kerb its own intercept (least squares over the marked samples within 1.5 cells of it).
  double sxy = 0, sxx = 0, lo = 1e9, hi = -1e9;
  for (const double kerb : {pair.first, pair.second}) {
    double n = 0, sa = 0, sl = 0, saa = 0, sal = 0, first = 1e9, last = -1e9;
    for (int b = -half; b <= half; ++b) {
      const std::vector<double>& at = marked_at[b + half];
      if (std::abs(b * r - kerb) > 1.5 * r || at.empty()) continue;
      for (const double a : at) n += 1, sa += a, sl += b * r, saa += a * a, sal += a * b * r;
      first = std::min(first, at.front()), last = std::max(last, at.back());
    }
    if (n < 2) continue;
    sxx += saa - sa * sa / n;
    sxy += sal - sa * sl / n;
    lo = std::min(lo, first), hi = std::max(hi, last);
  }
  const double centre = here + 0.5 * (options_.centre_from + options_.centre_to);
  if (sxx > 0 && hi - lo >= options_.kerb_fit_span) turnLine(std::atan(sxy / sxx), centre);
  shiftLine(*middle);
  return true;
}

void RouteFollower::turnLine(double angle, double at) {
  const double turn = options_.kerb_align_gain * angle;
  if (turn == 0) return;
  const double px = line_.x + at * line_.ux, py = line_.y + at * line_.uy;
  const double c = std::cos(turn), s = std::sin(turn), ux = c * line_.ux - s * line_.uy, uy = s * line_.ux + c * line_.uy;
  line_ = {px - at * ux, py - at * uy, ux, uy};
}

void RouteFollower::shiftLine(double left) {
  if (std::abs(left) < 0.02) return;
  line_.x -= left * line_.uy;
  line_.y += left * line_.ux;
}

// The street's middle is where the crossroads ahead lies across it: a patch's anchor is good
// sideways (the bearing) though not along the view (the depth). False if none is near enough.
bool RouteFollower::centreOnCrossroads(const FollowerInput& in) {
  const double here = line_.along(in.robot.x, in.robot.y);
  const std::vector<SeenLandmark> ahead = crossroadsAhead(in);
  if (ahead.empty() || line_.along(ahead.front().x, ahead.front().y) - here > options_.crossroads_range) return false;
  shiftLine(line_.lateral(ahead.front().x, ahead.front().y));
  return true;
}

// The goal moved sideways, as little as it takes, to where the obstacle grid has nothing within
// ~goal_clearance of it (the planner finds no stance otherwise): the walking goals ahead of a
// line a little off the middle, or beside an obstacle on the street. A goal whose place along
// the street the route leaves open may also move on by up to `slide` (m) if no place beside it
// is free: past an obstacle too wide to stand beside.
ril_common::Pose2 RouteFollower::clearOf(const FollowerInput& in, const ril_common::Pose2& goal, double slide) const {
  const ril_common::OccupancyGrid* g = in.obstacles;
  if (!g || g->width == 0) return goal;
  const double r = options_.goal_clearance;
  const auto free = [&](double x, double y) {
    for (double dy = -r; dy <= r + 1e-9; dy += g->resolution)
      for (double dx = -r; dx <= r + 1e-9; dx += g->resolution) {
        int ix, iy;
        if (dx * dx + dy * dy <= r * r && g->cellOf(x + dx, y + dy, &ix, &iy) && ril_common::OccupancyGrid::isObstacle(g->at(ix, iy)))
          return false;
      }
    return true;
  };
  const double ux = std::cos(goal.yaw), uy = std::sin(goal.yaw);  // ahead, and (-uy, ux) its left
  for (double on = 0; on <= slide + 1e-9; on += 0.05)
    for (double d = 0; d <= options_.goal_sidestep + 1e-9; d += 0.05)
      for (const double side : {1.0, -1.0}) {
        const double x = goal.x + on * ux - side * d * uy, y = goal.y + on * uy + side * d * ux;
        if (free(x, y)) return {x, y, goal.yaw};
        if (d == 0) break;
      }
  return goal;
}

// The goal where the walk ends, once perception tells where that is.
std::optional<ril_common::Pose2> RouteFollower::walkEnd(const FollowerInput& in, Task& task) {
  const double heading = line_.heading();
  const auto onLine = [&](double along) {
    return ril_common::Pose2{line_.x + along * line_.ux, line_.y + along * line_.uy, heading};
  };
  const std::vector<SeenLandmark> ahead = crossroadsAhead(in);
  if (task.end == End::kAcross && task.from_crossroads && start_at_crossroads_ && last_crossroads_) {
    // The robot stands at a crossroads (it walked to it): that is the one it crosses.
    crossing_ = onLine(line_.along(last_crossroads_->x, last_crossroads_->y));
    return onLine(line_.along(crossing_->x, crossing_->y) + options_.street_width / 2 + options_.across_beyond);
  }
  if (task.end == End::kCrossroads || task.end == End::kAcross) {
    const int n = task.end == End::kAcross ? 1 : task.count;
    if (static_cast<int>(ahead.size()) < n) return std::nullopt;
    const SeenLandmark& c = ahead[n - 1];
    const double beyond = task.end == End::kAcross ? options_.street_width / 2 + options_.across_beyond : 0.0;
    if (task.end == End::kAcross) crossing_ = onLine(line_.along(c.x, c.y));
    // On the street line (kept in the middle of the street), where the crossroads lies along it.
    return onLine(line_.along(c.x, c.y) + beyond);
  }
  if (const SeenLandmark* l = findLandmark(in, task)) {
    if (fallback_noted_) note(task.landmark.name + " recognised after all");
    fallback_noted_ = false;
    return onLine(line_.along(l->x, l->y));
  }
  // Not recognised (yet). The landmark faces the street between two crossroads, ahead of the
  // walk, and the cameras see about a block ahead: walking on brings each block's middle into
  // view before the robot gets there, so a landmark not seen yet is further on, however many
  // blocks the route leaves out. Only the first block of a street the robot turned into at a
  // crossroads was never in view (from the crossroads the cameras do not reach so far to the
  // side): once the street has ended (or the walk goes too far) without the landmark, it was
  // there, so go back to its middle.
  if (!fallback_noted_ && !streetEnded(in) && !walkedTooFar(in, task)) return std::nullopt;
  const std::optional<double> mid = blindBlockMiddle(in);
  if (!mid) return std::nullopt;
  if (!fallback_noted_)
    note(task.landmark.name + " not recognised: falling back on the route's topology, midway in the first block of the street");
  fallback_noted_ = true;
  return onLine(*mid);
}

// The middle of the first block of the street, along the street line, if the robot turned into
// it at a crossroads where this walk began.
std::optional<double> RouteFollower::blindBlockMiddle(const FollowerInput& in) const {
  if (!street_entry_) return std::nullopt;
  const double entry = line_.along(street_entry_->x, street_entry_->y);
  if (entry < walk_start_along_ - options_.at_crossroads) return std::nullopt;  // a block walked before this walk
  std::optional<double> behind, next;
  blockAround(in, entry + options_.at_crossroads, &behind, &next);
  return next ? (entry + *next) / 2 : entry + measured_block_.value_or(options_.block_length) / 2;
}

// Whether the robot has walked fallback_margin past the street's last crossroads: one behind it
// and none ahead on the street line.
bool RouteFollower::streetEnded(const FollowerInput& in) const {
  const double here = line_.along(in.robot.x, in.robot.y);
  std::optional<double> behind, next;
  blockAround(in, here, &behind, &next);
  return behind && !next && here > *behind + options_.fallback_margin;
}

// Whether the walk has gone walk_limit blocks (to its n-th crossroads) without its end: lost. A
// walk to a landmark goes on over the crossroads it meets: its blocks count from the last one.
bool RouteFollower::walkedTooFar(const FollowerInput& in, const Task& task) const {
  const double along = line_.along(in.robot.x, in.robot.y);
  double walked_from = walk_start_along_;
  if (task.end == End::kLandmark) {
    std::optional<double> behind, next;
    blockAround(in, along, &behind, &next);
    if (behind) walked_from = std::max(walked_from, *behind);
  }
  return along - walked_from > options_.walk_limit * measured_block_.value_or(options_.block_length) * task.count;
}

// The crossroads on the street line around the point `at` along it (m): the last one at or
// before it (or the one the robot last stood at), and the first one after; either may be unknown.
void RouteFollower::blockAround(const FollowerInput& in, double at, std::optional<double>* behind,
                                std::optional<double>* next) const {
  const auto take = [&](double x, double y) {
    if (std::abs(line_.lateral(x, y)) > 0.75 * options_.street_width) return;
    const double a = line_.along(x, y);
    if (a <= at) {
      if (!*behind || a > **behind) *behind = a;
    } else if (!*next || a < **next) {
      *next = a;
    }
  };
  for (const SeenLandmark& l : in.landmarks)
    if (l.name == "CrossRoads") take(l.x, l.y);
  if (last_crossroads_) take(last_crossroads_->x, last_crossroads_->y);
}

void RouteFollower::startTask(const FollowerInput& in) {
  Task& task = tasks_[current_];
  task_started_ = true;
  task_start_time_ = in.time;
  sent_.reset();
  sent_is_end_ = false;
  retry_ = false;
  resends_ = 0;
  carrot_extra_ = 0;
  fallback_noted_ = false;
  centred_by_.fill(0);
  walk_start_along_ = line_.along(in.robot.x, in.robot.y);
  start_at_crossroads_ =
      last_crossroads_ && std::hypot(in.robot.x - last_crossroads_->x, in.robot.y - last_crossroads_->y) <= options_.at_crossroads;
  crossing_.reset();
  const std::string line = plan()[current_];
  note("start " + line + " [" + actions_[task.action].script + "]");
  state_ = line;
}

FollowerOutput RouteFollower::update(const FollowerInput& in) {
  FollowerOutput out;
  if (finished_) {
    out.finished = true;
    return out;
  }
  if (!started_) {
    started_ = true;
    line_ = {in.robot.x, in.robot.y, std::cos(in.robot.yaw), std::sin(in.robot.yaw)};
    for (const std::string& p : plan()) note("plan: " + p);
  }
  if (in.fallen) {
    finish(&out, false, format("fallen at (%.2f, %.2f)", in.robot.x, in.robot.y));
    return out;
  }
  checkViews(in, start_views_);  // where the robot starts (START on the left of ...)
  if (current_ >= tasks_.size()) {
    finish(&out, true, "route done");
    return out;
  }
  if (!task_started_) startTask(in);
  Task& task = tasks_[current_];
  if (in.time - task_start_time_ > options_.segment_timeout) {
    finish(&out, false, "lost: " + plan()[current_] +
                            format(" not done after %.0f s, at (%.2f, %.2f)", options_.segment_timeout, in.robot.x, in.robot.y));
    return out;
  }
  if (in.planner_not_ready && sent_) {
    retry_ = true;
  } else if (in.planner_failed && sent_) {
    if (++planner_failures_ >= options_.max_planner_failures) {
      finish(&out, false, "blocked: the footstep planner cannot reach the goal (" + in.planner_reason + ")" +
                              format(" from (%.2f, %.2f)", in.robot.x, in.robot.y));
      return out;
    }
    // Try again (the map may have changed); a walking goal is moved further along the street,
    // past what may block it.
    retry_ = true;
    if (!sent_is_end_) carrot_extra_ += options_.lookahead / 2;
  } else if (!in.planner_failed) {
    planner_failures_ = 0;  // failures count when they follow one another
  }

  if (task.kind == Kind::kTurn) {
    if (!sent_) {
      const bool at_crossroads =
          last_crossroads_ && std::hypot(in.robot.x - last_crossroads_->x, in.robot.y - last_crossroads_->y) <= options_.at_crossroads;
      const ril_common::Pose2 centre = at_crossroads ? *last_crossroads_ : in.robot;
      const double c = std::cos(task.turn), s = std::sin(task.turn);
      line_ = {centre.x, centre.y, c * line_.ux - s * line_.uy, s * line_.ux + c * line_.uy};
      street_entry_ = at_crossroads ? std::optional<ril_common::Pose2>(centre) : std::nullopt;
      send({centre.x, centre.y, line_.heading()}, &out);
      sent_is_end_ = true;
      state_ = plan()[current_];
    } else if (reached(in, *sent_, true) || (in.standing && !resend(in, &out))) {
      note(format("turned: heading %.0f deg at (%.2f, %.2f)", line_.heading() * 180 / M_PI, in.robot.x, in.robot.y));
      ++current_;
      task_started_ = false;
    }
    return out;
  }

  // Walking: keep to the street, watch for the expectations, head for the end once known.
  // The kerb lines first (painted, they lie where the street is to a centimetre), then the
  // crossroads ahead: the fronts' middle moves with what stands on the street (a barrier on
  // one half), and the two taking turns would send the planner a new goal every frame.
  ++centred_by_[centreOnKerbs(in) ? 0 : centreOnCrossroads(in) ? 1 : centreOnFronts(in) ? 2 : 3];
  checkViews(in, task.views);
  const std::optional<ril_common::Pose2> end = walkEnd(in, task);
  if (end) {
    // A crossing ends anywhere beyond the crossroads: the walk goes on from there.
    const double slide = task.end == End::kAcross ? options_.lookahead : 0.0;
    if (send(clearOf(in, *end, slide), &out) || !sent_is_end_) state_ = plan()[current_] + ": end in sight";
    sent_is_end_ = true;
    if (reached(in, *sent_, false) || (in.standing && !out.goal && !resend(in, &out))) {
      if (task.end == End::kCrossroads || task.end == End::kAcross) {
        const ril_common::Pose2 here{sent_->x, sent_->y, 0};
        if (task.end == End::kCrossroads) {
          // The street's direction stays as the turns made it: the anchors of crossroads lie up
          // to a third of a street width off along the view, so a direction taken through two
          // of them would lead the robot off the street within a block.
          if (last_crossroads_) {
            const double d = std::hypot(here.x - last_crossroads_->x, here.y - last_crossroads_->y);
            if (d > options_.block_length / 2) measured_block_ = d;
          }
          last_crossroads_ = here;
          line_.x = here.x, line_.y = here.y;
        } else if (crossing_) {
          // Crossed: the crossroads behind is the one the next block starts at.
          if (last_crossroads_) {
            const double d = std::hypot(crossing_->x - last_crossroads_->x, crossing_->y - last_crossroads_->y);
            if (d > options_.block_length / 2) measured_block_ = d;
          }
          last_crossroads_ = ril_common::Pose2{crossing_->x, crossing_->y, 0};
        }
      }
      // An expectation not met does not stop the walk: its end is the route's topology (the
      // crossroads counted, the landmark it ends at), and the log says the walk fell back on it.
      for (size_t v : task.views)
        if (!views_[v].confirmed)
          note("expected " + views_[v].text() + ": " + views_[v].name + " not recognised, falling back on the route's topology (" +
               (task.end == End::kLandmark ? "the segment's end landmark" : "the crossroads count") + ")");
      note(format("done at (%.2f, %.2f): ", in.robot.x, in.robot.y) + plan()[current_] +
           format(" (frames centred on the kerbs %d, a crossroads %d, the fronts %d, nothing %d)", centred_by_[0],
                  centred_by_[1], centred_by_[2], centred_by_[3]));
      const bool segment_ends = current_ + 1 >= tasks_.size() || tasks_[current_ + 1].segment != task.segment;
      if (segment_ends) ++segments_done_;
      if (task.destination) {
        finish(&out, true, "arrived: " + actions_[task.action].script);
        return out;
      }
      ++current_;
      task_started_ = false;
    }
    return out;
  }
  // No end in sight: a goal ahead on the street line, renewed before the robot gets there;
  // but not for ever (past the city's last crossroads, say).
  const double along = line_.along(in.robot.x, in.robot.y);
  if (walkedTooFar(in, task)) {
    finish(&out, false, "lost: " + plan()[current_] + format(": its end not found after %.1f m, at (%.2f, %.2f)",
                                                             along - walk_start_along_, in.robot.x, in.robot.y));
    return out;
  }
  if (!sent_ || sent_is_end_ || retry_ || std::hypot(in.robot.x - sent_->x, in.robot.y - sent_->y) <= options_.renew_within) {
    sent_is_end_ = false;
    const double a = along + options_.lookahead + carrot_extra_;
    send(clearOf(in, {line_.x + a * line_.ux, line_.y + a * line_.uy, line_.heading()}), &out);
  }
  return out;
}

}  // namespace route_follower
