#include "vision/synth/ground_truth.h"

#include <filesystem>

#include "vision/core/json_reader.h"
#include "vision/core/whole_number.h"
#include "vision/percepts/detections.h"

namespace sv::vision {
namespace {

}  // namespace

Json ToJson(const FrameTruth& t) {
  Json j = Json::MakeObject();
  j.Set("index", t.index);
  j.Set("lighting", t.lighting);
  Json fb = Json::MakeObject();
  fb.Set("area_fraction", t.field_boundary.area_fraction);
  fb.Set("mask_file", t.field_boundary.mask_file);
  fb.Set("observable", t.field_boundary.observable);
  j.Set("field_boundary", fb);
  Json balls = Json::MakeArray();
  for (const auto& b : t.balls) {
    Json o = Json::MakeObject();
    o.Set("ego_m", ToJson(b.ego_m));
    o.Set("center_px", b.projected ? ToJson(b.center_px) : Json());
    o.Set("radius_px", b.radius_px);
    o.Set("visible_fraction", b.visible_fraction);
    o.Set("in_field", b.in_field);
    o.Set("distance_m", b.distance_m);
    o.Set("observable", b.observable);
    balls.Push(o);
  }
  j.Set("balls", balls);
  Json lines = Json::MakeArray();
  for (const auto& l : t.lines) {
    Json o = Json::MakeObject();
    o.Set("name", l.name);
    o.Set("a_m", ToJson(l.a_m));
    o.Set("b_m", ToJson(l.b_m));
    o.Set("a_px", ToJson(l.a_px));
    o.Set("b_px", ToJson(l.b_px));
    o.Set("length_m", l.length_m);
    o.Set("observable", l.observable);
    lines.Push(o);
  }
  j.Set("lines", lines);
  Json field_lines = Json::MakeArray();
  for (const auto& l : t.field_lines) {
    Json o = Json::MakeObject();
    o.Set("name", l.name);
    o.Set("a_m", ToJson(l.a_m));
    o.Set("b_m", ToJson(l.b_m));
    field_lines.Push(o);
  }
  j.Set("field_lines", field_lines);
  if (t.centre_circle) {
    const TruthCircle& c = *t.centre_circle;
    Json o = Json::MakeObject();
    o.Set("center_m", ToJson(c.center_m));
    o.Set("center_px", c.center_in_image ? ToJson(c.center_px) : Json());
    o.Set("radius_m", c.radius_m);
    o.Set("visible_fraction", c.visible_fraction);
    o.Set("observable", c.observable);
    j.Set("centre_circle", o);
  } else {
    j.Set("centre_circle", Json());
  }
  Json posts = Json::MakeArray();
  for (const auto& g : t.goal_posts) {
    Json o = Json::MakeObject();
    o.Set("base_m", ToJson(g.base_m));
    o.Set("base_px", g.projected ? ToJson(g.base_px) : Json());
    o.Set("top_px", g.projected ? ToJson(g.top_px) : Json());
    o.Set("distance_m", g.distance_m);
    o.Set("base_visible", g.base_visible);
    o.Set("margin_ok", g.margin_ok);
    o.Set("observable", g.observable);
    posts.Push(o);
  }
  j.Set("goal_posts", posts);
  Json robots = Json::MakeArray();
  for (const auto& r : t.robots) {
    Json o = Json::MakeObject();
    o.Set("ego_m", ToJson(r.ego_m));
    Json feet = Json::MakeArray();
    for (const auto& f : r.feet_px) feet.Push(ToJson(f));
    o.Set("feet_px", feet);
    o.Set("feet_visible", r.feet_visible);
    o.Set("distance_m", r.distance_m);
    o.Set("observable", r.observable);
    robots.Push(o);
  }
  j.Set("robots", robots);
  return j;
}

Result<FrameTruth> FrameTruthFromJson(const Json& j) {
  if (!j.is_object()) return Error{"expected a JSON object"};
  JsonReader r;
  FrameTruth t;
  t.index = 0;
  if (const double index = r.Number(j, "index", ""); !r.failed()) {
    if (IsWholeNumberIn(index, -kMaxExactInteger, kMaxExactInteger)) t.index = static_cast<int64_t>(index);
    else r.Fail("index: expected an integer in [-2^53, 2^53]");
  }
  t.lighting = r.String(j, "lighting", "");
  if (const Json* fb = j.Find("field_boundary"); fb && fb->is_object()) {
    t.field_boundary.area_fraction = r.Number(*fb, "area_fraction", "field_boundary.");
    t.field_boundary.mask_file = r.String(*fb, "mask_file", "field_boundary.");
    t.field_boundary.observable = r.Bool(*fb, "observable", "field_boundary.");
  } else {
    r.Fail("field_boundary: expected an object");
  }
  r.Each(j, "balls", [&](const Json& o, const std::string& w) {
    TruthBall b;
    b.ego_m = r.Vec(o, "ego_m", w);
    if (const Json* px = o.Find("center_px"); px && px->is_null()) b.projected = false;
    else b.center_px = r.Vec(o, "center_px", w);
    b.radius_px = r.Number(o, "radius_px", w);
    b.visible_fraction = r.Number(o, "visible_fraction", w);
    b.in_field = r.Bool(o, "in_field", w);
    b.distance_m = r.Number(o, "distance_m", w);
    b.observable = r.Bool(o, "observable", w);
    t.balls.push_back(b);
  });
  r.Each(j, "lines", [&](const Json& o, const std::string& w) {
    TruthLine l;
    l.name = r.String(o, "name", w);
    l.a_m = r.Vec(o, "a_m", w);
    l.b_m = r.Vec(o, "b_m", w);
    l.a_px = r.Vec(o, "a_px", w);
    l.b_px = r.Vec(o, "b_px", w);
    l.length_m = r.Number(o, "length_m", w);
    l.observable = r.Bool(o, "observable", w);
    t.lines.push_back(l);
  });
  r.Each(j, "field_lines", [&](const Json& o, const std::string& w) {
    TruthFieldLine l;
    l.name = r.String(o, "name", w);
    l.a_m = r.Vec(o, "a_m", w);
    l.b_m = r.Vec(o, "b_m", w);
    t.field_lines.push_back(l);
  });
  if (const Json* c = j.Find("centre_circle"); c && !c->is_null() && !r.failed()) {
    if (!c->is_object()) return Error{"centre_circle: expected an object or null"};
    TruthCircle tc;
    tc.center_m = r.Vec(*c, "center_m", "centre_circle.");
    if (const Json* px = c->Find("center_px"); px && !px->is_null()) {
      tc.center_px = r.Vec(*c, "center_px", "centre_circle.");
      tc.center_in_image = true;
    }
    tc.radius_m = r.Number(*c, "radius_m", "centre_circle.");
    tc.visible_fraction = r.Number(*c, "visible_fraction", "centre_circle.");
    tc.observable = r.Bool(*c, "observable", "centre_circle.");
    t.centre_circle = tc;
  }
  r.Each(j, "goal_posts", [&](const Json& o, const std::string& w) {
    TruthGoalPost g;
    g.base_m = r.Vec(o, "base_m", w);
    if (const Json* px = o.Find("base_px"); px && px->is_null()) {
      g.projected = false;
    } else {
      g.base_px = r.Vec(o, "base_px", w);
      g.top_px = r.Vec(o, "top_px", w);
    }
    g.distance_m = r.Number(o, "distance_m", w);
    g.base_visible = r.Bool(o, "base_visible", w);
    g.margin_ok = r.Bool(o, "margin_ok", w);
    g.observable = r.Bool(o, "observable", w);
    t.goal_posts.push_back(g);
  });
  r.Each(j, "robots", [&](const Json& o, const std::string& w) {
    TruthRobot rb;
    rb.ego_m = r.Vec(o, "ego_m", w);
    if (const Json* feet = o.Find("feet_px"); feet && feet->is_array()) {
      for (size_t i = 0; i < feet->as_array().size(); ++i) {
        auto v = Vector2FromJson(&feet->as_array()[i], w + "feet_px[" + std::to_string(i) + "]");
        if (!v) r.Fail(v.error()); else rb.feet_px.push_back(v.value());
      }
    }
    rb.feet_visible = r.Bool(o, "feet_visible", w);
    rb.distance_m = r.Number(o, "distance_m", w);
    rb.observable = r.Bool(o, "observable", w);
    t.robots.push_back(rb);
  });
  if (r.failed()) return Error{r.error()};
  return t;
}

Result<std::vector<FrameTruth>> ReadGroundTruth(const std::string& folder) {
  std::vector<FrameTruth> out;
  const Status read = ReadJsonLines(std::filesystem::path(folder) / "ground_truth.jsonl", [&](const Json& j, int) -> Status {
    auto t = FrameTruthFromJson(j);
    if (!t) return t.failure();
    out.push_back(std::move(t).value());
    return Ok();
  });
  if (!read) return read.failure();
  return out;
}

}  // namespace sv::vision
