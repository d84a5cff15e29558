// The default box world (corpora/worlds/default.json), as the world and solver tests start
// from it.
#pragma once

#include <catch2/catch.hpp>
#include <filesystem>

#include "construe/world/sim_world.hpp"
#include "construe/world/world_file.hpp"

namespace construe::testing {

inline world::SimWorld default_world() {
  auto spec =
      world::load_world(std::filesystem::path(CONSTRUE_SOURCE_DIR) / "corpora/worlds/default.json");
  REQUIRE(spec.has_value());
  auto created = world::SimWorld::create(spec.value());
  REQUIRE(created.has_value());
  return std::move(created).value();
}

}  // namespace construe::testing
