#include "construe/specializer/discourse.hpp"

#include <algorithm>

#include "construe/specializer/specializer.hpp"

namespace construe {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxReferents = 64;

// The objects a descriptor (stripped of internal fields) fits in the world; none when it
// does not read as a descriptor.
std::size_t fits(const ReferenceQuery& world, const json& probe) {
  auto d = request::object_from_json(probe, "");
  return d ? world(d.value()).size() : 0;
}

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
// antecedent is the most recent description that is not a pronoun (a proper name gives its
// category) and, when the world is known, whose category with the new qualifiers fits
// something.
json Discourse::resolve_one(const json& one, const ReferenceQuery* world) const {
  json bare = one;
  strip_internal(bare);
  bare.erase("anaphoric_one");
  const json* antecedent = nullptr;
  for (auto it = stack_.rbegin(); it != stack_.rend() && !antecedent; ++it) {
    if (!it->contains("type") || it->contains("pronoun") || (*it)["type"] == words_->general_type)
      continue;
    if (world && *world) {
      json probe = bare;
      probe["type"] = (*it)["type"];
      if (fits(*world, probe) == 0) continue;
    }
    antecedent = &*it;
  }
  json out = one;
  if (!antecedent) return out;
  if (!out.contains("type") || out["type"] == words_->general_type)
    out["type"] = (*antecedent)["type"];
  // The fewest qualifiers that make the description unique win (docs/ntuple.md).
  for (const std::string& q : words_->one_takes) {
    if (world && *world) {
      json probe = out;
      strip_internal(probe);
      probe.erase("anaphoric_one");
      if (fits(*world, probe) == 1) break;
    }
    if (!out.contains(q) && antecedent->contains(q)) out[q] = (*antecedent)[q];
  }
  return out;
}

void Discourse::push(json descriptor, const std::string& path) {
  stack_.push_back(std::move(descriptor));
  serials_.push_back(next_serial_);
  last_.emplace_back(path, next_serial_++);
  if (stack_.size() > kMaxReferents) {
    stack_.erase(stack_.begin());
    serials_.erase(serials_.begin());
  }
}

std::optional<std::uint64_t> Discourse::serial_at(std::string_view path) const {
  for (const auto& [at, serial] : last_) {
    if (at == path) return serial;
  }
  return std::nullopt;
}

std::optional<std::size_t> Discourse::index_of(std::uint64_t serial) const {
  auto it = std::find(serials_.begin(), serials_.end(), serial);
  if (it == serials_.end()) return std::nullopt;
  return static_cast<std::size_t>(it - serials_.begin());
}

json* Discourse::mentioned_at(std::string_view path) {
  const auto serial = serial_at(path);
  const auto i = serial ? index_of(*serial) : std::nullopt;
  return i ? &stack_[*i] : nullptr;
}

// The answer to "which boxes are red?" is the red boxes: a later "them" means the
// wh-protagonist with what the question said of it, as a definite description.
void Discourse::take_in_answer(const json& predication, const std::string& path) {
  json* asked = mentioned_at(path + "/protagonist");
  if (!asked || asked->value("givenness", "") != "wh") return;
  if (predication.contains("property") && predication["property"].is_object()) {
    const json& p = predication["property"];
    const std::string name = p.value("name", "");
    if ((name == "color" || name == "size") && p.contains("value")) (*asked)[name] = p["value"];
  }
  if (predication.contains("relation") && predication["relation"].is_object()) {
    (*asked)["location"] = predication["relation"];
  }
  (*asked)["givenness"] = "definite";
}

void Discourse::ground(std::string_view pointer, const std::string& object) {
  if (json* d = mentioned_at(pointer)) (*d)["_object"] = object;
}

namespace {

std::string child_path(const std::string& path, const std::string& key) {
  return (json::json_pointer(path) / key).to_string();
}

// A pronoun's antecedent found in the world earlier stands for that object: it keeps what
// the object is (category, colour, size) but not where it was (a location or a superlative
// that may no longer fit once things have moved), and is definite.
json as_grounded(const json& antecedent, const json& pronoun) {
  if (!antecedent.contains("_object")) {
    json resolved = antecedent;
    resolved["pronoun"] = pronoun["pronoun"];
    return resolved;
  }
  json resolved = json::object();
  for (const char* k : {"type", "number", "color", "size", "_gender"}) {
    if (antecedent.contains(k)) resolved[k] = antecedent[k];
  }
  resolved["givenness"] = "definite";
  resolved["referent"] = antecedent["_object"];
  resolved["_object"] = antecedent["_object"];
  resolved["pronoun"] = pronoun["pronoun"];
  return resolved;
}

}  // namespace

// A list of two or more descriptors ("box1 and box2") is also one plural referent, for
// "them": it names its members by their serials, so that it sees their grounding.
void Discourse::push_group(const json& list, const std::string& path) {
  if (list.size() < 2) return;
  json serials = json::array();
  std::string type;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!is_descriptor(list[i])) return;
    const auto serial = serial_at(path + "/" + std::to_string(i));
    if (!serial) return;
    serials.push_back(*serial);
    const std::string t = list[i].value("type", words_->general_type);
    type = i == 0 || t == type ? t : words_->general_type;
  }
  push(json{{"type", type}, {"number", "plural"}, {"_members", std::move(serials)}}, path);
}

