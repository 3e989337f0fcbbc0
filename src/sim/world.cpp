// The Box2D world behind World: obstacle bodies, the car's sensor body, the contact listener and
// ray casts. Box2D runs in floats; the true obstacle state (mover displacement, velocity) is kept
// here in doubles and computed from the trigger time, so obstacle_box() is exact and Box2D's
// bodies are re-placed from it every step.
#include "occnav/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <box2d/box2d.h>

#include "occnav/sim/spatial_grid.hpp"

namespace occnav {

namespace {

// Fixture user data: obstacle index + 1 for obstacles, 0 for the car.
constexpr std::uintptr_t kCarTag = 0;
std::uintptr_t obstacle_tag(int i) { return static_cast<std::uintptr_t>(i) + 1; }
// GetUserData() is not const in Box2D 2.4, hence the non-const fixture.
int obstacle_of(b2Fixture* f) { return static_cast<int>(f->GetUserData().pointer) - 1; }

b2Vec2 to_b2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }

// A box polygon with Box2D's skin removed. SetAsBox gives every polygon a radius of
// b2_polygonRadius (1 cm), and sensor overlap (b2TestOverlap) includes both radii, so contacts
// would begin while the boxes are still 2 cm apart — more than one physics step at 1.8 m/s and
// 100 Hz. No fixture here is solved (the car is a sensor), so radius 0 is safe and makes the
// overlap test exact. Ray casts ignore the radius either way.
b2PolygonShape exact_box(Vec2 size) {
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(0.5 * size.x), static_cast<float>(0.5 * size.y));
  shape.m_radius = 0.0f;
  return shape;
}

// The same box placed at `c` with yaw `yaw` in the frame of a body at the origin.
b2PolygonShape exact_box(Vec2 size, Vec2 c, double yaw) {
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(0.5 * size.x), static_cast<float>(0.5 * size.y), to_b2(c), static_cast<float>(yaw));
  shape.m_radius = 0.0f;
  return shape;
}

// Records contacts that begin between the car and an obstacle. An obstacle of several fixtures
// (a wall, a polygon split into triangles) begins contact when its first fixture does.
class CarContactListener final : public b2ContactListener {
 public:
  std::vector<ContactEvent>* sink = nullptr;
  std::vector<int> touching;  // fixtures of each obstacle in contact with the car
  double t = 0.0;

  void BeginContact(b2Contact* contact) override {
    const int i = obstacle_in(contact);
    if (i < 0) return;
    if (touching[static_cast<std::size_t>(i)]++ == 0) sink->push_back({t, i});
  }
  void EndContact(b2Contact* contact) override {
    const int i = obstacle_in(contact);
    if (i >= 0 && touching[static_cast<std::size_t>(i)] > 0) --touching[static_cast<std::size_t>(i)];
  }

 private:
  static int obstacle_in(b2Contact* contact) {
    const int ia = obstacle_of(contact->GetFixtureA()), ib = obstacle_of(contact->GetFixtureB());
    // Exactly one side is the car (obstacle-obstacle pairs never touch: none is dynamic).
    if ((ia < 0) == (ib < 0)) return -1;
    return ia < 0 ? ib : ia;
  }
};

// Fixtures of a non-box shape's pieces (given in the frame of the body they go on): a circle, a
// convex polygon of at most b2_maxPolygonVertices (else a fan of triangles), a box per wall segment.
void add_piece_fixtures(b2Body* body, const std::vector<ShapePiece>& pieces, b2FixtureDef fix) {
  for (const ShapePiece& p : pieces) {
    if (p.is_circle) {
      b2CircleShape c;
      c.m_p = to_b2(p.circle.c);
      c.m_radius = static_cast<float>(p.circle.r);
      fix.shape = &c;
      body->CreateFixture(&fix);
      continue;
    }
    const auto add_polygon = [&](const std::vector<Vec2>& v) {
      b2Vec2 pts[b2_maxPolygonVertices];
      for (std::size_t k = 0; k < v.size(); ++k) pts[k] = to_b2(v[k]);
      b2PolygonShape shape;
      shape.Set(pts, static_cast<int32>(v.size()));
      shape.m_radius = 0.0f;
      fix.shape = &shape;
      body->CreateFixture(&fix);
    };
    if (p.polygon.size() <= static_cast<std::size_t>(b2_maxPolygonVertices)) {
      add_polygon(p.polygon);
    } else {
      for (std::size_t k = 1; k + 1 < p.polygon.size(); ++k) add_polygon({p.polygon[0], p.polygon[k], p.polygon[k + 1]});
    }
  }
}

