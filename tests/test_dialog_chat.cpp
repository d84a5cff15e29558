// The chat loop in process (dialog::Chat): turns and their speakers, the commands, bad
// turns that keep the session going, language switches, the saved script, and the
// pictures and HTML it writes.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "construe/dialog/chat.hpp"
#include "construe/robot/robot_app.hpp"
#include "support/files.hpp"

using namespace construe;
namespace fs = std::filesystem;

namespace {

fs::path small_world() {
  return fs::path(CONSTRUE_SOURCE_DIR) / "tests" / "data" / "dialog" / "small-world.json";
}

dialog::ChatConfig config() {
  dialog::ChatConfig c;
  c.default_table = [](const std::string& lang) {
    return (fs::path(CONSTRUE_BINARY_DIR) / "share" / (lang + "-robot.ecgt")).string();
  };
  auto factory = robot::factory(small_world());
  REQUIRE(factory);
  c.application = std::move(factory).value();
  c.state_file = small_world();
  c.default_state = false;
  return c;
}

dialog::Chat open_chat(dialog::ChatConfig c = config()) {
  auto chat = dialog::Chat::create(std::move(c));
  if (!chat) FAIL(chat.error().message);
  return std::move(chat).value();
}

double x_of(dialog::Chat& chat, const std::string& name) {
  auto* robot = dynamic_cast<robot::RobotApplication*>(&chat.session().application());
  REQUIRE(robot);
  auto o = robot->world().object(name);
  REQUIRE(o);
  return o->pose.x;
}

fs::path scratch(const std::string& what) {
  fs::path p =
      fs::temp_directory_path() / ("construe_chat_" + std::to_string(getpid()) + "_" + what);
  fs::remove_all(p);
  return p;
}

using test_support::slurp;

}  // namespace

TEST_CASE("chat: a command, its undo, the world and the analysis", "[dialog][chat]") {
  dialog::Chat chat = open_chat();
  dialog::ChatEvent ev = chat.handle("Robot1, push the blue box East!");
  CHECK(ev.kind == dialog::ChatEvent::Kind::turn);
  CHECK(ev.speaker == "robot1");
  CHECK(ev.text == "OK, I pushed the blue box 1.0 m east.");
  CHECK(ev.record.at("status") == "done");
  CHECK(x_of(chat, "box1") == Approx(4.0).margin(0.05));

  ev = chat.handle(":world");
  CHECK(ev.kind == dialog::ChatEvent::Kind::command);
  CHECK(ev.text.rfind("name      type    colour  size   x       y       heading\n", 0) == 0);
  CHECK(ev.text.find("\nbox1      box     blue    1.00   ") != std::string::npos);
  CHECK(ev.text.find("\nbox2      box     yellow  0.40   1.50    3.00    30° (northeast)\n") !=
        std::string::npos);

  ev = chat.handle(":why");
  CHECK(ev.text.find("analysis of \"Robot1, push the blue box East!\": complete") == 0);
  CHECK(ev.text.find("construction tree") != std::string::npos);
  CHECK(ev.text.find("[0,") != std::string::npos);  // spans
  CHECK(ev.text.find("SemSpec (the meaning") != std::string::npos);
  CHECK(ev.text.find("      content: CausedMotion #") != std::string::npos);
  CHECK(ev.text.find("          color: @blue\n") != std::string::npos);
  CHECK(ev.text.find("size: @size") == std::string::npos);  // unfilled: not shown
  CHECK(ev.text.find("\"predicate_type\": \"command\"") != std::string::npos);

  CHECK(chat.handle(":undo").text == "OK, the world is back as it was before the last command.");
  CHECK(x_of(chat, "box1") == Approx(3.0).margin(0.01));
  CHECK(chat.handle(":undo").text == "There is nothing to undo.");
  CHECK_FALSE(chat.finished());
  CHECK(chat.handle(":quit").text == "Bye.");
  CHECK(chat.finished());
}

