#include "specializer/discourse.hpp"

#include "specializer/specializer.hpp"

namespace construe {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxReferents = 64;
constexpr const char* kMostGeneralType = "object";

// The qualifiers an anaphoric "one" may take over from its antecedent, in the order they are
// tried (docs/ntuple.md: the fewest that make the description unique win).
constexpr const char* kQualifiers[] = {"color", "size", "location", "degree", "referent"};

bool number_agrees(const json& a, const json& b) {
  if (!a.contains("number") || !b.contains("number")) return true;
  return a["number"] == b["number"];
}

}  // namespace

bool is_descriptor(const json& j) {
  return j.is_object() && (j.contains("type") || j.contains("referent") || j.contains("pronoun") ||
                           j.contains("anaphoric_one"));
}

// The antecedent must agree in number and (where the language marks it) gender, and be of a
// type the pronoun's role accepts (an object that is pushed must be movable).
bool Discourse::compatible(const json& antecedent, const json& pronoun) const {
  if (!number_agrees(antecedent, pronoun)) return false;
  if (antecedent.contains("_gender") && pronoun.contains("_gender") &&
      antecedent["_gender"] != pronoun["_gender"]) {
    return false;
  }
  if (pronoun.contains("_accepts") && pronoun["_accepts"].is_string()) {
    std::string accepts = pronoun["_accepts"];
    if (!accepts.empty() && accepts.front() == '@') accepts.erase(0, 1);
    auto super = table_->find_type(format::Lattice::Ontology, accepts);
    if (!super || !antecedent.contains("type") || !antecedent["type"].is_string()) return false;
    auto sub = table_->find_type(format::Lattice::Ontology, antecedent["type"].get<std::string>());
    if (!sub || !table_->subtype(*sub, *super)) return false;
  }
  return true;
}

std::optional<json> Discourse::antecedent_for(const json& pronoun) const {
  for (auto it = stack_.rbegin(); it != stack_.rend(); ++it) {
    if (!it->contains("pronoun") && compatible(*it, pronoun)) return *it;
  }
  for (auto it = stack_.rbegin(); it != stack_.rend(); ++it) {  // a pronoun's own resolution
    if (compatible(*it, pronoun)) return *it;
  }
  return std::nullopt;
}

// "the small one": the antecedent's category plus the new qualifiers, then the antecedent's
// qualifiers one by one until exactly one object fits (all of them without a world). The
// antecedent is the most recent description that is not a proper name or a pronoun and,
// when the world is known, whose category with the new qualifiers fits something.
json Discourse::resolve_one(const json& one, const ReferenceQuery* world) const {
  const json* antecedent = nullptr;
  for (auto it = stack_.rbegin(); it != stack_.rend() && !antecedent; ++it) {
    if (!it->contains("type") || it->contains("referent") || it->contains("pronoun")) continue;
    if (world && *world) {
      json probe = one;
      probe["type"] = (*it)["type"];
      probe.erase("anaphoric_one");
      if ((*world)(probe).empty()) continue;
    }
    antecedent = &*it;
  }
  json out = one;
  if (!antecedent) return out;
  if (!out.contains("type") || out["type"] == kMostGeneralType) out["type"] = (*antecedent)["type"];
  for (const char* q : kQualifiers) {
    if (world && *world && (*world)(out).size() == 1) break;
    if (!out.contains(q) && antecedent->contains(q)) out[q] = (*antecedent)[q];
  }
  return out;
}

void Discourse::push(json descriptor) {
  stack_.push_back(std::move(descriptor));
  if (stack_.size() > kMaxReferents) stack_.erase(stack_.begin());
}

void Discourse::walk(json& j, const ReferenceQuery* world, bool resolve) {
  if (j.is_array()) {
    for (json& e : j) walk(e, world, resolve);
    return;
  }
  if (!j.is_object()) return;
  for (auto& [key, value] : j.items()) {
    if (!key.empty() && key.front() == '_') continue;
    walk(value, world, resolve);  // nested descriptors (landmarks) first: the head is mentioned last
  }
  if (!is_descriptor(j)) return;
  if (resolve && j.contains("pronoun")) {
    if (auto a = antecedent_for(j)) {
      json resolved = *a;
      resolved["pronoun"] = j["pronoun"];
      if (j.contains("_accepts")) resolved["_accepts"] = j["_accepts"];
      j = std::move(resolved);
    }
  } else if (resolve && j.value("anaphoric_one", false)) {
    j = resolve_one(j, world);
  }
  push(j);
}

// A descriptor still without a category after resolution (a pronoun with no antecedent, a
// fragment "the small one") is of the most general type, as the n-tuple requires one.
void give_every_descriptor_a_type(json& j) {
  if (j.is_array()) {
    for (json& e : j) give_every_descriptor_a_type(e);
    return;
  }
  if (!j.is_object()) return;
  for (auto& [key, value] : j.items()) give_every_descriptor_a_type(value);
  if (is_descriptor(j) && !j.contains("type")) j["type"] = kMostGeneralType;
}

json Discourse::resolve(json ntuple, const ReferenceQuery* world) {
  if (ntuple.value("predicate_type", "") != "fragment") walk(ntuple, world, true);
  strip_internal(ntuple);
  give_every_descriptor_a_type(ntuple);
  return ntuple;
}

void Discourse::remember(const json& ntuple) {
  json copy = ntuple;
  walk(copy, nullptr, false);
}

}  // namespace construe