// Position on a trajectory `tau` seconds after its start: piecewise linear between waypoints,
// held at the last one; `vel` gets the segment's velocity (0 once through), `yaw` the heading
// interpolated the short way round (unchanged without headings).
void trajectory_at(const PathMotion& m, double tau, double yaw0, Vec2& pos, Vec2& vel, double& yaw, bool& moving) {
  const std::size_t n = m.times.size();
  yaw = m.headings.empty() ? yaw0 : m.headings.back();
  if (tau >= m.times[n - 1]) {
    pos = m.points[n - 1];
    vel = {};
    moving = false;
    return;
  }
  std::size_t k = static_cast<std::size_t>(std::upper_bound(m.times.begin(), m.times.end(), std::max(tau, 0.0)) - m.times.begin());
  k = std::max<std::size_t>(k, 1) - 1;  // times[k] <= tau < times[k + 1]
  const double span = m.times[k + 1] - m.times[k];
  const double u = (std::max(tau, 0.0) - m.times[k]) / span;
  pos = m.points[k] + (m.points[k + 1] - m.points[k]) * u;
  vel = (m.points[k + 1] - m.points[k]) / span;
  if (!m.headings.empty()) yaw = m.headings[k] + wrap_angle(m.headings[k + 1] - m.headings[k]) * u;
  moving = true;
}

// Keeps the closest obstacle hit; callbacks come in no particular order, so the returned
// fraction clips the ray to the best hit so far.
class ClosestObstacleRay final : public b2RayCastCallback {
 public:
  RayHit hit;

  float ReportFixture(b2Fixture* fixture, const b2Vec2& point, const b2Vec2&, float fraction) override {
    const int i = obstacle_of(fixture);
    if (i < 0) return -1.0f;  // the car does not block its own sensor
    // Equal fractions (shared edges) go to the lower index, whatever the callback order.
    if (hit.obstacle < 0 || fraction < hit.fraction || (fraction == hit.fraction && i < hit.obstacle)) {
      hit.obstacle = i;
      hit.fraction = fraction;
      hit.point = {point.x, point.y};
    }
    return fraction;
  }
};

}  // namespace

// Episode state of one obstacle.
struct ObstacleState {
  b2Body* body = nullptr;
  Vec2 lateral{0.0, 1.0};      // unit direction of motion (left normal of the path at the start)
  bool triggered = false;
  double t_trigger = 0.0;      // time the mover started, s
  double displacement = 0.0;   // signed distance moved along `lateral`, m
  bool moving = false;         // started and not yet through its travel
  // Format 2 obstacles (any shape, motion or trigger): the exact origin pose and velocity.
  Pose pose;
  Vec2 vel;
  std::vector<ShapePiece> pieces;  // static non-box shapes: world pieces, built once
};

namespace {

// True for obstacles the format 2 code paths handle; format 1 obstacles keep the original ones.
bool is_v2(const ObstacleSpec& o) {
  return o.shape.kind != ShapeSpec::Kind::kBox || o.path.has_value() || o.trigger.has_value() || o.shared_trigger >= 0;
}

}  // namespace

struct World::Impl {
  Scenario scenario;             // own copy: the world never depends on the caller's lifetime
  CarContactListener listener;   // declared before b2 so it outlives the Box2D world
  std::unique_ptr<b2World> b2;
  b2Body* car = nullptr;
  std::vector<ObstacleState> obstacles;
  std::vector<int> movers;         // indices of the obstacles with a motion, ascending
  SpatialGrid static_grid;         // bounding boxes of the static obstacles (they never move)
  mutable std::vector<int> near;   // query scratch
  std::vector<ContactEvent> new_contacts;
  std::vector<int> new_triggers;
  double t = 0.0;
  std::vector<char> v2;                      // per obstacle: is_v2
  std::vector<double> shared_fired;          // per Scenario::triggers entry: fire time (NaN: not yet)
  std::function<bool(const Pose&, int)> visible_test;
  mutable std::vector<ShapePiece> scratch;

  explicit Impl(const Scenario& s) : scenario(s) { build(); }

