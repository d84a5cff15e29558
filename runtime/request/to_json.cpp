// The typed request's JSON form, and the names of its enums in that form.
#include <array>

#include "construe/request/request.hpp"

namespace construe::request {

namespace {

using nlohmann::json;

template <class E, std::size_t N>
using Table = std::array<Named<E>, N>;

constexpr Table<PredicateType, 6> kPredicateTypes{
    {{"command", PredicateType::command},
     {"query", PredicateType::query},
     {"assertion", PredicateType::assertion},
     {"conditional", PredicateType::conditional},
     {"fragment", PredicateType::fragment},
     {"not_understood", PredicateType::not_understood}}};
constexpr Table<ReturnType, 8> kReturnTypes{{{"error_descriptor", ReturnType::error_descriptor},
                                             {"boolean", ReturnType::boolean},
                                             {"location", ReturnType::location},
                                             {"object_list", ReturnType::object_list},
                                             {"count", ReturnType::count},
                                             {"property", ReturnType::property},
                                             {"distance", ReturnType::distance},
                                             {"none", ReturnType::none}}};
constexpr Table<Givenness, 4> kGivenness{{{"definite", Givenness::definite},
                                          {"indefinite", Givenness::indefinite},
                                          {"wh", Givenness::wh},
                                          {"unspecified", Givenness::unspecified}}};
constexpr Table<Number, 2> kNumbers{{{"singular", Number::singular}, {"plural", Number::plural}}};
constexpr Table<SizeWord, 2> kSizes{{{"big", SizeWord::big}, {"small", SizeWord::small}}};
constexpr Table<Degree, 3> kDegrees{{{"positive", Degree::positive},
                                     {"comparative", Degree::comparative},
                                     {"superlative", Degree::superlative}}};
constexpr Table<Heading, 4> kHeadings{{{"north", Heading::north},
                                       {"south", Heading::south},
                                       {"east", Heading::east},
                                       {"west", Heading::west}}};
constexpr Table<ControlState, 2> kControlStates{
    {{"ongoing", ControlState::ongoing}, {"ended", ControlState::ended}}};
constexpr Table<ProcessKind, 7> kKinds{{{"motion", ProcessKind::motion},
                                        {"caused_motion", ProcessKind::caused_motion},
                                        {"serial", ProcessKind::serial},
                                        {"conditional", ProcessKind::conditional},
                                        {"stop", ProcessKind::stop},
                                        {"refrain", ProcessKind::refrain},
                                        {"turn", ProcessKind::turn}}};
constexpr Table<Rotation, 3> kRotations{
    {{"left", Rotation::left}, {"right", Rotation::right}, {"around", Rotation::around}}};
constexpr Table<Wh, 5> kWh{{{"where", Wh::where},
                            {"which", Wh::which},
                            {"what", Wh::what},
                            {"how_many", Wh::how_many},
                            {"how_far", Wh::how_far}}};
constexpr Table<Activity, 2> kActivities{
    {{"completed", Activity::completed}, {"ongoing", Activity::ongoing}}};
constexpr Table<Qualifier, 5> kQualifiers{{{"color", Qualifier::color},
                                           {"size", Qualifier::size},
                                           {"location", Qualifier::location},
                                           {"degree", Qualifier::degree},
                                           {"features", Qualifier::features}}};
constexpr Table<Unmatched, 4> kUnmatched{{{"no_analysis", Unmatched::no_analysis},
                                          {"no_meaning", Unmatched::no_meaning},
                                          {"no_template", Unmatched::no_template},
                                          {"required_field", Unmatched::required_field}}};
constexpr Table<Relation, 25> kRelations{{{"at", Relation::at},
                                          {"location", Relation::location},
                                          {"near", Relation::near},
                                          {"next_to", Relation::next_to},
                                          {"behind", Relation::behind},
                                          {"in_front_of", Relation::in_front_of},
                                          {"left_of", Relation::left_of},
                                          {"right_of", Relation::right_of},
                                          {"between", Relation::between},
                                          {"north_side", Relation::north_side},
                                          {"south_side", Relation::south_side},
                                          {"east_side", Relation::east_side},
                                          {"west_side", Relation::west_side},
                                          {"north_of", Relation::north_of},
                                          {"south_of", Relation::south_of},
                                          {"east_of", Relation::east_of},
                                          {"west_of", Relation::west_of},
                                          {"start_point", Relation::start_point},
                                          {"previous_place", Relation::previous_place},
                                          {"closest_to", Relation::closest_to},
                                          {"farthest_from", Relation::farthest_from},
                                          {"away_from", Relation::away_from},
                                          {"on", Relation::on},
                                          {"on_top_of", Relation::on_top_of},
                                          {"in", Relation::in}}};

json predication_json(const Predication& p);

json process_json(const Process& p) {
  json j{{"kind", name(p.kind)}};
  if (!p.action.empty()) j["action"] = p.action;
  if (p.protagonist) j["protagonist"] = to_json(*p.protagonist);
  if (p.acted_upon_group) {
    json list = json::array();
    for (const ObjectDescriptor& d : p.acted_upon)
      list.push_back(to_json(d));
    j["acted_upon"] = std::move(list);
  } else if (!p.acted_upon.empty()) {
    j["acted_upon"] = to_json(p.acted_upon.front());
  }
  if (p.heading) j["heading"] = name(*p.heading);
  if (p.distance) j["distance"] = {{"value", p.distance->value}, {"units", p.distance->units}};
  if (p.speed) j["speed"] = *p.speed;
  if (p.goal) j["goal"] = to_json(*p.goal);
  if (p.rotation) j["rotation"] = name(*p.rotation);
  if (p.facing) j["facing"] = to_json(*p.facing);
  if (p.control_state) j["control_state"] = name(*p.control_state);
  if (!p.steps.empty()) {
    json steps = json::array();
    for (const Process& s : p.steps)
      steps.push_back(process_json(s));
    j["processes"] = std::move(steps);
  }
  if (p.condition) j["condition"] = predication_json(*p.condition);
  if (p.consequence) j["process"] = process_json(*p.consequence);
  if (p.refrained) j["process"] = process_json(*p.refrained);
  return j;
}

json predication_json(const Predication& p) {
  json j{{"protagonist", to_json(p.protagonist)}};
  if (p.property) {
    json property{{"name", p.property->name}};
    if (!p.property->value.empty()) property["value"] = p.property->value;
    if (p.property->degree) property["degree"] = name(*p.property->degree);
    j["property"] = std::move(property);
  }
  if (p.relation) j["relation"] = to_json(*p.relation);
  if (p.comparison) {
    j["comparison"] = {{"property", "size"},
                       {"direction", p.comparison->more ? "more" : "less"},
                       {"object", to_json(p.comparison->object)}};
  }
  if (p.category) j["category"] = to_json(*p.category);
  if (p.negated) j["negated"] = true;
  if (p.activity) j["activity"] = name(*p.activity);
  return j;
}

json query_json(const Query& q) {
  json j{{"predication", predication_json(q.predication)}};
  if (q.wh) j["specific_wh"] = name(*q.wh);
  if (q.asked_property) j["asked_property"] = *q.asked_property;
  return j;
}

}  // namespace

template <>
std::span<const Named<PredicateType>> names() {
  return kPredicateTypes;
}
template <>
std::span<const Named<ReturnType>> names() {
  return kReturnTypes;
}
template <>
std::span<const Named<Givenness>> names() {
  return kGivenness;
}
template <>
std::span<const Named<Number>> names() {
  return kNumbers;
}
template <>
std::span<const Named<SizeWord>> names() {
  return kSizes;
}
template <>
std::span<const Named<Degree>> names() {
  return kDegrees;
}
template <>
std::span<const Named<Heading>> names() {
  return kHeadings;
}
template <>
std::span<const Named<ControlState>> names() {
  return kControlStates;
}
template <>
std::span<const Named<ProcessKind>> names() {
  return kKinds;
}
template <>
std::span<const Named<Rotation>> names() {
  return kRotations;
}
template <>
std::span<const Named<Wh>> names() {
  return kWh;
}
template <>
std::span<const Named<Activity>> names() {
  return kActivities;
}
template <>
std::span<const Named<Qualifier>> names() {
  return kQualifiers;
}
template <>
std::span<const Named<Unmatched>> names() {
  return kUnmatched;
}
template <>
std::span<const Named<Relation>> names() {
  return kRelations;
}

json to_json(const ObjectDescriptor& d) {
  json j = json::object();
  if (!d.type.empty()) j["type"] = d.type;
  if (d.stated.givenness || d.givenness != Givenness::unspecified)
    j["givenness"] = name(d.givenness);
  if (d.stated.number || d.number != Number::singular) j["number"] = name(d.number);
  if (d.referent) j["referent"] = *d.referent;
  if (d.color) j["color"] = *d.color;
  if (d.size) j["size"] = name(*d.size);
  if (!d.features.empty()) j["features"] = d.features;
  if (d.stated.degree || d.degree != Degree::positive) j["degree"] = name(d.degree);
  if (d.location) j["location"] = to_json(*d.location);
  if (d.pronoun) j["pronoun"] = *d.pronoun;
  if (d.anaphoric_one) j["anaphoric_one"] = true;
  if (d.hearer) j["hearer"] = true;
  return j;
}

json to_json(const LocationDescriptor& l) {
  json j{{"relation", name(l.relation)}};
  if (l.point) {
    j["x"] = l.point->x;
    j["y"] = l.point->y;
  }
  static constexpr const char* kLandmarkKeys[] = {"object", "second_object"};
  for (std::size_t i = 0; i < l.landmarks.size() && i < 2; ++i)
    j[kLandmarkKeys[i]] = to_json(l.landmarks[i]);
  return j;
}

json to_json(const Request& r) {
  json j{{"version", r.version},
         {"predicate_type", name(r.type)},
         {"return_type", name(r.return_type)}};
  if (!r.utterance.empty()) j["utterance"] = r.utterance;
  if (r.addressee_group) {
    json list = json::array();
    for (const ObjectDescriptor& d : r.addressees)
      list.push_back(to_json(d));
    j["addressee"] = std::move(list);
  } else if (!r.addressees.empty()) {
    j["addressee"] = to_json(r.addressees.front());
  }
  if (r.process) j["process"] = process_json(*r.process);
  if (r.condition) j["condition"] = predication_json(*r.condition);
  if (r.assertion) j["assertion"] = predication_json(*r.assertion);
  if (r.query) j["query"] = query_json(*r.query);
  if (r.fragment) j["fragment"] = to_json(*r.fragment);
  if (!r.missing.empty()) j["missing"] = r.missing;
  if (r.reason) j["reason"] = name(*r.reason);
  return j;
}

}  // namespace construe::request
