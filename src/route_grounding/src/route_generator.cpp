// Routes are made move by move on the street grid, each move told with one of the Table 1
// forms that fit where the robot is (README.md lists them with their meaning). The English
// clause of every instruction is chosen so that the controlled-English reader's discourse
// rules (docs/ril.md) give back the same instruction.
#include "route_grounding/route_generator.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>

#include "street_grid.h"

namespace route_grounding {

using ode_humanoid_sim::Landmark;
using ode_humanoid_sim::WorldModel;

std::string FormUse::label() const {
  return form + (side.empty() ? "" : " " + side) + " " + context;
}

namespace {

constexpr int kAttempts = 200;
constexpr int kMaxCount = 3;  // "the third right" at most: a count beyond is seldom told
const char* const kOrdinals[] = {"", "first", "second", "third"};

enum class Place { kMidBlock, kArrived, kTurned };  // arrived walking straight, or just turned

// Where the robot is while the route is told.
struct State {
  Eigen::Vector2i node = Eigen::Vector2i::Zero();  // the last intersection passed or stood at
  int dir = 0;
  double offset = 0;  // m beyond node along dir
  Place place = Place::kMidBlock;
  std::string street = "on the start street";
  const Landmark* at_landmark = nullptr;  // the definite landmark the robot stands at
};

// A landmark ahead on the street line the robot walks.
struct Ahead {
  const Spot* spot = nullptr;
  double t = 0;  // m from the robot
  std::string side;
  Segment segment;  // in walking order
  double along = 0;
};

struct Instruction {
  std::string ril;
  std::string english;  // a clause, lower case
  FormUse form;
  std::vector<LandmarkClaim> claims;
  std::string separator;  // English after the clause: "" ends the sentence, ", ", " and "
};

const char* sideName(bool left) { return left ? "LEFT" : "RIGHT"; }
std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

struct RouteGenerator::Impl {
  Impl(const WorldModel& world, GeneratorOptions o) : grid(world), options(std::move(o)) {
    for (const Spot& s : grid.spots())
      if (grid.clearance(s.point) >= options.start_clearance) start_spots.push_back(s);
  }
  StreetGrid grid;
  GeneratorOptions options;
  std::vector<Spot> start_spots;  // the spots a route may start at
};

namespace {

// Builds one route; every plan checks that it applies before it emits anything.
class Builder {
 public:
  Builder(const StreetGrid& grid, const std::vector<Spot>& start_spots, const GeneratorOptions& options,
          std::mt19937& rng)
      : grid_(grid), start_spots_(start_spots), options_(options), rng_(rng), margin_(0.1 * grid.pitch()) {}

  bool build() {
    start();
    const int moves = uniform(options_.min_moves, options_.max_moves);
    for (int i = 0; i < moves && !stopped_; ++i)
      if (!move(i + 1 == moves)) return false;
    return stopped_ || stopHere() || openWalk(true);
  }

  GeneratedRoute take() {
    GeneratedRoute r;
    r.start = start_;
    r.destination = destination_;
    r.waypoints = waypoints_;
    std::string sentence;
    for (size_t i = 0; i < out_.size(); ++i) {
      r.ril += out_[i].ril + "\n";
      r.forms.push_back(out_[i].form);
      for (LandmarkClaim c : out_[i].claims) {
        c.instruction = i;
        r.claims.push_back(c);
      }
      sentence += out_[i].english;
      if (!out_[i].separator.empty() && i + 1 < out_.size()) {
        sentence += out_[i].separator;
        continue;
      }
      sentence[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(sentence[0])));
      r.english += (r.english.empty() ? "" : " ") + sentence + ".";
      sentence.clear();
    }
    return r;
  }

 private:
  // ---- random choices, from the engine's output alone (std's distributions differ between
  // standard libraries: a seed would not give the same routes everywhere)
  int uniform(int lo, int hi) { return lo + int(rng_() % uint32_t(hi - lo + 1)); }
  bool chance(double p) { return rng_() < p * 4294967296.0; }
  template <typename T>
  void shuffle(std::vector<T>& v) {
    for (int i = int(v.size()) - 1; i > 0; --i) std::swap(v[i], v[uniform(0, i)]);
  }
  template <typename T>
  T pick(const std::vector<T>& v) { return v[uniform(0, int(v.size()) - 1)]; }

