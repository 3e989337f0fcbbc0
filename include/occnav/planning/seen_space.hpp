// Seen space and blind hiding points: where a hidden obstacle can be that no shadow accounts for.
//
// The risk regions of risk_regions.hpp sit on the shadow edges of visible occluders, where a
// hidden obstacle that leaves the shadow is seen (Assumption 1) and the robot can react. A
// sensor with a limited field of view has a second kind of unseen space. A mover waiting behind a
// block beside the route is in the block's shadow while the robot approaches; when the robot
// draws level with the block, the block and the space behind it have left the view cone (a 51°
// one long before) without that space ever having been seen, and the mover can cross into the
// robot's path from outside the view, unseen until it is there. Likewise a block the robot saw at
// rest and remembers (obstacle_memory.hpp) may be a mover that starts once it is out of view.
//
// SeenSpace keeps, for each cell of a grid of `cell`-sized squares (a ring buffer of `window`²
// cells around the robot, so memory is bounded on any route length), whether the sensor has
// seen it since the episode began, or has had it in view only behind an obstacle (shadowed), or
// neither. update() casts rays across the field of view, no farther apart than half a cell at the
// range: a cell is seen when a ray passes within a quarter cell of its centre before entering
// any obstacle of the observation (visible or remembered), shadowed when a ray crosses it after
// entering one. The first update looks all around (the robot has stood at its start); with a
// full 360° view there is nothing to do.
//
// blind_points() returns, nearest first:
//   * up to `points` frontier points: centres of shadowed, never-seen cells that border a seen
//     cell, outside the current field of view (a frontier cell inside the view cone is a shadow
//     or the range limit: the shadow-edge risk regions cover it), not behind the robot's centre,
//     within `reach`, with room for a hidden obstacle (its inscribed disc, from the observation's
//     default_obstacle_size, overlaps no known obstacle: hiding_room.hpp's clearance) and an
//     occluder close enough to hide behind (that clearance at most r_in + hide_distance·2·r_in),
//     at least one hidden-obstacle width apart;
//   * up to `remembered_points` remembered obstacles of a mover's size (bounding radius at most
//     twice the default size's) that are out of view, ahead of the robot's centre and within
//     `reach`, at their centres with their own bounding radius.
// The planner turns each into a risk circle: compute_blind_risk_regions in risk_regions.hpp.
// None of it is the paper's; the CMPC family's parameters blind_points and blind_remembered
// (default 2 each; 0 and the paper-literal preset turn it off) set it, and README ("Seen movers
// and blind points", Robustness) gives what it changes.
#pragma once

#include <cstdint>
#include <vector>

#include "occnav/core/geometry.hpp"
#include "occnav/planning/observation.hpp"

namespace occnav {

// How much longer than the default obstacle's longer side a remembered obstacle's longer side may
// be and still count as a possible mover (SeenSpaceParams::mover_sides): a quarter.
inline constexpr double kMoverSideSlack = 1.25;

struct SeenSpaceParams {
  double cell = 0.5;    // edge of a grid cell, m
  int window = 256;     // cells per side of the ring buffer (128 m at 0.5 m; a power of two wraps by a mask)
  int points = 2;       // most blind hiding points returned from the seen-space frontier
  int remembered_points = 2;  // most remembered obstacles returned as blind points
  // A remembered obstacle counts as a mover's size only when also its longer side is at most
  // kMoverSideSlack × the default obstacle's longer side (false: the bounding radius alone).
  bool mover_sides = false;
  double reach = 10.0;  // search radius around the robot's centre, m
  // Farthest a hidden obstacle's edge is from the nearest known obstacle, in hidden-obstacle
  // widths (its inscribed diameter): a hidden obstacle waits behind an occluder.
  double hide_distance = 1.0;
};

// One blind hiding point: where a hidden obstacle's centre may be.
struct BlindPoint {
  Vec2 p;               // world frame, m
  double distance = 0;  // from the robot's centre, m
  std::int64_t key = 0; // the cell's identity (stable while the cell stays the same), or
                        // kRememberedKey + the obstacle's id
  double radius = 0;    // the hidden obstacle's bounding radius, m; 0: the default size's
};

// BlindPoint::key of a remembered obstacle: this plus its id (cells use the 24 bits below).
inline constexpr std::int64_t kRememberedKey = std::int64_t{1} << 24;

class SeenSpace {
 public:
  explicit SeenSpace(SeenSpaceParams p = {});
  const SeenSpaceParams& params() const { return params_; }
  void clear();
  // Marks the cells seen from obs.pose (range, field of view, rays stopped by obs.obstacles).
  // Nothing to do with a full 360° view (no blind point is ever returned then).
  void update(const Observation& obs);
  // True when the cell containing `p` has been seen (and is still in the window).
  bool seen(Vec2 p) const;
  // Blind hiding points of `obs` under the rules above, nearest first; `out` is cleared.
  void blind_points(const Observation& obs, std::vector<BlindPoint>& out) const;
  // Cells marked seen so far (for tests).
  std::size_t seen_count() const { return seen_count_; }

 private:
  static constexpr std::uint8_t kUnknown = 0;   // never in view
  static constexpr std::uint8_t kShadowed = 1;  // in view only behind an obstacle, never seen
  static constexpr std::uint8_t kSeen = 2;
  struct Cell {
    std::int32_t ix = 0;
    std::int32_t iy = 0;
    std::uint8_t state = kUnknown;
  };
  std::uint8_t state(std::int32_t ix, std::int32_t iy) const;
  std::int32_t index_of(double x) const;
  const Cell& slot(std::int32_t ix, std::int32_t iy) const;
  Cell& slot(std::int32_t ix, std::int32_t iy);
  bool seen_cell(std::int32_t ix, std::int32_t iy) const;
  void mark(std::int32_t ix, std::int32_t iy, std::uint8_t st);
  // The frontier points of blind_points(), appended to `out`.
  void frontier_points(const Observation& obs, Vec2 heading, double fov, double reach, std::vector<BlindPoint>& out) const;

  SeenSpaceParams params_;
  double inv_cell_ = 2.0;  // 1 / params_.cell
  std::vector<Cell> cells_;
  std::size_t seen_count_ = 0;
  bool looked_ = false;  // the first update (all around) is done
  mutable std::vector<BlindPoint> candidates_;
  mutable std::vector<int> near_;
};

}  // namespace occnav
