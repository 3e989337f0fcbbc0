// steps.json written straight into one string: the same document steps_to_json() builds as a
// JSON tree, without the tree (for a 21 s episode the tree was ≈ 100 ms of CPU and most of the
// allocations of `occnav run`). Numbers are the shortest text that reads back to the same double
// (std::to_chars), integral ones with a fraction and non-finite ones null, as nlohmann's dump
// writes them.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "occnav/episode/result_io.hpp"

namespace occnav {

namespace {

class JsonText {
 public:
  explicit JsonText(std::string& out) : out_(out) {}

  JsonText& raw(const char* s) {
    out_ += s;
    return *this;
  }
  JsonText& num(double x) {
    if (!std::isfinite(x)) return raw("null");
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, x);
    out_.append(buf, res.ptr);
    // An integral value keeps a fraction ("2.0", "-0.0"), so it reads back as a double: "-0"
    // would read as the integer 0 and lose the sign.
    if (std::find_if(buf, res.ptr, [](char c) { return c == '.' || c == 'e'; }) == res.ptr) out_ += ".0";
    return *this;
  }
  JsonText& integer(long x) {
    char buf[24];
    const auto res = std::to_chars(buf, buf + sizeof buf, x);
    out_.append(buf, res.ptr);
    return *this;
  }
  JsonText& boolean(bool b) { return raw(b ? "true" : "false"); }
  // Strings go through nlohmann's escaping (quotes, backslashes, control characters, UTF-8).
  JsonText& str(const std::string& s) {
    out_ += nlohmann::json(s).dump();
    return *this;
  }
  JsonText& key(const char* k) {
    out_ += '"';
    out_ += k;
    out_ += "\":";
    return *this;
  }
  JsonText& vec(Vec2 v) { return raw("[").num(v.x).raw(",").num(v.y).raw("]"); }
  JsonText& pose(const Pose& p) { return raw("[").num(p.p.x).raw(",").num(p.p.y).raw(",").num(p.theta).raw("]"); }
  JsonText& circle(const Circle& c) { return raw("{").key("c").vec(c.c).raw(",").key("r").num(c.r).raw("}"); }
  JsonText& box(const OrientedBox& b) {
    return raw("{").key("c").vec(b.c).raw(",").key("size").vec(b.size).raw(",").key("yaw").num(b.yaw).raw("}");
  }
  // "[f(x0),f(x1),...]"
  template <class Seq, class F>
  JsonText& list(const Seq& seq, F&& f) {
    raw("[");
    bool first = true;
    for (const auto& x : seq) {
      if (!first) raw(",");
      first = false;
      f(x);
    }
    return raw("]");
  }

 private:
  std::string& out_;
};

void write_plan(JsonText& j, const Plan& p) {
  j.raw("{").key("v_cmd").num(p.v_cmd).raw(",").key("omega_cmd").num(p.omega_cmd);
  j.raw(",").key("status").str(to_string(p.status));
  j.raw(",").key("branches").list(p.branches, [&](const PlannedTrajectory& b) {
    j.raw("{").key("label").str(b.label).raw(",").key("probability").num(b.probability);
    j.raw(",").key("states").list(b.states, [&](const Pose& s) { j.pose(s); });
    j.raw(",").key("inputs").list(b.inputs, [&](Vec2 u) { j.vec(u); });
    j.raw("}");
  });
  j.raw(",").key("consensus_steps").integer(p.consensus_steps);
  j.raw(",").key("executed_branch").integer(p.executed_branch);
  j.raw(",").key("risk_regions").list(p.risk_regions, [&](const RiskRegionRecord& r) {
    j.raw("{").key("branch").integer(r.branch).raw(",").key("circle").circle(r.circle).raw("}");
  });
  j.raw(",").key("occluded_regions").list(p.occluded_regions, [&](const OccludedRegionRecord& o) {
    j.raw("{").key("apex").vec(o.apex).raw(",").key("angle_lo").num(o.angle_lo);
    j.raw(",").key("angle_hi").num(o.angle_hi).raw(",").key("occluder").circle(o.occluder);
    j.raw(",").key("range").num(o.range).raw("}");
  });
  j.raw(",").key("guidance_path").list(p.guidance_path, [&](Vec2 g) { j.vec(g); });
  j.raw(",").key("guidance_point").vec(p.guidance_point);
  const PlanTelemetry& t = p.telemetry;
  j.raw(",").key("telemetry").raw("{").key("solve_ms").num(t.solve_ms).raw(",").key("plan_ms").num(t.plan_ms);
  j.raw(",").key("iterations").integer(t.iterations).raw(",").key("primal_residual").num(t.primal_residual);
  j.raw(",").key("dual_residual").num(t.dual_residual).raw(",").key("max_violation").num(t.max_violation);
  j.raw(",").key("converged").boolean(t.converged).raw(",").key("fallback").boolean(t.fallback).raw("}");
  j.raw("}");
}

}  // namespace

std::string steps_json_text(const EpisodeRecord& record) {
  std::string out;
  out.reserve(4096 + record.steps.size() * 8192);
  JsonText j(out);
  j.raw("{").key("format").str("occnav-steps-1").raw(",").key("steps").raw("[");
  bool first = true;
  for (const RecordedStep& s : record.steps) {
    if (!first) j.raw(",\n");
    first = false;
    j.raw("{").key("t").num(s.t).raw(",").key("pose").pose(s.pose).raw(",").key("v").num(s.v);
    j.raw(",").key("steer").num(s.steer).raw(",").key("velocity").vec(s.velocity);
    j.raw(",").key("obstacles").list(s.obstacles, [&](const RecordedObstacle& o) {
      j.raw("{").key("box").box(o.box).raw(",").key("visible").boolean(o.visible);
      j.raw(",").key("moving").boolean(o.moving).raw("}");
    });
    j.raw(",").key("plan");
    write_plan(j, s.plan);
    j.raw("}");
  }
  j.raw("]}\n");
  return out;
}

}  // namespace occnav