  // ---- the street ahead
  double pitch() const { return grid_.pitch(); }
  Eigen::Vector2d here() const {
    return grid_.position(s_.node) + s_.offset * unit(s_.dir).cast<double>();
  }
  // Crossroads ahead: node + k * unit(dir), k = 1..crossroadsAhead().
  int crossroadsAhead() const {
    int k = 0;
    while (grid_.hasStreet(s_.node + k * unit(s_.dir), s_.dir)) ++k;
    return k;
  }
  Eigen::Vector2i crossroads(int k) const { return s_.node + k * unit(s_.dir); }
  double distanceTo(int k) const { return k * pitch() - s_.offset; }
  std::string sideOf(const Spot& s) const { return sideName(s.toward == leftOf(s_.dir)); }

  // Landmarks beside the street line ahead, nearest first, from `after` to `before` m.
  std::vector<Ahead> ahead(double after, double before, bool definite_only) const {
    std::vector<Ahead> out;
    for (int k = 0; k < crossroadsAhead(); ++k) {
      const Eigen::Vector2i from = crossroads(k);
      for (const Spot& s : grid_.spotsBeside(from, s_.dir)) {
        const double along = (s.point - grid_.position(from)).norm();
        const double t = k * pitch() + along - s_.offset;
        if (t <= after || t >= before || (definite_only && !s.definite())) continue;
        out.push_back({&s, t, sideOf(s), {from, crossroads(k + 1)}, along});
      }
    }
    std::sort(out.begin(), out.end(), [](const Ahead& a, const Ahead& b) { return a.t < b.t; });
    return out;
  }

  void advance(double t) {
    const double total = s_.offset + t;
    const int k = int(std::floor(total / pitch() + 1e-9));
    s_.node += k * unit(s_.dir);
    s_.offset = total - k * pitch();
    if (std::abs(s_.offset) < 1e-9) s_.offset = 0;
    s_.at_landmark = nullptr;
    prepassed_ = nullptr;
  }
  void turn(bool left) {
    waypoints_.push_back(here());
    s_.dir = left ? leftOf(s_.dir) : rightOf(s_.dir);
    s_.place = Place::kTurned;
    s_.street = std::string("on a new street after a ") + (left ? "left" : "right") + " turn";
    s_.at_landmark = nullptr;
  }
  // The sides (left first) with a street at `node` for a robot heading dir.
  std::vector<bool> turnSides(const Eigen::Vector2i& node) const {
    std::vector<bool> out;
    for (bool left : {true, false})
      if (grid_.hasStreet(node, left ? leftOf(s_.dir) : rightOf(s_.dir))) out.push_back(left);
    return out;
  }
  // The block inside a turn to `side_dir` at the node the robot stands at.
  Eigen::Vector2i cornerBlock(int side_dir) const {
    const Eigen::Vector2i diagonal = unit(side_dir) - unit(s_.dir);  // components +-1
    return s_.node + Eigen::Vector2i((diagonal.x() - 1) / 2, (diagonal.y() - 1) / 2);
  }

  // ---- English words
  std::string phrase(const std::string& name) {
    const auto it = options_.english_names.find(name);
    std::string p = it == options_.english_names.end() || it->second.empty() ? name : pick(it->second);
    for (const char* article : {"the ", "The ", "a ", "an "})
      if (p.rfind(article, 0) == 0) p = p.substr(std::string(article).size());
    return p;
  }
  std::string the(const Landmark& l) {
    if (l.definite) return "the " + phrase(l.name);
    const std::string p = phrase(l.name);
    return (std::string("aeiou").find(std::tolower(p[0])) != std::string::npos ? "an " : "a ") + p;
  }
  std::string crossroadsWords(bool next) {
    return std::string(next ? "the next " : "the ") + phrase("CrossRoads");
  }
  std::string streetWords() { return "the " + phrase("Street"); }
  static std::string side(const std::string& s) { return lower(s); }
  std::string yourSide(const std::string& s) {
    return (chance(0.7) ? "on your " : "to your ") + side(s);
  }

