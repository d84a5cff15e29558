// The dialog engine with a task that is not the robot: a test-only application of three
// named objects that logs the requests it is given. Pronouns and "one" are resolved by the
// engine's discourse through the application's reference query; a sentence the grammar
// does not understand is refused by the engine; undo goes through the application's
// snapshots; the chat shows the application's own views and no speaker.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "construe/dialog/chat.hpp"
#include "construe/dialog/session.hpp"
#include "test_app_support.hpp"

using namespace construe;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

struct Thing {
  std::string name, type, color;
};

// What the fake task remembers: the names of the objects acted on, in order.
using Log = std::vector<std::string>;

class Shelf final : public app::Application {
 public:
  explicit Shelf(std::shared_ptr<int> queries) : queries_(std::move(queries)) {}

  std::vector<request::Request> requests;  // every request carried out, in order
  Log log;

  std::string_view task() const override { return "shelf"; }

  app::Outcome carry_out(const request::Request& r, const app::TypeOracle& isa) override {
    requests.push_back(r);
    app::Outcome o;
    o.status = app::Status::refused;
    o.said.push_back(phrase(outcome::Kind::not_understood));
    if (r.type != request::PredicateType::command || !r.process) return o;
    for (const request::ObjectDescriptor& d : r.process->acted_upon) {
      const std::vector<std::string> fits = matching(d, isa);
      if (fits.size() != 1) return o;
      log.push_back(fits.front());
      o.grounded.push_back({d.pointer, fits.front()});
    }
    o.status = app::Status::done;
    o.said = {phrase(outcome::Kind::done)};
    o.details = {{"log", log}};
    return o;
  }
  app::Outcome refused_ntuple(const request::Error& e) const override {
    app::Outcome o;
    o.said.push_back(phrase(outcome::Kind::bad_ntuple));
    o.said.back().detail = e.message;
    return o;
  }
  ReferenceQuery reference_query(const app::TypeOracle& isa) const override {
    return [this, isa](const request::ObjectDescriptor& d) {
      ++*queries_;
      return matching(d, isa);
    };
  }
  app::Snapshot snapshot() const override { return {log}; }
  void restore(const app::Snapshot& s) override {
    if (const auto* l = std::any_cast<Log>(&s.state)) log = *l;
  }
  json state_json() const override { return {{"log", log}}; }
  std::string state_table(const reply::Replies&) const override {
    std::string out;
    for (const Thing& t : things_)
      out += t.name + " " + t.color + " " + t.type + "\n";
    return out;
  }
  std::string picture(const reply::Replies&, const app::PictureText& text) const override {
    return "<svg><text>" + text.title + "</text></svg>";
  }
  std::vector<std::string> banner_lines(const reply::Replies&) const override {
    std::vector<std::string> lines;
    for (const Thing& t : things_)
      lines.push_back("shelf object " + t.name);
    return lines;
  }
  std::string speaker(const app::Outcome&, const json&) const override { return ""; }

 private:
  static app::Phrase phrase(outcome::Kind k) {
    app::Phrase p;
    p.kind = k;
    return p;
  }
  std::vector<std::string> matching(const request::ObjectDescriptor& d,
                                    const app::TypeOracle& isa) const {
    std::vector<std::string> out;
    for (const Thing& t : things_) {
      if (d.referent && *d.referent != t.name) continue;
      if (!d.type.empty() && !isa(t.type, d.type)) continue;
      if (d.color && *d.color != t.color) continue;
      out.push_back(t.name);
    }
    return out;
  }
  std::vector<Thing> things_{
      {"jar", "box", "red"}, {"tin", "box", "blue"}, {"pot", "box", "green"}};
  std::shared_ptr<int> queries_;
};

const request::ObjectDescriptor& acted_upon(const request::Request& r) {
  REQUIRE(r.process);
  REQUIRE(r.process->acted_upon.size() == 1);
  return r.process->acted_upon.front();
}

}  // namespace

TEST_CASE("fake app: the engine resolves pronouns and 'one' through its query", "[app][fake]") {
  auto queries = std::make_shared<int>(0);
  auto owned = std::make_unique<Shelf>(queries);
  Shelf& shelf = *owned;
  auto made = dialog::Session::create(testing::english_table(), std::move(owned));
  REQUIRE(made);
  dialog::Session& s = made.value();

  const dialog::Turn first = s.say("push the red box north");
  REQUIRE(first.outcome.status == app::Status::done);
  CHECK(first.record().at("log") == json{"jar"});
  CHECK(shelf.log == std::vector<std::string>{"jar"});

  // "it" is the object the last command was found to be, not a description of it.
  const int before_it = *queries;
  const dialog::Turn it = s.say("push it east");
  REQUIRE(it.outcome.status == app::Status::done);
  REQUIRE(shelf.requests.size() == 2);
  CHECK(acted_upon(shelf.requests[1]).referent == std::optional<std::string>("jar"));
  CHECK(shelf.log == std::vector<std::string>{"jar", "jar"});

  // "the blue one": a box (the noun said before) that is blue, which only the task knows.
  const dialog::Turn one = s.say("push the blue one west");
  REQUIRE(one.outcome.status == app::Status::done);
  CHECK(acted_upon(shelf.requests[2]).type == "box");
  CHECK(acted_upon(shelf.requests[2]).color == std::optional<std::string>("blue"));
  CHECK(shelf.log.back() == "tin");
  CHECK(*queries > before_it);

  // Undo takes back the last turn that was done, through the task's snapshot.
  CHECK(s.undo());
  CHECK(shelf.log == std::vector<std::string>{"jar", "jar"});
}

TEST_CASE("fake app: a sentence not understood is refused by the engine", "[app][fake]") {
  auto owned = std::make_unique<Shelf>(std::make_shared<int>(0));
  Shelf& shelf = *owned;
  auto made = dialog::Session::create(testing::english_table(), std::move(owned));
  REQUIRE(made);
  const dialog::Turn t = made.value().say("glorp the frobnitz");
  CHECK(t.outcome.status == app::Status::error);
  REQUIRE(t.outcome.said.size() == 1);
  CHECK(t.outcome.said.front().kind == outcome::Kind::unknown_words);
  CHECK(t.outcome.reply == "Sorry, I don't know the words 'glorp' and 'frobnitz'.");
  CHECK(shelf.log.empty());
  CHECK_FALSE(made.value().undo());
}

TEST_CASE("fake app: the chat shows the task's views and no speaker", "[app][fake]") {
  dialog::ChatConfig c;
  c.default_table = [](const std::string& lang) {
    return (fs::path(CONSTRUE_BINARY_DIR) / "share" / (lang + "-robot.ecgt")).string();
  };
  c.application = []() -> Result<std::unique_ptr<app::Application>, Error> {
    return std::unique_ptr<app::Application>(std::make_unique<Shelf>(std::make_shared<int>(0)));
  };
  c.task = "shelf";
  c.state_file = "shelf.json";
  auto chat = dialog::Chat::create(std::move(c));
  REQUIRE(chat);
  CHECK(chat.value().banner().find("shelf object tin\n") != std::string::npos);
  const dialog::ChatEvent ev = chat.value().handle("push the green box south");
  CHECK(ev.speaker.empty());
  CHECK(ev.record.at("status") == "done");
  CHECK(ev.record.at("log") == json{"pot"});
  CHECK(chat.value().handle(":world").text == "jar red box\ntin blue box\npot green box\n");
  CHECK(chat.value().script().find("--task shelf") != std::string::npos);
}
