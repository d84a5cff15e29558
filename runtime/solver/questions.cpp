// Predications (conditions, yes/no questions, assertions) and wh-questions.
#include <algorithm>
#include <cmath>
#include <functional>

#include "internal.hpp"
#include "spatial.hpp"
#include "thresholds.hpp"
#include "words.hpp"

namespace construe::solver::detail {

namespace {

namespace th = thresholds;
using world::ObjectInfo;

// Tells whether a predication holds of one object named `subject` in the reply.
using Test = std::function<Truth(const ObjectInfo& o, const std::string& subject)>;

std::string with_article(const std::string& noun) {
  const bool vowel = !noun.empty() && std::string("aeiou").find(noun[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + noun;
}

Test color_test(const Property& p) {
  return [p](const ObjectInfo& o, const std::string& s) {
    if (same_word(o.color, p.value)) return Truth{true, s + " is " + p.value};
    const std::string actual = o.color.empty() ? "it has no colour" : "it is " + o.color;
    return Truth{false, s + " is not " + p.value + " (" + actual + ")"};
  };
}

// `among`, when given, is the comparison class: the objects a which-question's protagonist
// stands for ("which blue box is the smallest?": the blue boxes, `words` "blue box"); else
// every object of the type.
Test size_test(const Property& p, const std::string& type, const Scene& scene,
               const std::vector<ObjectInfo>* among = nullptr, const std::string& words = "") {
  const std::vector<ObjectInfo> of_type = objects_of_type(scene, type);
  const bool big = p.value == "big";
  if (p.degree == Degree::superlative || p.degree == Degree::comparative) {
    const std::vector<ObjectInfo> kind = among && !among->empty() ? *among : of_type;
    const std::string label = among && !words.empty() ? words : type;
    return [kind, big, type = label](const ObjectInfo& o, const std::string& s) {
      const auto best = std::max_element(kind.begin(), kind.end(),
                                         [big](const ObjectInfo& a, const ObjectInfo& b) {
                                           return big ? a.size < b.size : a.size > b.size;
                                         });
      const std::string word = big ? "biggest " : "smallest ";
      const bool yes = best == kind.end() || std::abs(best->size - o.size) <= th::kSizeTolerance;
      if (yes) return Truth{true, s + " is the " + word + type};
      return Truth{false, s + " is not the " + word + type + " (" + best->name + " is)"};
    };
  }
  const std::vector<ObjectInfo> kind = among && sizes_vary(*among) ? *among : of_type;
  return [kind, big](const ObjectInfo& o, const std::string& s) {
    const SizeClass c = size_class(o, kind);
    const char* wanted = big ? "big" : "small";
    if (c == (big ? SizeClass::big : SizeClass::small)) return Truth{true, s + " is " + wanted};
    const char* actual = c == SizeClass::big     ? "big"
                         : c == SizeClass::small ? "small"
                                                 : "middle-sized";
    return Truth{
        false, s + " is not " + wanted + " (it is " + actual + ", " + format_metres(o.size) + ")"};
  };
}

Test relation_test(const LocationDescriptor& loc, const std::vector<ObjectInfo>& marks,
                   const Scene& scene) {
  const std::string phrase = describe(loc);
  return [loc, marks, phrase, viewer = scene.viewer](const ObjectInfo& o, const std::string& s) {
    const bool yes = relation_holds(loc.relation, o, marks, loc.point, viewer);
    std::string detail;
    if (!marks.empty() && (loc.relation == Relation::near || loc.relation == Relation::next_to)) {
      detail = " (" + format_metres(gap(o, marks.front())) + (yes ? " apart)" : " away)");
    }
    return Truth{yes, s + (yes ? " is " : " is not ") + phrase + detail};
  };
}

Test comparison_test(const Comparison& c, const ObjectInfo& other, const std::string& other_words) {
  return [c, other, other_words](const ObjectInfo& o, const std::string& s) {
    const bool yes = c.more ? o.size > other.size + th::kSizeTolerance
                            : o.size < other.size - th::kSizeTolerance;
    const std::string adjective = c.more ? "bigger" : "smaller";
    return Truth{yes, s + " (" + format_metres(o.size) + ")" + (yes ? " is " : " is not ") +
                          adjective + " than " + other_words + " (" + format_metres(other.size) +
                          ")"};
  };
}

Test category_test(const ObjectDescriptor& cat, const TypeOracle& isa) {
  return [cat, isa](const ObjectInfo& o, const std::string& s) {
    if (isa(o.type, cat.type)) return Truth{true, s + " is " + with_article(cat.type)};
    return Truth{false,
                 s + " is not " + with_article(cat.type) + " (it is " + with_article(o.type) + ")"};
  };
}

// The test of a predication, its landmarks and compared objects resolved first. `among`:
// the comparison class of a size word (size_test).
std::variant<Test, Verdict> make_test(const Predication& p, Context& ctx,
                                      const std::vector<ObjectInfo>* among = nullptr) {
  const Scene scene = ctx.scene();
  if (p.property && p.property->value.empty())
    return failed("Sorry, I can't tell what " + p.property->name + " to check for.");
  if (p.property && p.property->name == "color") return color_test(*p.property);
  if (p.property) {
    return size_test(*p.property, p.protagonist.type, scene, among,
                     among ? describe(p.protagonist) : "");
  }
  if (p.relation) {
    std::vector<ObjectInfo> marks;
    for (const ObjectDescriptor& d : p.relation->landmarks) {
      auto meant = objects_meant(d, ctx);
      if (auto* v = std::get_if<Verdict>(&meant)) return *v;
      marks.push_back(std::get<std::vector<ObjectInfo>>(meant).front());
    }
    return relation_test(*p.relation, marks, scene);
  }
  if (p.comparison) {
    auto meant = objects_meant(p.comparison->object, ctx);
    if (auto* v = std::get_if<Verdict>(&meant)) return *v;
    const ObjectInfo other = std::get<std::vector<ObjectInfo>>(meant).front();
    return comparison_test(*p.comparison, other, mention(p.comparison->object, other));
  }
  if (p.category) return category_test(*p.category, ctx.isa);
  // No predicate: "is there a red box?" holds of whatever the protagonist found.
  return Test([](const ObjectInfo&, const std::string& s) { return Truth{true, "there is " + s}; });
}

Verdict answered(std::string reply, nlohmann::json answer) {
  return {Status::answered, std::move(reply), std::move(answer), {}};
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
    if (std::get<Test>(test)(o, o.name).value) out.push_back(o);
  }
  return out;
}

Verdict where(const ObjectDescriptor& d, Context& ctx) {
  auto meant = objects_meant(d, ctx);
  if (auto* v = std::get_if<Verdict>(&meant)) return *v;
  std::vector<std::string> clauses;
  nlohmann::json objects = nlohmann::json::array();
  for (const ObjectInfo& o : std::get<std::vector<ObjectInfo>>(meant)) {
    clauses.push_back(capitalize(mention(d, o)) + " is at " + format_point(o.pose.position()));
    objects.push_back({{"name", o.name}, {"x", o.pose.x}, {"y", o.pose.y}});
  }
  return answered(join_words(clauses) + ".", {{"objects", objects}});
}

Verdict what(const Query& q, Context& ctx) {
  const ObjectDescriptor& d = q.predication.protagonist;
  const std::string asked = q.asked_property.value_or("location");
  if (asked == "location") return where(d, ctx);
  auto meant = objects_meant(d, ctx);
  if (auto* v = std::get_if<Verdict>(&meant)) return *v;
  const std::vector<ObjectInfo> kind = objects_of_type(ctx.scene(), d.type);
  std::vector<std::string> clauses;
  nlohmann::json objects = nlohmann::json::array();
  for (const ObjectInfo& o : std::get<std::vector<ObjectInfo>>(meant)) {
    const std::string s = capitalize(mention(d, o));
    if (asked == "color") {
      clauses.push_back(o.color.empty() ? s + " has no colour" : s + " is " + o.color);
      objects.push_back({{"name", o.name}, {"color", o.color}});
    } else {
      const SizeClass c = size_class(o, kind);
      const char* word = c == SizeClass::big     ? "big"
                         : c == SizeClass::small ? "small"
                                                 : "middle-sized";
      clauses.push_back(s + " is " + word + " (" + format_metres(o.size) + ")");
      objects.push_back({{"name", o.name}, {"size", o.size}, {"size_class", word}});
    }
  }
  return answered(join_words(clauses) + ".", {{"objects", objects}});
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
  std::vector<std::string> statements;
  for (const Truth& t : truths)
    statements.push_back(t.statement);
  return Truth{true, join_words(statements)};
}

Verdict answer_query(const Query& q, Context& ctx) {
  const Predication& p = q.predication;
  if (!q.wh && !p.property && !p.relation && !p.comparison && !p.category) {
    // "Is there a red box?": existence, which is no reason to apologise when there is none.
    Found found = find_matches(p.protagonist, ctx.scene(), ctx.rng);
    if (!std::holds_alternative<Matches>(found)) return unresolved(found);
    const std::size_t n = std::get<Matches>(found).objects.size();
    const std::string words = describe(p.protagonist);
    const bool plural = p.protagonist.number == Number::plural;
    const std::string yes = !plural  ? "Yes, there is " + with_article(words) + "."
                            : n == 1 ? "Yes, there is just one."
                                     : "Yes, there are " + std::to_string(n) + " " + words + ".";
    return answered(n > 0 ? yes : "No, I see no " + words + ".", {{"value", n > 0}});
  }
  if (!q.wh) {
    auto t = evaluate(q.predication, ctx);
    if (auto* v = std::get_if<Verdict>(&t)) return *v;
    const Truth& truth = std::get<Truth>(t);
    return answered((truth.value ? "Yes, " : "No, ") + truth.statement + ".",
                    {{"value", truth.value}});
  }
  switch (*q.wh) {
    case Wh::where:
      return where(q.predication.protagonist, ctx);
    case Wh::what:
      return what(q, ctx);
    case Wh::which:
    case Wh::how_many: {
      auto found = which(q.predication, ctx);
      if (auto* v = std::get_if<Verdict>(&found)) return *v;
      std::vector<std::string> names;
      for (const ObjectInfo& o : std::get<std::vector<ObjectInfo>>(found))
        names.push_back(o.name);
      if (*q.wh == Wh::which) {
        return answered(names.empty() ? "None." : join_words(names) + ".", {{"objects", names}});
      }
      const std::string reply = names.empty() ? "There are none."
                                : names.size() == 1
                                    ? "There is 1."
                                    : "There are " + std::to_string(names.size()) + ".";
      return answered(reply, {{"count", names.size()}, {"objects", names}});
    }
  }
  return failed("Unknown question.");
}

Verdict answer_assertion(const Predication& p, Context& ctx) {
  auto t = evaluate(p, ctx);
  if (auto* v = std::get_if<Verdict>(&t)) return *v;
  const Truth& truth = std::get<Truth>(t);
  return answered((truth.value ? "Yes, that's right: " : "No, ") + truth.statement + ".",
                  {{"value", truth.value}});
}

}  // namespace construe::solver::detail