  // ---- output
  std::string context() const {
    const char* place = s_.place == Place::kMidBlock ? "mid-block"
                        : s_.place == Place::kArrived ? "at a crossroads"
                                                      : "at a crossroads, just turned";
    return s_.street + ", " + place;
  }
  void emit(Instruction in, const std::string& form, const std::string& side_named = "") {
    in.form.command = form.substr(0, form.find('('));
    in.form.form = form;
    in.form.side = side_named;
    in.form.context = in.form.command == "PASS" ? s_.street : context();
    const std::string& c = in.form.command;
    if (c == "GO" || c == "CROSS" || c == "FOLLOW") english_open_ = true;
    else if (c != "PASS") english_open_ = false;
    out_.push_back(std::move(in));
  }
  LandmarkClaim besideClaim(const Ahead& a, const std::string& side) const {
    return {LandmarkClaim::Kind::kBeside, 0, a.spot->name(), side, a.segment, a.along};
  }
  LandmarkClaim crossroadsClaim(int k) const {  // k = 0: the one the robot stands at
    return {LandmarkClaim::Kind::kCrossroads, 0, "CrossRoads", "", {crossroads(k - 1), crossroads(k)}, pitch()};
  }
  std::string landmarkForm(const Spot& s) const { return s.definite() ? "Landmark" : s.name(); }
  static std::string sideIfNamed(const std::string& form, const std::string& side) {
    return form.find("(Direction") != std::string::npos ? side : "";
  }

  // ---- the start
  void start() {
    const Spot& spot = pick(start_spots_);
    const int along_dir = spot.a.x() != spot.b.x() ? 0 : 1;
    s_.dir = chance(0.5) ? along_dir : along_dir + 2;
    s_.node = s_.dir == along_dir ? spot.a : spot.b;
    s_.offset = (spot.point - grid_.position(s_.node)).norm();
    s_.at_landmark = spot.definite() ? spot.landmark : nullptr;
    start_ = {spot.point.x(), spot.point.y(), yawOf(s_.dir)};
    waypoints_.push_back(spot.point);

    const Ahead me{&spot, 0, sideOf(spot), {s_.node, crossroads(1)}, s_.offset};
    Instruction in;
    std::string form;
    tellPosition(me, "START", "start with", in, form);
    emit(in, form, sideIfNamed(form, me.side));
  }

  // A position at the landmark `me` (START, BE, STOP): its side, AT it, BETWEEN it and the
  // landmark facing it, NEAR another of the stretch, in FRONT of a building facing it.
  void tellPosition(const Ahead& me, const std::string& command, const std::string& verb,
                    Instruction& in, std::string& form) {
    std::vector<std::function<void()>> ways;
    const Landmark& l = *me.spot->landmark;
    const std::string name = l.name, cmd = "$" + command + "(";
    const std::vector<Ahead> around = ahead(me.t - 0.5 * pitch(), me.t + 0.5 * pitch(), false);
    in.claims = {besideClaim(me, me.side)};
    const std::string position = verb + " " + the(l) + " " + yourSide(me.side);
    ways.push_back([&] {
      in.ril = cmd + me.side + ", " + name + ")";
      in.english = position;
      form = command + "(Direction," + landmarkForm(*me.spot) + ")";
    });
    if (l.definite) {
      ways.push_back([&] {
        in.ril = cmd + "AT, " + name + ")";
        if (command == "START") in.ril = cmd + name + ")";
        in.english = (command == "START" ? "begin" : "stop") + std::string(" at ") + the(l);
        in.claims = {besideClaim(me, "")};
        form = command + (command == "START" ? "(Landmark)" : "(AT,Landmark)");
      });
    }
    for (const Ahead& o : around) {
      const bool same_segment = o.segment.from == me.segment.from && o.segment.to == me.segment.to;
      if (o.spot->landmark == me.spot->landmark || !same_segment) continue;
      const bool across = o.side != me.side;
      const bool facing = across && std::abs(o.t - me.t) <= options_.tolerance_fraction * pitch();
      if (l.definite && o.spot->definite() && facing)
        ways.push_back([&, o] {
          in.ril = cmd + "BETWEEN, " + name + ", AND, " + o.spot->name() + ")";
          in.english = (command == "START" ? "start" : "stop") + std::string(" between ") + the(l) +
                       " and " + the(*o.spot->landmark);
          in.claims = {besideClaim(me, me.side), besideClaim(o, o.side)};
          form = command + "(BETWEEN,Landmark,AND,Landmark)";
        });
      const bool near = o.spot->definite();  // NEAR another definite one, FRONT a building across
      if (!near && !across) continue;
      ways.push_back([&, o, near] {
        in.ril = cmd + me.side + ", " + name + (near ? ", NEAR, " : ", FRONT, ") + o.spot->name() + ")";
        in.english = position + (near ? " near " : " in front of ") + the(*o.spot->landmark);
        in.claims = {besideClaim(me, me.side), besideClaim(o, near ? "" : o.side)};
        form = command + "(Direction," + landmarkForm(*me.spot) + (near ? ",NEAR,Landmark)" : ",FRONT,Building)");
      });
    }
    pick(ways)();
  }

