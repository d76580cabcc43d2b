#include "vision/percepts/detections.h"

#include "vision/core/whole_number.h"

namespace sv::vision {

namespace {

// A whole number in [min, max], or 0 after recording "<where><key>: expected an integer in [min,
// max]" (a number beyond an integer type's range must not be converted: undefined behaviour).
int64_t Integer(JsonReader& r, const Json& obj, const std::string& key, const std::string& where, int64_t min, int64_t max) {
  const double v = r.Number(obj, key, where);
  if (r.failed()) return 0;
  if (!IsWholeNumberIn(v, static_cast<double>(min), static_cast<double>(max))) {
    r.Fail(where + key + ": expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    return 0;
  }
  return static_cast<int64_t>(v);
}

Json Polygon(const std::vector<Eigen::Vector2d>& pts) {
  Json a = Json::MakeArray();
  for (const auto& p : pts) a.Push(ToJson(p));
  return a;
}

BallVerdict VerdictFromString(const std::string& s, bool* ok) {
  *ok = true;
  for (BallVerdict v : {BallVerdict::kBall, BallVerdict::kColour, BallVerdict::kCascade})
    if (s == ToString(v)) return v;
  *ok = false;
  return BallVerdict::kCascade;
}

}  // namespace

const char* ToString(BallVerdict v) {
  switch (v) {
    case BallVerdict::kBall:
      return "ball";
    case BallVerdict::kColour:
      return "colour";
    case BallVerdict::kCascade:
      return "cascade";
  }
  return "cascade";
}

Json ToJson(const Detections& d) {
  Json j = Json::MakeObject();
  j.Set("frame", d.frame_index);
  j.Set("stamp_s", d.stamp_s);
  j.Set("name", d.frame_name);
  j.Set("pose_known", d.pose_known);
  Json fb = Json::MakeObject();
  fb.Set("found", d.field_boundary.found);
  fb.Set("polygon_px", Polygon(d.field_boundary.polygon_px));
  fb.Set("probability", d.field_boundary.probability);
  j.Set("field_boundary", fb);
  Json balls = Json::MakeArray();
  for (const auto& b : d.balls) {
    Json o = Json::MakeObject();
    o.Set("center_px", ToJson(b.center_px));
    o.Set("radius_px", b.radius_px);
    o.Set("ego_m", ToJson(b.ego_m));
    o.Set("probability", b.probability);
    balls.Push(o);
  }
  j.Set("balls", balls);
  Json candidates = Json::MakeArray();
  for (const auto& c : d.ball_candidates) {
    Json o = Json::MakeObject();
    o.Set("center_px", ToJson(c.center_px));
    o.Set("radius_px", c.radius_px);
    o.Set("box_px", Json(Json::Array{c.box_px[0], c.box_px[1], c.box_px[2], c.box_px[3]}));
    o.Set("arc_fraction", c.arc_fraction);
    o.Set("fill", c.fill);
    o.Set("colour_distance", c.colour_distance);
    o.Set("stages_passed", c.stages_passed);
    o.Set("probability", c.probability);
    o.Set("verdict", ToString(c.verdict));
    candidates.Push(o);
  }
  j.Set("ball_candidates", candidates);
  Json lines = Json::MakeArray();
  for (const auto& l : d.lines) {
    Json o = Json::MakeObject();
    o.Set("a_px", ToJson(l.a_px));
    o.Set("b_px", ToJson(l.b_px));
    o.Set("a_m", ToJson(l.a_m));
    o.Set("b_m", ToJson(l.b_m));
    o.Set("v_w", l.v_w);
    o.Set("v_g", l.v_g);
    o.Set("v_e", l.v_e);
    o.Set("probability", l.probability);
    lines.Push(o);
  }
  j.Set("lines", lines);
  if (d.centre_circle) {
    Json o = Json::MakeObject();
    o.Set("center_m", ToJson(d.centre_circle->center_m));
    o.Set("center_px", d.centre_circle->center_in_image ? ToJson(d.centre_circle->center_px) : Json());
    o.Set("points", d.centre_circle->points);
    o.Set("probability", d.centre_circle->probability);
    j.Set("centre_circle", o);
  } else {
    j.Set("centre_circle", Json());
  }
  Json posts = Json::MakeArray();
  for (const auto& g : d.goal_posts) {
    Json o = Json::MakeObject();
    o.Set("base_px", ToJson(g.base_px));
    o.Set("top_px", ToJson(g.top_px));
    o.Set("base_m", ToJson(g.base_m));
    o.Set("probability", g.probability);
    posts.Push(o);
  }
  j.Set("goal_posts", posts);
  Json obstacles = Json::MakeArray();
  for (const auto& ob : d.obstacles) {
    Json o = Json::MakeObject();
    o.Set("foot_px", ToJson(ob.foot_px));
    o.Set("ego_m", ToJson(ob.ego_m));
    o.Set("box_px", Json(Json::Array{ob.box_px[0], ob.box_px[1], ob.box_px[2], ob.box_px[3]}));
    o.Set("probability", ob.probability);
    obstacles.Push(o);
  }
  j.Set("obstacles", obstacles);
  Json t = Json::MakeObject();
  t.Set("hsv", d.times.hsv_ms);
  t.Set("field_boundary", d.times.field_boundary_ms);
  t.Set("ball", d.times.ball_ms);
  t.Set("lines", d.times.lines_ms);
  t.Set("circle", d.times.circle_ms);
  t.Set("goal_posts", d.times.goal_posts_ms);
  t.Set("obstacles", d.times.obstacles_ms);
  t.Set("total", d.times.total_ms);
  j.Set("stage_ms", t);
  return j;
}

Result<Detections> DetectionsFromJson(const Json& j) {
  if (!j.is_object()) return Error{"expected a JSON object per frame"};
  JsonReader r;
  Detections d;
  d.frame_index = Integer(r, j, "frame", "", -kMaxExactInteger, kMaxExactInteger);
  if (const Json* s = j.Find("stamp_s"); s && s->is_number()) d.stamp_s = s->as_number();
  if (const Json* n = j.Find("name"); n && n->is_string()) d.frame_name = n->as_string();
  if (const Json* p = j.Find("pose_known"); p && p->is_bool()) d.pose_known = p->as_bool();

  if (const Json* fb = r.Field(j, "field_boundary", ""); fb && !r.failed()) {
    if (!fb->is_object()) return Error{"field_boundary: expected an object"};
    const Json* found = r.Field(*fb, "found", "field_boundary.");
    if (found && !found->is_bool()) r.Fail("field_boundary.found: expected true or false");
    if (found && found->is_bool()) d.field_boundary.found = found->as_bool();
    if (const auto* poly = r.List(*fb, "polygon_px", "field_boundary.")) {
      for (size_t i = 0; i < poly->size() && !r.failed(); ++i) {
        auto v = Vector2FromJson(&(*poly)[i], "field_boundary.polygon_px[" + std::to_string(i) + "]");
        if (!v) r.Fail(v.error()); else d.field_boundary.polygon_px.push_back(v.value());
      }
    }
    if (fb->Find("probability")) d.field_boundary.probability = r.Number(*fb, "probability", "field_boundary.");
  }
  r.Each(j, "balls", [&](const Json& o, const std::string& w) {
    BallDetection b;
    b.center_px = r.Vec(o, "center_px", w);
    b.radius_px = r.Number(o, "radius_px", w);
    b.ego_m = r.Vec(o, "ego_m", w);
    b.probability = r.Number(o, "probability", w);
    d.balls.push_back(b);
  });
  if (j.Find("ball_candidates"))  // optional: files written before the ball stage have none
    r.Each(j, "ball_candidates", [&](const Json& o, const std::string& w) {
      BallCandidate c;
      c.center_px = r.Vec(o, "center_px", w);
      c.radius_px = r.Number(o, "radius_px", w);
      if (const Json* box = o.Find("box_px"); box && box->is_array() && box->as_array().size() == 4) {
        for (int k = 0; k < 4; ++k)
          if (box->as_array()[static_cast<size_t>(k)].is_number()) c.box_px[k] = box->as_array()[static_cast<size_t>(k)].as_number();
      }
      c.arc_fraction = r.Number(o, "arc_fraction", w);
      if (o.Find("fill")) c.fill = r.Number(o, "fill", w);
      c.colour_distance = r.Number(o, "colour_distance", w);
      c.stages_passed = static_cast<int>(Integer(r, o, "stages_passed", w, -kMaxInt, kMaxInt));
      c.probability = r.Number(o, "probability", w);
      const Json* v = o.Find("verdict");
      bool ok = v && v->is_string();
      if (ok) c.verdict = VerdictFromString(v->as_string(), &ok);
      if (!ok) r.Fail(w + "verdict: expected \"ball\", \"colour\" or \"cascade\"");
      d.ball_candidates.push_back(c);
    });
  r.Each(j, "lines", [&](const Json& o, const std::string& w) {
    LineDetection l;
    l.a_px = r.Vec(o, "a_px", w);
    l.b_px = r.Vec(o, "b_px", w);
    l.a_m = r.Vec(o, "a_m", w);
    l.b_m = r.Vec(o, "b_m", w);
    if (o.Find("v_w")) l.v_w = static_cast<int>(Integer(r, o, "v_w", w, -kMaxInt, kMaxInt));
    if (o.Find("v_g")) l.v_g = static_cast<int>(Integer(r, o, "v_g", w, -kMaxInt, kMaxInt));
    if (o.Find("v_e")) l.v_e = static_cast<int>(Integer(r, o, "v_e", w, -kMaxInt, kMaxInt));
    l.probability = r.Number(o, "probability", w);
    d.lines.push_back(l);
  });
  if (!r.failed()) {
    const Json* c = j.Find("centre_circle");
    if (c && !c->is_null()) {
      if (!c->is_object()) return Error{"centre_circle: expected an object or null"};
      CircleDetection cd;
      cd.center_m = r.Vec(*c, "center_m", "centre_circle.");
      if (const Json* px = c->Find("center_px"); px && !px->is_null()) {
        cd.center_px = r.Vec(*c, "center_px", "centre_circle.");
        cd.center_in_image = true;
      }
      if (c->Find("points")) cd.points = static_cast<int>(Integer(r, *c, "points", "centre_circle.", -kMaxInt, kMaxInt));
      cd.probability = r.Number(*c, "probability", "centre_circle.");
      d.centre_circle = cd;
    }
  }
  r.Each(j, "goal_posts", [&](const Json& o, const std::string& w) {
    GoalPostDetection g;
    g.base_px = r.Vec(o, "base_px", w);
    if (o.Find("top_px")) g.top_px = r.Vec(o, "top_px", w);
    g.base_m = r.Vec(o, "base_m", w);
    g.probability = r.Number(o, "probability", w);
    d.goal_posts.push_back(g);
  });
  r.Each(j, "obstacles", [&](const Json& o, const std::string& w) {
    ObstacleDetection ob;
    ob.foot_px = r.Vec(o, "foot_px", w);
    ob.ego_m = r.Vec(o, "ego_m", w);
    if (const Json* box = o.Find("box_px"); box && box->is_array() && box->as_array().size() == 4) {
      for (int k = 0; k < 4; ++k)
        if (box->as_array()[static_cast<size_t>(k)].is_number()) ob.box_px[k] = box->as_array()[static_cast<size_t>(k)].as_number();
    }
    ob.probability = r.Number(o, "probability", w);
    d.obstacles.push_back(ob);
  });
  if (const Json* t = j.Find("stage_ms"); t && t->is_object()) {
    auto get = [&](const char* k, double& v) { if (const Json* x = t->Find(k); x && x->is_number()) v = x->as_number(); };
    get("hsv", d.times.hsv_ms);
    get("field_boundary", d.times.field_boundary_ms);
    get("ball", d.times.ball_ms);
    get("lines", d.times.lines_ms);
    get("circle", d.times.circle_ms);
    get("goal_posts", d.times.goal_posts_ms);
    get("obstacles", d.times.obstacles_ms);
    get("total", d.times.total_ms);
  }
  if (r.failed()) return Error{r.error()};
  return d;
}

}  // namespace sv::vision
