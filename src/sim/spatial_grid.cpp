#include "occnav/sim/spatial_grid.hpp"

#include <algorithm>
#include <cmath>

namespace occnav {

namespace {

// Cell index of coordinate v (m from the origin) on an axis of n cells, clamped in double first
// so that far or non-finite coordinates never overflow the integer conversion.
int cell_of(double v, double cell, int n) {
  const double c = std::floor(v / cell);
  if (!(c >= 0.0)) return 0;  // also NaN
  if (c >= static_cast<double>(n - 1)) return n - 1;
  return static_cast<int>(c);
}

}  // namespace

Aabb Aabb::of(const OrientedBox& b) {
  Vec2 c[4];
  b.corners(c);
  Aabb a{c[0], c[0]};
  for (int i = 1; i < 4; ++i) {
    a.lo.x = std::min(a.lo.x, c[i].x);
    a.lo.y = std::min(a.lo.y, c[i].y);
    a.hi.x = std::max(a.hi.x, c[i].x);
    a.hi.y = std::max(a.hi.y, c[i].y);
  }
  return a;
}

double Aabb::distance_to(const Aabb& o) const {
  const double dx = std::max({0.0, o.lo.x - hi.x, lo.x - o.hi.x});
  const double dy = std::max({0.0, o.lo.y - hi.y, lo.y - o.hi.y});
  return std::hypot(dx, dy);
}

void SpatialGrid::build(const std::vector<Aabb>& items, const std::vector<int>& ids, double cell, long max_cells) {
  items_ = items;
  ids_ = ids;
  stamp_.assign(items_.size(), 0);
  query_count_ = 0;
  cell_start_.clear();
  cell_items_.clear();
  nx_ = ny_ = 0;
  if (items_.empty()) return;
  Aabb ext = items_[0];
  for (const Aabb& a : items_) {
    ext.lo.x = std::min(ext.lo.x, a.lo.x);
    ext.lo.y = std::min(ext.lo.y, a.lo.y);
    ext.hi.x = std::max(ext.hi.x, a.hi.x);
    ext.hi.y = std::max(ext.hi.y, a.hi.y);
  }
  const double w = std::max(ext.hi.x - ext.lo.x, 1e-6), h = std::max(ext.hi.y - ext.lo.y, 1e-6);
  cell_ = std::max(cell, std::sqrt(w * h / static_cast<double>(max_cells)));
  origin_ = ext.lo;
  nx_ = static_cast<int>(std::min<double>(std::floor(w / cell_) + 1.0, static_cast<double>(max_cells)));
  ny_ = static_cast<int>(std::min<double>(std::floor(h / cell_) + 1.0, static_cast<double>(max_cells)));
  // Two passes (count, then fill) into a compressed row layout: one allocation per array.
  const auto range = [&](const Aabb& a, int& x0, int& x1, int& y0, int& y1) {
    x0 = cell_of(a.lo.x - origin_.x, cell_, nx_);
    x1 = cell_of(a.hi.x - origin_.x, cell_, nx_);
    y0 = cell_of(a.lo.y - origin_.y, cell_, ny_);
    y1 = cell_of(a.hi.y - origin_.y, cell_, ny_);
  };
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (const Aabb& a : items_) {
    int x0, x1, y0, y1;
    range(a, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) ++cell_start_[static_cast<std::size_t>(y) * nx_ + x + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_items_.assign(static_cast<std::size_t>(cell_start_.back()), 0);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int k = 0; k < static_cast<int>(items_.size()); ++k) {
    int x0, x1, y0, y1;
    range(items_[k], x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) cell_items_[fill[static_cast<std::size_t>(y) * nx_ + x]++] = k;
  }
}

double SpatialGrid::reach(const Aabb& q) const {
  if (items_.empty()) return 0.0;
  const Vec2 far_lo = origin_, far_hi = origin_ + Vec2{nx_ * cell_, ny_ * cell_};
  const double dx = std::max(std::abs(far_hi.x - q.lo.x), std::abs(q.hi.x - far_lo.x));
  const double dy = std::max(std::abs(far_hi.y - q.lo.y), std::abs(q.hi.y - far_lo.y));
  return std::hypot(dx, dy) + cell_;
}

void SpatialGrid::query(const Aabb& q, double r, std::vector<int>& out) const {
  out.clear();
  if (items_.empty()) return;
  if (++query_count_ == 0) {  // stamps wrapped around: start again
    std::fill(stamp_.begin(), stamp_.end(), 0);
    query_count_ = 1;
  }
  const Aabb e = q.expanded(r);
  // Outside the grid on one side: no cell can hold an item within r.
  if (e.hi.x < origin_.x || e.hi.y < origin_.y || e.lo.x > origin_.x + nx_ * cell_ || e.lo.y > origin_.y + ny_ * cell_)
    return;
  const int x0 = cell_of(e.lo.x - origin_.x, cell_, nx_), x1 = cell_of(e.hi.x - origin_.x, cell_, nx_);
  const int y0 = cell_of(e.lo.y - origin_.y, cell_, ny_), y1 = cell_of(e.hi.y - origin_.y, cell_, ny_);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
      for (int j = cell_start_[c]; j < cell_start_[c + 1]; ++j) {
        const int k = cell_items_[static_cast<std::size_t>(j)];
        if (stamp_[static_cast<std::size_t>(k)] == query_count_) continue;
        stamp_[static_cast<std::size_t>(k)] = query_count_;
        if (items_[static_cast<std::size_t>(k)].distance_to(q) <= r) out.push_back(ids_[static_cast<std::size_t>(k)]);
      }
    }
  std::sort(out.begin(), out.end());
}

}  // namespace occnav