  // ---- moves
  bool move(bool last) {
    std::vector<std::function<bool()>> plans = {
        [&] { return walkToCrossroads(); }, [&] { return walkToLandmark(); },
        [&] { return turnHere(last); },     [&] { return turnAtNext(); },
        [&] { return takeNth(last); },      [&] { return cross(last); },
        [&] { return openWalk(last); }};
    shuffle(plans);
    for (const auto& plan : plans) {
      const size_t told = out_.size();
      if (plan()) return true;
      if (out_.size() != told) return false;  // failed half-way: the route is dropped
    }
    return false;
  }

  // After a turn, a PASS may tell what the next walk passes first (issue 16's route); the
  // landmark must lie before the walk's end at `end` m. `required`: a landmark must be told.
  bool passBefore(double end, bool required) {
    if (s_.place != Place::kTurned) return !required;
    if (!required && !chance(0.4)) return true;
    const std::vector<Ahead> first = ahead(margin_, end - margin_, false);
    if (first.empty()) return false;
    emitPass(first.front(), "");
    prepassed_ = first.front().spot->landmark;
    return true;
  }

  void emitPass(const Ahead& a, const std::string& separator) {
    Instruction in;
    in.separator = separator;
    const Landmark& l = *a.spot->landmark;
    const std::string what = landmarkForm(*a.spot);
    const int way = uniform(a.spot->definite() ? 0 : 1, 2);
    if (way == 0) {
      in.ril = "$PASS(" + l.name + ")";
      in.english = "pass " + the(l);
      in.claims = {besideClaim(a, "")};
      emit(in, "PASS(" + what + ")");
      return;
    }
    in.ril = "$PASS(" + std::string(way == 2 ? "BY, " : "") + l.name + ", " + a.side + ")";
    in.english = std::string(way == 2 ? "pass by " : "pass ") + the(l) + " " + yourSide(a.side);
    in.claims = {besideClaim(a, a.side)};
    emit(in, way == 2 ? "PASS(BY," + what + ",Direction)" : "PASS(" + what + ",Direction)", a.side);
  }

  // Up to two landmarks passed between `after` and `before` m ahead, told in order; two
  // facing each other may be told as BETWEEN, two on their sides in one sentence.
  void passes(double after, double before, const Landmark* end) {
    std::vector<Ahead> seen;
    for (const Ahead& a : ahead(after + margin_, before - margin_, false))
      if (a.spot->landmark != end && a.spot->landmark != prepassed_ && chance(0.5) && seen.size() < 2)
        seen.push_back(a);
    if (seen.size() == 2 && seen[0].spot->definite() && seen[1].spot->definite() &&
        seen[0].side != seen[1].side &&
        std::abs(seen[0].t - seen[1].t) <= options_.tolerance_fraction * pitch() && chance(0.5)) {
      Instruction in;
      const Landmark &a = *seen[0].spot->landmark, &b = *seen[1].spot->landmark;
      in.ril = "$PASS(BETWEEN, " + a.name + ", AND, " + b.name + ")";
      in.english = "pass between " + the(a) + " and " + the(b);
      in.claims = {besideClaim(seen[0], seen[0].side), besideClaim(seen[1], seen[1].side)};
      in.separator = ", ";
      emit(in, "PASS(BETWEEN,Landmark,AND,Landmark)");
      return;
    }
    for (const Ahead& a : seen) emitPass(a, ", ");
    if (seen.size() == 2 && out_.back().form.form == "PASS(Landmark,Direction)" &&
        out_[out_.size() - 2].form.form == "PASS(Landmark,Direction)" && chance(0.5)) {
      // "pass the Karstadt store on your right and the Lidl on your left": the verb borrowed
      out_[out_.size() - 2].separator = " and ";
      out_.back().english = out_.back().english.substr(std::string("pass ").size());
    }
  }

