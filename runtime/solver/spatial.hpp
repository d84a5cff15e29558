// Spatial relations and sizes computed from the world's geometry. The thresholds are in
// thresholds.hpp (and docs/solver.md).
#pragma once

#include <optional>
#include <vector>

#include "construe/solver/ntuple.hpp"
#include "construe/world/world.hpp"

namespace construe::solver {

// Edge-to-edge distance of two objects' footprints (0 when they touch).
double gap(const world::ObjectInfo& a, const world::ObjectInfo& b);

// The direction a directional relation points to from the landmark: north_of is north;
// behind is away from the viewer (the robot), in_front_of toward it; left_of/right_of are
// to the viewer's left/right as it looks at the landmark. Empty for the other relations
// (and when the viewer stands on the landmark).
std::optional<world::Vec2> relation_axis(Relation r, world::Vec2 landmark, world::Vec2 viewer);

// Whether `o` stands in relation `r` to `landmarks` (one, or two for between), or to
// `point` for the relation `location`. `viewer` is the robot's position.
bool relation_holds(Relation r, const world::ObjectInfo& o,
                    const std::vector<world::ObjectInfo>& landmarks,
                    std::optional<world::Vec2> point, world::Vec2 viewer);

// The relations that pick, of several objects, the nearest to or the farthest from a
// landmark (closest_to, farthest_from): they hold of an object only among others.
bool is_extreme(Relation r);

// The indices of the objects of `among` whose footprints are nearest to (`r` closest_to)
// or farthest from (farthest_from) any of `landmarks`, ties within kSizeTolerance kept. A
// landmark is never one of them; no landmark, or nothing else among them: none.
std::vector<std::size_t> extreme_by_gap(Relation r, const std::vector<world::ObjectInfo>& among,
                                        const std::vector<world::ObjectInfo>& landmarks);

enum class SizeClass { big, small, neither };

// big/small of `o` relative to `kind`, the objects of its descriptor's type.
SizeClass size_class(const world::ObjectInfo& o, const std::vector<world::ObjectInfo>& kind);
// Whether the sides of `objects` spread enough for big and small to be relative to them.
bool sizes_vary(const std::vector<world::ObjectInfo>& objects);

}  // namespace construe::solver