  // Creates a fresh Box2D world with every body at its initial state.
  void build() {
    b2 = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
    b2->SetContinuousPhysics(false);  // nothing is solved, time of impact would be wasted work
    b2->SetContactListener(&listener);
    listener.sink = &new_contacts;
    listener.touching.assign(scenario.obstacles.size(), 0);
    new_contacts.clear();
    new_triggers.clear();
    t = 0.0;

    obstacles.assign(scenario.obstacles.size(), ObstacleState{});
    v2.assign(scenario.obstacles.size(), 0);
    shared_fired.assign(scenario.triggers.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
      const ObstacleSpec& o = scenario.obstacles[i];
      v2[i] = is_v2(o) ? 1 : 0;
      obstacles[i].pose = obstacle_origin(o);
      if (o.path && o.path->kind == PathMotion::Kind::kTrajectory) {
        obstacles[i].pose.p = o.path->points.front();
        if (!o.path->headings.empty()) obstacles[i].pose.theta = o.path->headings.front();
      }
    }
    movers.clear();
    std::vector<Aabb> static_boxes;
    std::vector<int> static_ids;
    for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
      if (scenario.obstacles[i].is_mover()) {
        movers.push_back(static_cast<int>(i));
      } else {
        static_boxes.push_back(Aabb::of(v2[i] ? box(static_cast<int>(i)) : scenario.obstacles[i].box));
        static_ids.push_back(static_cast<int>(i));
      }
    }
    static_grid.build(static_boxes, static_ids);
    // Static obstacles are fixtures of one static body at the origin: Box2D's per-step loops run
    // over bodies, so a thousand static bodies would cost a thousand iterations every physics
    // step, while fixtures only live in the broad-phase tree. Movers keep a kinematic body each.
    b2BodyDef ground_def;  // static
    b2Body* ground = b2->CreateBody(&ground_def);
    // A mover's kinematic body at its start pose (a lateral mover also gets its sliding direction).
    const auto mover_body = [&](const ObstacleSpec& spec, ObstacleState& st) {
      b2BodyDef def;
      def.type = b2_kinematicBody;
      def.allowSleep = false;
      if (spec.motion) st.lateral = path_left_normal(scenario.reference_path, spec.box.c);
      def.position = to_b2(st.pose.p);
      def.angle = static_cast<float>(st.pose.theta);
      return b2->CreateBody(&def);
    };
    for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
      const ObstacleSpec& spec = scenario.obstacles[i];
      ObstacleState& st = obstacles[i];
      b2FixtureDef fix;
      fix.userData.pointer = obstacle_tag(static_cast<int>(i));
      if (v2[i] && spec.shape.kind != ShapeSpec::Kind::kBox) {
        st.body = spec.is_mover() ? mover_body(spec, st) : ground;
        std::vector<ShapePiece> pieces;
        shape_pieces(spec, spec.is_mover() ? Pose{} : st.pose, pieces);
        add_piece_fixtures(st.body, pieces, fix);
        if (!spec.is_mover()) st.pieces = std::move(pieces);
        continue;
      }
      if (!spec.is_mover()) {
        const b2PolygonShape shape = exact_box(spec.box.size, spec.box.c, spec.box.yaw);
        fix.shape = &shape;
        st.body = ground;
        ground->CreateFixture(&fix);
        continue;
      }
      st.body = mover_body(spec, st);
      const b2PolygonShape shape = exact_box(spec.box.size);
      fix.shape = &shape;
      st.body->CreateFixture(&fix);
    }

    // The car: dynamic (Box2D only pairs fixtures when one body is dynamic), never asleep (a
    // sleeping pair is not updated), its footprint a sensor (contacts are reported, not solved).
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.allowSleep = false;
    def.position = to_b2(scenario.robot.start.p);
    def.angle = static_cast<float>(scenario.robot.start.theta);
    car = b2->CreateBody(&def);
    const b2PolygonShape shape = exact_box({scenario.robot.length, scenario.robot.width});
    b2FixtureDef fix;
    fix.shape = &shape;
    fix.isSensor = true;
    fix.density = 1.0f;
    fix.userData.pointer = kCarTag;
    car->CreateFixture(&fix);
  }

  OrientedBox box(int i) const {
    if (v2[static_cast<std::size_t>(i)])
      return shape_bounds(scenario.obstacles[static_cast<std::size_t>(i)], obstacles[static_cast<std::size_t>(i)].pose);
    OrientedBox b = scenario.obstacles[static_cast<std::size_t>(i)].box;
    b.c += obstacles[static_cast<std::size_t>(i)].lateral * obstacles[static_cast<std::size_t>(i)].displacement;
    return b;
  }

  Vec2 velocity(int i) const {
    const ObstacleState& st = obstacles[static_cast<std::size_t>(i)];
    if (v2[static_cast<std::size_t>(i)]) return st.moving ? st.vel : Vec2{};
    if (!st.moving) return {};
    return st.lateral * scenario.obstacles[static_cast<std::size_t>(i)].motion->velocity;
  }

  // Mover state at time t, from its trigger time (exact, no accumulation).
  void update_mover(int i) {
    ObstacleState& st = obstacles[static_cast<std::size_t>(i)];
    const ObstacleSpec& spec = scenario.obstacles[static_cast<std::size_t>(i)];
    if (!st.triggered) return;
    // Time since the trigger, warped by a format 2 speed profile (SpeedProfile: the motion at
    // τ(t), its velocity times the scale in force; a pause is a scale of 0).
    const double since = t - st.t_trigger;
    const double tau = spec.profile ? spec.profile->warp(since) : since;
    const double scale = spec.profile ? spec.profile->scale_at(since) : 1.0;
    if (spec.path) {
      const PathMotion& pm = *spec.path;
      if (pm.kind == PathMotion::Kind::kVelocity) {
        const double tc = std::min(tau, pm.duration);
        st.pose.p = spec.box.c + pm.velocity * tc;
        st.vel = pm.velocity * scale;
        st.moving = tau < pm.duration && squared_norm(pm.velocity) > 0.0 && scale > 0.0;
      } else {
        trajectory_at(pm, tau, spec.box.yaw, st.pose.p, st.vel, st.pose.theta, st.moving);
        st.vel = st.vel * scale;
        st.moving = st.moving && scale > 0.0;
      }
      return;
    }
    const LateralMotion& m = *spec.motion;
    const double speed = std::abs(m.velocity);
    const double travelled = speed * tau;
    const double dist = std::min(travelled, m.travel);
    st.displacement = std::copysign(dist, m.velocity);
    st.moving = speed > 0.0 && travelled < m.travel && scale > 0.0;
    if (v2[static_cast<std::size_t>(i)]) {
      st.pose.p = spec.box.c + st.lateral * st.displacement;
      st.vel = st.lateral * (m.velocity * scale);
    }
  }

  // Pieces of obstacle i at its current place (static ones: built once).
  const std::vector<ShapePiece>& pieces(int i) const {
    const ObstacleState& st = obstacles[static_cast<std::size_t>(i)];
    if (!st.pieces.empty()) return st.pieces;
    shape_pieces(scenario.obstacles[static_cast<std::size_t>(i)], st.pose, scratch);
    return scratch;
  }

  // Distance from a point to obstacle i's shape at its current place, m.
  double shape_distance(int i, Vec2 p) const {
    if (!v2[static_cast<std::size_t>(i)] || scenario.obstacles[static_cast<std::size_t>(i)].shape.kind == ShapeSpec::Kind::kBox)
      return box(i).distance_to(p);
    return pieces_point_distance(pieces(i), p);
  }

  // Whether a format 2 trigger's condition holds for obstacle i (-1: none) with the car at `car`.
  bool condition(const TriggerSpec& tr, int i, const Pose& car_at) const {
    using K = TriggerSpec::Kind;
    switch (tr.kind) {
      case K::kDistance: return i >= 0 && shape_distance(i, car_at.p) <= tr.distance;
      case K::kPoint: return distance(car_at.p, tr.point) <= tr.distance;
      case K::kTime: return t >= tr.time - 1e-9;
      case K::kVisible: return i >= 0 && visible_test && visible_test(car_at, i);
      case K::kRegion: return tr.region.contains(car_at.p);
    }
    return false;
  }

  // Puts every kinematic body where its exact state says (Box2D integrates them during Step).
  void place_movers() {
    for (const int i : movers) {
      if (v2[static_cast<std::size_t>(i)]) {
        const ObstacleState& st = obstacles[static_cast<std::size_t>(i)];
        st.body->SetTransform(to_b2(st.pose.p), static_cast<float>(st.pose.theta));
        st.body->SetLinearVelocity(to_b2(velocity(i)));
        continue;
      }
      const OrientedBox b = box(i);
      obstacles[static_cast<std::size_t>(i)].body->SetTransform(to_b2(b.c), static_cast<float>(b.yaw));
      obstacles[static_cast<std::size_t>(i)].body->SetLinearVelocity(to_b2(velocity(i)));
    }
  }
};