  // To the next crossroads: GO(FORWARD, CrossRoads) [PAST a landmark], FOLLOW(Street, TO,
  // CrossRoads).
  bool walkToCrossroads() {
    if (crossroadsAhead() < 1) return false;
    const double t = distanceTo(1);
    if (!passBefore(t, false)) return false;
    Instruction in;
    in.claims = {crossroadsClaim(1)};
    std::string form;
    std::vector<Ahead> on_way = ahead(margin_, t - margin_, true);
    on_way.erase(std::remove_if(on_way.begin(), on_way.end(),
                                [&](const Ahead& a) { return a.spot->landmark == prepassed_; }),
                 on_way.end());
    const int way = uniform(0, on_way.empty() ? 1 : 2);
    if (way == 0) {
      in.ril = "$GO(FORWARD, CrossRoads)";
      in.english = (chance(0.5) ? "go straight to " : "walk straight ahead to ") + crossroadsWords(chance(0.5));
      form = "GO(FORWARD,CrossRoads)";
    } else if (way == 1) {
      in.ril = "$FOLLOW(Street, TO, CrossRoads)";
      in.english = "follow " + streetWords() + " to " + crossroadsWords(true);
      form = "FOLLOW(Street,TO,CrossRoads)";
    } else {
      const Ahead& past = pick(on_way);
      in.ril = "$GO(FORWARD, CrossRoads, PAST, " + past.spot->name() + ")";
      in.english = "walk straight to " + crossroadsWords(false) + (chance(0.5) ? " past " : " by ") +
                   the(*past.spot->landmark);
      in.claims.push_back(besideClaim(past, ""));
      form = "GO(FORWARD,CrossRoads,PAST,Landmark)";
    }
    emit(in, form);
    advance(t);
    s_.place = Place::kArrived;
    return true;
  }

  // To a definite landmark along the street: GO(TO|FORWARD, X), GO(FROM, Y, TO, X),
  // FOLLOW(Street, TO, X).
  bool walkToLandmark() {
    const std::vector<Ahead> targets = ahead(margin_, 1e9, true);
    if (targets.empty()) return false;
    const Ahead target = pick(targets);
    if (!passBefore(target.t, false)) return false;
    const Landmark& x = *target.spot->landmark;
    Instruction in;
    in.claims = {besideClaim(target, "")};
    std::string form;
    const int way = uniform(s_.at_landmark ? 0 : 1, 3);
    if (way == 0) {
      in.ril = "$GO(FROM, " + s_.at_landmark->name + ", TO, " + x.name + ")";
      in.english = "walk from " + the(*s_.at_landmark) + " to " + the(x);
      form = "GO(FROM,Landmark,TO,Landmark)";
    } else if (way == 1) {
      // Rule 1 would read "walk to X" after a walk as where that walk ends.
      in.ril = "$GO(TO, " + x.name + ")";
      in.english = (english_open_ ? "go straight to " : chance(0.5) ? "walk to " : "head towards ") + the(x);
      form = "GO(TO,Landmark)";
    } else if (way == 2) {
      in.ril = "$GO(FORWARD, " + x.name + ")";
      in.english = "go straight ahead to " + the(x);
      form = "GO(FORWARD,Landmark)";
    } else {
      in.ril = "$FOLLOW(Street, TO, " + x.name + ")";
      in.english = "follow " + streetWords() + " to " + the(x);
      form = "FOLLOW(Street,TO,Landmark)";
    }
    emit(in, form);
    advance(target.t);
    s_.place = Place::kMidBlock;
    s_.at_landmark = &x;
    return true;
  }

