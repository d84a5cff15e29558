// Predications (conditions, yes/no questions, assertions) and wh-questions over the game.
#include <algorithm>
#include <functional>

#include "app_internal.hpp"

namespace construe::solitaire::detail {

namespace {

using nlohmann::json;
using K = outcome::Kind;

// Tells whether a predication holds of one object, said as `subject` in the reply.
using Test = std::function<Truth(const Thing& t, const Mention& subject)>;

Truth truth(bool value, K k, const Mention& subject) {
  app::Phrase p = app::phrase(k);
  p.subject = subject;
  return Truth{value, std::move(p)};
}

// The object's value of a property the templates name: its colour, rank or suit; empty
// when it has none.
std::string value_of(const Thing& t, std::string_view property) {
  if (property == words::color) return t.color;
  const auto it = t.features.find(property);
  return it == t.features.end() ? std::string() : it->second;
}

Test property_test(const request::Property& prop) {
  return [prop](const Thing& t, const Mention& s) {
    bool yes = false;
    std::string actual;
    if (prop.name == words::state) {
      yes = std::find(t.states.begin(), t.states.end(), prop.value) != t.states.end();
    } else {
      actual = value_of(t, prop.name);
      yes = actual == prop.value;
    }
    const bool state = prop.name == words::state;
    const K k = state            ? (yes ? K::has_state : K::lacks_state)
                : yes            ? K::is_color
                : actual.empty() ? K::is_not_colored
                                 : K::is_not_color;
    Truth out = truth(yes, k, s);
    out.statement.value = prop.value;
    out.statement.actual = actual;
    return out;
  };
}

Test relation_test(const LocationDescriptor& loc, std::vector<const Thing*> marks) {
  return [loc, marks](const Thing& t, const Mention& s) {
    const auto mark = std::find_if(marks.begin(), marks.end(),
                                   [&](const Thing* m) { return related(loc.relation, t, *m); });
    const bool yes = mark != marks.end();
    Truth out = truth(yes, yes ? K::in_relation : K::not_in_relation, s);
    // Where it holds, the reply names the pile or card it holds of ("on top of the fourth
    // column"); where it does not, the place as it was said.
    out.statement.place = yes ? place_of(loc.relation, **mark) : loc;
    return out;
  };
}

Test category_test(const ObjectDescriptor& category, const Isa& isa) {
  return [category, isa](const Thing& t, const Mention& s) {
    const bool yes = isa(t.type, category.type);
    Truth out = truth(yes, yes ? K::is_category : K::is_not_category, s);
    out.statement.description = category;
    out.statement.description->givenness = Givenness::indefinite;
    if (!yes) {
      ObjectDescriptor actual;
      actual.type = t.type;
      actual.givenness = Givenness::indefinite;
      out.statement.actual_kind = actual;
    }
    return out;
  };
}

// The test a predication makes of each object, or the verdict to give instead.
std::variant<Test, Verdict> make_test(const Predication& p, const std::vector<Thing>& all,
                                      Context& ctx) {
  Test test;
  if (p.property) {
    test = property_test(*p.property);
  } else if (p.relation) {
    if (p.relation->landmarks.empty())
      return failed(with_detail(K::bad_ntuple, p.relation->pointer));
    const ObjectDescriptor& mark = p.relation->landmarks.front();
    std::vector<const Thing*> marks = fitting(mark, all, ctx.isa);
    if (mark.givenness == Givenness::definite || mark.referent) {
      auto found = meant(mark, all, ctx);
      if (auto* v = std::get_if<Verdict>(&found)) return *v;
      marks = std::get<std::vector<const Thing*>>(found);
    }
    test = relation_test(*p.relation, std::move(marks));
  } else if (p.category) {
    test = category_test(*p.category, ctx.isa);
  } else {
    return failed(app::phrase(K::unknown_question));
  }
  if (!p.negated) return test;
  return Test([test](const Thing& t, const Mention& s) {
    Truth out = test(t, s);
    out.value = !out.value;
    return out;
  });
}

bool existence(const Predication& p) {
  return !p.property && !p.relation && !p.comparison && !p.category;
}

// The objects a wh-question's protagonist stands for, of which the predication holds.
std::variant<std::vector<const Thing*>, Verdict> which(const Predication& p,
                                                       const std::vector<Thing>& all,
                                                       Context& ctx) {
  std::vector<const Thing*> fits = fitting(p.protagonist, all, ctx.isa);
  if (existence(p)) return fits;
  auto test = make_test(p, all, ctx);
  if (auto* v = std::get_if<Verdict>(&test)) return *v;
  std::erase_if(fits, [&](const Thing* t) { return !std::get<Test>(test)(*t, named(*t)).value; });
  return fits;
}

Verdict where(const ObjectDescriptor& d, const std::vector<Thing>& all, Context& ctx) {
  auto found = meant(d, all, ctx);
  if (auto* v = std::get_if<Verdict>(&found)) return *v;
  app::Phrase said = app::phrase(K::answer);
  json objects = json::array();
  for (const Thing* t : std::get<std::vector<const Thing*>>(found)) {
    if (!t->card) return failed(app::phrase(K::unknown_question));
    app::Phrase at = app::phrase(K::in_relation);
    at.subject = mention(d, *t);
    at.place = where_is(*t, all);
    said.parts.push_back(std::move(at));
    objects.push_back({{"name", t->name}, {"pile", pile_id(t->pile)}});
  }
  return answered(std::move(said), {{"objects", objects}});
}

Verdict what(const request::Query& q, const std::vector<Thing>& all, Context& ctx) {
  const ObjectDescriptor& d = q.predication.protagonist;
  const std::string asked = q.asked_property.value_or("location");
  if (asked == "location") return where(d, all, ctx);
  auto found = meant(d, all, ctx);
  if (auto* v = std::get_if<Verdict>(&found)) return *v;
  app::Phrase said = app::phrase(K::answer);
  json objects = json::array();
  for (const Thing* t : std::get<std::vector<const Thing*>>(found)) {
    const std::string value = value_of(*t, asked);
    app::Phrase part = app::phrase(value.empty() ? K::no_property_value : K::color_of);
    part.subject = mention(d, *t);
    part.value = value.empty() ? asked : value;
    said.parts.push_back(std::move(part));
    objects.push_back({{"name", t->name}, {asked, value}});
  }
  return answered(std::move(said), {{"objects", objects}});
}

Verdict exists(const Predication& p, const std::vector<Thing>& all, Context& ctx) {
  const std::size_t n = fitting(p.protagonist, all, ctx.isa).size();
  const bool plural = p.protagonist.number == Number::plural;
  app::Phrase said = app::phrase(n == 0    ? K::exists_none
                                 : !plural ? K::exists_one
                                 : n == 1  ? K::exists_just_one
                                           : K::exists_many);
  said.description = p.protagonist;
  said.description->givenness = plural ? Givenness::unspecified : Givenness::indefinite;
  said.count = n;
  return answered(std::move(said), {{"value", n > 0}});
}

}  // namespace

std::variant<Truth, Verdict> evaluate(const Predication& p, Context& ctx) {
  const std::vector<Thing> all = things(ctx.game.state);
  auto test = make_test(p, all, ctx);
  if (auto* v = std::get_if<Verdict>(&test)) return *v;
  auto found = meant(p.protagonist, all, ctx);
  if (auto* v = std::get_if<Verdict>(&found)) return *v;
  std::vector<Truth> truths;
  for (const Thing* t : std::get<std::vector<const Thing*>>(found))
    truths.push_back(std::get<Test>(test)(*t, mention(p.protagonist, *t)));
  if (truths.size() == 1) return truths.front();
  // Plural: true when it holds of every one; the reason is the first that fails.
  for (const Truth& t : truths) {
    if (!t.value) return t;
  }
  app::Phrase every = app::phrase(K::all_of);
  for (Truth& t : truths)
    every.parts.push_back(std::move(t.statement));
  return Truth{true, std::move(every)};
}

Verdict answer_query(const request::Query& q, Context& ctx) {
  const Predication& p = q.predication;
  const std::vector<Thing> all = things(ctx.game.state);
  if (!q.wh) {
    if (existence(p) && !p.negated) return exists(p, all, ctx);
    auto t = evaluate(p, ctx);
    if (auto* v = std::get_if<Verdict>(&t)) return *v;
    Truth& truth = std::get<Truth>(t);
    const bool value = truth.value;
    return answered(because_of(value ? K::yes : K::no, std::move(truth.statement)),
                    {{"value", value}});
  }
  switch (*q.wh) {
    case request::Wh::where:
      return where(p.protagonist, all, ctx);
    case request::Wh::what:
      return what(q, all, ctx);
    case request::Wh::which:
    case request::Wh::how_many: {
      auto found = which(p, all, ctx);
      if (auto* v = std::get_if<Verdict>(&found)) return *v;
      std::vector<std::string> names;
      for (const Thing* t : std::get<std::vector<const Thing*>>(found))
        names.push_back(t->name);
      if (*q.wh == request::Wh::which) {
        app::Phrase said = app::phrase(names.empty() ? K::which_none : K::which);
        said.names = names;
        return answered(std::move(said), {{"objects", names}});
      }
      app::Phrase said = app::phrase(names.empty()       ? K::count_none
                                     : names.size() == 1 ? K::count_one
                                                         : K::count_many);
      said.count = names.size();
      return answered(std::move(said), {{"count", names.size()}, {"objects", names}});
    }
    case request::Wh::how_far:
      break;
  }
  return failed(app::phrase(K::unknown_question));
}

Verdict answer_assertion(const Predication& p, Context& ctx) {
  auto t = evaluate(p, ctx);
  if (auto* v = std::get_if<Verdict>(&t)) return *v;
  Truth& truth = std::get<Truth>(t);
  const bool value = truth.value;
  return answered(because_of(value ? K::assert_yes : K::assert_no, std::move(truth.statement)),
                  {{"value", value}});
}

}  // namespace construe::solitaire::detail
