#include "construe/specializer/discourse.hpp"

#include <algorithm>
#include <memory>
#include <utility>

#include "construe/specializer/specializer.hpp"

namespace construe {

using nlohmann::json;
using request::Givenness;
using request::LocationDescriptor;
using request::Number;
using request::ObjectDescriptor;
using request::Predication;
using request::Process;
using request::Qualifier;
using request::Request;

namespace {

constexpr std::size_t kMaxReferents = 64;

// The objects a descriptor fits in the world, as the world is asked: without what only the
// discourse reads.
std::size_t fits(const ReferenceQuery& world, ObjectDescriptor probe) {
  probe.anaphoric_one = false;
  probe.gender.reset();
  probe.accepts.reset();
  return world(probe).size();
}

// Whether the descriptor says its number (the default, singular, may go unsaid).
bool says_number(const ObjectDescriptor& d) {
  return d.stated.number || d.number != Number::singular;
}

bool number_agrees(const ObjectDescriptor& a, const ObjectDescriptor& b) {
  return !says_number(a) || !says_number(b) || a.number == b.number;
}

bool has(const ObjectDescriptor& d, Qualifier q) {
  switch (q) {
    case Qualifier::color:
      return d.color.has_value();
    case Qualifier::size:
      return d.size.has_value();
    case Qualifier::location:
      return d.location != nullptr;
    case Qualifier::degree:
      return d.stated.degree || d.degree != request::Degree::positive;
    case Qualifier::features:
      return !d.features.empty();
  }
  return false;
}

void take(ObjectDescriptor& to, const ObjectDescriptor& from, Qualifier q) {
  switch (q) {
    case Qualifier::color:
      to.color = from.color;
      break;
    case Qualifier::size:
      to.size = from.size;
      break;
    case Qualifier::location:
      to.location = from.location;
      break;
    case Qualifier::degree:
      to.degree = from.degree;
      to.stated.degree = true;
      break;
    case Qualifier::features:
      // What "one" says itself wins; the antecedent gives the features it does not say.
      for (const auto& [name, value] : from.features)
        to.features.emplace(name, value);
      break;
  }
}

// A pronoun's antecedent found in the world earlier stands for that object: it keeps what
// the object is (category, number, colour, size, gender) but not where it was (a location
// or a superlative that may no longer fit once things have moved), and is definite.
Referent as_grounded(const Referent& antecedent, const ObjectDescriptor& pronoun) {
  if (!antecedent.object) {
    Referent resolved = antecedent;
    resolved.descriptor.pronoun = pronoun.pronoun;
    return resolved;
  }
  const ObjectDescriptor& a = antecedent.descriptor;
  ObjectDescriptor d;
  d.type = a.type;
  d.number = a.number;
  d.stated.number = says_number(a);
  d.color = a.color;
  d.size = a.size;
  d.gender = a.gender;
  d.givenness = Givenness::definite;
  d.stated.givenness = true;
  d.referent = antecedent.object;
  d.pronoun = pronoun.pronoun;
  return Referent{std::move(d), antecedent.object, {}};
}

template <class T>
std::shared_ptr<const T> edited(const std::shared_ptr<const T>& p, auto edit) {
  T copy = *p;
  edit(copy);
  return std::make_shared<const T>(std::move(copy));
}

}  // namespace

// One pass over a request's descriptors in the order of the n-tuple's JSON fields (by name),
// landmarks before the description they are part of. `resolve`: pronouns and "one" are
// resolved; `record`: descriptors become referents. Every pass sets the descriptors'
// pointers and gives those without a category the task's general type.
struct Discourse::Walk {
  Discourse& d;
  const ReferenceQuery* world;
  bool resolve;
  bool record;
  std::optional<request::Error> fault;

  void fail(std::string pointer, std::string message) {
    if (!fault) fault = request::Error{std::move(pointer), std::move(message)};
  }

  void request(Request& r) {
    if (!r.addressees.empty()) slot(r.addressees, r.addressee_group, "/addressee", true);
    if (r.assertion) predication(*r.assertion, "/assertion");
    if (r.condition) predication(*r.condition, "/condition");
    if (r.fragment) single(*r.fragment, "/fragment", false);
    if (r.process) process(*r.process, "/process");
    if (r.query) predication(r.query->predication, "/query/predication");
  }

