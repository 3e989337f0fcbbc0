// Snapshots draw every obstacle as its shape (format 2: circle, convex polygon, wall, box), not as
// the bounding box a recorded step keeps. The expected geometry is worked out here from each
// shape's definition (rotations by hand), not with the library's shape code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "occnav/episode/episode.hpp"
#include "occnav/render/obstacle_shape.hpp"
#include "occnav/render/renderer.hpp"
#include "occnav/render/snapshot.hpp"
#include "occnav/scenario/loader.hpp"

namespace occnav {
namespace {

namespace fs = std::filesystem;

// The view of every test here: 800 x 800 px showing x in [-10, 30], y in [-20, 20], 20 px/m.
constexpr double kScale = 20.0;
Vec2 world_of(const DrawVertex& d) { return {(d.x - 400.0) / kScale + 10.0, (400.0 - d.y) / kScale}; }

RenderOptions plain_options() {
  RenderOptions o;
  o.width = o.height = 800;
  o.view = ViewWindow{{10.0, 0.0}, 40.0};
  o.legend = o.scale_bar = o.time_label = o.grid = o.reference_path = o.obstacle_labels = false;
  return o;
}

// p rotated by a (by hand) and moved to c.
Vec2 place(Vec2 c, double a, Vec2 p) { return {c.x + std::cos(a) * p.x - std::sin(a) * p.y, c.y + std::sin(a) * p.x + std::cos(a) * p.y}; }

// One obstacle of each shape, far from the robot (start (0, -15)) and from each other.
Scenario four_shapes() {
  Scenario s;
  s.format = 2;
  s.robot.start = {{0.0, -15.0}, 0.0};
  s.robot.goal = {25.0, -15.0};
  s.reference_path = {{0.0, -15.0}, {25.0, -15.0}};
  ObstacleSpec circle;
  circle.name = "pillar";
  circle.shape.kind = ShapeSpec::Kind::kCircle;
  circle.shape.radius = 1.0;
  circle.box.c = {0.0, 0.0};
  ObstacleSpec polygon;
  polygon.name = "building";
  polygon.shape.kind = ShapeSpec::Kind::kPolygon;
  polygon.shape.points = {{-1.0, -1.0}, {2.0, -1.0}, {1.0, 1.5}, {-1.0, 1.0}};
  polygon.box = {{8.0, 1.0}, {}, 0.5};
  ObstacleSpec wall;
  wall.name = "kerb";
  wall.shape.kind = ShapeSpec::Kind::kWall;
  wall.shape.thickness = 0.4;
  wall.shape.points = {{14.0, -2.0}, {18.0, -2.0}, {20.0, 1.0}};
  ObstacleSpec box;
  box.name = "crate";
  box.box = {{25.0, 0.0}, {2.0, 1.0}, 0.3};
  for (ObstacleSpec* o : {&circle, &polygon, &wall}) {
    Vec2 offset;
    shape_local_bounds(o->shape, o->box.size, offset, o->box.size);  // as the loader stores it
  }
  s.obstacles = {circle, polygon, wall, box};
  return s;
}

// The recorded step: each obstacle's bounding box at its pose (as the simulator records it), all
// visible.
RecordedStep step_at(const Scenario& s, const std::vector<Pose>& poses) {
  RecordedStep st;
  st.pose = s.robot.start;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    st.obstacles.push_back({shape_bounds(s.obstacles[i], poses[i]), true, false});
  return st;
}

// The fill triangles of the visible obstacles (their colour is used nowhere else with these
// options), in world coordinates.
std::vector<std::array<Vec2, 3>> obstacle_triangles(const DrawList& dl) {
  std::vector<std::array<Vec2, 3>> tris;
  const auto& v = dl.vertices();
  for (std::size_t i = 0; i + 2 < v.size(); i += 3)
    if (v[i].color == palette::kVisibleObstacle)
      tris.push_back({world_of(v[i]), world_of(v[i + 1]), world_of(v[i + 2])});
  return tris;
}

double area(const std::array<Vec2, 3>& t) {
  return 0.5 * std::abs((t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y));
}

// Every vertex of `tris` is one of `expected` (within 1e-4 m: float pixels) and every expected
// point is used; the triangles' areas add up to `expected_area`.
void expect_exactly(const std::vector<std::array<Vec2, 3>>& tris, const std::vector<Vec2>& expected, double expected_area) {
  std::vector<bool> used(expected.size(), false);
  double sum = 0.0;
  for (const auto& t : tris) {
    sum += area(t);
    for (const Vec2& p : t) {
      bool found = false;
      for (std::size_t k = 0; k < expected.size(); ++k)
        if (std::hypot(p.x - expected[k].x, p.y - expected[k].y) < 1e-4) found = used[k] = true;
      EXPECT_TRUE(found) << "vertex " << p.x << ", " << p.y << " is not on the shape's definition";
    }
  }
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_TRUE(used[k]) << "corner " << k << " not drawn";
  EXPECT_NEAR(sum, expected_area, 1e-3);
}

// Triangles whose first vertex lies in x ∈ [x0, x1].
std::vector<std::array<Vec2, 3>> in_x(const std::vector<std::array<Vec2, 3>>& tris, double x0, double x1) {
  std::vector<std::array<Vec2, 3>> out;
  for (const auto& t : tris)
    if (t[0].x >= x0 && t[0].x <= x1) out.push_back(t);
  return out;
}

void check_circle(const std::vector<std::array<Vec2, 3>>& tris, Vec2 c, double r) {
  ASSERT_FALSE(tris.empty());
  // A fan around the centre: each triangle is the centre and two rim points at distance r.
  double sum = 0.0, chord = 0.0;
  for (const auto& t : tris) {
    EXPECT_NEAR(std::hypot(t[0].x - c.x, t[0].y - c.y), 0.0, 1e-4);
    for (int k : {1, 2}) EXPECT_NEAR(std::hypot(t[k].x - c.x, t[k].y - c.y), r, 1e-4);
    sum += area(t);
    chord = std::max(chord, std::hypot(t[1].x - t[2].x, t[1].y - t[2].y));
  }
  // n equal segments: the area is (n/2) r^2 sin(2 pi / n), and a chord of length L is at most
  // r - sqrt(r^2 - L^2/4) from the circle: under 0.15 px ("enough segments").
  const double n = static_cast<double>(tris.size());
  EXPECT_NEAR(sum, 0.5 * n * r * r * std::sin(2.0 * kPi / n), 1e-3);
  EXPECT_LE((r - std::sqrt(r * r - 0.25 * chord * chord)) * kScale, 0.15 + 1e-6);
  EXPECT_GE(n, 16.0);
}

TEST(ShapeDrawing, DrawListHoldsEachShapesOwnGeometry) {
  const Scenario s = four_shapes();
  std::vector<Pose> poses;
  for (const ObstacleSpec& o : s.obstacles) poses.push_back(obstacle_origin(o));
  const RecordedStep st = step_at(s, poses);
  const DrawList dl = compose_snapshot({s, st, {}}, plain_options());
  const auto tris = obstacle_triangles(dl);

  // Circle: radius 1 about (0, 0).
  check_circle(in_x(tris, -1.5, 1.5), {0.0, 0.0}, 1.0);

  // Polygon: its vertices turned by 0.5 rad about (8, 1); shoelace area of the local vertices
  // (3 + 4 + 2.5 + 2) / 2 = 5.75 m^2 (a rotation keeps it).
  std::vector<Vec2> poly;
  for (Vec2 p : {Vec2{-1.0, -1.0}, Vec2{2.0, -1.0}, Vec2{1.0, 1.5}, Vec2{-1.0, 1.0}}) poly.push_back(place({8.0, 1.0}, 0.5, p));
  expect_exactly(in_x(tris, 5.0, 11.0), poly, 5.75);

  // Wall: two thick segments with square caps (t/2 = 0.2 beyond each end). (14,-2)-(18,-2) gives
  // x 13.8..18.2, y -2.2..-1.8; (18,-2)-(20,1) has direction (2,3)/sqrt(13), normal (-3,2)/sqrt(13).
  const double q = std::sqrt(13.0);
  const Vec2 d{2.0 / q, 3.0 / q}, n{-3.0 / q, 2.0 / q};
  std::vector<Vec2> wall = {{13.8, -2.2}, {18.2, -2.2}, {18.2, -1.8}, {13.8, -1.8}};
  for (double sd : {-1.0, 1.0})
    for (double sn : {-1.0, 1.0}) {
      const Vec2 end = sd < 0 ? Vec2{18.0, -2.0} : Vec2{20.0, 1.0};
      wall.push_back({end.x + 0.2 * (sd * d.x + sn * n.x), end.y + 0.2 * (sd * d.y + sn * n.y)});
    }
  expect_exactly(in_x(tris, 13.0, 21.0), wall, 4.4 * 0.4 + (q + 0.4) * 0.4);

  // Box: 2 x 1 turned by 0.3 about (25, 0), as before.
  std::vector<Vec2> box;
  for (Vec2 p : {Vec2{-1.0, -0.5}, Vec2{1.0, -0.5}, Vec2{1.0, 0.5}, Vec2{-1.0, 0.5}}) box.push_back(place({25.0, 0.0}, 0.3, p));
  expect_exactly(in_x(tris, 23.0, 27.0), box, 2.0);
  EXPECT_EQ(in_x(tris, 1.5, 5.0).size() + in_x(tris, 11.0, 13.0).size() + in_x(tris, 21.0, 23.0).size(), 0u);
}

TEST(ShapeDrawing, AMovedAndTurnedShapeIsDrawnWhereItIs) {
  // A mover's recorded box is its bounding box at the current pose; the polygon is found again
  // from it: origin (7, -3), yaw -1.2.
  Scenario s = four_shapes();
  std::vector<Pose> poses;
  for (const ObstacleSpec& o : s.obstacles) poses.push_back(obstacle_origin(o));
  poses[1] = {{7.0, -3.0}, -1.2};
  poses[0] = {{-2.0, 5.0}, 2.0};  // a circle turns about its centre: only the centre matters
  const RecordedStep st = step_at(s, poses);
  const auto tris = obstacle_triangles(compose_snapshot({s, st, {}}, plain_options()));
  std::vector<Vec2> poly;
  for (Vec2 p : {Vec2{-1.0, -1.0}, Vec2{2.0, -1.0}, Vec2{1.0, 1.5}, Vec2{-1.0, 1.0}}) poly.push_back(place({7.0, -3.0}, -1.2, p));
  expect_exactly(in_x(tris, 4.0, 10.5), poly, 5.75);
  check_circle(in_x(tris, -3.5, -0.5), {-2.0, 5.0}, 1.0);
  // The origin found from the box is the pose the box was made from.
  const Pose back = shape_origin_from_bounds(s.obstacles[1], st.obstacles[1].box);
  EXPECT_NEAR(back.p.x, 7.0, 1e-12);
  EXPECT_NEAR(back.p.y, -3.0, 1e-12);
  EXPECT_NEAR(back.theta, -1.2, 1e-12);
}

// The bundled format 2 example, run and drawn: pixels inside each shape's bounding box but off
// the shape are background, pixels on the shape are obstacle grey.
TEST(ShapeDrawing, SnapshotOfTheFormat2Example) {
  auto renderer = make_renderer();
  if (!renderer->available()) GTEST_SKIP() << renderer->description();
  const Scenario s = load_scenario_file(std::string(OCCNAV_SOURCE_DIR) + "/scenarios/format2-examples/shapes-and-motions.yaml");
  EpisodeOptions eo;
  eo.planner = "tracker";
  eo.record_steps = true;
  const EpisodeResult r = run_episode(s, eo);
  ASSERT_EQ(r.status, "ok");
  ASSERT_FALSE(r.record.steps.empty());
  RenderOptions o;
  o.width = 1200;
  o.height = 400;
  o.view = ViewWindow{{18.0, 0.0}, 36.0};  // 33.3 px/m, x 0..36, y -6..6
  o.legend = o.grid = o.obstacle_labels = false;
  SnapshotOptions so;
  so.times = {0.0};
  so.render = o;
  so.out_dir = (fs::temp_directory_path() / "occnav-test-shape-snapshot").string();
  fs::remove_all(so.out_dir);
  const auto files = render_snapshots(s, r.record, so);
  ASSERT_EQ(files.size(), 1u);
  const Image img = read_png(files[0].path);
  if (const char* dir = std::getenv("OCCNAV_RENDER_DUMP")) write_png(std::string(dir) + "/format2_shapes.png", img);
  const double k = 1200.0 / 36.0;
  const auto at = [&](Vec2 p) { return img.at(static_cast<int>(600 + (p.x - 18.0) * k), static_cast<int>(200 - p.y * k)); };
  const auto grey = [](Rgba c) { return c == palette::kVisibleObstacle || c == palette::kHiddenObstacle; };
  // pillar: circle r 0.5 at (8, 2.2); (8.42, 2.62) is in its box, 0.59 m from the centre.
  EXPECT_TRUE(grey(at({8.0, 2.2})));
  EXPECT_EQ(at({8.42, 2.62}), palette::kBackground);
  // building at (15, 3.2): vertices (-1.5,-1) (1.5,-1) (1.5,1) (-1.5,1.5); its top edge at local
  // x = 1.3 is y = 1 + 0.2 / 3 x 0.5 = 1.033, so local (1.3, 1.4) is in the box, off the polygon.
  EXPECT_TRUE(grey(at({15.0, 3.2})));
  EXPECT_EQ(at({16.3, 4.6}), palette::kBackground);
  // kerb: 0.2 thick along y = -2.5 to x = 20, then to (26, -3.5): at x = 10 the box reaches
  // y = -3.64, the wall only -2.6.
  EXPECT_TRUE(grey(at({10.0, -2.5})));
  EXPECT_EQ(at({10.0, -3.2}), palette::kBackground);
  EXPECT_TRUE(grey(at({31.0, -3.5})));
}

}  // namespace
}  // namespace occnav
