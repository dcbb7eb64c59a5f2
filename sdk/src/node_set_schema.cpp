// Structural validation of NodeSet and PointRefs parameters. The geometry (which nodes match)
// is resolved later against the mesh (node_selection.hpp); here only the shape is checked.
#include <cmath>

#include "schema_detail.hpp"

namespace softafford::schema_detail {
namespace {

const std::vector<std::string> kSelectorKeys{"box", "plane", "nearest", "all"};
const char* const kNodeSetForms =
    "a node index, a list of node indices, or one of {box: {min: [..], max: [..]}}, "
    "{plane: {point: [..], normal: [..]}}, {nearest: [..]}, {all: true}";
constexpr double kDefaultPlaneTolerance = 1e-9;  // m

bool checkNodeIndex(const Value& v, const Context& ctx) {
  if (!v.isInt()) return false;
  if (v.asInt() < 0) ctx.report(v, "expected a node index >= 0, got " + v.describe());
  return true;
}

/// A required point-like entry `key` of `map`: a list of 2 to 3 numbers.
bool checkPointEntry(Value& map, const std::string& key, const std::string& meaning,
                     const Context& ctx) {
  Value* point = map.find(key);
  if (point == nullptr) {
    ctx.reportMissing(map, key, "missing required key '" + key + "' (" + meaning + ")");
    return false;
  }
  return checkNumberVector(*point, 2, 3, "m", ctx);
}

void checkBox(Value& box, const Context& ctx) {
  if (!box.isMap()) {
    ctx.report(box, "expected a map {min: [..], max: [..]}, got " + given(box));
    return;
  }
  reportUnknownKeys(box, {"min", "max"}, "box", ctx);
  const bool min_ok = checkPointEntry(box, "min", "lower corner [x, y(, z)], m", ctx);
  const bool max_ok = checkPointEntry(box, "max", "upper corner [x, y(, z)], m", ctx);
  if (!min_ok || !max_ok) return;
  const Vector lo = box.at("min").asVector();
  const Vector hi = box.at("max").asVector();
  if (lo.size() != hi.size()) {
    ctx.report(box.at("max"), "expected " + std::to_string(lo.size()) +
                                  " numbers like 'min', got " + std::to_string(hi.size()));
  } else if ((lo.array() > hi.array()).any()) {
    ctx.report(box.at("max"), "expected max >= min on every axis, got min " +
                                  box.at("min").describe() + ", max " + box.at("max").describe());
  }
}

void checkPlane(Value& plane, const Context& ctx) {
  if (!plane.isMap()) {
    ctx.report(plane,
               "expected a map {point: [..], normal: [..], tolerance: x}, got " + given(plane));
    return;
  }
  reportUnknownKeys(plane, {"point", "normal", "tolerance"}, "plane", ctx);
  checkPointEntry(plane, "point", "a point on the plane [x, y(, z)], m", ctx);
  if (checkPointEntry(plane, "normal", "the plane normal [nx, ny(, nz)]", ctx) &&
      plane.at("normal").asVector().norm() == 0.0) {
    ctx.report(plane.at("normal"),
               "expected a non-zero normal, got " + plane.at("normal").describe());
  }
  Value* tolerance = plane.find("tolerance");
  if (tolerance == nullptr) {
    plane.set("tolerance", Value::real(kDefaultPlaneTolerance, {plane.location().file, 0, 0}));
  } else if (!tolerance->isNumber() || !(tolerance->asReal() >= 0.0) ||
             std::isinf(tolerance->asReal())) {
    ctx.report(*tolerance, "expected a distance >= 0 (m), got " + given(*tolerance));
  } else if (tolerance->isInt()) {
    replaceKeepingOrigin(*tolerance, Value::real(static_cast<double>(tolerance->asInt())));
  }
}

void checkSelector(Value& selector, const Context& ctx) {
  reportUnknownKeys(selector, kSelectorKeys, "node selector", ctx);
  std::vector<std::string> present;
  for (const auto& [key, child] : selector.asMap()) {
    for (const std::string& k : kSelectorKeys)
      if (key == k) present.push_back(key);
  }
  if (present.size() != 1) {
    const std::string got = present.empty() ? "none" : joinWords(present, " and ");
    if (present.empty() && !selector.asMap().empty()) return;  // unknown keys already reported
    ctx.report(selector, "expected exactly one of box, plane, nearest, all; got " + got);
    return;
  }
  Value& body = *selector.find(present.front());
  if (present.front() == "box") {
    checkBox(body, ctx);
  } else if (present.front() == "plane") {
    checkPlane(body, ctx);
  } else if (present.front() == "nearest") {
    checkNumberVector(body, 2, 3, "m", ctx);
  } else if (!body.isBool() || !body.asBool()) {
    ctx.report(body, "expected true (select every node), got " + given(body));
  }
}

}  // namespace

void checkNodeSet(Value& v, const Context& ctx) {
  if (checkNodeIndex(v, ctx)) return;
  if (v.isMap()) {
    checkSelector(v, ctx);
    return;
  }
  if (!v.isList()) {
    ctx.report(v, std::string("expected ") + kNodeSetForms + ", got " + given(v));
    return;
  }
  for (Value& item : v.asList()) {
    if (checkNodeIndex(item, ctx)) continue;
    if (item.isMap()) {
      checkSelector(item, ctx);
    } else {
      ctx.report(item,
                 "expected a node index >= 0 or a selector map ({box: ..}, {plane: ..}, "
                 "{nearest: ..}, {all: true}), got " +
                     given(item));
    }
  }
}

void checkPointRefs(Value& v, const Context& ctx) {
  if (!v.isList()) {
    ctx.report(v, "expected a list of points (each a node index or {position: [x, y(, z)]}), got " +
                      given(v));
    return;
  }
  for (Value& item : v.asList()) {
    if (checkNodeIndex(item, ctx)) continue;
    if (!item.isMap()) {
      ctx.report(item, "expected a node index >= 0 or {position: [x, y(, z)]}, got " + given(item));
      continue;
    }
    reportUnknownKeys(item, {"position"}, "point", ctx);
    checkPointEntry(item, "position", "rest coordinates [x, y(, z)], m", ctx);
  }
}

}  // namespace softafford::schema_detail
