#include "resolve.hpp"

#include <algorithm>
#include <cctype>

#include "spatial.hpp"
#include "thresholds.hpp"

namespace construe::solver {

namespace {

using world::ObjectInfo;

std::vector<ObjectInfo> pick(const Scene& scene, const std::vector<std::size_t>& indices) {
  std::vector<ObjectInfo> out;
  for (std::size_t i : indices)
    out.push_back(scene.objects[i]);
  return out;
}

// Keeps the candidates that stand in the location's relation to its landmarks. The
// landmarks are resolved first; a problem with one of them is the answer.
std::optional<Found> filter_location(const LocationDescriptor& loc, const Scene& scene,
                                     std::mt19937_64& rng, std::vector<std::size_t>& cands) {
  std::vector<std::vector<ObjectInfo>> landmark_sets;
  for (const ObjectDescriptor& l : loc.landmarks) {
    Found f = resolve(l, scene, rng);
    if (!std::holds_alternative<Matches>(f)) return f;
    landmark_sets.push_back(pick(scene, std::get<Matches>(f).objects));
  }
  if (is_extreme(loc.relation)) {
    // "the box closest to box1": the nearest of what the rest of the description fits.
    const std::vector<ObjectInfo> among = pick(scene, cands);
    std::vector<std::size_t> kept;
    for (std::size_t k :
         extreme_by_gap(loc.relation, among,
                        landmark_sets.empty() ? std::vector<ObjectInfo>{} : landmark_sets.front()))
      kept.push_back(cands[k]);
    cands = std::move(kept);
    return std::nullopt;
  }
  std::erase_if(cands, [&](std::size_t i) {
    const ObjectInfo& o = scene.objects[i];
    if (loc.relation == Relation::between) {
      return !relation_holds(loc.relation, o, {landmark_sets[0][0], landmark_sets[1][0]},
                             point_of(loc), scene.viewer);
    }
    if (landmark_sets.empty())
      return !relation_holds(loc.relation, o, {}, point_of(loc), scene.viewer);
    // A plural landmark ("near the red boxes"): any of them will do.
    return std::none_of(landmark_sets[0].begin(), landmark_sets[0].end(), [&](const ObjectInfo& l) {
      return relation_holds(loc.relation, o, {l}, point_of(loc), scene.viewer);
    });
  });
  return std::nullopt;
}

void filter_size(const ObjectDescriptor& d, const Scene& scene, std::vector<std::size_t>& cands) {
  if (!d.size || cands.empty()) return;
  const bool big = *d.size == SizeWord::big;
  if (d.degree == Degree::superlative || d.degree == Degree::comparative) {
    // The biggest (smallest) of what the rest of the description fits; ties stay.
    double best = scene.objects[cands[0]].size;
    for (std::size_t i : cands) {
      best = big ? std::max(best, scene.objects[i].size) : std::min(best, scene.objects[i].size);
    }
    std::erase_if(cands, [&](std::size_t i) {
      return std::abs(scene.objects[i].size - best) > thresholds::kSizeTolerance;
    });
    return;
  }
  // The comparison class (thresholds.hpp): the candidates when their sizes differ, so that
  // "the big one" of two yellow boxes is the bigger of them whatever the other boxes are.
  const std::vector<ObjectInfo> fitting = pick(scene, cands);
  const std::vector<ObjectInfo> kind =
      sizes_vary(fitting) ? fitting : objects_of_type(scene, d.type);
  const SizeClass wanted = big ? SizeClass::big : SizeClass::small;
  std::erase_if(cands, [&](std::size_t i) { return size_class(scene.objects[i], kind) != wanted; });
}

}  // namespace

bool same_word(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

std::vector<ObjectInfo> objects_of_type(const Scene& scene, std::string_view type) {
  std::vector<ObjectInfo> out;
  for (const ObjectInfo& o : scene.objects) {
    if (scene.isa(o.type, type)) out.push_back(o);
  }
  return out;
}

Found find_matches(const ObjectDescriptor& d, const Scene& scene, std::mt19937_64& rng) {
  std::vector<std::size_t> cands;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectInfo& o = scene.objects[i];
    if (!scene.isa(o.type, d.type)) continue;
    if (d.color && !same_word(o.color, *d.color)) continue;
    // The box world's objects have no features beyond colour and size: a description
    // that names one ("the five of hearts") fits nothing here.
    if (!d.features.empty()) continue;
    cands.push_back(i);
  }
  if (d.location) {
    if (auto problem = filter_location(*d.location, scene, rng, cands)) return *problem;
  }
  filter_size(d, scene, cands);
  // The name last: a clarified description ("the big one": box1) keeps the comparison
  // class its size word was chosen in.
  if (d.referent) {
    std::erase_if(cands,
                  [&](std::size_t i) { return !same_word(scene.objects[i].name, *d.referent); });
  }
  return Matches{cands};
}

Found resolve(const ObjectDescriptor& d, const Scene& scene, std::mt19937_64& rng) {
  Found found = find_matches(d, scene, rng);
  if (!std::holds_alternative<Matches>(found)) return found;
  std::vector<std::size_t> cands = std::get<Matches>(found).objects;
  if (cands.empty()) return Unknown{d};
  if (d.number == Number::plural || d.givenness == Givenness::wh) return Matches{cands};
  if (d.givenness == Givenness::indefinite) {
    const std::size_t chosen = cands[rng() % cands.size()];
    return Matches{{chosen}};
  }
  if (cands.size() > 1) {
    std::vector<std::string> names;
    for (std::size_t i : cands)
      names.push_back(scene.objects[i].name);
    return Ambiguous{d.pointer, names, d};
  }
  return Matches{cands};
}

bool default_isa(std::string_view sub, std::string_view super) {
  return same_word(sub, super);
}

}  // namespace construe::solver
