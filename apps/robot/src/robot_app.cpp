#include "construe/robot/robot_app.hpp"

#include "construe/robot/scene_svg.hpp"
#include "construe/robot/world_views.hpp"
#include "construe/solver/reference_query.hpp"
#include "construe/world/sim_world.hpp"
#include "construe/world/world_file.hpp"

namespace construe::robot {

using nlohmann::json;

app::Outcome to_app(solver::Outcome o) {
  app::Outcome out;
  out.status = o.status;
  out.said = std::move(o.said);
  out.reply = std::move(o.reply);
  out.answer = std::move(o.answer);
  out.pending = std::move(o.pending);
  out.ntuple = std::move(o.ntuple);
  out.grounded = std::move(o.grounded);
  if (!o.actions.empty()) out.actor = o.actions.front().robot;
  json actions = json::array();
  for (const solver::Action& a : o.actions)
    actions.push_back(solver::to_json(a));
  out.details = {{"actions", std::move(actions)}, {"world", solver::world_to_json(o.world)}};
  return out;
}

Result<std::unique_ptr<RobotApplication>, Error> RobotApplication::create(
    const world::WorldSpec& spec, std::uint64_t seed) {
  auto sim = world::SimWorld::create(spec);
  if (!sim) return Error{sim.error().pointer + ": " + sim.error().message};
  return std::make_unique<RobotApplication>(
      std::make_unique<world::SimWorld>(std::move(sim).value()), seed);
}

RobotApplication::RobotApplication(std::unique_ptr<world::RobotApi> world, std::uint64_t seed)
    : world_(std::make_unique<RecordingWorld>(std::move(world))), session_(seed) {}

app::Outcome RobotApplication::carry_out(const request::Request& request,
                                         const app::TypeOracle& isa) {
  return to_app(solver::solve(request, *world_, session_, isa));
}

app::Outcome RobotApplication::refused_ntuple(const request::Error& e) const {
  return to_app(solver::refused_ntuple(e, *world_));
}

ReferenceQuery RobotApplication::reference_query(const app::TypeOracle& isa) const {
  return solver::make_reference_query(*world_, isa);
}

app::Snapshot RobotApplication::snapshot() const {
  // The world only: the solver's memory of the dialog (an open question, the generator, the
  // commands carried out) is not undone; it skips commands later than the world's time.
  return {world_->snapshot()};
}

void RobotApplication::restore(const app::Snapshot& s) {
  if (const auto* w = std::any_cast<world::Snapshot>(&s.state)) world_->restore(*w);
}

void RobotApplication::begin_turn() {
  world_->begin_turn();
}

json RobotApplication::state_json() const {
  json j = solver::world_to_json(world_->objects());
  const world::Room& room = world_->room();
  j["room"] = {
      {"min_x", room.min_x}, {"max_x", room.max_x}, {"min_y", room.min_y}, {"max_y", room.max_y}};
  j["time"] = world_->time();
  return j;
}

std::string RobotApplication::state_table(const reply::Replies& words) const {
  return world_table(world_->objects(), words);
}

std::string RobotApplication::picture(const reply::Replies& words,
                                      const app::PictureText& text) const {
  const SceneText scene{text.title, text.caption, scene_legend(words), scene_axes(words)};
  return scene_svg(world_->room(), world_->objects(), world_->tracks(), scene);
}

std::vector<std::string> RobotApplication::banner_lines(const reply::Replies& words) const {
  return robot::banner_lines(world_->objects(), words);
}

std::string RobotApplication::speaker(const app::Outcome& o, const json& ntuple) const {
  if (ntuple.is_object() && ntuple.contains("addressee")) {
    const json& a = ntuple["addressee"];
    if (a.is_object() && a.contains("referent") && a["referent"].is_string()) {
      std::string name = a["referent"].get<std::string>();
      if (world_->object(name)) return name;
    }
  }
  if (!o.actor.empty()) return o.actor;
  for (const world::ObjectInfo& obj : world_->objects()) {
    if (obj.body == world::BodyKind::robot) return obj.name;
  }
  return "robot";
}

app::Factory factory(world::WorldSpec spec, std::uint64_t seed) {
  return [spec = std::move(spec), seed]() -> Result<std::unique_ptr<app::Application>, Error> {
    auto made = RobotApplication::create(spec, seed);
    if (!made) return made.error();
    return std::unique_ptr<app::Application>(std::move(made).value());
  };
}

Result<app::Factory, Error> factory(const std::filesystem::path& world_file, std::uint64_t seed) {
  auto spec = world::load_world(world_file);
  if (!spec) return Error{spec.error().text()};
  return factory(std::move(spec).value(), seed);
}

Result<app::Factory, Error> factory_of_json(const json& world, std::string_view source,
                                            std::uint64_t seed) {
  auto spec = world::parse_world(world.dump(), source);
  if (!spec) return Error{spec.error().text()};
  return factory(std::move(spec).value(), seed);
}

}  // namespace construe::robot
