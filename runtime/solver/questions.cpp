// Predications (conditions, yes/no questions, assertions) and wh-questions.
#include <algorithm>
#include <cmath>
#include <functional>

#include "internal.hpp"
#include "spatial.hpp"
#include "thresholds.hpp"

namespace construe::solver::detail {

namespace {

namespace th = thresholds;
using world::ObjectInfo;

// Tells whether a predication holds of one object, said as `subject` in the reply.
using Test = std::function<Truth(const ObjectInfo& o, const Mention& subject)>;

Truth truth(bool value, outcome::Kind k, const Mention& subject) {
  Phrase p = phrase(k);
  p.subject = subject;
  return Truth{value, std::move(p)};
}

// The words of a size class: the keys a reply file words ("big", "small", "middle").
const char* size_word(SizeClass c) {
  return c == SizeClass::big ? "big" : c == SizeClass::small ? "small" : "middle";
}

Test color_test(const Property& p) {
  return [p](const ObjectInfo& o, const Mention& s) {
    if (same_word(o.color, p.value)) {
      Truth t = truth(true, outcome::Kind::is_color, s);
      t.statement.value = p.value;
      return t;
    }
    Truth t = truth(
        false, o.color.empty() ? outcome::Kind::is_not_colored : outcome::Kind::is_not_color, s);
    t.statement.value = p.value;
    t.statement.actual = o.color;
    return t;
  };
}

// The descriptor of "the biggest box" (or of `among`'s words: "the smallest blue box").
ObjectDescriptor extreme(const ObjectDescriptor& kind, bool big) {
  ObjectDescriptor d;
  d.type = kind.type;
  d.color = kind.color;
  d.location = kind.location;
  d.size = big ? SizeWord::big : SizeWord::small;
  d.degree = Degree::superlative;
  d.givenness = Givenness::definite;
  return d;
}

// `among`, when given, is the comparison class: the objects a which-question's protagonist
// stands for ("which blue box is the smallest?": the blue boxes, `words` the protagonist);
// else every object of the type.
Test size_test(const Property& p, const ObjectDescriptor& protagonist, const Scene& scene,
               const std::vector<ObjectInfo>* among = nullptr) {
  const std::vector<ObjectInfo> of_type = objects_of_type(scene, protagonist.type);
  const bool big = p.value == "big";
  if (p.degree == Degree::superlative || p.degree == Degree::comparative) {
    const std::vector<ObjectInfo> kind = among && !among->empty() ? *among : of_type;
    ObjectDescriptor label;
    label.type = protagonist.type;
    if (among) label = protagonist;
    const ObjectDescriptor words = extreme(label, big);
    return [kind, big, words](const ObjectInfo& o, const Mention& s) {
      const auto best = std::max_element(kind.begin(), kind.end(),
                                         [big](const ObjectInfo& a, const ObjectInfo& b) {
                                           return big ? a.size < b.size : a.size > b.size;
                                         });
      const bool yes = best == kind.end() || std::abs(best->size - o.size) <= th::kSizeTolerance;
      Truth t = truth(yes, yes ? outcome::Kind::is_extreme : outcome::Kind::is_not_extreme, s);
      t.statement.description = words;
      if (!yes) t.statement.other = named(*best);
      return t;
    };
  }
  const std::vector<ObjectInfo> kind = among && sizes_vary(*among) ? *among : of_type;
  return [kind, big](const ObjectInfo& o, const Mention& s) {
    const SizeClass c = size_class(o, kind);
    const char* wanted = big ? "big" : "small";
    if (c == (big ? SizeClass::big : SizeClass::small)) {
      Truth t = truth(true, outcome::Kind::is_size, s);
      t.statement.value = wanted;
      return t;
    }
    Truth t = truth(false, outcome::Kind::is_not_size, s);
    t.statement.value = wanted;
    t.statement.actual = size_word(c);
    t.statement.size = o.size;
    return t;
  };
}

Test relation_test(const LocationDescriptor& loc, const std::vector<ObjectInfo>& marks,
                   const Scene& scene) {
  return [loc, marks, viewer = scene.viewer](const ObjectInfo& o, const Mention& s) {
    const bool yes = relation_holds(loc.relation, o, marks, point_of(loc), viewer);
    const bool gap_said =
        !marks.empty() && (loc.relation == Relation::near || loc.relation == Relation::next_to);
    using K = outcome::Kind;
    const K k = yes ? (gap_said ? K::in_relation_gap : K::in_relation)
                    : (gap_said ? K::not_in_relation_gap : K::not_in_relation);
    Truth t = truth(yes, k, s);
    t.statement.place = loc;
    if (gap_said) t.statement.size = gap(o, marks.front());
    return t;
  };
}

// "which box is closest to box1?", "is box3 the farthest from you?": the relation holds of
// the nearest (farthest) of `among`, the objects the question is about.
Test extreme_test(const LocationDescriptor& loc, const std::vector<ObjectInfo>& marks,
                  const std::vector<ObjectInfo>& among) {
  std::vector<std::string> winners;
  for (std::size_t k : extreme_by_gap(loc.relation, among, marks))
    winners.push_back(among[k].name);
  return [loc, winners](const ObjectInfo& o, const Mention& s) {
    const bool yes = std::find(winners.begin(), winners.end(), o.name) != winners.end();
    Truth t = truth(yes, yes ? outcome::Kind::in_relation : outcome::Kind::not_in_relation, s);
    t.statement.place = loc;
    return t;
  };
}

Test comparison_test(const Comparison& c, const ObjectInfo& other, const Mention& other_said) {
  return [c, other, other_said](const ObjectInfo& o, const Mention& s) {
    const bool yes = c.more ? o.size > other.size + th::kSizeTolerance
                            : o.size < other.size - th::kSizeTolerance;
    Truth t = truth(yes, yes ? outcome::Kind::compared : outcome::Kind::not_compared, s);
    t.statement.value = c.more ? "bigger" : "smaller";
    t.statement.size = o.size;
    t.statement.other = other_said;
    t.statement.other_size = other.size;
    return t;
  };
}

// "a box": the descriptor of a bare type, indefinite.
ObjectDescriptor a_kind(const std::string& type) {
  ObjectDescriptor d;
  d.type = type;
  d.givenness = Givenness::indefinite;
  return d;
}

Test category_test(const ObjectDescriptor& cat, const TypeOracle& isa) {
  return [cat, isa](const ObjectInfo& o, const Mention& s) {
    const bool yes = isa(o.type, cat.type);
    Truth t = truth(yes, yes ? outcome::Kind::is_category : outcome::Kind::is_not_category, s);
    t.statement.description = a_kind(cat.type);
    if (!yes) t.statement.actual_kind = a_kind(o.type);
    return t;
  };
}

// The test of a predication as if it were not denied, its landmarks and compared objects
// resolved first. `among`: the comparison class of a size word (size_test).
std::variant<Test, Verdict> affirmative_test(const Predication& p, Context& ctx,
                                             const std::vector<ObjectInfo>* among) {
  const Scene scene = ctx.scene();
  if (p.property && p.property->value.empty()) {
    Phrase no = phrase(outcome::Kind::no_property_value);
    no.value = p.property->name;
    return failed(std::move(no));
  }
  if (p.property && p.property->name == "color") return color_test(*p.property);
  if (p.property && p.property->name != "size") {
    // A property of another task ("is it hearts?"): the box world has no such property.
    Phrase no = phrase(outcome::Kind::no_property_value);
    no.value = p.property->name;
    return failed(std::move(no));
  }
  if (p.property) return size_test(*p.property, p.protagonist, scene, among);
  if (p.relation) {
    std::vector<ObjectInfo> marks;
    for (const ObjectDescriptor& d : p.relation->landmarks) {
      auto meant = objects_meant(d, ctx);
      if (auto* v = std::get_if<Verdict>(&meant)) return *v;
      marks.push_back(std::get<std::vector<ObjectInfo>>(meant).front());
    }
    // "near you": the reply names the robot spoken to ("near robot2").
    LocationDescriptor said = *p.relation;
    for (std::size_t k = 0; k < said.landmarks.size() && k < marks.size(); ++k) {
      ObjectDescriptor& lm = said.landmarks[k];
      if (!lm.hearer) continue;
      lm.hearer = false;
      lm.referent = marks[k].name;
    }
    if (is_extreme(said.relation)) {
      return extreme_test(
          said, marks,
          among && !among->empty() ? *among : objects_of_type(scene, p.protagonist.type));
    }
    return relation_test(said, marks, scene);
  }
  if (p.comparison) {
    auto meant = objects_meant(p.comparison->object, ctx);
    if (auto* v = std::get_if<Verdict>(&meant)) return *v;
    const ObjectInfo other = std::get<std::vector<ObjectInfo>>(meant).front();
    return comparison_test(*p.comparison, other, mention(p.comparison->object, other));
  }
  if (p.category) return category_test(*p.category, ctx.isa);
  // No predicate: "is there a red box?" holds of whatever the protagonist found.
  return Test(
      [](const ObjectInfo&, const Mention& s) { return truth(true, outcome::Kind::there_is, s); });
}

// The test of a predication. A denied one ("the box is not red") holds where the
// affirmative does not; its statement is the affirmative's, which says what is the case
// either way ("box1 is not red (it is blue)", "box1 is red").
std::variant<Test, Verdict> make_test(const Predication& p, Context& ctx,
                                      const std::vector<ObjectInfo>* among = nullptr) {
  auto test = affirmative_test(p, ctx, among);
  if (!p.negated || std::holds_alternative<Verdict>(test)) return test;
  return Test(
      [affirmative = std::get<Test>(std::move(test))](const ObjectInfo& o, const Mention& s) {
        Truth t = affirmative(o, s);
        t.value = !t.value;
        return t;
      });
}

// The objects the wh-protagonist denotes that the predication holds of.
// A size word compares the objects the protagonist stands for ("which blue box is the
// smallest?": the smallest of the blue boxes).
std::variant<std::vector<ObjectInfo>, Verdict> which(const Predication& p, Context& ctx) {
  const Scene scene = ctx.scene();
  Found found = find_matches(p.protagonist, scene, ctx.rng);
  if (!std::holds_alternative<Matches>(found)) return unresolved(found);
  std::vector<ObjectInfo> candidates;
  for (std::size_t i : std::get<Matches>(found).objects)
    candidates.push_back(scene.objects[i]);
  auto test = make_test(p, ctx, &candidates);
  if (auto* v = std::get_if<Verdict>(&test)) return *v;
  std::vector<ObjectInfo> out;
  for (const ObjectInfo& o : candidates) {
    if (std::get<Test>(test)(o, named(o)).value) out.push_back(o);
  }
  return out;
}

Verdict where(const ObjectDescriptor& d, Context& ctx) {
  auto meant = objects_meant(d, ctx);
  if (auto* v = std::get_if<Verdict>(&meant)) return *v;
  Phrase said = phrase(outcome::Kind::answer);
  nlohmann::json objects = nlohmann::json::array();
  for (const ObjectInfo& o : std::get<std::vector<ObjectInfo>>(meant)) {
    Phrase at = phrase(d.hearer ? outcome::Kind::located_self : outcome::Kind::located);
    if (!d.hearer) at.subject = mention(d, o);
    at.position = o.pose.position();
    said.parts.push_back(std::move(at));
    objects.push_back({{"name", o.name}, {"x", o.pose.x}, {"y", o.pose.y}});
  }
  return answered(std::move(said), {{"objects", objects}});
}

// "how far is box1 from box2?", "how far am I from the blue box?": the gap between the
// footprints, edge to edge, as "near" measures it (0 when they touch).
Verdict how_far(const Predication& p, Context& ctx) {
  if (!p.relation || p.relation->landmarks.empty())
    return failed(phrase(outcome::Kind::unknown_question));
  const ObjectDescriptor& from = p.relation->landmarks.front();
  auto marks = objects_meant(from, ctx);
  if (auto* v = std::get_if<Verdict>(&marks)) return *v;
  const ObjectInfo landmark = std::get<std::vector<ObjectInfo>>(marks).front();
  auto meant = objects_meant(p.protagonist, ctx);
  if (auto* v = std::get_if<Verdict>(&meant)) return *v;
  Phrase said = phrase(outcome::Kind::answer);
  nlohmann::json objects = nlohmann::json::array();
  for (const ObjectInfo& o : std::get<std::vector<ObjectInfo>>(meant)) {
    const bool self = p.protagonist.hearer;
    Phrase part = phrase(self ? outcome::Kind::distance_self_from : outcome::Kind::distance_from);
    if (!self) part.subject = mention(p.protagonist, o);
    // "from you": the reply names the robot spoken to.
    part.other = from.hearer ? named(landmark) : mention(from, landmark);
    part.distance = o.name == landmark.name ? 0.0 : gap(o, landmark);
    objects.push_back({{"name", o.name}, {"from", landmark.name}, {"distance", *part.distance}});
    said.parts.push_back(std::move(part));
  }
  return answered(std::move(said), {{"objects", objects}});
}

Verdict what(const Query& q, Context& ctx) {
  const ObjectDescriptor& d = q.predication.protagonist;
  const std::string asked = q.asked_property.value_or("location");
  if (asked == "location") return where(d, ctx);
  if (asked != "color" && asked != "size") {
    Phrase no = phrase(outcome::Kind::no_property_value);
    no.value = asked;
    return failed(std::move(no));
  }
  auto meant = objects_meant(d, ctx);
  if (auto* v = std::get_if<Verdict>(&meant)) return *v;
  const std::vector<ObjectInfo> kind = objects_of_type(ctx.scene(), d.type);
  Phrase said = phrase(outcome::Kind::answer);
  nlohmann::json objects = nlohmann::json::array();
  for (const ObjectInfo& o : std::get<std::vector<ObjectInfo>>(meant)) {
    Phrase part;
    if (asked == "color") {
      part = phrase(o.color.empty() ? outcome::Kind::no_color_of : outcome::Kind::color_of);
      part.value = o.color;
      objects.push_back({{"name", o.name}, {"color", o.color}});
    } else {
      const SizeClass c = size_class(o, kind);
      part = phrase(outcome::Kind::size_of);
      part.value = size_word(c);
      part.size = o.size;
      objects.push_back({{"name", o.name}, {"size", o.size}, {"size_class", part.value}});
    }
    part.subject = mention(d, o);
    said.parts.push_back(std::move(part));
  }
  return answered(std::move(said), {{"objects", objects}});
}

}  // namespace

std::variant<Truth, Verdict> evaluate(const Predication& p, Context& ctx) {
  auto test = make_test(p, ctx);
  if (auto* v = std::get_if<Verdict>(&test)) return *v;
  auto meant = objects_meant(p.protagonist, ctx);
  if (auto* v = std::get_if<Verdict>(&meant)) return *v;
  const auto& objects = std::get<std::vector<ObjectInfo>>(meant);
  std::vector<Truth> truths;
  for (const ObjectInfo& o : objects)
    truths.push_back(std::get<Test>(test)(o, mention(p.protagonist, o)));
  if (truths.size() == 1) return truths.front();
  // Plural: true when it holds of every one; the reason is the first that fails.
  for (const Truth& t : truths) {
    if (!t.value) return t;
  }
  Phrase all = phrase(outcome::Kind::all_of);
  for (Truth& t : truths)
    all.parts.push_back(std::move(t.statement));
  return Truth{true, std::move(all)};
}

Verdict answer_query(const Query& q, Context& ctx) {
  const Predication& p = q.predication;
  if (!q.wh && !p.negated && !p.property && !p.relation && !p.comparison && !p.category) {
    // "Is there a red box?": existence, which is no reason to apologise when there is none.
    Found found = find_matches(p.protagonist, ctx.scene(), ctx.rng);
    if (!std::holds_alternative<Matches>(found)) return unresolved(found);
    const std::size_t n = std::get<Matches>(found).objects.size();
    const bool plural = p.protagonist.number == Number::plural;
    using K = outcome::Kind;
    Phrase said = phrase(n == 0    ? K::exists_none
                         : !plural ? K::exists_one
                         : n == 1  ? K::exists_just_one
                                   : K::exists_many);
    said.description = p.protagonist;
    said.description->givenness = plural ? Givenness::unspecified : Givenness::indefinite;
    said.count = n;
    return answered(std::move(said), {{"value", n > 0}});
  }
  if (!q.wh) {
    auto t = evaluate(q.predication, ctx);
    if (auto* v = std::get_if<Verdict>(&t)) return *v;
    Truth& truth = std::get<Truth>(t);
    const bool value = truth.value;
    return answered(
        because_of(value ? outcome::Kind::yes : outcome::Kind::no, std::move(truth.statement)),
        {{"value", value}});
  }
  switch (*q.wh) {
    case Wh::where:
      return where(q.predication.protagonist, ctx);
    case Wh::what:
      return what(q, ctx);
    case Wh::how_far:
      return how_far(q.predication, ctx);
    case Wh::which:
    case Wh::how_many: {
      auto found = which(q.predication, ctx);
      if (auto* v = std::get_if<Verdict>(&found)) return *v;
      std::vector<std::string> names;
      for (const ObjectInfo& o : std::get<std::vector<ObjectInfo>>(found))
        names.push_back(o.name);
      using K = outcome::Kind;
      if (*q.wh == Wh::which) {
        Phrase said = phrase(names.empty() ? K::which_none : K::which);
        said.names = names;
        return answered(std::move(said), {{"objects", names}});
      }
      Phrase said = phrase(names.empty()       ? K::count_none
                           : names.size() == 1 ? K::count_one
                                               : K::count_many);
      said.count = names.size();
      return answered(std::move(said), {{"count", names.size()}, {"objects", names}});
    }
  }
  return failed(phrase(outcome::Kind::unknown_question));
}

Verdict answer_activity(request::Activity asked, Context& ctx,
                        const std::vector<Carried>& carried) {
  const double now = ctx.world.time();
  const auto last = std::find_if(carried.rbegin(), carried.rend(), [&](const Carried& c) {
    return c.time <= now + 1e-9 &&
           std::find(c.robots.begin(), c.robots.end(), ctx.robot) != c.robots.end();
  });
  using K = outcome::Kind;
  // Between two requests a robot holds still: "what are you doing?" says so, and what it
  // did last.
  const bool ongoing = asked == request::Activity::ongoing;
  if (last == carried.rend())
    return answered(phrase(ongoing ? K::doing_nothing_yet : K::did_nothing), {{"did", nullptr}});
  Phrase said = phrase(ongoing ? K::doing_nothing : K::did);
  said.parts = last->clauses;
  return answered(std::move(said), {{"did", last->time}});
}

Verdict answer_assertion(const Predication& p, Context& ctx) {
  auto t = evaluate(p, ctx);
  if (auto* v = std::get_if<Verdict>(&t)) return *v;
  Truth& truth = std::get<Truth>(t);
  const bool value = truth.value;
  return answered(because_of(value ? outcome::Kind::assert_yes : outcome::Kind::assert_no,
                             std::move(truth.statement)),
                  {{"value", value}});
}

}  // namespace construe::solver::detail
