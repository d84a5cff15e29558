// Plane geometry of the box world: points, poses, square footprints and the room.
// Metres and radians; x east, y north, yaw counter-clockwise from east. No Simbody here:
// the solver and the world file checks use these too.
#pragma once

#include <array>
#include <cmath>

namespace construe::world {

// This header is also read by the Simbody unit, which is compiled as C++17 (see
// CMakeLists.txt), hence no <numbers>.
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kSqrt2 = 1.41421356237309504880;

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator-(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec2 operator*(double s, Vec2 a) {
  return {s * a.x, s * a.y};
}
inline double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
// The z component of the 3D cross product: positive when b is counter-clockwise of a.
inline double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
inline double norm(Vec2 a) {
  return std::hypot(a.x, a.y);
}
inline bool operator==(Vec2 a, Vec2 b) {
  return a.x == b.x && a.y == b.y;
}

// The unit vector pointing along a yaw angle.
inline Vec2 direction(double yaw) {
  return {std::cos(yaw), std::sin(yaw)};
}
// The yaw of a non-zero vector.
inline double yaw_of(Vec2 v) {
  return std::atan2(v.y, v.x);
}
// Rotates v counter-clockwise by yaw.
inline Vec2 rotate(Vec2 v, double yaw) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

// An angle in (-pi, pi].
double wrap_angle(double angle);

inline double degrees(double radians) {
  return radians * 180.0 / kPi;
}
inline double radians(double degrees) {
  return degrees * kPi / 180.0;
}

struct Pose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;  // radians
  Vec2 position() const { return {x, y}; }
};

// The floor: an axis-aligned rectangle with a wall on each side.
struct Room {
  double min_x = -6.0;
  double max_x = 6.0;
  double min_y = -6.0;
  double max_y = 6.0;
};

// The square an object covers on the floor.
struct Footprint {
  Vec2 center;
  double side = 0.0;
  double yaw = 0.0;
};

// Corners in counter-clockwise order.
std::array<Vec2, 4> corners(const Footprint& f);

// Distance from a point to the square (0 inside it).
double distance(const Footprint& f, Vec2 point);
// Distance between two squares (0 when they touch or overlap).
double distance(const Footprint& a, const Footprint& b);
// Distance from the segment a-b to the square (0 when the segment meets it).
double distance(const Footprint& f, Vec2 a, Vec2 b);
// True when the two squares share an area larger than touching (`tolerance` metres of
// overlap along the shallowest direction are forgiven).
bool overlaps(const Footprint& a, const Footprint& b, double tolerance);

// The smallest distance from the square to any wall; negative when it sticks out.
double wall_clearance(const Room& room, const Footprint& f);
// The smallest distance from a point to any wall; negative outside the room.
double wall_clearance(const Room& room, Vec2 point);

}  // namespace construe::world
