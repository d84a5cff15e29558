// The simulated box world: the Robot API over a Simbody planar multibody system. This
// header does not include Simbody, and neither does the program: the Simbody unit is the
// world library (libconstrue_world_simbody.so in the build's lib/), which create() loads on
// first use, so that commands which never simulate never load Simbody.
#pragma once

#include <memory>

#include "construe/world/result.hpp"
#include "construe/world/spec.hpp"
#include "construe/world/world.hpp"

namespace construe::world {

class SimWorld final : public RobotApi {
 public:
  // Builds the simulation; the spec is checked first (check_spec). A world library that
  // cannot be loaded is a problem with an empty pointer.
  static Result<SimWorld, SpecProblem> create(const WorldSpec& spec);

  SimWorld(SimWorld&&) noexcept;
  SimWorld& operator=(SimWorld&&) noexcept;
  ~SimWorld() override;

  const WorldSpec& spec() const;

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
  std::optional<Pose> start_pose(std::string_view robot) const override;
  std::optional<Pose> pose_before_last_move(std::string_view robot) const override;

  struct Impl;  // opaque: the loaded library and its world (sim_world.cpp)

 private:
  explicit SimWorld(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Whether the translation unit that includes Simbody was compiled with NDEBUG defined (also
// true when the world library cannot be loaded: nothing vouches for it). It must not be: Debian's
// Simbody is built without NDEBUG and some of its classes have members only then, so such a unit
// disagrees with the library about layouts and crashes.
bool simbody_unit_has_ndebug();

}  // namespace construe::world
