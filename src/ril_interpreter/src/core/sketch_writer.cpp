// The sketch writer: a typed sketch -> its canonical JSON, which parseSketch reads back to
// the same sketch. What the parser would default (tolerances, empty ids, kind auto) is left
// out, so that the canonical form stays short.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ril_interpreter/sketch.h"

namespace ril_interpreter {
namespace {

using nlohmann::ordered_json;

ordered_json pointJson(const Point2& p) { return ordered_json::array({p.x, p.y}); }

// Only the tolerances that differ from the defaults: an empty object when none does.
ordered_json tolerancesJson(const SketchTolerances& tolerances) {
  const SketchTolerances defaults;
  ordered_json tol = ordered_json::object();
  const auto field = [&](const char* key, double v, double d) {
    if (v != d) tol[key] = v;
  };
  field("snap", tolerances.snap, defaults.snap);
  field("snap_fraction", tolerances.snap_fraction, defaults.snap_fraction);
  field("straight", tolerances.straight, defaults.straight);
  field("right_angle", tolerances.right_angle, defaults.right_angle);
  field("backward", tolerances.backward, defaults.backward);
  field("bend", tolerances.bend, defaults.bend);
  field("side", tolerances.side, defaults.side);
  return tol;
}

ordered_json landmarkJson(const SketchLandmark& l) {
  return {{"id", l.id}, {"name", l.name}, {"at", pointJson(l.at)}};
}

ordered_json moveJson(const SketchMove& m) {
  ordered_json e;
  if (!m.id.empty()) e["id"] = m.id;
  e["points"] = ordered_json::array();
  for (const Point2& p : m.points) e["points"].push_back(pointJson(p));
  return e;
}

ordered_json junctionJson(const SketchJunction& j) {
  ordered_json e;
  if (!j.id.empty()) e["id"] = j.id;
  e["at"] = pointJson(j.at);
  return e;
}

ordered_json notifyJson(const SketchNotify& n) {
  ordered_json e;
  if (!n.id.empty()) e["id"] = n.id;
  e["from"] = pointJson(n.from);
  e["landmark"] = n.landmark;
  if (n.kind != NotifyKind::kAuto) e["kind"] = n.kind == NotifyKind::kPass ? "pass" : "be";
  return e;
}

ordered_json stopJson(const SketchStop& stop) {
  ordered_json e;
  if (!stop.id.empty()) e["id"] = stop.id;
  if (stop.at) e["at"] = pointJson(*stop.at);
  e["landmarks"] = stop.landmarks;
  return e;
}

// Each list as a JSON array, empty lists included.
template <typename Element, typename ToJson>
ordered_json listJson(const std::vector<Element>& elements, ToJson toJson) {
  ordered_json arr = ordered_json::array();
  for (const Element& e : elements) arr.push_back(toJson(e));
  return arr;
}

}  // namespace

std::string sketchToJson(const Sketch& sketch) {
  ordered_json doc;
  doc["sketch"] = sketch.version;
  if (!sketch.title.empty()) doc["title"] = sketch.title;
  doc["robot"] = {{"at", pointJson(sketch.robot)}, {"heading", sketch.heading}};
  const ordered_json tol = tolerancesJson(sketch.tolerances);
  if (!tol.empty()) doc["tolerances"] = tol;
  doc["landmarks"] = listJson(sketch.landmarks, landmarkJson);
  doc["moves"] = listJson(sketch.moves, moveJson);
  doc["junctions"] = listJson(sketch.junctions, junctionJson);
  doc["notifies"] = listJson(sketch.notifies, notifyJson);
  if (sketch.stop) doc["stop"] = stopJson(*sketch.stop);
  return doc.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace ril_interpreter