TEST_CASE("chat: bad turns get a clear reply and the session goes on", "[dialog][chat]") {
  dialog::Chat chat = open_chat();
  CHECK(chat.handle("").text == "Please say something.");
  CHECK(chat.handle("Robot1, fly to the blue box!").text == "Sorry, I don't know the word 'fly'.");
  CHECK(chat.handle("blue the the box").text ==
        "Sorry, I understood only parts of that: I could not fit 'blue' and 'the' in with the "
        "rest.");
  CHECK(chat.handle("Robot1, move to location 40 40!").record.at("status") == "refused");
  CHECK(chat.handle(":frobnicate").text ==
        "I don't know the command ':frobnicate'; :help lists the commands.");
  CHECK(chat.handle(":why").text.find("analysis of \"Robot1, move to location 40 40!\"") == 0);
  CHECK(chat.handle("where is the blue box?").text == "The blue box is at (3.0, 2.0).");
  CHECK_FALSE(chat.finished());
}

TEST_CASE("chat: :lang switches the grammar and the world goes on", "[dialog][chat]") {
  dialog::Chat chat = open_chat();
  chat.handle("Robot1, push the blue box East!");
  // The Spanish table answers in Spanish, its own commands too.
  CHECK(chat.handle(":lang es").text.rfind("Ahora hablo español", 0) == 0);
  CHECK(chat.handle("dónde está la caja azul?").text == "La caja azul está en (4,0; 2,0).");
  CHECK(chat.handle(":lang fr").text.rfind("Lo siento, no puedo cambiar a 'fr'", 0) == 0);
  CHECK(chat.handle("dónde está la caja azul?").record.at("status") == "answered");
  chat.handle(":reset");
  CHECK(chat.handle("dónde está la caja azul?").text == "La caja azul está en (3,0; 2,0).");
}

TEST_CASE("chat: in Spanish the banner, help, world table and analysis are Spanish",
          "[dialog][chat]") {
  dialog::ChatConfig c = config();
  c.lang = "es";
  dialog::Chat chat = open_chat(c);
  const std::string banner = chat.banner();
  CHECK(banner.rfind("Chat de Construe, en español, en el mundo " + small_world().string() + ":\n",
                     0) == 0);
  CHECK(banner.find("  robot1: robot en (") != std::string::npos);
  CHECK(banner.find("  box1: caja azul, 1,0 m, en (3,0; 2,0)\n") != std::string::npos);
  CHECK(banner.find("\n:help enumera las órdenes; :quit o Ctrl-D sale.\n") != std::string::npos);
  const std::string help = chat.handle(":help").text;
  CHECK(help.rfind("Pide algo o haz una pregunta, por ejemplo:\n", 0) == 0);
  CHECK(help.find("\n  :world       el mundo ahora, como tabla\n") != std::string::npos);
  const std::string world = chat.handle(":world").text;
  CHECK(world.rfind("nombre    tipo    color   tamaño x       y       rumbo\n", 0) == 0);
  CHECK(world.find("\nbox1      caja    azul    1.00   ") != std::string::npos);
  chat.handle("Robot1, empuja la caja azul al este!");
  const std::string why = chat.handle(":why").text;
  CHECK(why.rfind("análisis de \"Robot1, empuja la caja azul al este!\": completo, coste ", 0) ==
        0);
  CHECK(why.find("\nárbol de construcciones") != std::string::npos);
  CHECK(why.find("\nn-tupla:\n") != std::string::npos);
  for (const char* english : {"robot at", "facing", "Talk to", "Commands", "analysis of"}) {
    CHECK(banner.find(english) == std::string::npos);
    CHECK(help.find(english) == std::string::npos);
    CHECK(why.find(english) == std::string::npos);
  }
  // The English table keeps its words.
  dialog::Chat english = open_chat();
  CHECK(english.banner().rfind("Construe chat, speaking English, in the world ", 0) == 0);
  CHECK(english.handle(":help").text.rfind("Say a request or ask a question, for example:\n", 0) ==
        0);
}

