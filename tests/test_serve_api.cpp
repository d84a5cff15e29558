// `ecg serve`'s JSON API through a real HTTP client against a server the test starts:
// one-sentence analyses and n-tuples the same as `ecg analyze` / `ecg ntuple` print, dialog
// sessions each in its own world (say, world, undo, turns, delete), corpus runs with
// progress, coverage.
#include <chrono>
#include <thread>

#include "construe/solitaire/application.hpp"
#include "test_serve_support.hpp"

using namespace serve_test;

namespace {

// What the ecg binary prints for one sentence, as JSON.
json ecg_prints(const std::string& command, const std::string& sentence, const std::string& lang) {
  const test_support::Ran r =
      test_support::run(test_support::binary("ecg"), {command, "--lang", lang, sentence});
  INFO(r.err);
  return json::parse(r.out);
}

json say(unsigned short port, const std::string& id, const std::string& utterance) {
  const Reply r = post(port, "/api/sessions/" + id + "/say", {{"utterance", utterance}});
  INFO(r.body);
  REQUIRE(r.status == 200);
  return r.data();
}

json object_named(const json& world, const std::string& name) {
  for (const json& o : world.at("objects"))
    if (o.at("name") == name) return o;
  FAIL("no object " << name);
  return {};
}

}  // namespace

TEST_CASE("serve: /api/analyze answers the record ecg analyze prints", "[serve]") {
  Served s;
  for (const auto& [lang, sentence] : std::vector<std::pair<std::string, std::string>>{
           {"en", "Robot1, push the blue box East!"},
           {"es", "Robot1, empuje la caja azul al este!"}}) {
    const Reply r = post(s.port, "/api/analyze", {{"sentence", sentence}, {"lang", lang}});
    REQUIRE(r.status == 200);
    CHECK(r.content_type == "application/json");
    json got = r.data(), want = ecg_prints("analyze", sentence, lang);
    got.erase("time_us");
    want.erase("time_us");
    CHECK(got == want);
    CHECK(got.at("ok") == true);
  }
}

TEST_CASE("serve: /api/ntuple answers the n-tuple ecg ntuple prints", "[serve]") {
  Served s;
  const std::string sentence = "Robot1, move to the north side of the blue box!";
  const Reply r = post(s.port, "/api/ntuple", {{"sentence", sentence}, {"lang", "en"}});
  REQUIRE(r.status == 200);
  CHECK(r.data() == ecg_prints("ntuple", sentence, "en"));
  CHECK(r.data().at("predicate_type") == "command");
}

TEST_CASE("serve: a session acts in its own world, with undo, turns and delete", "[serve]") {
  Served s;
  const Reply created = post(s.port, "/api/sessions", {{"lang", "en"}});
  REQUIRE(created.status == 201);
  const std::string a = created.data().at("id");
  const std::string b = post(s.port, "/api/sessions", {{"lang", "en"}}).data().at("id");
  CHECK(a != b);
  const json start = http(s.port, "GET", "/api/sessions/" + a + "/world").data();
  const double x0 = object_named(start, "box1").at("x");

  const json pushed = say(s.port, a, "Robot1, push the blue box East!");
  CHECK(pushed.at("status") == "done");
  CHECK(pushed.at("turn") == 1);
  CHECK(!pushed.at("actions").empty());
  CHECK(pushed.at("reply").get<std::string>().size() > 0);
  const json after = http(s.port, "GET", "/api/sessions/" + a + "/world").data();
  CHECK(object_named(after, "box1").at("x").get<double>() > x0 + 0.5);
  CHECK(object_named(pushed.at("world"), "box1") == object_named(after, "box1"));
  // The other session's world did not move.
  const json other = http(s.port, "GET", "/api/sessions/" + b + "/world").data();
  CHECK(object_named(other, "box1").at("x").get<double>() == Approx(x0));

  // The turn again, with its analysis and its picture.
  const Reply turn = http(s.port, "GET", "/api/sessions/" + a + "/turns/1");
  REQUIRE(turn.status == 200);
  CHECK(turn.data().at("analysis").at("tree").at("cxn").is_string());
  CHECK(turn.data().at("scene").get<std::string>().find("<svg") != std::string::npos);
  CHECK(http(s.port, "GET", "/api/sessions/" + a + "/turns/2").status == 404);
  const Reply scene = http(s.port, "GET", "/api/sessions/" + a + "/scene");
  CHECK(scene.content_type == "image/svg+xml");
  CHECK(scene.body.find("data-name=\"box1\"") != std::string::npos);

  const Reply undo = post(s.port, "/api/sessions/" + a + "/undo", json::object());
  REQUIRE(undo.status == 200);
  CHECK(undo.data().at("undone") == true);
  CHECK(object_named(undo.data().at("world"), "box1").at("x").get<double>() == Approx(x0));
  CHECK(post(s.port, "/api/sessions/" + a + "/undo", json::object()).data().at("undone") == false);

  CHECK(http(s.port, "DELETE", "/api/sessions/" + a).status == 200);
  CHECK(http(s.port, "GET", "/api/sessions/" + a + "/world").status == 404);
  CHECK(post(s.port, "/api/sessions/" + a + "/say", {{"utterance", "hello"}}).status == 404);
}

