// A uniform grid over axis-aligned bounding boxes, for the simulator's queries whose cost would
// otherwise grow with the obstacle count: the clearance of the car to the nearest static block
// and the static blocks within sensor range. Built once per world from the static obstacles
// (movers are few and are checked one by one), queried every control step; no allocation in a
// query once its output vector has grown. Queries keep a visit stamp: one grid serves one thread.
#pragma once

#include <cstdint>
#include <vector>

#include "occnav/core/geometry.hpp"

namespace occnav {

// Axis-aligned box [lo, hi], m.
struct Aabb {
  Vec2 lo, hi;
  static Aabb of(const OrientedBox& b);
  // Distance between two boxes (0 when they overlap), a lower bound of the distance between
  // any shapes they contain.
  double distance_to(const Aabb& o) const;
  Aabb expanded(double r) const { return {{lo.x - r, lo.y - r}, {hi.x + r, hi.y + r}}; }
};

class SpatialGrid {
 public:
  // Items are numbered by their position in `items`; `ids[k]` is what queries report for item k.
  // The cell size is `cell` (m), enlarged where the extent would need more than `max_cells`.
  void build(const std::vector<Aabb>& items, const std::vector<int>& ids, double cell = 2.0,
             long max_cells = 1L << 20);
  bool empty() const { return items_.empty(); }
  // Ids of the items whose box comes within `r` of `q` (Aabb distance ≤ r), ascending.
  void query(const Aabb& q, double r, std::vector<int>& out) const;
  // Half the diagonal of the grid's extent plus one cell: a query radius beyond which every
  // item is reported.
  double reach(const Aabb& q) const;

 private:
  std::vector<Aabb> items_;
  std::vector<int> ids_;
  Vec2 origin_;
  double cell_ = 2.0;
  int nx_ = 0, ny_ = 0;
  std::vector<int> cell_start_;   // CSR: items of cell c are entries [cell_start_[c], cell_start_[c+1])
  std::vector<int> cell_items_;
  mutable std::vector<std::uint32_t> stamp_;  // per item: the query that last visited it
  mutable std::uint32_t query_count_ = 0;
};

}  // namespace occnav
