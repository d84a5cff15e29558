#include "tasks.hpp"

#include "construe/robot/robot_app.hpp"
#include "construe/solitaire/application.hpp"
#include "construe/world/world_file.hpp"

namespace construe::cli {

const std::vector<Task>& tasks() {
  static const std::vector<Task> known{
      {"robot", [](const std::filesystem::path& exe) { return world::default_world_path(exe); },
       [](const std::filesystem::path& state, std::uint64_t seed) {
         return robot::factory(state, seed);
       },
       [](const nlohmann::json& state, std::string_view source, std::uint64_t seed) {
         return robot::factory_of_json(state, source, seed);
       }},
      // A deal is its own seed: the generator's seed picks nothing in a card game.
      {"solitaire",
       [](const std::filesystem::path& exe) { return solitaire::default_state_path(exe); },
       [](const std::filesystem::path& state, std::uint64_t) { return solitaire::factory(state); },
       [](const nlohmann::json& state, std::string_view source, std::uint64_t) {
         return solitaire::factory_of_json(state, source);
       }},
  };
  return known;
}

Result<const Task*, Error> find_task(std::string_view name) {
  std::string known;
  for (const Task& t : tasks()) {
    if (t.name == name) return &t;
    known += (known.empty() ? "" : ", ") + t.name;
  }
  return Error{"unknown task '" + std::string(name) + "' (known: " + known + ")"};
}

}  // namespace construe::cli