TEST_CASE("serve: a clarification question and its answer across two requests", "[serve]") {
  Served s;
  const std::string id = post(s.port, "/api/sessions", {{"lang", "en"}}).data().at("id");
  const json asked = say(s.port, id, "Robot1, move to the red box!");
  CHECK(asked.at("status") == "clarify");
  CHECK(asked.at("reply").get<std::string>().find("Which red box") != std::string::npos);
  const json answered = say(s.port, id, "the small one");
  CHECK(answered.at("status") == "done");
}

TEST_CASE("serve: the sessions talk to the task's application (the card game)", "[serve]") {
  const fs::path deal = source_dir() / "apps" / "solitaire" / "data" / "default.json";
  const serve::TaskSpec game{"solitaire", [deal](const json& state, std::uint64_t) {
                               return state.is_null()
                                          ? construe::solitaire::factory(deal)
                                          : construe::solitaire::factory_of_json(state, "world");
                             }};
  Served s({{"en", {}, binary_dir() / "share" / "en-solitaire.ecgt", {}}}, {}, game);
  const Reply created = post(s.port, "/api/sessions", {{"lang", "en"}});
  REQUIRE(created.status == 201);
  const std::string id = created.data().at("id");
  const json start = http(s.port, "GET", "/api/sessions/" + id + "/world").data();
  REQUIRE(start.at("waste").empty());
  const json drew = say(s.port, id, "draw");
  CHECK(drew.at("status") == "done");
  const json after = http(s.port, "GET", "/api/sessions/" + id + "/world").data();
  CHECK(after.at("waste").size() == 1);
  CHECK(after.at("stock").size() + 1 == start.at("stock").size());
  const Reply scene = http(s.port, "GET", "/api/sessions/" + id + "/scene");
  CHECK(scene.content_type == "image/svg+xml");
  CHECK(scene.body.find("<svg") != std::string::npos);
  const Reply undo = post(s.port, "/api/sessions/" + id + "/undo", json::object());
  CHECK(undo.data().at("undone") == true);
  CHECK(undo.data().at("world") == start);
  // A state the request brings is the game's to check.
  json bad = start;
  bad["waste"] = json::array({"ZZ"});
  const Reply refused = post(s.port, "/api/sessions", {{"lang", "en"}, {"world", bad}});
  CHECK(refused.status == 422);
  CHECK(refused.data().at("error").get<std::string>().find("world") != std::string::npos);
}

