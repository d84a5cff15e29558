#include "construe/solver/ntuple.hpp"

namespace construe::solver {

std::string_view to_string(Heading h) {
  return request::name(h);
}

std::string_view to_string(Relation r) {
  return request::name(r);
}

world::Vec2 unit_vector(Heading h) {
  switch (h) {
    case Heading::north:
      return {0.0, 1.0};
    case Heading::south:
      return {0.0, -1.0};
    case Heading::east:
      return {1.0, 0.0};
    case Heading::west:
      return {-1.0, 0.0};
  }
  return {};
}

double yaw_of(Heading h) {
  return world::yaw_of(unit_vector(h));
}

std::optional<world::Vec2> point_of(const LocationDescriptor& l) {
  if (!l.point) return std::nullopt;
  return world::Vec2{l.point->x, l.point->y};
}

}  // namespace construe::solver
