#include "robot_session.hpp"

#include "construe/analyzer/analysis_json.hpp"
#include "construe/dialog/explain.hpp"
#include "construe/dialog/recorder.hpp"
#include "construe/dialog/scene_svg.hpp"
#include "construe/dialog/session.hpp"
#include "construe/solver/solver.hpp"
#include "construe/world/sim_world.hpp"

namespace construe::serve {

namespace {
constexpr std::size_t kKeptTurns = 100;
}

struct RobotSession::Dialog {
  dialog::RecordingWorld* world = nullptr;  // owned by the session
  dialog::Session session;
  std::vector<dialog::Track> tracks;  // of the last turn
};

namespace {

Result<std::unique_ptr<dialog::RecordingWorld>, Error> make_world(const world::WorldSpec& spec) {
  auto sim = world::SimWorld::create(spec);
  if (!sim) return Error{"world " + sim.error().pointer + ": " + sim.error().message};
  return std::make_unique<dialog::RecordingWorld>(
      std::make_unique<world::SimWorld>(std::move(sim).value()));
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
  auto w = make_world(world);
  if (!w) return w.error();
  auto* recording = w.value().get();
  dialog::Options options;
  options.seed = seed;
  options.analyzer = analyzer;
  auto session = dialog::Session::create(*s->table_, std::move(w).value(), options);
  if (!session) return session.error();
  s->dialog_.reset(new Dialog{recording, std::move(session).value(), {}});
  return s;
}

const TurnView& RobotSession::say(std::string_view utterance) {
  dialog_->world->begin_turn();
  dialog::Turn turn = dialog_->session.say(utterance);
  dialog_->tracks = dialog_->world->tracks();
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
  const world::RobotApi& w = *dialog_->world;
  const world::Room& room = w.room();
  nlohmann::json j = solver::world_to_json(w.objects());
  j["room"] = {
      {"min_x", room.min_x}, {"max_x", room.max_x}, {"min_y", room.min_y}, {"max_y", room.max_y}};
  j["time"] = w.time();
  return j;
}

std::string RobotSession::scene() const {
  const world::RobotApi& w = *dialog_->world;
  const reply::Replies& words = dialog_->session.replies();
  dialog::SceneText text{title_, "", dialog::scene_legend(words), dialog::scene_axes(words)};
  return dialog::scene_svg(w.room(), w.objects(), dialog_->tracks, text);
}

const TurnView* RobotSession::turn(std::size_t n) const {
  if (n < first_kept_ || n >= first_kept_ + views_.size()) return nullptr;
  return &views_[n - first_kept_];
}

Result<void, Error> RobotSession::adopt(std::shared_ptr<const Table> table) {
  auto w = make_world(spec_);
  if (!w) return w.error();
  w.value()->restore(dialog_->world->snapshot());
  auto* recording = w.value().get();
  dialog::Options options;
  options.seed = seed_;
  options.analyzer = analyzer_;
  auto session = dialog::Session::create(*table, std::move(w).value(), options);
  if (!session) return session.error();
  // The old dialog refers to the old table: it goes first.
  dialog_.reset(new Dialog{recording, std::move(session).value(), {}});
  table_ = std::move(table);
  return boost::outcome_v2::success();
}

}  // namespace construe::serve