  // At the crossroads the robot walked to: TURN, ROTATE around the corner's landmark, or
  // GO(Direction) into the side street.
  bool turnHere(bool last) {
    if (s_.place != Place::kArrived) return false;
    const std::vector<bool> sides = turnSides(s_.node);
    if (sides.empty()) return false;
    const bool left = pick(sides);
    const std::string dir = sideName(left);
    const Landmark* around = grid_.definiteInBlock(cornerBlock(left ? leftOf(s_.dir) : rightOf(s_.dir)));
    Instruction in;
    std::string form;
    const int way = uniform(0, around ? 5 : 4);
    const std::string d = side(dir);
    if (way == 0) in.ril = "$TURN(" + dir + ")", in.english = "turn " + d, form = "TURN(Direction)";
    if (way == 1) in.ril = "$TURN(TO, " + dir + ")", in.english = "turn to the " + d, form = "TURN(TO,Direction)";
    if (way == 2)
      in.ril = "$TURN(" + dir + ", INTO, Street)", in.english = "turn " + d + " into " + streetWords(),
      form = "TURN(Direction,INTO,Street)";
    if (way == 3)
      in.ril = "$TURN(" + dir + ", AT, CrossRoads)", in.english = "turn " + d + " at " + crossroadsWords(false),
      form = "TURN(Direction,AT,CrossRoads)";
    if (way == 5) {
      in.ril = "$ROTATE(" + dir + ", AROUND, " + around->name + ")";
      in.english = (chance(0.5) ? "rotate " : "circle ") + d + (chance(0.5) ? " around " : " round ") + the(*around);
      in.claims = {{LandmarkClaim::Kind::kBlock, 0, around->name, dir, {crossroads(-1), s_.node}, pitch()}};
      form = "ROTATE(Direction,AROUND,Landmark)";
    }
    if (way == 4) {  // GO(Direction): into the side street and along it
      in.ril = "$GO(" + dir + ")";
      in.english = (chance(0.5) ? "go " : "walk to the ") + d;
      emit(in, "GO(Direction)", dir);
      turn(left);
      return openWalkEnd(last);
    }
    emit(in, form, dir);
    turn(left);
    return true;
  }
  // From mid-block: TURN(Direction, AT, CrossRoads) at the next crossroads.
  bool turnAtNext() {
    if (s_.place != Place::kMidBlock || crossroadsAhead() < 1) return false;
    const std::vector<bool> sides = turnSides(crossroads(1));
    if (sides.empty()) return false;
    const bool left = pick(sides);
    const std::string dir = sideName(left);
    Instruction in;
    in.ril = "$TURN(" + dir + ", AT, CrossRoads)";
    in.english = "turn " + side(dir) + " at " + crossroadsWords(true);
    return turnAt(1, left, in, "TURN(Direction,AT,CrossRoads)", dir);
  }

  // Emits `in`, walks to the k-th crossroads and turns there.
  bool turnAt(int k, bool left, Instruction in, const std::string& form, const std::string& dir) {
    in.claims.push_back(crossroadsClaim(k));
    emit(in, form, dir);
    advance(distanceTo(k));
    turn(left);
    return true;
  }

  // From mid-block: GO(n, Direction) (the walk goes on in the new street) or TURN(n, Direction):
  // the n-th crossroads with a street on that side.
  bool takeNth(bool last) {
    if (s_.place != Place::kMidBlock) return false;
    const bool left = chance(0.5);
    const int side_dir = left ? leftOf(s_.dir) : rightOf(s_.dir);
    std::vector<int> with_branch;
    for (int k = 1; k <= crossroadsAhead() && int(with_branch.size()) < kMaxCount; ++k)
      if (grid_.hasStreet(crossroads(k), side_dir)) with_branch.push_back(k);
    if (with_branch.empty()) return false;
    const int n = uniform(1, int(with_branch.size()));
    const std::string dir = sideName(left), d = side(dir);
    const std::string count = chance(0.5) ? std::to_string(n) : kOrdinals[n];
    Instruction in;
    if (chance(0.5)) {
      in.ril = "$TURN(" + count + ", " + dir + ")";
      in.english = std::string(chance(0.5) ? "turn into the " : "turn at the ") + kOrdinals[n] + " " + d;
      return turnAt(with_branch[n - 1], left, in, "TURN(Count,Direction)", dir);
    }
    in.ril = "$GO(" + count + ", " + dir + ")";
    in.english = std::string("take the ") + kOrdinals[n] + " " + d;
    turnAt(with_branch[n - 1], left, in, "GO(Count,Direction)", dir);
    return openWalkEnd(last);
  }