World::World(const Scenario& scenario) : impl_(std::make_unique<Impl>(scenario)) {}
World::~World() = default;

void World::reset() { impl_->build(); }

void World::step(double dt, const Pose& car_pose, Vec2 car_velocity) {
  Impl& w = *impl_;
  w.new_contacts.clear();
  w.new_triggers.clear();
  w.t += dt;

  // Shared triggers: a distance or visibility condition holds when it holds for any member.
  for (std::size_t k = 0; k < w.scenario.triggers.size(); ++k) {
    if (!std::isnan(w.shared_fired[k])) continue;
    const TriggerSpec& tr = w.scenario.triggers[k].trigger;
    bool fire = false;
    if (tr.kind == TriggerSpec::Kind::kDistance || tr.kind == TriggerSpec::Kind::kVisible) {
      for (const int mi : w.movers)
        if (w.scenario.obstacles[static_cast<std::size_t>(mi)].shared_trigger == static_cast<int>(k) &&
            w.condition(tr, mi, car_pose)) {
          fire = true;
          break;
        }
    } else {
      fire = w.condition(tr, -1, car_pose);
    }
    if (fire) w.shared_fired[k] = w.t;
  }

  // Start movers whose trigger the car's centre has reached, then bring every mover to time t.
  for (const int mi : w.movers) {
    const auto i = static_cast<std::size_t>(mi);
    const ObstacleSpec& spec = w.scenario.obstacles[i];
    ObstacleState& st = w.obstacles[i];
    if (w.v2[i]) {
      bool start = false;
      if (!st.triggered) {
        if (spec.shared_trigger >= 0) start = !std::isnan(w.shared_fired[static_cast<std::size_t>(spec.shared_trigger)]);
        else if (spec.trigger) start = w.condition(*spec.trigger, mi, car_pose);
        else start = w.shape_distance(mi, car_pose.p) <= (spec.motion ? spec.motion->trigger_distance : 2.0);
      }
      if (start) {
        st.triggered = true;
        st.t_trigger = w.t;
        w.new_triggers.push_back(mi);
      }
      w.update_mover(mi);
      continue;
    }
    if (!st.triggered && w.box(static_cast<int>(i)).distance_to(car_pose.p) <= spec.motion->trigger_distance) {
      st.triggered = true;
      st.t_trigger = w.t;
      w.new_triggers.push_back(static_cast<int>(i));
    }
    w.update_mover(static_cast<int>(i));
  }
  w.place_movers();

  // Place the car, then let Box2D pair and test the fixtures at these transforms.
  w.car->SetTransform(to_b2(car_pose.p), static_cast<float>(car_pose.theta));
  w.car->SetLinearVelocity(to_b2(car_velocity));
  w.listener.t = w.t;
  w.b2->Step(static_cast<float>(dt), 1, 1);

  // Step integrated the car and movers by their velocities: put them back at time t, so ray
  // casts and contacts see the true state.
  w.place_movers();
  w.car->SetTransform(to_b2(car_pose.p), static_cast<float>(car_pose.theta));

  // Deterministic order: by obstacle, one event per obstacle.
  std::sort(w.new_contacts.begin(), w.new_contacts.end(),
            [](const ContactEvent& a, const ContactEvent& b) { return a.obstacle < b.obstacle; });
  w.new_contacts.erase(std::unique(w.new_contacts.begin(), w.new_contacts.end(),
                                   [](const ContactEvent& a, const ContactEvent& b) { return a.obstacle == b.obstacle; }),
                       w.new_contacts.end());
}