// The members of a group referent as the pronoun's resolution (each as as_grounded makes
// it), or nothing when one of them has left the discourse.
std::optional<json> Discourse::group_members(const json& group, const json& pronoun) const {
  json out = json::array();
  for (const json& serial : group["_members"]) {
    const auto i = index_of(serial.get<std::uint64_t>());
    if (!i) return std::nullopt;
    json member = as_grounded(stack_[*i], pronoun);
    member["number"] = "singular";
    if (pronoun.contains("_accepts")) member["_accepts"] = pronoun["_accepts"];
    out.push_back(std::move(member));
  }
  return out;
}

// `hearer`: the descriptor is the one spoken to (the addressee, or the protagonist of a
// commanded process), who is "you", not a third-person referent for "it".
void Discourse::walk(json& j, const std::string& path, bool hearer, const ReferenceQuery* world,
                     bool resolve) {
  if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)  // a group spoken to is spoken to, each one
      walk(j[i], path + "/" + std::to_string(i), hearer, world, resolve);
    if (!hearer) push_group(j, path);
    return;
  }
  if (!j.is_object()) return;
  const bool process = j.contains("kind");  // only processes have a kind
  for (auto& [key, value] : j.items()) {
    if (!key.empty() && key.front() == '_') continue;
    const bool spoken_to = key == "addressee" || (process && key == "protagonist");
    // Nested descriptors (landmarks) first: the head is mentioned last.
    walk(value, child_path(path, key), spoken_to, world, resolve);
  }
  if (j.contains("protagonist") && !process) take_in_answer(j, path);
  if (!is_descriptor(j)) return;
  if (resolve && j.contains("pronoun")) {
    if (auto a = antecedent_for(j)) {
      if (a->contains("_members")) {
        if (auto members = group_members(*a, j)) {  // "them" after "push box1 and box2"
          j = std::move(*members);
          if (!hearer) push(*a, path);
          return;
        }
      }
      json resolved = as_grounded(*a, j);
      if (j.contains("_accepts")) resolved["_accepts"] = j["_accepts"];
      j = std::move(resolved);
    }
  } else if (resolve && j.value("anaphoric_one", false)) {
    j = resolve_one(j, world);
  }
  if (!hearer) push(j, path);
}

namespace {

// A descriptor still without a category after resolution (a pronoun with no antecedent, a
// fragment "the small one") is of the task's most general type, as the n-tuple requires one.
void give_every_descriptor_a_type(json& j, const std::string& general) {
  if (j.is_array()) {
    for (json& e : j)
      give_every_descriptor_a_type(e, general);
    return;
  }
  if (!j.is_object()) return;
  for (auto& [key, value] : j.items())
    give_every_descriptor_a_type(value, general);
  if (is_descriptor(j) && !j.contains("type")) j["type"] = general;
}

}  // namespace

json Discourse::resolve(json ntuple, const ReferenceQuery* world) {
  last_.clear();
  if (ntuple.value("predicate_type", "") != "fragment") walk(ntuple, "", false, world, true);
  strip_internal(ntuple);
  if (!words_->general_type.empty()) give_every_descriptor_a_type(ntuple, words_->general_type);
  return ntuple;
}

void Discourse::remember(const json& ntuple) {
  last_.clear();
  json copy = ntuple;
  walk(copy, "", false, nullptr, false);
}

}  // namespace construe
