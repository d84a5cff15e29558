#include "spatial.hpp"

#include <algorithm>
#include <cmath>

#include "thresholds.hpp"

namespace construe::solver {

namespace {

using world::ObjectInfo;
using world::Vec2;

namespace th = thresholds;

// Whether the direction from `from` to `to` lies within the relation cone around `axis`.
bool in_cone(Vec2 from, Vec2 to, Vec2 axis) {
  const Vec2 d = to - from;
  const double n = world::norm(d);
  if (n == 0.0) return false;
  return world::dot(d, axis) >= std::cos(th::kConeHalfAngle) * n * world::norm(axis);
}

bool between(const ObjectInfo& o, const ObjectInfo& a, const ObjectInfo& b) {
  const Vec2 ab = b.pose.position() - a.pose.position();
  const double len2 = world::dot(ab, ab);
  if (len2 == 0.0) return false;
  const Vec2 ao = o.pose.position() - a.pose.position();
  const double t = world::dot(ao, ab) / len2;
  const double off = std::abs(world::cross(ab, ao)) / std::sqrt(len2);
  return t > 0.0 && t < 1.0 && off <= th::kBetweenHalfWidth;
}

Vec2 heading_axis(Relation r) {
  switch (r) {
    case Relation::north_of:
    case Relation::north_side:
      return {0.0, 1.0};
    case Relation::south_of:
    case Relation::south_side:
      return {0.0, -1.0};
    case Relation::east_of:
    case Relation::east_side:
      return {1.0, 0.0};
    default:
      return {-1.0, 0.0};
  }
}

}  // namespace

double gap(const ObjectInfo& a, const ObjectInfo& b) {
  return world::distance(a.footprint(), b.footprint());
}

std::optional<Vec2> relation_axis(Relation r, Vec2 landmark, Vec2 viewer) {
  switch (r) {
    case Relation::north_of:
    case Relation::south_of:
    case Relation::east_of:
    case Relation::west_of:
    case Relation::north_side:
    case Relation::south_side:
    case Relation::east_side:
    case Relation::west_side:
      return heading_axis(r);
    case Relation::behind:
    case Relation::in_front_of:
    case Relation::left_of:
    case Relation::right_of: {
      const Vec2 look = landmark - viewer;
      const double n = world::norm(look);
      if (n == 0.0) return std::nullopt;
      const Vec2 away = (1.0 / n) * look;
      if (r == Relation::behind) return away;
      if (r == Relation::in_front_of) return -1.0 * away;
      return world::rotate(away, r == Relation::left_of ? world::kPi / 2 : -world::kPi / 2);
    }
    default:
      return std::nullopt;
  }
}

bool relation_holds(Relation r, const ObjectInfo& o, const std::vector<ObjectInfo>& landmarks,
                    std::optional<Vec2> point, Vec2 viewer) {
  if (r == Relation::location) {
    return point && world::distance(o.footprint(), *point) <= th::kAtPointGap;
  }
  if (r == Relation::between) {
    return landmarks.size() == 2 && between(o, landmarks[0], landmarks[1]);
  }
  if (landmarks.empty()) return false;
  const ObjectInfo& l = landmarks.front();
  if (o.name == l.name) return false;
  switch (r) {
    case Relation::near:
      return gap(o, l) <= th::kNearGap;
    case Relation::at:
    case Relation::next_to:
      return gap(o, l) <= th::kNextToGap;
    default:
      break;
  }
  const auto axis = relation_axis(r, l.pose.position(), viewer);
  if (!axis || !in_cone(l.pose.position(), o.pose.position(), *axis)) return false;
  const bool side = r == Relation::north_side || r == Relation::south_side ||
                    r == Relation::east_side || r == Relation::west_side;
  const bool view = r == Relation::behind || r == Relation::in_front_of || r == Relation::left_of ||
                    r == Relation::right_of;
  if (side) return gap(o, l) <= th::kNearGap;
  if (view) return gap(o, l) <= th::kViewRelationGap;
  return true;
}

bool is_extreme(Relation r) {
  return r == Relation::closest_to || r == Relation::farthest_from;
}

std::vector<std::size_t> extreme_by_gap(Relation r, const std::vector<ObjectInfo>& among,
                                        const std::vector<ObjectInfo>& landmarks) {
  const bool closest = r == Relation::closest_to;
  // Each object's gap to the nearest of the landmarks; a landmark itself takes no part.
  std::vector<std::optional<double>> gaps(among.size());
  for (std::size_t i = 0; i < among.size(); ++i) {
    for (const ObjectInfo& l : landmarks) {
      if (among[i].name == l.name) {
        gaps[i].reset();
        break;
      }
      const double g = gap(among[i], l);
      if (!gaps[i] || g < *gaps[i]) gaps[i] = g;
    }
  }
  std::optional<double> best;
  for (const auto& g : gaps) {
    if (g && (!best || (closest ? *g < *best : *g > *best))) best = g;
  }
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < among.size(); ++i) {
    if (gaps[i] && std::abs(*gaps[i] - *best) <= th::kSizeTolerance) out.push_back(i);
  }
  return out;
}

bool sizes_vary(const std::vector<ObjectInfo>& objects) {
  if (objects.size() < 2) return false;
  double lo = objects.front().size;
  double hi = lo;
  for (const ObjectInfo& o : objects) {
    lo = std::min(lo, o.size);
    hi = std::max(hi, o.size);
  }
  return hi - lo >= th::kRelativeSizeSpread * hi;
}

SizeClass size_class(const ObjectInfo& o, const std::vector<ObjectInfo>& kind) {
  double lo = o.size;
  double hi = o.size;
  for (const ObjectInfo& k : kind) {
    lo = std::min(lo, k.size);
    hi = std::max(hi, k.size);
  }
  if (hi - lo < th::kRelativeSizeSpread * hi) {
    return o.size >= th::kAbsoluteBigSide ? SizeClass::big : SizeClass::small;
  }
  const double mid = (lo + hi) / 2.0;
  if (o.size > mid + th::kSizeTolerance) return SizeClass::big;
  if (o.size < mid - th::kSizeTolerance) return SizeClass::small;
  return SizeClass::neither;
}

}  // namespace construe::solver
