// CommonRoad XML (2020a, and 2018b's <obstacle role=...>) to a format 2 scenario.
//
// Mapping (every length multiplied by `scale`; times unchanged, so speeds scale too):
//   lanelets          -> walls along the outer bounds of the route's lanelets and of the lanelets
//                        beside them (a bound shared with an adjacent lanelet is not a wall; the
//                        bounds of lanelets off the route are not walls, and are reported)
//   staticObstacle,
//   environmentObstacle,
//   2018b static obstacle -> static obstacles (rectangle: box, circle, polygon: convex hull)
//   dynamicObstacle,
//   2018b dynamic obstacle -> trajectory movers (waypoints every timeStepSize with headings),
//                        started at time 0 (trigger kind time)
//   planningProblem   -> start pose; start speed: the initial velocity (clamped to the robot's
//                        speed range, reported when clamped), which is also v_ref unless below
//                        1 m/s x scale (v_ref and max_speed capped at 100 m/s, reported); goal (a region: box, polygon, the lanelet's convex hull;
//                        a circle: point and tolerance; orientation interval: heading and tolerance)
//   reference path    -> centre lines of the lanelets from the start's lanelet to a goal lanelet
//                        (breadth-first over successors and same-direction neighbours)
// What is not mapped (traffic signs and lights, intersections, time and speed goals, set-based
// predictions, uncertain states reduced to their centre, ...) is listed, never dropped silently.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "occnav/scenario/scenario.hpp"

namespace occnav {

struct CommonRoadOptions {
  std::string planning_problem;   // id; "" = the first one
  double scale = 1.0;             // lengths multiplied by this
  double wall_thickness = 1.0;    // of lanelet-bound walls, centred on the bound, m (before scaling)
  double sensor_range = 50.0;     // m (before scaling)
  // For a file without a planning problem: start pose and goal point (before scaling).
  std::optional<Pose> start;
  std::optional<Vec2> goal;
};

struct CommonRoadImport {
  Scenario scenario;                      // format 2, validated
  std::vector<std::string> unmapped;      // one line per element (or group) not mapped
  std::vector<std::string> notes;         // approximations made while mapping
  std::vector<std::string> hidden_at_start;  // movers occluded from the start pose
  int lanelets = 0, walls = 0, static_obstacles = 0, movers = 0;
};

// Reads and maps the file. Bad XML or a missing or malformed required element throws InputError
// naming the file, line, column and element.
CommonRoadImport import_commonroad_file(const std::string& path, const CommonRoadOptions& options);
CommonRoadImport import_commonroad_text(const std::string& xml, const std::string& file_name,
                                        const CommonRoadOptions& options);
// The scenario as YAML, after a comment block with the source, the counts, the movers hidden at
// the start and every `unmapped:` and approximation line.
std::string commonroad_import_yaml(const CommonRoadImport& imp, const std::string& source);

// Which movers of `s` are occluded from the start pose under the scenario's sensor (the
// simulator's perception at time 0), by name.
std::vector<std::string> movers_hidden_at_start(const Scenario& s);

}  // namespace occnav
