#include "rbfnav/world/grid_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rbfnav {

namespace {

// Touch tolerance in cells: a point within this of a blocked cell touches it.
// Rounding of map-unit coordinates is far below it; a real gap is far above.
constexpr double kTouch = 1e-9;
constexpr std::int64_t kFar = std::int64_t{1} << 50;

// Felzenszwalb and Huttenlocher's 1D squared Euclidean distance transform of
// the sampled function f (kFar where no site), in place, exact in integers.
void distance_transform_1d(std::vector<std::int64_t>& f, std::vector<std::int64_t>& d,
                           std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  d.resize(n);
  v.resize(n);
  z.resize(n + 1);
  auto intersection = [&](int q, int p) {
    return (static_cast<double>(f[q] + std::int64_t{q} * q) - static_cast<double>(f[p] + std::int64_t{p} * p)) /
           (2.0 * (q - p));
  };
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kFar) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -std::numeric_limits<double>::infinity();
      z[1] = std::numeric_limits<double>::infinity();
      continue;
    }
    double s = intersection(q, v[k]);
    while (s <= z[k]) s = intersection(q, v[--k]);  // z[0] = -inf stops it
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0) {
    std::fill(d.begin(), d.end(), kFar);
  } else {
    int m = 0;
    for (int q = 0; q < n; ++q) {
      while (z[m + 1] < q) ++m;
      const std::int64_t dq = q - v[m];
      d[q] = dq * dq + f[v[m]];
    }
  }
  f.swap(d);
}

// 2D squared EDT of a w x h grid of sites (site[idx] true), row-major.
std::vector<std::int64_t> distance_transform_2d(int w, int h, const std::vector<bool>& site) {
  std::vector<std::int64_t> g(static_cast<std::size_t>(w) * h);
  std::vector<std::int64_t> f, d;
  std::vector<int> v;
  std::vector<double> z;
  f.resize(h);
  for (int i = 0; i < w; ++i) {  // columns
    f.assign(h, 0);
    for (int j = 0; j < h; ++j) f[j] = site[static_cast<std::size_t>(j) * w + i] ? 0 : kFar;
    distance_transform_1d(f, d, v, z);
    for (int j = 0; j < h; ++j) g[static_cast<std::size_t>(j) * w + i] = f[j];
  }
  for (int j = 0; j < h; ++j) {  // rows
    f.assign(g.begin() + static_cast<std::ptrdiff_t>(j) * w, g.begin() + static_cast<std::ptrdiff_t>(j + 1) * w);
    distance_transform_1d(f, d, v, z);
    std::copy(f.begin(), f.end(), g.begin() + static_cast<std::ptrdiff_t>(j) * w);
  }
  return g;
}

std::uint32_t clamp_u32(std::int64_t x) {
  return static_cast<std::uint32_t>(std::min<std::int64_t>(x, std::numeric_limits<std::uint32_t>::max()));
}

}  // namespace

GridWorld::GridWorld(int width, int height, double cell_size, Vec2 origin, std::vector<std::uint8_t> blocked)
    : width_(width), height_(height), cell_(cell_size), origin_(origin), blocked_(std::move(blocked)) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("grid world: empty grid");
  if (!(cell_size > 0.0)) throw std::invalid_argument("grid world: cell size must be > 0");
  if (blocked_.size() != static_cast<std::size_t>(width) * height)
    throw std::invalid_argument("grid world: " + std::to_string(blocked_.size()) + " cells for " +
                                std::to_string(width) + " x " + std::to_string(height));
  const int pw = width + 2, ph = height + 2;
  std::vector<bool> site(static_cast<std::size_t>(pw) * ph, true);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) site[padded(i, j)] = cell_blocked(i, j);
  const std::vector<std::int64_t> free_sq = distance_transform_2d(pw, ph, site);
  free_edt_sq_.resize(free_sq.size());
  std::transform(free_sq.begin(), free_sq.end(), free_edt_sq_.begin(), clamp_u32);

  std::vector<bool> free_site(static_cast<std::size_t>(width) * height);
  for (std::size_t k = 0; k < free_site.size(); ++k) free_site[k] = blocked_[k] == 0;
  free_cells_ = static_cast<std::size_t>(std::count(free_site.begin(), free_site.end(), true));
  const std::vector<std::int64_t> blocked_sq = distance_transform_2d(width, height, free_site);
  blocked_edt_sq_.resize(blocked_sq.size());
  std::transform(blocked_sq.begin(), blocked_sq.end(), blocked_edt_sq_.begin(), clamp_u32);

  // 4-connected components of the free cells, by an explicit-stack fill.
  component_.assign(blocked_.size(), -1);
  std::vector<std::size_t> stack;
  std::int32_t label = 0;
  for (std::size_t s = 0; s < component_.size(); ++s) {
    if (blocked_[s] != 0 || component_[s] >= 0) continue;
    component_[s] = label;
    stack.push_back(s);
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      const int i = static_cast<int>(k % width), j = static_cast<int>(k / width);
      const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
      for (int n = 0; n < 4; ++n) {
        const int a = i + di[n], b = j + dj[n];
        if (cell_blocked(a, b)) continue;
        const std::size_t kk = static_cast<std::size_t>(b) * width + a;
        if (component_[kk] >= 0) continue;
        component_[kk] = label;
        stack.push_back(kk);
      }
    }
    ++label;
  }
}

