// Measures how much faster than real time the box world runs on the default scene:
// robot1 drives to the north side of box4 and pushes it 1 m south, then everything
// settles. Prints the median over repeats of simulated seconds per wall-clock second,
// for the whole scene and for the push alone, and the final box4 position (the same on
// every repeat: the simulation is deterministic). A second figure runs the same request
// through the solver ("push the small red box 1 m south" as an n-tuple), planning
// included. Wall-clock figures suffer when other work shares the cores; the figure per
// CPU second of this process does not.
//
//   bench_world [--repeats N] [--world FILE]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "construe/bench/stats.hpp"
#include "construe/solver/solver.hpp"
#include "construe/world/sim_world.hpp"
#include "construe/world/world_file.hpp"

namespace {

using construe::world::Pose;
using construe::world::SimWorld;

struct Run {
  double scene_ratio = 0.0;  // simulated / wall seconds, whole scene
  double scene_cpu = 0.0;    // simulated / CPU seconds, whole scene
  double push_ratio = 0.0;   // simulated / wall seconds, the push drive only
  double simulated = 0.0;    // simulated seconds of the whole scene
  Pose box4;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Run run_once(const construe::world::WorldSpec& spec) {
  auto made = SimWorld::create(spec);
  SimWorld& w = made.value();
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  const Pose box = *w.pose("box4");
  // Robot front 0.2 m short of the box's north face, facing south.
  const Pose contact{box.x, box.y + 0.25 + 0.25 + 0.2, -std::numbers::pi / 2};
  w.move_to("robot1", Pose{contact.x + 1.0, contact.y + 0.6, 0.0}, 0.8);  // clear of box2
  w.move_to("robot1", contact, 0.8);
  const double before_push = w.time();
  const auto t_push = std::chrono::steady_clock::now();
  w.drive("robot1", 1.2, 0.48);
  const double push_wall = seconds_since(t_push);
  const double push_sim = w.time() - before_push;
  w.settle();
  const double wall = seconds_since(t0);
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  return {w.time() / wall, w.time() / cpu, push_sim / push_wall, w.time(), *w.pose("box4")};
}

// Simulated seconds per wall second of the solver running the push n-tuple.
double run_solver_once(const construe::world::WorldSpec& spec) {
  auto made = SimWorld::create(spec);
  SimWorld& w = made.value();
  const auto ntuple = nlohmann::json::parse(R"({"predicate_type": "command",
    "return_type": "error_descriptor",
    "process": {"kind": "caused_motion", "action": "push",
                "acted_upon": {"type": "box", "givenness": "definite", "color": "red", "size": "small"},
                "heading": "south", "distance": {"value": 1, "units": "meter"}}})");
  construe::solver::Session session;
  const auto t0 = std::chrono::steady_clock::now();
  construe::solver::solve(ntuple, {{"meter", 1.0}}, w, session);
  return w.time() / seconds_since(t0);
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5;
  std::string world_file =
      construe::world::default_world_path(std::filesystem::path(argv[0]).parent_path()).string();
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--world") == 0) world_file = argv[i + 1];
  }
  auto spec = construe::world::load_world(world_file);
  if (!spec) {
    std::fprintf(stderr, "%s\n", spec.error().text().c_str());
    return 1;
  }
  std::vector<double> scene;
  std::vector<double> scene_cpu;
  std::vector<double> push;
  std::vector<double> solver;
  Run last;
  for (int r = 0; r < repeats; ++r) {
    last = run_once(spec.value());
    scene.push_back(last.scene_ratio);
    scene_cpu.push_back(last.scene_cpu);
    push.push_back(last.push_ratio);
    solver.push_back(run_solver_once(spec.value()));
  }
  std::printf("world: %s\nrepeats: %d\n", world_file.c_str(), repeats);
  std::printf("scene: %.1f simulated s, median %.1fx real time (%.1f simulated s per CPU s)\n",
              last.simulated, construe::bench::median(scene), construe::bench::median(scene_cpu));
  std::printf("push alone: median %.1fx real time\n", construe::bench::median(push));
  std::printf("solver, push n-tuple (planning included): median %.1fx real time\n",
              construe::bench::median(solver));
  std::printf("box4 after the push: (%.6f, %.6f), yaw %.4f deg\n", last.box4.x, last.box4.y,
              construe::world::degrees(last.box4.yaw));
  return 0;
}
