#include "robot_session.hpp"

#include "construe/analyzer/analysis_json.hpp"
#include "construe/dialog/session.hpp"
#include "construe/robot/robot_app.hpp"
#include "construe/robot/scene_svg.hpp"
#include "construe/robot/world_views.hpp"
#include "construe/solver/solver.hpp"

namespace construe::serve {

namespace {
constexpr std::size_t kKeptTurns = 100;
}

struct RobotSession::Dialog {
  robot::RobotApplication* robot = nullptr;  // owned by the session
  dialog::Session session;
  std::vector<robot::Track> tracks;  // of the last turn
};

namespace {

Result<std::unique_ptr<robot::RobotApplication>, Error> make_robot(const world::WorldSpec& spec,
                                                                   std::uint64_t seed) {
  auto made = robot::RobotApplication::create(spec, seed);
  if (!made) return Error{"world " + made.error().message};
  return made;
}

}  // namespace

RobotSession::~RobotSession() = default;

Result<std::unique_ptr<RobotSession>, Error> RobotSession::create(
    std::shared_ptr<const Table> table, const world::WorldSpec& world, std::uint64_t seed,
    const AnalyzerOptions& analyzer) {
  std::unique_ptr<RobotSession> s(new RobotSession());
  s->table_ = std::move(table);
  s->spec_ = world;
  s->seed_ = seed;
  s->analyzer_ = analyzer;
  auto r = make_robot(world, seed);
  if (!r) return r.error();
  auto* robot = r.value().get();
  dialog::Options options;
  options.analyzer = analyzer;
  auto session = dialog::Session::create(*s->table_, std::move(r).value(), options);
  if (!session) return session.error();
  s->dialog_.reset(new Dialog{robot, std::move(session).value(), {}});
  return s;
}

const TurnView& RobotSession::say(std::string_view utterance) {
  dialog::Turn turn = dialog_->session.say(utterance);
  dialog_->tracks = dialog_->robot->tracks();
  TurnView view;
  view.record = turn.record();
  view.record["turn"] = turns() + 1;
  view.analysis = analysis_json(*table_, utterance, turn.analysis);
  title_ = std::to_string(turns() + 1) + " · " + std::string(utterance);
  view.scene = scene();
  views_.push_back(std::move(view));
  if (views_.size() > kKeptTurns) {
    views_.pop_front();
    ++first_kept_;
  }
  return views_.back();
}

bool RobotSession::undo() {
  dialog_->tracks.clear();
  title_ = "after undo";
  return dialog_->session.undo();
}

nlohmann::json RobotSession::world_json() const {
  const world::RobotApi& w = dialog_->robot->world();
  const world::Room& room = w.room();
  nlohmann::json j = solver::world_to_json(w.objects());
  j["room"] = {
      {"min_x", room.min_x}, {"max_x", room.max_x}, {"min_y", room.min_y}, {"max_y", room.max_y}};
  j["time"] = w.time();
  return j;
}

std::string RobotSession::scene() const {
  const world::RobotApi& w = dialog_->robot->world();
  const reply::Replies& words = dialog_->session.replies();
  robot::SceneText text{title_, "", robot::scene_legend(words), robot::scene_axes(words)};
  return robot::scene_svg(w.room(), w.objects(), dialog_->tracks, text);
}

const TurnView* RobotSession::turn(std::size_t n) const {
  if (n < first_kept_ || n >= first_kept_ + views_.size()) return nullptr;
  return &views_[n - first_kept_];
}

Result<void, Error> RobotSession::adopt(std::shared_ptr<const Table> table) {
  auto r = make_robot(spec_, seed_);
  if (!r) return r.error();
  r.value()->restore(dialog_->robot->snapshot());
  auto* robot = r.value().get();
  dialog::Options options;
  options.analyzer = analyzer_;
  auto session = dialog::Session::create(*table, std::move(r).value(), options);
  if (!session) return session.error();
  // The old dialog refers to the old table: it goes first.
  dialog_.reset(new Dialog{robot, std::move(session).value(), {}});
  table_ = std::move(table);
  return boost::outcome_v2::success();
}

}  // namespace construe::serve
