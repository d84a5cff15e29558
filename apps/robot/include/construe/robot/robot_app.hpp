// The box world as an application of the dialog engine (construe/app/application.hpp):
// requests go to the problem solver (runtime/solver), which acts in the world through the
// Robot API; a recording world keeps where things went during each turn for the picture.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string_view>

#include "construe/app/application.hpp"
#include "construe/robot/recorder.hpp"
#include "construe/solver/solver.hpp"
#include "construe/world/spec.hpp"
#include "construe/world/world.hpp"

namespace construe::robot {

class RobotApplication final : public app::Application {
 public:
  // A simulated world built from `spec`; `seed` starts the generator that picks among
  // indefinite matches.
  static Result<std::unique_ptr<RobotApplication>, Error> create(const world::WorldSpec& spec,
                                                                 std::uint64_t seed = 1);
  // Over a world given whole (a test's, or one that is not simulated).
  explicit RobotApplication(std::unique_ptr<world::RobotApi> world, std::uint64_t seed = 1);

  std::string_view task() const override { return "robot"; }
  app::Outcome carry_out(const request::Request& request, const app::TypeOracle& isa) override;
  app::Outcome refused_ntuple(const request::Error& e) const override;
  ReferenceQuery reference_query(const app::TypeOracle& isa) const override;
  app::Snapshot snapshot() const override;
  void restore(const app::Snapshot& s) override;
  void begin_turn() override;
  nlohmann::json state_json() const override;
  std::string state_table(const reply::Replies& words) const override;
  std::string picture(const reply::Replies& words, const app::PictureText& text) const override;
  std::vector<std::string> banner_lines(const reply::Replies& words) const override;
  // The robot the request addressed, else the one that acted, else the world's first.
  std::string speaker(const app::Outcome& o, const nlohmann::json& ntuple) const override;

  // The world (through the recorder), and where things went since the turn began.
  world::RobotApi& world() { return *world_; }
  const world::RobotApi& world() const { return *world_; }
  std::vector<Track> tracks() const { return world_->tracks(); }

 private:
  std::unique_ptr<RecordingWorld> world_;
  solver::Session session_;
};

// The solver's outcome in the engine's terms: the actions and the world after them become
// the record's details.
app::Outcome to_app(solver::Outcome o);

// The task's starting state: the world file read (and checked) once; every application the
// factory makes starts from it. The error names the file and what is wrong with it.
Result<app::Factory, Error> factory(const std::filesystem::path& world_file,
                                    std::uint64_t seed = 1);
// The same from a world already read.
app::Factory factory(world::WorldSpec spec, std::uint64_t seed = 1);
// The applications of a world given as JSON (a request's "world"), checked as a world file
// is; the error says what is wrong with it, `source` naming where it came from.
Result<app::Factory, Error> factory_of_json(const nlohmann::json& world, std::string_view source,
                                            std::uint64_t seed = 1);

}  // namespace construe::robot