TEST_CASE("serve: a session in a world the request brings", "[serve]") {
  Served s;
  const json world = json::parse(slurp(source_dir() / "corpora" / "worlds" / "default.json"));
  json one_box = world;
  json kept = json::array();
  for (const json& o : world.at("objects"))
    if (o.value("name", "") != "box2") kept.push_back(o);
  one_box["objects"] = kept;
  const Reply r = post(s.port, "/api/sessions", {{"lang", "en"}, {"world", one_box}});
  REQUIRE(r.status == 201);
  const std::string id = r.data().at("id");
  const json w = http(s.port, "GET", "/api/sessions/" + id + "/world").data();
  CHECK(w.at("objects").size() == kept.size());
  // A world with a defect is refused with what is wrong.
  json bad = world;
  bad["objects"][0]["size"] = -1;
  const Reply refused = post(s.port, "/api/sessions", {{"world", bad}});
  CHECK(refused.status == 422);
  CHECK(refused.data().at("error").get<std::string>().find("/objects/0") != std::string::npos);
}

TEST_CASE("serve: a corpus run shows its progress and each item's verdict", "[serve]") {
  Served s;
  const Reply started = post(s.port, "/api/corpus", {{"lang", "en"}});
  REQUIRE(started.status == 202);
  CHECK(post(s.port, "/api/corpus", {{"lang", "en"}}).status == 409);  // one run at a time
  json status;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::size_t seen_total = 0;
  do {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    status = http(s.port, "GET", "/api/status").data().at("grammars").at(0).at("corpus");
    seen_total = std::max<std::size_t>(seen_total, status.at("total").get<std::size_t>());
    CHECK(status.at("done").get<std::size_t>() <= status.at("total").get<std::size_t>() + 0);
  } while (status.at("state") == "running" && std::chrono::steady_clock::now() < deadline);
  REQUIRE(status.at("state") == "done");
  const json run = http(s.port, "GET", "/api/corpus?lang=en").data();
  CHECK(run.at("done") == run.at("total"));
  CHECK(run.at("items").size() == run.at("total").get<std::size_t>());
  CHECK(run.at("total").get<std::size_t>() > 50);
  CHECK(run.at("passed").get<std::size_t>() + run.at("failed").get<std::size_t>() > 50);
  CHECK(!run.contains("changes"));  // the first run has nothing to compare with
  // A second run is compared with the first: the same table changes nothing.
  REQUIRE(post(s.port, "/api/corpus", {{"lang", "en"}}).status == 202);
  do {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    status = http(s.port, "GET", "/api/corpus?lang=en").data();
  } while (status.at("state") == "running");
  REQUIRE(status.contains("changes"));
  CHECK(status.at("changes").at("broke").empty());
  CHECK(status.at("changes").at("fixed").empty());
}

TEST_CASE("serve: coverage of the corpus with the dead grammar", "[serve]") {
  Served s;
  const Reply r = http(s.port, "GET", "/api/coverage?lang=es");
  REQUIRE(r.status == 200);
  const json c = r.data();
  CHECK(c.at("sentences").get<std::size_t>() > 50);
  CHECK(c.at("constructions").at("used").get<std::size_t>() > 20);
  CHECK(c.at("constructions").at("total").get<std::size_t>() >=
        c.at("constructions").at("used").get<std::size_t>());
  CHECK(c.at("constructions").at("dead").size() ==
        c.at("constructions").at("total").get<std::size_t>() -
            c.at("constructions").at("used").get<std::size_t>());
}

TEST_CASE("serve: the page and its files", "[serve]") {
  Served s;
  const Reply page = http(s.port, "GET", "/");
  REQUIRE(page.status == 200);
  CHECK(page.content_type.find("text/html") == 0);
  CHECK(page.body.find("<script type=\"module\" src=\"/app.js\">") != std::string::npos);
  CHECK(http(s.port, "GET", "/app.js").content_type.find("text/javascript") == 0);
  CHECK(http(s.port, "GET", "/style.css").status == 200);
  CHECK(http(s.port, "GET", "/nothing.js").status == 404);
}