double World::time() const { return impl_->t; }
int World::obstacle_count() const { return static_cast<int>(impl_->obstacles.size()); }
OrientedBox World::obstacle_box(int i) const { return impl_->box(i); }
Pose World::obstacle_pose(int i) const {
  if (impl_->v2[static_cast<std::size_t>(i)]) return impl_->obstacles[static_cast<std::size_t>(i)].pose;
  const OrientedBox b = impl_->box(i);
  return {b.c, b.yaw};
}
bool World::obstacle_is_box(int i) const {
  return impl_->scenario.obstacles[static_cast<std::size_t>(i)].shape.kind == ShapeSpec::Kind::kBox;
}
const ObstacleSpec& World::obstacle_spec(int i) const { return impl_->scenario.obstacles[static_cast<std::size_t>(i)]; }
void World::obstacle_pieces(int i, std::vector<ShapePiece>& out) const {
  if (!impl_->v2[static_cast<std::size_t>(i)]) {
    shape_pieces(impl_->scenario.obstacles[static_cast<std::size_t>(i)], obstacle_pose(i), out);
    return;
  }
  out = impl_->pieces(i);
}
void World::set_visibility_test(std::function<bool(const Pose&, int)> test) { impl_->visible_test = std::move(test); }
Vec2 World::obstacle_velocity(int i) const { return impl_->velocity(i); }
bool World::obstacle_triggered(int i) const { return impl_->obstacles[static_cast<std::size_t>(i)].triggered; }