  // The protagonist of a commanded process is the one spoken to.
  void process(Process& p, const std::string& at) {
    p.pointer = at;
    if (!p.acted_upon.empty()) slot(p.acted_upon, p.acted_upon_group, at + "/acted_upon", false);
    if (p.condition)
      p.condition = edited(p.condition, [&](Predication& c) { predication(c, at + "/condition"); });
    if (p.facing) single(*p.facing, at + "/facing", false);
    if (p.goal) location(*p.goal, at + "/goal");
    for (auto* inner : {&p.consequence, &p.refrained}) {
      if (*inner) *inner = edited(*inner, [&](Process& q) { process(q, at + "/process"); });
    }
    for (std::size_t i = 0; i < p.steps.size(); ++i)
      process(p.steps[i], at + "/processes/" + std::to_string(i));
    if (p.protagonist) single(*p.protagonist, at + "/protagonist", true);
  }

  void predication(Predication& p, const std::string& at) {
    p.pointer = at;
    if (p.category) single(*p.category, at + "/category", false);
    if (p.comparison) single(p.comparison->object, at + "/comparison/object", false);
    single(p.protagonist, at + "/protagonist", false);
    if (p.relation) location(*p.relation, at + "/relation");
    if (record) d.take_in_answer(p, at);
  }

  void location(LocationDescriptor& l, const std::string& at) {
    l.pointer = at;
    for (std::size_t i = 0; i < l.landmarks.size(); ++i)
      single(l.landmarks[i], at + (i == 0 ? "/object" : "/second_object"), false);
  }

  // A place that holds one descriptor or a group of them (the objects acted upon, the
  // agents addressed). A group spoken to is spoken to, each one.
  void slot(std::vector<ObjectDescriptor>& list, bool& group, const std::string& at, bool hearer) {
    if (!group) {
      if (auto members = object(list.front(), at, hearer)) {
        list = std::move(*members);
        group = true;
      }
      return;
    }
    for (std::size_t i = 0; i < list.size(); ++i)
      single(list[i], at + "/" + std::to_string(i), hearer);
    if (!hearer && record) d.push_group(list, at);
  }

  // A place for one descriptor only.
  void single(ObjectDescriptor& o, const std::string& at, bool hearer) {
    if (object(o, at, hearer)) fail(at, "a group of objects where one object is meant");
  }

  // `hearer`: the descriptor is the one spoken to (the addressee, or the protagonist of a
  // commanded process), who is "you", not a third-person referent for "it". The members of
  // a group when the descriptor is a plural pronoun for one ("them" after "take the cup
  // and the jar").
  std::optional<std::vector<ObjectDescriptor>> object(ObjectDescriptor& o, const std::string& at,
                                                      bool hearer) {
    if (o.location)
      o.location =
          edited(o.location, [&](LocationDescriptor& l) { location(l, at + "/location"); });
    Referent mention{o, std::nullopt, {}};
    bool replaced = false;
    if (resolve && o.pronoun) {
      if (auto a = d.antecedent_for(o)) {
        if (!a->members.empty()) {
          if (auto members = d.group_members(*a, o)) {
            if (!hearer && record) d.push(std::move(*a), at);
            for (std::size_t i = 0; i < members->size(); ++i)
              settle((*members)[i], at + "/" + std::to_string(i));
            return members;
          }
        }
        mention = as_grounded(*a, o);
        if (o.accepts) mention.descriptor.accepts = o.accepts;
        replaced = true;
      }
    } else if (resolve && o.anaphoric_one) {
      mention.descriptor = d.resolve_one(o, world);
      replaced = true;
    }
    mention.descriptor.pointer = at;
    if (!hearer && record) d.push(mention, at);
    o = std::move(mention.descriptor);
    if (replaced) {
      settle(o, at);
    } else {
      give_type(o, at);
    }
    return std::nullopt;
  }

  // A descriptor put in place by the discourse: its pointers and categories, its landmarks
  // neither resolved nor recorded again.
  void settle(ObjectDescriptor& o, const std::string& at) {
    Walk quiet{d, nullptr, false, false, std::nullopt};
    quiet.object(o, at, true);
    if (quiet.fault) fail(quiet.fault->pointer, quiet.fault->message);
  }