  // Straight over a crossroads: the one the robot walked to, or the next one (after a turn
  // only once a PASS or a walk has put the crossroads on the new street); then walk on.
  bool cross(bool last) {
    const int k = s_.place == Place::kArrived ? 0 : 1;
    if (crossroadsAhead() < k + 1) return false;
    if (k == 1) {
      const bool walk = chance(0.5);
      if (walk) {
        if (!passBefore(distanceTo(1), false)) return false;
        Instruction go;
        go.ril = "$GO(FORWARD)";
        go.english = "walk straight on";
        go.separator = ", ";
        emit(go, "GO(FORWARD)");
        passes(0, distanceTo(1), nullptr);
      } else if (!passBefore(distanceTo(1), s_.place == Place::kTurned)) {
        return false;
      }
    }
    Instruction in;
    in.claims = {crossroadsClaim(k)};
    const std::string at = crossroadsWords(k == 1 && chance(0.5));
    const bool over = chance(0.5);
    std::string form;
    if (chance(0.5)) {
      in.ril = std::string("$CROSS(") + (over ? "ACROSS, " : "") + "Street, AT, CrossRoads)";
      in.english = std::string(over ? "cross over " : "cross ") + streetWords() + " at " + at;
      form = over ? "CROSS(ACROSS,Street,AT,CrossRoads)" : "CROSS(Street,AT,CrossRoads)";
    } else {
      in.ril = std::string("$CROSS(") + (over ? "ACROSS, " : "") + "CrossRoads)";
      in.english = std::string(over ? "cross over " : "cross ") + at;
      form = over ? "CROSS(ACROSS,CrossRoads)" : "CROSS(CrossRoads)";
    }
    emit(in, form);
    advance(distanceTo(k));
    s_.place = Place::kMidBlock;  // just beyond the crossroads, walking on
    s_.street = "after a crossing";
    return openWalkEnd(last);
  }

  // GO() or GO(FORWARD), what it passes and where it ends.
  bool openWalk(bool last) {
    if (crossroadsAhead() < 1) return false;
    if (!passBefore(distanceTo(1), false)) return false;
    Instruction in;
    const bool bare = chance(0.3);
    in.ril = bare ? "$GO()" : "$GO(FORWARD)";
    in.english = bare ? (chance(0.5) ? "walk" : "go")
                      : pick(std::vector<std::string>{"walk straight on", "go straight ahead", "walk down the street"});
    in.separator = chance(0.5) ? ", " : "";
    emit(in, bare ? "GO()" : "GO(FORWARD)");
    return openWalkEnd(last);
  }

  // The end of a walk told without one (GO(), GO(FORWARD), GO(Direction), GO(Count,
  // Direction), CROSS): the next crossroads (BE AT it, TURN there, STOP there) or a definite
  // landmark ahead (BE or STOP at it), with what is passed on the way.
  bool openWalkEnd(bool last) {
    std::vector<std::function<bool()>> ends;
    if (crossroadsAhead() >= 1) {
      ends.push_back([&] { return endAtCrossroads(last); });
    }
    const std::vector<Ahead> targets = ahead(margin_, 1e9, true);
    if (!targets.empty()) ends.push_back([&] { return endAtLandmark(pick(targets), last); });
    if (ends.empty()) return false;
    return pick(ends)();
  }

  bool endAtCrossroads(bool last) {
    const double t = distanceTo(1);
    passes(0, t, nullptr);
    Instruction in;
    in.claims = {crossroadsClaim(1)};
    const std::vector<bool> sides = turnSides(crossroads(1));
    if (last) {
      in.ril = "$STOP(AT, CrossRoads)";
      in.english = "stop at " + crossroadsWords(true);
      emit(in, "STOP(AT,CrossRoads)");
      advance(t);
      stopAtCrossroads();
      return true;
    }
    if (!sides.empty() && chance(0.4)) {
      const bool left = pick(sides);
      const std::string dir = sideName(left);
      in.ril = "$TURN(" + dir + ", AT, CrossRoads)";
      in.english = "turn " + side(dir) + " at " + crossroadsWords(true);
      in.claims.clear();  // turnAt claims it
      return turnAt(1, left, in, "TURN(Direction,AT,CrossRoads)", dir);
    }
    in.ril = "$BE(AT, CrossRoads)";
    in.english = pick(std::vector<std::string>{"walk to " + crossroadsWords(true),
                                               "walk on until you reach " + crossroadsWords(true),
                                               "go on until reaching " + crossroadsWords(true)});
    emit(in, "BE(AT,CrossRoads)");
    advance(t);
    s_.place = Place::kArrived;
    return true;
  }

  bool endAtLandmark(const Ahead& target, bool last) {
    passes(0, target.t, target.spot->landmark);
    const std::string command = last ? "STOP" : "BE";
    Instruction in;
    std::string form;
    tellPosition(target, command, "stop with", in, form);
    if (!last) in.english = untilClause(in.english);
    else if (chance(0.4) && in.english.rfind("stop with ", 0) == 0)
      in.english = untilClause(in.english) + ", which is your destination";  // rule 5
    emit(in, form, sideIfNamed(form, target.side));
    advance(target.t);
    s_.place = Place::kMidBlock;
    s_.at_landmark = target.spot->landmark;
    if (last) stopAtLandmark(target);
    return true;
  }