double World::obstacle_trigger_time(int i) const {
  const ObstacleState& st = impl_->obstacles[static_cast<std::size_t>(i)];
  return st.triggered ? st.t_trigger : std::numeric_limits<double>::quiet_NaN();
}

const std::vector<ContactEvent>& World::new_contacts() const { return impl_->new_contacts; }
const std::vector<int>& World::new_triggers() const { return impl_->new_triggers; }

std::vector<int> World::touching() const {
  std::vector<int> out;
  for (b2ContactEdge* e = impl_->car->GetContactList(); e; e = e->next) {
    if (!e->contact->IsTouching()) continue;
    const int ia = obstacle_of(e->contact->GetFixtureA());
    const int ib = obstacle_of(e->contact->GetFixtureB());
    out.push_back(ia < 0 ? ib : ia);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

double World::obstacle_distance(int i, const OrientedBox& footprint) const {
  const Impl& w = *impl_;
  return w.scenario.obstacles[static_cast<std::size_t>(i)].shape.kind != ShapeSpec::Kind::kBox
             ? pieces_box_distance(w.pieces(i), footprint)
             : box_distance(footprint, w.box(i));
}

double World::clearance(const OrientedBox& footprint, int* nearest) const {
  const Impl& w = *impl_;
  double best = std::numeric_limits<double>::infinity();
  int best_i = -1;
  // Keeps the smallest (distance, index) pair: the lowest index among equal distances, as a
  // plain loop over the obstacles in index order would.
  const auto consider = [&](int i) {
    const double d = obstacle_distance(i, footprint);
    if (d < best || (d == best && i < best_i)) {
      best = d;
      best_i = i;
    }
  };
  for (const int i : w.movers) consider(i);
  // Static obstacles through the grid, in rings of doubling radius: once the best distance is
  // within the radius searched, every obstacle outside it (bounding-box distance > radius ≥
  // best, so true distance > best) cannot be nearer or tie. kSlack absorbs rounding between the
  // bounding-box bound and box_distance, so the pruning never changes the result.
  constexpr double kSlack = 1e-9;
  if (!w.static_grid.empty()) {
    const Aabb q = Aabb::of(footprint);
    const double reach = w.static_grid.reach(q);
    for (double r = 2.0;; r *= 2.0) {
      w.static_grid.query(q, r, w.near);
      for (const int i : w.near) {
        if (Aabb::of(w.box(i)).distance_to(q) > best + kSlack) continue;  // a lower bound: cannot win
        consider(i);
      }
      if (best + kSlack <= r || r >= reach) break;
    }
  }
  if (nearest && best_i >= 0) *nearest = best_i;
  return best;
}

void World::obstacles_near(Vec2 p, double r, std::vector<int>& out) const {
  const Impl& w = *impl_;
  const Aabb q{p, p};
  w.static_grid.query(q, r, out);
  for (const int i : w.movers)
    if (Aabb::of(w.box(i)).distance_to(q) <= r) out.push_back(i);
  std::sort(out.begin(), out.end());
}

RayHit World::ray_cast(Vec2 a, Vec2 b) const {
  ClosestObstacleRay cb;
  cb.hit.point = b;
  // Box2D asserts on a zero-length ray; a point sees nothing.
  const b2Vec2 a2 = to_b2(a), b2v = to_b2(b);
  if ((b2v - a2).LengthSquared() <= 0.0f) return cb.hit;
  impl_->b2->RayCast(&cb, a2, b2v);
  return cb.hit;
}

}  // namespace occnav
