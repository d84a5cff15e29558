// SimWorld: the Simbody box world, loaded on first use. Simbody and its libraries take
// longer to load than most commands take to run, so the Simbody unit is a library of its own
// (libconstrue_world_simbody.so, simbody_world.cpp) that this file opens when a world is
// made; a program that only analyses never maps it.
#include "construe/world/sim_world.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <filesystem>
#include <string>
#include <system_error>

#include "simbody_world.hpp"

namespace construe::world {
namespace {

// Beside the program's folder (build/bin/../lib), else where the build wrote it.
std::filesystem::path library_path() {
  std::error_code ec;
  const std::filesystem::path exe = boost::dll::program_location(ec);
  if (!ec) {
    const std::filesystem::path beside =
        exe.parent_path() / ".." / "lib" / std::filesystem::path(CONSTRUE_WORLD_LIBRARY).filename();
    if (std::filesystem::exists(beside, ec)) return beside.lexically_normal();
  }
  return CONSTRUE_WORLD_LIBRARY;
}

// The library stays mapped once loaded (RTLD_NODELETE): worlds come and go, one per corpus
// item, and loading Simbody again each time would cost more than the item.
Result<boost::dll::shared_library, SpecProblem> open_library() {
  const std::filesystem::path path = library_path();
  std::error_code ec;
  const auto mode = boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local |
                    static_cast<boost::dll::load_mode::type>(RTLD_NODELETE);
  boost::dll::shared_library library(path, mode, ec);
  if (ec || !library.has(kWorldLibraryCreate) || !library.has(kWorldLibraryHasNdebug))
    return failure(SpecProblem{"", "the world library " + path.string() + " cannot be loaded" +
                                       (ec ? ": " + ec.message() : "")});
  return library;
}

}  // namespace

struct SimWorld::Impl {
  boost::dll::shared_library library;  // declared first: outlives the backend's code
  WorldSpec spec;
  std::unique_ptr<RobotApi> backend;
  std::vector<NamedPose> before_last_move;
  std::vector<std::string> moving;  // robots that have moved since the last settle()

  // A robot's first motion since the last settle starts a move: where it stands is then
  // where it was before its last move.
  void starts_moving(std::string_view robot) {
    if (std::find(moving.begin(), moving.end(), robot) != moving.end()) return;
    const std::optional<Pose> now = backend->pose(robot);
    if (!now) return;
    moving.emplace_back(robot);
    auto it = std::find_if(before_last_move.begin(), before_last_move.end(),
                           [&](const NamedPose& p) { return p.name == robot; });
    if (it == before_last_move.end()) {
      before_last_move.push_back({std::string(robot), *now});
    } else {
      it->pose = *now;
    }
  }
};

Result<SimWorld, SpecProblem> SimWorld::create(const WorldSpec& spec) {
  if (auto problem = check_spec(spec)) return failure(*problem);
  auto library = open_library();
  if (!library) return failure(library.error());
  auto impl = std::make_unique<Impl>();
  impl->library = std::move(library).value();
  impl->spec = spec;
  impl->backend.reset(impl->library.get<WorldLibraryCreate>(kWorldLibraryCreate)(&impl->spec));
  return SimWorld(std::move(impl));
}

SimWorld::SimWorld(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SimWorld::SimWorld(SimWorld&&) noexcept = default;
SimWorld& SimWorld::operator=(SimWorld&&) noexcept = default;
SimWorld::~SimWorld() = default;

const WorldSpec& SimWorld::spec() const {
  return impl_->spec;
}
const Room& SimWorld::room() const {
  return impl_->backend->room();
}
std::vector<ObjectInfo> SimWorld::objects() const {
  return impl_->backend->objects();
}
std::optional<ObjectInfo> SimWorld::object(std::string_view name) const {
  return impl_->backend->object(name);
}
std::optional<Pose> SimWorld::pose(std::string_view name) const {
  return impl_->backend->pose(name);
}
MotionResult SimWorld::move_to(std::string_view robot, Pose goal, double speed) {
  impl_->starts_moving(robot);
  return impl_->backend->move_to(robot, goal, speed);
}
MotionResult SimWorld::turn_to(std::string_view robot, double yaw) {
  impl_->starts_moving(robot);
  return impl_->backend->turn_to(robot, yaw);
}
MotionResult SimWorld::drive(std::string_view robot, double distance, double speed) {
  impl_->starts_moving(robot);
  return impl_->backend->drive(robot, distance, speed);
}
void SimWorld::step(double seconds) {
  impl_->backend->step(seconds);
}
void SimWorld::settle() {
  impl_->backend->settle();
  impl_->moving.clear();
}
double SimWorld::time() const {
  return impl_->backend->time();
}
Snapshot SimWorld::snapshot() const {
  Snapshot s = impl_->backend->snapshot();
  s.before_last_move = impl_->before_last_move;
  s.moving = impl_->moving;
  return s;
}
void SimWorld::restore(const Snapshot& snapshot) {
  impl_->backend->restore(snapshot);
  impl_->before_last_move = snapshot.before_last_move;
  impl_->moving = snapshot.moving;
}
std::optional<Pose> SimWorld::start_pose(std::string_view robot) const {
  for (const ObjectSpec& o : impl_->spec.objects) {
    if (o.name == robot && o.body == BodyKind::robot) return o.pose;
  }
  return std::nullopt;
}
std::optional<Pose> SimWorld::pose_before_last_move(std::string_view robot) const {
  for (const NamedPose& p : impl_->before_last_move) {
    if (p.name == robot) return p.pose;
  }
  return std::nullopt;
}

bool simbody_unit_has_ndebug() {
  auto library = open_library();
  if (!library) return true;  // nothing vouches for the unit
  return library.value().get<WorldLibraryHasNdebug>(kWorldLibraryHasNdebug)();
}

}  // namespace construe::world
