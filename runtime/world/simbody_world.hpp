// The Simbody implementation of the Robot API and the two entry points of the world library
// (libconstrue_world_simbody.so) that SimWorld (sim_world.cpp) looks up by name. The library
// and the program that loads it come from one build, so C++ types may cross between them.
// Read by the C++17 Simbody unit: no C++20 here.
#pragma once

#include <memory>

#include "construe/world/spec.hpp"
#include "construe/world/world.hpp"

#define CONSTRUE_WORLD_LIBRARY_EXPORT __attribute__((visibility("default")))

namespace construe::world {

class SimbodyWorld final : public RobotApi {
 public:
  explicit SimbodyWorld(const WorldSpec& spec);  // the spec has passed check_spec
  SimbodyWorld(const SimbodyWorld&) = delete;
  SimbodyWorld& operator=(const SimbodyWorld&) = delete;
  ~SimbodyWorld() override;

  const Room& room() const override;
  std::vector<ObjectInfo> objects() const override;
  std::optional<ObjectInfo> object(std::string_view name) const override;
  std::optional<Pose> pose(std::string_view name) const override;
  MotionResult move_to(std::string_view robot, Pose goal, double speed) override;
  MotionResult turn_to(std::string_view robot, double yaw) override;
  MotionResult drive(std::string_view robot, double distance, double speed) override;
  void step(double seconds) override;
  void settle() override;
  double time() const override;
  Snapshot snapshot() const override;
  void restore(const Snapshot& snapshot) override;

  struct Impl;  // opaque: defined in simbody_world.cpp

 private:
  std::unique_ptr<Impl> impl_;
};

// The names SimWorld looks up, and their types.
inline constexpr const char* kWorldLibraryCreate = "construe_world_library_create";
inline constexpr const char* kWorldLibraryHasNdebug = "construe_world_library_has_ndebug";
using WorldLibraryCreate = RobotApi*(const WorldSpec*);  // a new world, owned by the caller
using WorldLibraryHasNdebug = bool();

}  // namespace construe::world
