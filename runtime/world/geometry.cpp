#include "construe/world/geometry.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>

namespace construe::world {

namespace {

namespace bg = boost::geometry;
using Point = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<Point, /*clockwise=*/false, /*closed=*/true>;
using Segment = bg::model::segment<Point>;

Polygon polygon_of(const Footprint& f) {
  Polygon p;
  for (const Vec2 c : corners(f))
    bg::append(p.outer(), Point(c.x, c.y));
  const Vec2 first = corners(f)[0];
  bg::append(p.outer(), Point(first.x, first.y));
  return p;
}

}  // namespace

double wrap_angle(double angle) {
  double a = std::remainder(angle, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

std::array<Vec2, 4> corners(const Footprint& f) {
  const double h = f.side / 2.0;
  const std::array<Vec2, 4> local{Vec2{h, -h}, Vec2{h, h}, Vec2{-h, h}, Vec2{-h, -h}};
  std::array<Vec2, 4> out{};
  for (std::size_t i = 0; i < local.size(); ++i)
    out[i] = f.center + rotate(local[i], f.yaw);
  return out;
}

double distance(const Footprint& f, Vec2 point) {
  // In the square's own frame the distance is that to an axis-aligned box.
  const Vec2 local = rotate(point - f.center, -f.yaw);
  const double h = f.side / 2.0;
  const double dx = std::max(std::abs(local.x) - h, 0.0);
  const double dy = std::max(std::abs(local.y) - h, 0.0);
  return std::hypot(dx, dy);
}

double distance(const Footprint& a, const Footprint& b) {
  return bg::distance(polygon_of(a), polygon_of(b));
}

double distance(const Footprint& f, Vec2 a, Vec2 b) {
  return bg::distance(Segment(Point(a.x, a.y), Point(b.x, b.y)), polygon_of(f));
}

bool overlaps(const Footprint& a, const Footprint& b, double tolerance) {
  const Footprint sa{a.center, std::max(a.side - 2.0 * tolerance, 0.0), a.yaw};
  const Footprint sb{b.center, std::max(b.side - 2.0 * tolerance, 0.0), b.yaw};
  return bg::intersects(polygon_of(sa), polygon_of(sb));
}

double wall_clearance(const Room& room, Vec2 point) {
  return std::min(
      {point.x - room.min_x, room.max_x - point.x, point.y - room.min_y, room.max_y - point.y});
}

double wall_clearance(const Room& room, const Footprint& f) {
  double least = wall_clearance(room, f.center);
  for (const Vec2 c : corners(f))
    least = std::min(least, wall_clearance(room, c));
  return least;
}

}  // namespace construe::world