  // "stop with the X on your left [near the Y]" -> "walk on until the X is on your left [...]";
  // "stop at the X" -> "walk on until you reach the X"; "stop between" -> "until you are between".
  static std::string untilClause(const std::string& e) {
    if (e.rfind("stop with ", 0) == 0) {
      const std::string rest = e.substr(10);
      const size_t on = rest.find(" on your ") != std::string::npos ? rest.find(" on your ") : rest.find(" to your ");
      return "walk on until " + rest.substr(0, on) + " is" + rest.substr(on);
    }
    if (e.rfind("stop at ", 0) == 0) return "walk on until you reach " + e.substr(8);
    return "walk on until you are " + e.substr(5);
  }

  // ---- the STOP
  bool stopHere() {
    if (s_.at_landmark) {
      for (const Ahead& a : ahead(-1e-6, 1e-6, true))
        if (a.spot->landmark == s_.at_landmark) {
          Instruction in;
          std::string form;
          tellPosition(a, "STOP", "stop with", in, form);
          emit(in, form, sideIfNamed(form, a.side));
          stopAtLandmark(a);
          return true;
        }
    }
    if (s_.place != Place::kArrived) return false;
    Instruction in;
    in.ril = "$STOP(AT, CrossRoads)";
    in.english = "stop at " + crossroadsWords(false);
    in.claims = {crossroadsClaim(0)};
    emit(in, "STOP(AT,CrossRoads)");
    stopAtCrossroads();
    return true;
  }

  void stopAtLandmark(const Ahead& a) {
    const Instruction& in = out_.back();
    Destination& d = destination_;
    d.segment = a.segment;
    d.point = a.spot->point;
    d.along = a.along;
    d.landmark = a.spot->name();
    d.side = in.form.side;
    for (size_t i = 1; i < in.claims.size(); ++i) d.also.push_back(in.claims[i].landmark);
    finish();
  }
  void stopAtCrossroads() {
    Destination& d = destination_;
    d.segment = {crossroads(-1), s_.node};
    d.point = grid_.position(s_.node);
    d.along = pitch();
    d.landmark = "CrossRoads";
    finish();
  }
  void finish() {
    destination_.tolerance = options_.tolerance_fraction * pitch();
    destination_.heading = yawOf(s_.dir);
    waypoints_.push_back(destination_.point);
    stopped_ = true;
  }

  const StreetGrid& grid_;
  const std::vector<Spot>& start_spots_;
  const GeneratorOptions& options_;
  std::mt19937& rng_;
  const double margin_;
  State s_;
  bool english_open_ = false;  // the English reader's open walk (rule 1 applies)
  const Landmark* prepassed_ = nullptr;  // told by a PASS before the walk that passes it
  bool stopped_ = false;
  Pose2D start_;
  Destination destination_;
  std::vector<Eigen::Vector2d> waypoints_;
  std::vector<Instruction> out_;
};

}  // namespace

RouteGenerator::RouteGenerator(const WorldModel& world, GeneratorOptions options)
    : impl_(std::make_unique<Impl>(world, std::move(options))) {
  const GeneratorOptions& o = impl_->options;
  if (o.min_moves < 1 || o.max_moves < o.min_moves)
    throw GeneratorError("GeneratorOptions: need 1 <= min_moves <= max_moves");
  if (impl_->start_spots.empty())
    throw GeneratorError("world '" + world.source() + "': no landmark's place on a street is " +
                         std::to_string(o.start_clearance) + " m clear of obstacles: no route can start");
}

RouteGenerator::~RouteGenerator() = default;

GeneratedRoute RouteGenerator::generate(std::mt19937& rng) const {
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    Builder b(impl_->grid, impl_->start_spots, impl_->options, rng);
    if (b.build()) return b.take();
  }
  throw GeneratorError("no route could be made in " + std::to_string(kAttempts) +
                       " attempts: the street grid leaves no room to move");
}

std::vector<GeneratedRoute> RouteGenerator::generate(uint32_t seed, size_t count) const {
  std::mt19937 rng(seed);
  std::vector<GeneratedRoute> out;
  for (size_t i = 0; i < count; ++i) {
    out.push_back(generate(rng));
    out.back().seed = seed;
    out.back().index = i;
  }
  return out;
}

}  // namespace route_grounding
