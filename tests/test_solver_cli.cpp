// `ecg run`: the n-tuple file formats, the records it prints, the default world.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "construe/solver/run_loop.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Ran {
  int status = -1;
  std::vector<json> records;
  std::string text;
};

// Runs build/bin/ecg with `args`, its stdout parsed as JSON lines.
Ran ecg(const std::string& args) {
  const fs::path exe = test_support::binary("ecg");
  REQUIRE(fs::exists(exe));
  const test_support::Ran ran = test_support::run_line(exe, "run " + args);
  Ran r;
  r.status = ran.status;
  r.text = ran.merged();
  std::istringstream lines(ran.out);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty() && line[0] == '{') r.records.push_back(json::parse(line));
  }
  return r;
}

std::string data(const std::string& rel) {
  return (fs::path(CONSTRUE_SOURCE_DIR) / "tests/data" / rel).string();
}

}  // namespace

TEST_CASE("n-tuple files: one object, an array, or JSON lines", "[solver][cli]") {
  auto one = construe::solver::parse_ntuple_text(R"({"predicate_type": "command"})");
  REQUIRE(one.has_value());
  CHECK(one.value().size() == 1);
  auto array = construe::solver::parse_ntuple_text(R"([{"a": 1}, {"b": 2}])");
  REQUIRE(array.has_value());
  CHECK(array.value().size() == 2);
  auto lines = construe::solver::parse_ntuple_text("{\"a\": 1}\n\n{\"b\": 2}\n{\"c\": 3}\n");
  REQUIRE(lines.has_value());
  CHECK(lines.value().size() == 3);
  auto bad = construe::solver::parse_ntuple_text("{\"a\": 1}\n{\"b\": }\n");
  REQUIRE_FALSE(bad.has_value());
  CHECK(bad.error().line == 2);
  CHECK_FALSE(construe::solver::parse_ntuple_text("[1, 2]").has_value());
}

TEST_CASE("ecg run prints one record per n-tuple, carrying the dialog", "[solver][cli]") {
  const fs::path file =
      fs::temp_directory_path() / ("ecg_run_dialog_" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream f(file);
    for (const char* name : {"where_green_box", "push_red_box_south", "fragment_the_small_one"}) {
      std::ifstream in(data(std::string("ntuples/") + name + ".json"));
      f << json::parse(in).dump() << '\n';
    }
  }
  const Ran r = ecg("--ntuple " + file.string());
  fs::remove(file);
  INFO(r.text);
  CHECK(r.status == 0);
  REQUIRE(r.records.size() == 3);
  CHECK(r.records[0]["reply"] == "The green box is at (-3.0, 3.0).");
  CHECK(r.records[1]["status"] == "clarify");
  CHECK(r.records[2]["status"] == "done");
  for (const json& rec : r.records) {
    for (const char* key : {"reply", "status", "ntuple", "actions", "world"})
      CHECK(rec.contains(key));
    CHECK(rec["world"]["objects"].size() == 6);
  }
  const json& box4 = r.records[2]["world"]["objects"][5];
  CHECK(box4["name"] == "box4");
  CHECK(box4["y"].get<double>() == Approx(0.2).margin(0.1));
}

TEST_CASE("ecg run takes a world file and reports a bad one", "[solver][cli]") {
  const Ran ok = ecg("-w " + data("worlds/narrow_room.json") + " --ntuple " +
                     data("ntuples/how_many_boxes.json"));
  INFO(ok.text);
  CHECK(ok.status == 0);
  REQUIRE(ok.records.size() == 1);
  CHECK(ok.records[0]["answer"]["count"] == 1);
  const Ran bad = ecg("-w " + data("worlds_bad/negative_size.json") + " --ntuple " +
                      data("ntuples/how_many_boxes.json"));
  CHECK(bad.status == 2);
  CHECK(bad.text.find("/objects/2/size") != std::string::npos);
  CHECK(ecg("--ntuple /nonexistent.json").status == 2);
  CHECK(ecg("").status == 2);  // nothing to run: no arguments, empty standard input
  CHECK(ecg("--ntuple " + data("ntuples/bad_heading.json")).status == 1);
}