Box GridWorld::bounds() const {
  return {origin_, {origin_.x + width_ * cell_, origin_.y + height_ * cell_}};
}

std::optional<Cell> GridWorld::cell_of(Vec2 p) const {
  const double u = std::floor((p.x - origin_.x) / cell_), v = std::floor((p.y - origin_.y) / cell_);
  if (!(u >= 0 && v >= 0 && u < width_ && v < height_)) return std::nullopt;
  return Cell{static_cast<int>(u), static_cast<int>(v)};
}

bool GridWorld::blocked(Vec2 p) const {
  const double u = (p.x - origin_.x) / cell_, v = (p.y - origin_.y) / cell_;
  if (!(u > kTouch && v > kTouch && u < width_ - kTouch && v < height_ - kTouch)) return true;
  // Off every grid line, the common case: p touches one cell (the same
  // test as the ranges below, without their floor and ceil; u, v > 0, so a
  // cast is the floor).
  if (const int i = static_cast<int>(u), j = static_cast<int>(v);
      u - kTouch > i && u + kTouch < i + 1 && v - kTouch > j && v + kTouch < j + 1)
    return blocked_[static_cast<std::size_t>(j) * width_ + i] != 0;
  const int i0 = ceil_to_int(u - kTouch) - 1, i1 = floor_to_int(u + kTouch);
  const int j0 = ceil_to_int(v - kTouch) - 1, j1 = floor_to_int(v + kTouch);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      if (cell_blocked(i, j)) return true;
  return false;
}

bool GridWorld::segment_free(Vec2 a, Vec2 b) const {
  // In cell coordinates, column by column: the closed segment meets the
  // closed cells (i, j) with j between its lowest and highest y over the
  // column's x-interval (widened by the touch tolerance).
  double ax = (a.x - origin_.x) / cell_, ay = (a.y - origin_.y) / cell_;
  double bx = (b.x - origin_.x) / cell_, by = (b.y - origin_.y) / cell_;
  if (blocked(a) || blocked(b)) return false;
  if (ax > bx) {
    std::swap(ax, bx);
    std::swap(ay, by);
  }
  const double dx = bx - ax;
  const int i0 = ceil_to_int(ax - kTouch) - 1, i1 = floor_to_int(bx + kTouch);
  for (int i = i0; i <= i1; ++i) {
    double ylo, yhi;
    if (dx <= kTouch) {
      ylo = std::min(ay, by);
      yhi = std::max(ay, by);
    } else {
      const double x0 = std::max(ax, static_cast<double>(i) - kTouch);
      const double x1 = std::min(bx, static_cast<double>(i + 1) + kTouch);
      const double y0 = ay + (by - ay) * ((x0 - ax) / dx), y1 = ay + (by - ay) * ((x1 - ax) / dx);
      ylo = std::min(y0, y1);
      yhi = std::max(y0, y1);
    }
    const int j0 = ceil_to_int(ylo - kTouch) - 1, j1 = floor_to_int(yhi + kTouch);
    for (int j = j0; j <= j1; ++j)
      if (cell_blocked(i, j)) return false;
  }
  return true;
}

