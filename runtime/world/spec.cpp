#include "construe/world/spec.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

namespace construe::world {

namespace {

std::string object_pointer(std::size_t i) {
  return "/objects/" + std::to_string(i);
}

std::string metres(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::optional<SpecProblem> check_room(const Room& r) {
  const bool finite = std::isfinite(r.min_x) && std::isfinite(r.max_x) && std::isfinite(r.min_y) &&
                      std::isfinite(r.max_y);
  if (!finite) return SpecProblem{"/room", "room bounds must be finite numbers"};
  const double wx = r.max_x - r.min_x;
  const double wy = r.max_y - r.min_y;
  if (wx < kMinRoomExtent || wy < kMinRoomExtent)
    return SpecProblem{"/room", "the room must be at least " + metres(kMinRoomExtent) +
                                    " m wide and deep (max above min)"};
  if (wx > kMaxRoomExtent || wy > kMaxRoomExtent)
    return SpecProblem{"/room",
                       "the room may be at most " + metres(kMaxRoomExtent) + " m wide and deep"};
  return std::nullopt;
}

struct Range {
  const char* field;
  double value;
  double lo;
  double hi;
};

std::optional<SpecProblem> check_physics(const Physics& p) {
  const Range ranges[] = {
      {"gravity", p.gravity, 0.1, 100.0},
      {"floor_friction", p.floor_friction, 0.0, 2.0},
      {"contact_friction", p.contact_friction, 0.0, 2.0},
      {"contact_stiffness", p.contact_stiffness, 1.0e2, 1.0e7},
      {"contact_damping", p.contact_damping, 0.0, 1.0e5},
      {"slip_velocity", p.slip_velocity, 1.0e-4, 1.0},
      {"sample_spacing", p.sample_spacing, 0.01, 1.0},
      {"robot_mass", p.robot_mass, kMinMass, kMaxMass},
      {"robot_max_force", p.robot_max_force, 1.0, 1.0e5},
      {"robot_max_torque", p.robot_max_torque, 0.1, 1.0e5},
      {"robot_max_speed", p.robot_max_speed, 0.01, 10.0},
      {"robot_max_turn_rate", p.robot_max_turn_rate, 0.01, 20.0},
      {"accuracy", p.accuracy, 1.0e-8, 1.0e-1},
  };
  for (const Range& r : ranges) {
    if (!std::isfinite(r.value) || r.value < r.lo || r.value > r.hi) {
      return SpecProblem{std::string("/physics/") + r.field,
                         std::string(r.field) + " must be between " + metres(r.lo) + " and " +
                             metres(r.hi) + ", got " + metres(r.value)};
    }
  }
  return std::nullopt;
}

std::optional<SpecProblem> check_object(const ObjectSpec& o, std::size_t i, const Room& room) {
  const std::string at = object_pointer(i);
  if (!is_identifier(o.name) || o.name.size() > kMaxNameLength)
    return SpecProblem{at + "/name", "a name is 1 to 64 letters, digits, '_' or '-'"};
  if (!is_identifier(o.type) || o.type.size() > kMaxNameLength)
    return SpecProblem{at + "/type", "a type is 1 to 64 letters, digits, '_' or '-'"};
  if (!o.color.empty() && (!is_identifier(o.color) || o.color.size() > kMaxNameLength))
    return SpecProblem{at + "/color", "a colour is 1 to 64 letters, digits, '_' or '-'"};
  if (!std::isfinite(o.size) || o.size < kMinObjectSide || o.size > kMaxObjectSide)
    return SpecProblem{at + "/size", "size (the side, in m) must be between " +
                                         metres(kMinObjectSide) + " and " + metres(kMaxObjectSide) +
                                         ", got " + metres(o.size)};
  if (!std::isfinite(o.mass) || o.mass < kMinMass || o.mass > kMaxMass)
    return SpecProblem{at + "/mass", "mass (in kg) must be between " + metres(kMinMass) + " and " +
                                         metres(kMaxMass) + ", got " + metres(o.mass)};
  if (!std::isfinite(o.pose.x)) return SpecProblem{at + "/x", "x must be a finite number"};
  if (!std::isfinite(o.pose.y)) return SpecProblem{at + "/y", "y must be a finite number"};
  if (!std::isfinite(o.pose.yaw)) return SpecProblem{at + "/yaw", "yaw must be a finite number"};
  if (wall_clearance(room, o.footprint()) < -kOverlapTolerance) {
    std::ostringstream msg;
    msg << o.name << " at (" << o.pose.x << ", " << o.pose.y << ") with side " << o.size
        << " m is not inside the room (x " << room.min_x << " to " << room.max_x << ", y "
        << room.min_y << " to " << room.max_y << ")";
    return SpecProblem{at, msg.str()};
  }
  return std::nullopt;
}

}  // namespace

bool is_identifier(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
  });
}

std::optional<SpecProblem> check_spec(const WorldSpec& spec) {
  if (auto p = check_room(spec.room)) return p;
  if (auto p = check_physics(spec.physics)) return p;
  if (spec.objects.size() > kMaxObjects)
    return SpecProblem{"/objects",
                       "a world holds at most " + std::to_string(kMaxObjects) + " objects"};
  std::set<std::string> names;
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    const ObjectSpec& o = spec.objects[i];
    if (auto p = check_object(o, i, spec.room)) return p;
    if (!names.insert(o.name).second)
      return SpecProblem{object_pointer(i) + "/name", "the name '" + o.name + "' is used twice"};
    for (std::size_t j = 0; j < i; ++j) {
      if (overlaps(o.footprint(), spec.objects[j].footprint(), kOverlapTolerance)) {
        return SpecProblem{object_pointer(i), o.name + " overlaps " + spec.objects[j].name + " (" +
                                                  object_pointer(j) + ")"};
      }
    }
  }
  return std::nullopt;
}

}  // namespace construe::world