TEST_CASE("chat: the HTML page of a Spanish dialog is Spanish", "[dialog][chat][svg]") {
  dialog::ChatConfig c = config();
  c.lang = "es";
  c.html_file = scratch("pagina.html");
  {
    dialog::Chat chat = open_chat(c);
    chat.handle("Robot1, empuja la caja azul al este!");
    chat.handle(":undo");
  }
  const std::string page = slurp(c.html_file);
  CHECK(page.find("<b>tú:</b> Robot1, empuja la caja azul al este!") != std::string::npos);
  CHECK(page.find("<b>tú:</b> :undo") != std::string::npos);
  CHECK(page.find("<summary>análisis</summary>") != std::string::npos);
  CHECK(page.find("árbol de construcciones") != std::string::npos);
  CHECK(page.find("n-tupla:") != std::string::npos);
  for (const char* english : {"<b>you:</b>", ">analysis<", "construction tree", "n-tuple:"})
    CHECK(page.find(english) == std::string::npos);
  fs::remove(c.html_file);
}

TEST_CASE("chat: the script replays the dialog without :save, :help or :quit", "[dialog][chat]") {
  dialog::ChatConfig c = config();
  c.seed = 7;
  dialog::Chat chat = open_chat(c);
  chat.handle("# a comment");
  chat.handle("Robot1, push the blue box East!");
  chat.handle(":help");
  chat.handle(":world");
  chat.handle(":save /nonexistent-folder/x.txt");
  chat.handle(":undo");
  const std::string script = chat.script();
  CHECK(script.find("-w " + small_world().string()) != std::string::npos);
  CHECK(script.find("--seed 7") != std::string::npos);
  const std::string body = script.substr(script.find('\n') + 1);
  CHECK(body == "# a comment\nRobot1, push the blue box East!\n:world\n:undo\n");
}

TEST_CASE("chat: pictures after each command and an HTML page", "[dialog][chat][svg]") {
  dialog::ChatConfig c = config();
  c.svg_dir = scratch("svg");
  c.html_file = scratch("page.html");
  dialog::Chat chat = open_chat(c);
  chat.handle("# First a push,");
  chat.handle("# then a question.");
  chat.handle("#");
  chat.handle("# A new paragraph.");
  chat.handle("Robot1, push the blue box East!");
  chat.handle("where is the blue box?");  // a question changes nothing: no picture
  dialog::ChatEvent ev = chat.handle("Robot1, move to the yellow box!");
  CHECK(ev.picture == (c.svg_dir / "turn-003.svg").string());
  chat.handle(":undo");
  std::vector<std::string> names;
  for (const fs::path& p : chat.pictures())
    names.push_back(p.filename().string());
  CHECK(names == std::vector<std::string>{"scene-000.svg", "turn-001.svg", "turn-003.svg",
                                          "turn-003-undo.svg"});
  // The push: the box's track and the robot's path are drawn.
  const std::string push = slurp(c.svg_dir / "turn-001.svg");
  boost::property_tree::ptree tree;
  std::istringstream in(push);
  boost::property_tree::read_xml(in, tree);
  CHECK(push.find("class=\"track\" data-name=\"box1\"") != std::string::npos);
  CHECK(push.find("class=\"path\" data-name=\"robot1\"") != std::string::npos);
  CHECK(push.find("class=\"was\" data-name=\"box1\"") != std::string::npos);
  CHECK(push.find("data-name=\"box2\"") != std::string::npos);
  CHECK(push.find("class=\"track\" data-name=\"box2\"") == std::string::npos);  // it stayed

  const std::string page = slurp(c.html_file);
  CHECK(page.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(page.find("OK, I pushed the blue box 1.0 m east.") != std::string::npos);
  CHECK(page.find("<b>you:</b> Robot1, push the blue box East!") != std::string::npos);
  CHECK(page.find("<summary>analysis</summary>") != std::string::npos);
  CHECK(page.find("construction tree (token spans") != std::string::npos);
  CHECK(page.find("&quot;predicate_type&quot;: &quot;command&quot;") != std::string::npos);
  CHECK(page.find("<svg") != std::string::npos);
  CHECK(page.find("src=\"") == std::string::npos);  // self-contained: nothing to fetch
  // A script's comment lines run together into paragraphs; "#" alone ends one.
  CHECK(page.find("<p class=\"comment\">First a push, then a question.</p>") != std::string::npos);
  CHECK(page.find("<p class=\"comment\">A new paragraph.</p>") != std::string::npos);
  fs::remove_all(c.svg_dir);
  fs::remove(c.html_file);
}