bool GridWorld::segment_clear(Vec2 a, Vec2 b) const {
  const double ax = (a.x - origin_.x) / cell_, ay = (a.y - origin_.y) / cell_;
  const double dx = (b.x - a.x) / cell_, dy = (b.y - a.y) / cell_;
  const Box box{{0.0, 0.0}, {static_cast<double>(width_), static_cast<double>(height_)}};
  if (!box.contains({ax, ay}) || !box.contains({ax + dx, ay + dy})) return false;
  // The parameters t in [0, 1] where the segment crosses grid lines, in
  // order; between two of them it stays in one cell (or on one line).
  std::vector<double> ts{0.0, 1.0};
  auto crossings = [&](double from, double d) {
    if (std::abs(d) < kTouch) return;
    const double lo = std::min(from, from + d), hi = std::max(from, from + d);
    for (double k = std::ceil(lo); k <= hi; k += 1.0) ts.push_back((k - from) / d);
  };
  crossings(ax, dx);
  crossings(ay, dy);
  std::sort(ts.begin(), ts.end());
  auto near_int = [](double u) { return std::abs(u - std::round(u)) < kTouch; };
  auto piece_blocked = [&](double t) {  // the point at t lies inside a piece
    const double u = ax + t * dx, v = ay + t * dy;
    const bool on_x = near_int(u), on_y = near_int(v);
    const int i = floor_to_int(u), j = floor_to_int(v);
    if (on_x && on_y) return false;  // a lone corner point: checked below
    if (on_x) {  // along a vertical line: blocked if both sides are
      const int k = static_cast<int>(std::round(u));
      return cell_blocked(k - 1, j) && cell_blocked(k, j);
    }
    if (on_y) {
      const int k = static_cast<int>(std::round(v));
      return cell_blocked(i, k - 1) && cell_blocked(i, k);
    }
    return cell_blocked(i, j);
  };
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    if (ts[k + 1] - ts[k] > 1e-12 && piece_blocked(0.5 * (ts[k] + ts[k + 1]))) return false;
    // Through a corner with both side cells blocked: a gap of width zero.
    const double t = ts[k + 1];
    if (t >= 1.0 - 1e-12) break;
    if (t <= 1e-12) continue;  // starting at a corner is not passing it
    const double u = ax + t * dx, v = ay + t * dy;
    if (near_int(u) && near_int(v) && std::abs(dx) >= kTouch && std::abs(dy) >= kTouch) {
      const int ci = static_cast<int>(std::round(u)), cj = static_cast<int>(std::round(v));
      const int bx = dx > 0 ? ci - 1 : ci, ax_ = dx > 0 ? ci : ci - 1;  // cell columns before / after
      const int by = dy > 0 ? cj - 1 : cj, ay_ = dy > 0 ? cj : cj - 1;
      if (cell_blocked(ax_, by) && cell_blocked(bx, ay_)) return false;
    }
  }
  return true;
}

bool GridWorld::nothing_within(Vec2 from, double max) const {
  // No blocked square (nor the ring around the grid) within max of from,
  // touch tolerance included, by the distance transform's bound: a walk
  // would find none.
  return max > 0.0 && clearance_lower_bound(from) > max + 1e-6 * cell_;
}

double GridWorld::ray_length(Vec2 from, Vec2 dir, double max) const {
  return nothing_within(from, max) ? max : walk_ray(from, dir, max);
}

void GridWorld::ray_lengths(Vec2 from, std::span<const Vec2> dirs, double max, std::span<double> out) const {
  // In open space most scans end here: one lookup, not a walk per ray.
  const bool clear = nothing_within(from, max);
  for (std::size_t k = 0; k < dirs.size(); ++k) out[k] = clear ? max : walk_ray(from, dirs[k], max);
}

