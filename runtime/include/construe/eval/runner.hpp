// Running corpus items end to end: each item in a fresh dialog session with its own world
// (a dialog's turns in order), the observations checked against the expectations, the
// outcome as a store record. Items run in parallel, one worker per core; results are
// handed back in the items' order whatever order they finish in.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "construe/app/application.hpp"
#include "construe/corpus/corpus.hpp"
#include "construe/eval/check.hpp"
#include "construe/store/store.hpp"
#include "construe/table/table.hpp"
#include "construe/world/spec.hpp"

namespace construe::eval {

enum class WorldMode {
  always,  // every item runs in a session with the solver and a simulated world
  needed,  // only items with status/reply/world expectations do; the others stop at the n-tuple
};

struct Config {
  const Table* table = nullptr;
  // The task's applications; empty: the robot's, in `world`. Only the robot's turns have a
  // world the `world:` expectations check (Observation::before and after).
  app::Factory factory;
  world::WorldSpec world;
  WorldMode world_mode = WorldMode::always;
  std::uint64_t seed = 1;  // the solver's generator for indefinite descriptions
  int jobs = 0;            // 0: every core
};

struct ItemRun {
  store::ItemRecord record;
  std::vector<Observation> turns;  // what each turn did (empty for a skipped item)
  // Per turn: the failing expectations' lines, for --update.
  std::vector<std::vector<int>> failed_lines;
};

// Whether an item's expectations need the solver and the world.
bool needs_world(const corpus::Item& item);

// One item, from scratch (a fresh discourse, and a fresh world when one is needed).
ItemRun run_item(const Config& config, const corpus::Item& item, std::int64_t ordinal);

// Every item; `done(i, run)` is called on the calling thread for items 0, 1, 2, ... in order,
// as soon as each one and those before it are finished. Returning false from `done` stops
// the run (the workers finish the item they are on).
void run_items(const Config& config, const std::vector<const corpus::Item*>& items,
               const std::vector<std::int64_t>& ordinals,
               const std::function<bool(std::size_t, ItemRun&&)>& done);

}  // namespace construe::eval
