#include "task_session.hpp"

#include "construe/analyzer/analysis_json.hpp"
#include "construe/dialog/session.hpp"

namespace construe::serve {

namespace {
constexpr std::size_t kKeptTurns = 100;
}

struct TaskSession::Dialog {
  app::Application* application = nullptr;  // owned by the session
  dialog::Session session;
};

Result<std::unique_ptr<TaskSession::Dialog>, Error> TaskSession::open_dialog(
    const Table& table, const app::Factory& applications, const AnalyzerOptions& analyzer,
    const app::Snapshot* from) {
  auto made = applications();
  if (!made) return made.error();
  if (from) made.value()->restore(*from);
  app::Application* application = made.value().get();
  dialog::Options options;
  options.analyzer = analyzer;
  auto session = dialog::Session::create(table, std::move(made).value(), options);
  if (!session) return session.error();
  return std::unique_ptr<TaskSession::Dialog>(
      new TaskSession::Dialog{application, std::move(session).value()});
}

TaskSession::~TaskSession() = default;

Result<std::unique_ptr<TaskSession>, Error> TaskSession::create(std::shared_ptr<const Table> table,
                                                                app::Factory applications,
                                                                const AnalyzerOptions& analyzer) {
  std::unique_ptr<TaskSession> s(new TaskSession());
  s->table_ = std::move(table);
  s->applications_ = std::move(applications);
  s->analyzer_ = analyzer;
  auto dialog = open_dialog(*s->table_, s->applications_, analyzer, nullptr);
  if (!dialog) return dialog.error();
  s->dialog_ = std::move(dialog).value();
  return s;
}

const TurnView& TaskSession::say(std::string_view utterance) {
  dialog::Turn turn = dialog_->session.say(utterance);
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

bool TaskSession::undo() {
  title_ = "after undo";
  const bool undone = dialog_->session.undo();
  // The picture after an undo shows no turn's doings: the undone turn's are gone.
  dialog_->application->begin_turn();
  return undone;
}

nlohmann::json TaskSession::state_json() const {
  return dialog_->application->state_json();
}

std::string TaskSession::scene() const {
  return dialog_->application->picture(dialog_->session.replies(), {title_, ""});
}

const TurnView* TaskSession::turn(std::size_t n) const {
  if (n < first_kept_ || n >= first_kept_ + views_.size()) return nullptr;
  return &views_[n - first_kept_];
}

Result<void, Error> TaskSession::adopt(std::shared_ptr<const Table> table) {
  const app::Snapshot now = dialog_->application->snapshot();
  auto dialog = open_dialog(*table, applications_, analyzer_, &now);
  if (!dialog) return dialog.error();
  // The old dialog refers to the old table: it goes first.
  dialog_ = std::move(dialog).value();
  table_ = std::move(table);
  return boost::outcome_v2::success();
}

}  // namespace construe::serve