double GridWorld::walk_ray(Vec2 from, Vec2 dir, double max) const {
  if (!(max > 0.0) || blocked(from)) return 0.0;
  // Cell coordinates; t runs in cells along the ray (dir is a unit vector).
  const double ax = (from.x - origin_.x) / cell_, ay = (from.y - origin_.y) / cell_;
  const double tmax = max / cell_;
  constexpr double kFlat = 1e-12;  // a direction component this small is 0
  const double dx = std::abs(dir.x) < kFlat ? 0.0 : dir.x, dy = std::abs(dir.y) < kFlat ? 0.0 : dir.y;
  // The parameter where the ray enters cell (i, j)'s closed square, widened
  // by the touch tolerance as every other query has it (the slab method).
  auto entry = [&](int i, int j) {
    return ray_box_entry({ax, ay}, {dx, dy}, Box{{i - kTouch, j - kTouch}, {i + 1 + kTouch, j + 1 + kTouch}}, tmax);
  };
  const double bx = ax + tmax * dx;
  // The columns the ray touches, in its order; within a column, the rows.
  const int step_i = dx < 0 ? -1 : 1;
  const int first_i = dx < 0 ? floor_to_int(ax + kTouch) : ceil_to_int(ax - kTouch) - 1;
  const int last_i = dx < 0 ? ceil_to_int(bx - kTouch) - 1 : floor_to_int(bx + kTouch);
  double best = std::numeric_limits<double>::infinity();
  auto try_cell = [&](int i, int j) {  // false if the ray only grazes the row range's rounding
    const double e = entry(i, j);
    best = std::min(best, e);
    return e != std::numeric_limits<double>::infinity();
  };
  for (int i = first_i; dx < 0 ? i >= last_i : i <= last_i; i += step_i) {
    // Where the ray is within the column (widened), as parameters.
    double c0 = 0.0, c1 = tmax;
    if (dx != 0.0) {
      double s0 = (i - kTouch - ax) / dx, s1 = (i + 1 + kTouch - ax) / dx;
      if (s0 > s1) std::swap(s0, s1);
      c0 = std::max(c0, s0);
      c1 = std::min(c1, s1);
    }
    if (c0 > best) break;  // every later cell is entered later
    if (c0 > c1) continue;
    const double y0 = ay + c0 * dy, y1 = ay + c1 * dy;
    const int j_lo = ceil_to_int(std::min(y0, y1) - kTouch) - 1;
    const int j_hi = floor_to_int(std::max(y0, y1) + kTouch);
    if (dy >= 0) {
      for (int j = j_lo; j <= j_hi; ++j)
        if (cell_blocked(i, j) && try_cell(i, j)) break;  // the column's later rows are entered later
    } else {
      for (int j = j_hi; j >= j_lo; --j)
        if (cell_blocked(i, j) && try_cell(i, j)) break;
    }
  }
  if (best == std::numeric_limits<double>::infinity()) return max;
  // Just short of the touch, so that segment_free holds up to it.
  return std::clamp(best * cell_ - 1e-9 * max, 0.0, max);
}

double GridWorld::segment_clearance(Vec2 a, Vec2 b, double below) const {
  if (!segment_free(a, b)) return 0.0;
  // The bounds: inside a box the distance to its sides is concave, so its
  // minimum along the segment is at an end.
  const Box box = bounds();
  auto to_bounds = [&](Vec2 p) { return std::min({p.x - box.lo.x, box.hi.x - p.x, p.y - box.lo.y, box.hi.y - p.y}); };
  double best = std::min({below, to_bounds(a), to_bounds(b), clearance(a), clearance(b)});
  // Every blocked square nearer than best lies within best of the segment:
  // in its bounding box widened by best.
  const double lo_x = std::min(a.x, b.x) - best, hi_x = std::max(a.x, b.x) + best;
  const double lo_y = std::min(a.y, b.y) - best, hi_y = std::max(a.y, b.y) + best;
  const int i0 = std::max(0, floor_to_int((lo_x - origin_.x) / cell_));
  const int i1 = std::min(width_ - 1, floor_to_int((hi_x - origin_.x) / cell_));
  const int j0 = std::max(0, floor_to_int((lo_y - origin_.y) / cell_));
  const int j1 = std::min(height_ - 1, floor_to_int((hi_y - origin_.y) / cell_));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      if (!cell_blocked(i, j)) continue;
      const Box c{{origin_.x + i * cell_, origin_.y + j * cell_}, {origin_.x + (i + 1) * cell_, origin_.y + (j + 1) * cell_}};
      best = std::min(best, segment_box_distance(a, b, c));
    }
  return best;
}

GridWorld::Located GridWorld::locate(Vec2 p) const {
  const double u = (p.x - origin_.x) / cell_, v = (p.y - origin_.y) / cell_;
  return {u, v, std::clamp(floor_to_int(u), 0, width_ - 1),
          std::clamp(floor_to_int(v), 0, height_ - 1)};
}