  // A descriptor still without a category after resolution (a pronoun with no antecedent, a
  // fragment "the small one") is of the task's most general type, as the contract requires.
  void give_type(ObjectDescriptor& o, const std::string& at) {
    o.pointer = at;
    if (!o.type.empty()) return;
    if (d.words_->general_type.empty()) return fail(at + "/type", "missing type");
    o.type = d.words_->general_type;
  }
};

Discourse::Discourse(const Table& table, const TaskWords& words) : table_(&table), words_(&words) {
  // The specializer refuses templates that name another qualifier (Specializer::create).
  for (const std::string& name : words.one_takes) {
    if (auto q = request::parse_name<Qualifier>(name)) one_takes_.push_back(*q);
  }
}

// The antecedent must agree in number and (where the language marks it) gender, and be of a
// type the pronoun's role accepts (an object that is carried must be movable).
bool Discourse::compatible(const ObjectDescriptor& antecedent,
                           const ObjectDescriptor& pronoun) const {
  if (!number_agrees(antecedent, pronoun)) return false;
  if (antecedent.gender && pronoun.gender && *antecedent.gender != *pronoun.gender) return false;
  if (pronoun.accepts) {
    std::string_view accepts = *pronoun.accepts;
    if (!accepts.empty() && accepts.front() == '@') accepts.remove_prefix(1);
    auto super = table_->find_type(format::Lattice::Ontology, accepts);
    if (!super || antecedent.type.empty()) return false;
    auto sub = table_->find_type(format::Lattice::Ontology, antecedent.type);
    if (!sub || !table_->subtype(*sub, *super)) return false;
  }
  return true;
}

std::optional<Referent> Discourse::antecedent_for(const ObjectDescriptor& pronoun) const {
  for (auto it = stack_.rbegin(); it != stack_.rend(); ++it) {
    if (!it->descriptor.pronoun && compatible(it->descriptor, pronoun)) return *it;
  }
  for (auto it = stack_.rbegin(); it != stack_.rend(); ++it) {  // a pronoun's own resolution
    if (compatible(it->descriptor, pronoun)) return *it;
  }
  return std::nullopt;
}

// "the small one": the antecedent's category plus the new qualifiers, then the antecedent's
// qualifiers one by one until exactly one object fits (all of them without a world). The
// antecedent is the most recent description that is not a pronoun (a proper name gives its
// category) and, when the world is known, whose category with the new qualifiers fits
// something.
ObjectDescriptor Discourse::resolve_one(const ObjectDescriptor& one,
                                        const ReferenceQuery* world) const {
  const std::string& general = words_->general_type;
  const bool asking = world && *world;
  const ObjectDescriptor* antecedent = nullptr;
  for (auto it = stack_.rbegin(); it != stack_.rend() && !antecedent; ++it) {
    const ObjectDescriptor& a = it->descriptor;
    if (a.type.empty() || a.pronoun || a.type == general) continue;
    if (asking) {
      ObjectDescriptor probe = one;
      probe.type = a.type;
      if (fits(*world, std::move(probe)) == 0) continue;
    }
    antecedent = &a;
  }
  ObjectDescriptor out = one;
  if (!antecedent) return out;
  if (out.type.empty() || out.type == general) out.type = antecedent->type;
  // The fewest qualifiers that make the description unique win (docs/ntuple.md).
  for (Qualifier q : one_takes_) {
    if (asking && fits(*world, out) == 1) break;
    // Features merge name by name (a "one" that names a feature of its own takes the
    // antecedent's others); any other qualifier is taken only when "one" says none.
    const bool open = q == Qualifier::features || !has(out, q);
    if (open && has(*antecedent, q)) take(out, *antecedent, q);
  }
  return out;
}

void Discourse::push(Referent r, const std::string& path) {
  stack_.push_back(std::move(r));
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

Referent* Discourse::mentioned_at(std::string_view path) {
  const auto serial = serial_at(path);
  const auto i = serial ? index_of(*serial) : std::nullopt;
  return i ? &stack_[*i] : nullptr;
}

// The answer to "which cups are red?" is the red cups: a later "them" means the
// wh-protagonist with what the question said of it, as a definite description.
void Discourse::take_in_answer(const Predication& p, const std::string& path) {
  Referent* asked = mentioned_at(path + "/protagonist");
  if (!asked || asked->descriptor.givenness != Givenness::wh) return;
  ObjectDescriptor& d = asked->descriptor;
  if (p.property && !p.property->value.empty()) {
    const auto q = request::parse_name<Qualifier>(p.property->name);
    if (q == Qualifier::color) {
      d.color = p.property->value;
    } else if (q == Qualifier::size) {
      if (auto size = request::parse_name<request::SizeWord>(p.property->value)) d.size = *size;
    } else {
      // A task's own property (neither colour nor size) is a feature of the description.
      d.features[p.property->name] = p.property->value;
    }
  }
  if (p.relation) d.location = std::make_shared<const LocationDescriptor>(*p.relation);
  d.givenness = Givenness::definite;
  d.stated.givenness = true;
}

void Discourse::ground(std::string_view pointer, const std::string& object) {
  if (Referent* r = mentioned_at(pointer)) r->object = object;
}

// A list of two or more descriptors ("the cup and the jar") is also one plural referent, for
// "them": it names its members by their serials, so that it sees their grounding.
void Discourse::push_group(const std::vector<ObjectDescriptor>& list, const std::string& path) {
  if (list.size() < 2) return;
  Referent group;
  std::string type;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto serial = serial_at(path + "/" + std::to_string(i));
    if (!serial) return;
    group.members.push_back(*serial);
    const std::string& t = list[i].type.empty() ? words_->general_type : list[i].type;
    type = i == 0 || t == type ? t : words_->general_type;
  }
  group.descriptor.pointer = path;
  group.descriptor.type = std::move(type);
  group.descriptor.number = Number::plural;
  group.descriptor.stated.number = true;
  push(std::move(group), path);
}

// The members of a group referent as the pronoun's resolution (each as as_grounded makes
// it), or nothing when one of them has left the discourse.
std::optional<std::vector<ObjectDescriptor>> Discourse::group_members(
    const Referent& group, const ObjectDescriptor& pronoun) const {
  std::vector<ObjectDescriptor> out;
  for (std::uint64_t serial : group.members) {
    const auto i = index_of(serial);
    if (!i) return std::nullopt;
    ObjectDescriptor member = as_grounded(stack_[*i], pronoun).descriptor;
    member.number = Number::singular;
    member.stated.number = true;
    if (pronoun.accepts) member.accepts = pronoun.accepts;
    out.push_back(std::move(member));
  }
  return out;
}

std::optional<request::Error> Discourse::resolve(Request& r, const ReferenceQuery* world) {
  last_.clear();
  const bool fragment = r.type == request::PredicateType::fragment;
  Walk walk{*this, world, !fragment, !fragment, std::nullopt};
  walk.request(r);
  return walk.fault;
}

Resolved Discourse::read(const json& specialized, const ReferenceQuery* world) {
  auto read = request::read_specialized(specialized, words_->units);
  if (!read) {
    json stripped = specialized;
    strip_internal(stripped);
    return Resolved{std::move(stripped), failure(read.error())};
  }
  Request r = std::move(read).value();
  const auto fault = resolve(r, world);
  json ntuple = request::to_json(r);
  ntuple.erase("version");  // the specializer's n-tuples carry none (docs/ntuple.md)
  if (fault) return Resolved{std::move(ntuple), failure(*fault)};
  return Resolved{std::move(ntuple), std::move(r)};
}

json Discourse::resolve(const json& specialized, const ReferenceQuery* world) {
  return read(specialized, world).ntuple;
}

void Discourse::remember(const Request& r) {
  last_.clear();
  Request copy = r;
  Walk walk{*this, nullptr, false, true, std::nullopt};
  walk.request(copy);
}

void Discourse::remember(const json& ntuple) {
  auto r = request::read_specialized(ntuple, words_->units);
  if (r) {
    remember(r.value());
  } else {
    last_.clear();
  }
}

}  // namespace construe
