#include "construe/solver/reference_query.hpp"

#include "construe/solver/ntuple.hpp"
#include "resolve.hpp"

namespace construe::solver {

namespace {

// Landmarks become plural: "near the red box" fits what is near any red box, since the
// specializer asks before anyone could say which red box.
ObjectDescriptor widened(ObjectDescriptor d) {
  if (!d.location) return d;
  LocationDescriptor loc = *d.location;
  for (ObjectDescriptor& l : loc.landmarks) {
    l = widened(std::move(l));
    l.number = Number::plural;
  }
  d.location = std::make_shared<const LocationDescriptor>(std::move(loc));
  return d;
}

}  // namespace

std::vector<std::string> matching_objects(const ObjectDescriptor& descriptor,
                                          const world::RobotApi& world, const TypeOracle& isa) {
  const ObjectDescriptor wide = widened(descriptor);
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
  Found found = find_matches(wide, scene, unused_rng);
  std::vector<std::string> names;
  if (const auto* m = std::get_if<Matches>(&found)) {
    for (std::size_t i : m->objects)
      names.push_back(scene.objects[i].name);
  }
  return names;
}

ReferenceQuery make_reference_query(const world::RobotApi& world, TypeOracle isa) {
  return [&world, isa = std::move(isa)](const ObjectDescriptor& descriptor) {
    return matching_objects(descriptor, world, isa);
  };
}

}  // namespace construe::solver