double GridWorld::square_distance_cells(double u, double v, int i, int j) const {
  const double ex = std::max(std::abs(u - (i + 0.5)) - 0.5, 0.0);
  const double ey = std::max(std::abs(v - (j + 0.5)) - 0.5, 0.0);
  return std::sqrt(ex * ex + ey * ey);
}

double GridWorld::clearance(Vec2 p) const {
  if (blocked(p)) return 0.0;
  const auto [u, v, i, j] = locate(p);
  // Every blocked centre is >= D from this cell's centre, so every blocked
  // square is >= D - sqrt(2) from p, and the one at D is <= D + 0.21 from p:
  // the nearest square has its centre in the annulus D <= r <= D + 1.62.
  const std::int64_t d_sq = free_edt_sq_[padded(i, j)];
  const double hi = std::sqrt(static_cast<double>(d_sq)) + 1.63;
  const std::int64_t hi_sq = static_cast<std::int64_t>(std::floor(hi * hi));
  const int r = ceil_to_int(hi);
  double best = std::numeric_limits<double>::infinity();
  for (int dy = -r; dy <= r; ++dy) {
    const std::int64_t dy2 = std::int64_t{dy} * dy;
    if (dy2 > hi_sq) continue;
    const std::int64_t lo2 = d_sq - dy2;
    int dx_min = 0;
    if (lo2 > 0) {
      dx_min = static_cast<int>(std::sqrt(static_cast<double>(lo2)));
      while (std::int64_t{dx_min} * dx_min < lo2) ++dx_min;
      while (dx_min > 0 && std::int64_t{dx_min - 1} * (dx_min - 1) >= lo2) --dx_min;
    }
    int dx_max = static_cast<int>(std::sqrt(static_cast<double>(hi_sq - dy2)));
    while (std::int64_t{dx_max} * dx_max + dy2 > hi_sq) --dx_max;
    for (int dx = dx_min; dx <= dx_max; ++dx) {
      if (cell_blocked(i + dx, j + dy)) best = std::min(best, square_distance_cells(u, v, i + dx, j + dy));
      if (dx != 0 && cell_blocked(i - dx, j + dy))
        best = std::min(best, square_distance_cells(u, v, i - dx, j + dy));
    }
  }
  return best * cell_;
}

double GridWorld::clearance_lower_bound(Vec2 p) const {
  if (blocked(p)) return 0.0;
  const auto [u, v, i, j] = locate(p);
  // Every blocked square is >= D - |p - c| - sqrt(2)/2 from p.
  const double d = std::sqrt(static_cast<double>(free_edt_sq_[padded(i, j)]));
  const double off = std::hypot(u - (i + 0.5), v - (j + 0.5));
  return std::max(0.0, d - off - 0.5 * std::sqrt(2.0)) * cell_;
}

bool GridWorld::same_component(Vec2 a, Vec2 b) const {
  if (blocked(a) || blocked(b)) return false;
  const auto ca = cell_of(a), cb = cell_of(b);
  return ca && cb && component(*ca) == component(*cb);
}

std::int32_t GridWorld::component(Cell c) const {
  if (cell_blocked(c.i, c.j)) return -1;
  return component_[static_cast<std::size_t>(c.j) * width_ + c.i];
}

double GridWorld::obstacle_depth_lower_bound(Vec2 p) const {
  const auto [u, v, i, j] = locate(p);
  if (!cell_blocked(i, j)) return 0.0;
  // A lower bound: the nearest free centre is D away from this centre, so
  // any free square is at least D - sqrt(2) from p.
  const double d = std::sqrt(static_cast<double>(blocked_edt_sq_[static_cast<std::size_t>(j) * width_ + i]));
  return std::max(0.0, d - std::sqrt(2.0)) * cell_;
}

std::size_t GridWorld::memory_bytes() const {
  return blocked_.capacity() * sizeof(std::uint8_t) + free_edt_sq_.capacity() * sizeof(std::uint32_t) +
         blocked_edt_sq_.capacity() * sizeof(std::uint32_t) + component_.capacity() * sizeof(std::int32_t);
}

}  // namespace rbfnav
