#include "construe/solver/reference_query.hpp"

#include "ntuple.hpp"
#include "resolve.hpp"

namespace construe::solver {

namespace {

using nlohmann::json;

// Landmarks become plural: "near the red box" fits what is near any red box, since the
// specializer asks before anyone could say which red box.
void widen_landmarks(json& descriptor) {
  if (!descriptor.is_object() || !descriptor.contains("location")) return;
  json& loc = descriptor["location"];
  if (!loc.is_object()) return;
  for (const char* key : {"object", "second_object"}) {
    if (!loc.contains(key) || !loc[key].is_object()) continue;
    loc[key]["number"] = "plural";
    widen_landmarks(loc[key]);
  }
}

}  // namespace

std::vector<std::string> matching_objects(const json& descriptor, const world::RobotApi& world,
                                          const TypeOracle& isa) {
  json wide = descriptor;
  widen_landmarks(wide);
  auto parsed = parse_object(wide, "");
  if (!parsed) return {};
  Scene scene;
  scene.objects = world.objects();
  scene.room = world.room();
  scene.isa = isa;
  for (const world::ObjectInfo& o : scene.objects) {
    if (o.body == world::BodyKind::robot) {
      scene.viewer = o.pose.position();
      break;
    }
  }
  std::mt19937_64 unused_rng(1);  // plural landmarks never draw from it
  Found found = find_matches(parsed.value(), scene, unused_rng);
  std::vector<std::string> names;
  if (const auto* m = std::get_if<Matches>(&found)) {
    for (std::size_t i : m->objects)
      names.push_back(scene.objects[i].name);
  }
  return names;
}

ReferenceQuery make_reference_query(const world::RobotApi& world, TypeOracle isa) {
  return [&world, isa = std::move(isa)](const json& descriptor) {
    return matching_objects(descriptor, world, isa);
  };
}

}  // namespace construe::solver
