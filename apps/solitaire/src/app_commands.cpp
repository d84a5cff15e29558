// Carrying out commands: moving cards, drawing, turning a card over, undoing, and the
// serial, conditional and refrained processes around them.
#include <algorithm>
#include <memory>

#include "app_internal.hpp"

namespace construe::solitaire::detail {

namespace {

using nlohmann::json;

// What a refused move was about, as far as it is known: the card moved, the pile it came
// from, the pile it was to go to and that pile's top card, and a card that covers the one
// meant as the goal.
struct About {
  const Thing* card = nullptr;
  const Thing* from = nullptr;
  const Thing* to = nullptr;
  const Thing* to_top = nullptr;
  const Thing* covered = nullptr;
};

// The rule a refusal names, with what it is about.
app::Phrase rule(Refusal r, const About& a) {
  using K = outcome::Kind;
  const auto said = [](K k, const Thing* subject = nullptr, const Thing* object = nullptr,
                       const Thing* other = nullptr) {
    app::Phrase p = app::phrase(k);
    if (subject) p.subject = named(*subject);
    if (object) p.object = named(*object);
    if (other) p.other = named(*other);
    return p;
  };
  switch (r) {
    case Refusal::empty_pile:
      return said(K::rule_empty_pile, a.from);
    case Refusal::no_such_cards:
      return said(K::rule_no_such_cards, a.from);
    case Refusal::card_face_down:
      return said(K::rule_face_down, a.card && !a.card->visible ? a.card : a.to_top);
    case Refusal::not_on_top:
      return said(K::rule_not_on_top, a.covered ? a.covered : a.card);
    case Refusal::already_face_up:
      return said(K::rule_already_face_up, a.card);
    case Refusal::same_pile:
      return said(K::rule_same_pile, a.card);
    case Refusal::not_a_target:
      return said(K::rule_not_a_target, a.to);
    case Refusal::not_alternating_colour:
      return said(K::rule_alternating_colour, nullptr, a.card, a.to_top);
    case Refusal::not_one_lower:
      return said(K::rule_one_lower, nullptr, a.card, a.to_top);
    case Refusal::only_king_on_empty:
      return said(K::rule_king_on_empty);
    case Refusal::wrong_suit:
      return said(K::rule_wrong_suit, nullptr, a.card, a.to);
    case Refusal::not_next_rank:
      return said(K::rule_next_rank, nullptr, a.card, a.to);
  }
  return said(K::internal);
}

// The top card of a pile as an object, if it has one.
const Thing* top_of(const std::vector<Thing>& all, const State& s, PileRef p) {
  const Pile& cards = pile(s, p);
  return cards.empty() ? nullptr : thing_named(all, short_name(cards.back().card));
}

bool is_action(const Process& p, std::initializer_list<std::string_view> actions) {
  return std::find(actions.begin(), actions.end(), p.action) != actions.end();
}

// A question back about a descriptor the request does not have yet ("move the five": where
// to?): the request with `added` at `pointer`, and the objects it could be.
Verdict ask_for(const std::string& pointer, const ObjectDescriptor& added,
                const std::vector<std::string>& candidates) {
  app::Phrase p = app::phrase(outcome::Kind::clarify);
  p.description = added;
  p.candidates = candidates;
  Verdict v{app::Status::clarify, std::move(p), {}, Ambiguous{pointer, candidates, added}};
  return v;
}

// The pile a goal's landmark names: a pile itself, or the pile whose top card it is.
struct Target {
  const Thing* landmark = nullptr;
  PileRef pile;
  std::optional<Refusal> refusal;  // the landmark is a card under others
};
Target target_of(const Thing& mark) {
  Target t{&mark, mark.pile, std::nullopt};
  if (mark.card && !mark.top) t.refusal = Refusal::not_on_top;
  return t;
}

Relation relation_to(const Thing& mark) {
  return mark.type == words::column ? Relation::in : Relation::on;
}

app::Phrase moved(const ObjectDescriptor& d, const Thing& card, const Thing& mark, int count) {
  app::Phrase p = app::phrase(count > 1 ? outcome::Kind::cards_moved : outcome::Kind::card_moved);
  p.object = mention(d, card);
  if (count > 1) p.count = static_cast<std::size_t>(count - 1);
  p.place = place_of(relation_to(mark), mark);
  return p;
}

app::Phrase cannot_move(const ObjectDescriptor& d, const Thing& card, const Target& to, Refusal why,
                        const std::vector<Thing>& all, const State& s) {
  app::Phrase p = app::phrase(outcome::Kind::cannot_move_card);
  p.object = mention(d, card);
  p.place = place_of(relation_to(*to.landmark), *to.landmark);
  About about;
  about.card = &card;
  about.from = thing_named(all, pile_id(card.pile));
  about.to = thing_named(all, pile_id(to.pile));
  about.to_top = top_of(all, s, to.pile);
  if (to.refusal) about.covered = to.landmark;
  p.because.push_back(rule(why, about));
  return p;
}

// Plays the move of `card` (and the cards above it) to the target.
Verdict play_card(const ObjectDescriptor& d, const Thing& card, const Target& to,
                  const std::vector<Thing>& all, Context& ctx) {
  const State& s = ctx.game.state;
  if (to.refusal) return refused(cannot_move(d, card, to, *to.refusal, all, s));
  auto m = move_of_card(s, *card.card, to.pile);
  if (!m) return refused(cannot_move(d, card, to, m.error(), all, s));
  const int count = m.value().count;
  if (auto why = check(s, m.value())) return refused(cannot_move(d, card, to, *why, all, s));
  play(ctx.game, m.value());
  return done(moved(d, card, *to.landmark, count));
}

bool legal_to(const State& s, const Thing& card, PileRef to) {
  auto m = move_of_card(s, *card.card, to);
  return m && !check(s, m.value());
}

// Of the piles a definite goal fits, the one meant: the only one the card can go to, else
// the foundation of its suit (whose refusal is the one to give); none: ask.
std::optional<Target> pick_target(const std::vector<const Thing*>& marks, const Thing& card,
                                  const State& s) {
  std::vector<Target> legal;
  for (const Thing* m : marks) {
    const Target t = target_of(*m);
    if (!t.refusal && legal_to(s, card, t.pile)) legal.push_back(t);
  }
  if (legal.size() == 1) return legal.front();
  if (!legal.empty()) return std::nullopt;
  for (const Thing* m : marks) {
    if (m->type == words::foundation && m->pile == foundation_pile(card.card->suit))
      return target_of(*m);
  }
  return std::nullopt;
}

Verdict move_card(const Process& p, const std::vector<Thing>& all, Context& ctx) {
  if (p.acted_upon.size() != 1) return failed(with_detail(outcome::Kind::no_theme, p.pointer));
  const ObjectDescriptor& what = p.acted_upon.front();
  auto found = meant(what, all, ctx);
  if (auto* v = std::get_if<Verdict>(&found)) return *v;
  const Thing& card = *std::get<std::vector<const Thing*>>(found).front();
  if (!card.card) {
    app::Phrase u = app::phrase(outcome::Kind::unknown);
    u.description = what;
    return refused(std::move(u));
  }
  if (!p.goal || p.goal->landmarks.empty()) {
    // No goal: the only pile a legal move takes the card to, else ask which.
    std::vector<std::string> targets;
    for (const Move& m : legal_moves(ctx.game.state)) {
      if (m.kind != MoveKind::move_cards || m.from != card.pile) continue;
      if (pile(ctx.game.state, m.from).size() - m.count != card.index) continue;
      targets.push_back(pile_id(m.to));
    }
    if (targets.size() == 1)
      return play_card(what, card, target_of(*thing_named(all, targets[0])), all, ctx);
    if (targets.empty()) {
      app::Phrase none = app::phrase(outcome::Kind::no_target);
      none.object = mention(what, card);
      return refused(std::move(none));
    }
    ObjectDescriptor where;
    where.type = "pile";
    where.givenness = Givenness::definite;
    where.stated.givenness = true;
    return ask_for(p.pointer + "/goal/object", where, targets);
  }
  const ObjectDescriptor& goal = p.goal->landmarks.front();
  const std::vector<const Thing*> marks = fitting(goal, all, ctx.isa);
  if (marks.empty()) {  // unknown, or a card that lies face down
    auto none = meant(goal, all, ctx);
    if (auto* v = std::get_if<Verdict>(&none)) return *v;
    return failed(with_detail(outcome::Kind::internal, "a goal found and not found"));
  }
  std::optional<Target> to;
  if (marks.size() == 1) {
    to = target_of(*marks.front());
  } else {
    to = pick_target(marks, card, ctx.game.state);
    if (!to && goal.givenness == Givenness::definite) {
      auto asked = meant(goal, all, ctx);
      if (auto* v = std::get_if<Verdict>(&asked)) return *v;
    }
    if (!to) to = target_of(*marks.front());
  }
  if (!goal.pointer.empty()) ctx.grounded.push_back({goal.pointer, to->landmark->name});
  return play_card(what, card, *to, all, ctx);
}

// "a card", or with `plural` "the cards on top of the columns".
Mention some_cards(bool plural) {
  ObjectDescriptor d;
  d.type = words::card;
  d.givenness = plural ? Givenness::definite : Givenness::indefinite;
  if (plural) {
    d.number = Number::plural;
    ObjectDescriptor columns;
    columns.type = words::column;
    columns.givenness = Givenness::definite;
    columns.number = Number::plural;
    auto on_top = std::make_shared<LocationDescriptor>();
    on_top->relation = Relation::on_top_of;
    on_top->landmarks.push_back(std::move(columns));
    d.location = std::move(on_top);
  }
  return Mention{Mention::Form::description, "", d.type, d};
}

// What could not be turned over (the object named, else "a card"), and why.
app::Phrase cannot_turn(const Thing* what, Refusal why, const About& about) {
  app::Phrase p = app::phrase(outcome::Kind::cannot_turn_over);
  p.object = what ? named(*what) : some_cards(false);
  p.because.push_back(rule(why, about));
  if (!about.card && why == Refusal::already_face_up) p.because.back().subject = some_cards(true);
  return p;
}

Verdict turn_column(const Thing& column, const std::vector<Thing>& all, Context& ctx) {
  const std::uint8_t c = column.pile.index;
  if (auto why = play(ctx.game, turn_over_move(ColumnIndex{c}))) {
    About about;
    about.from = &column;
    about.card = top_of(all, ctx.game.state, column.pile);
    return refused(cannot_turn(&column, *why, about));
  }
  app::Phrase said = app::phrase(outcome::Kind::turned_over);
  Thing card;
  card.name = short_name(pile(ctx.game.state, column.pile).back().card);
  card.type = words::card;
  said.object = named(card);
  return done(std::move(said));
}

Verdict turn_over(const Process& p, const std::vector<Thing>& all, Context& ctx) {
  const ObjectDescriptor* what = p.acted_upon.empty() ? nullptr : &p.acted_upon.front();
  const bool some_card = !what || (!what->referent && what->givenness != Givenness::definite &&
                                   what->features.empty() && ctx.isa(words::card, what->type));
  if (some_card) {
    // "turn over a card": the one column whose top card lies face down, else ask which.
    std::vector<std::string> columns;
    for (const Thing& t : all) {
      if (t.type != words::column) continue;
      const Pile& pl = pile(ctx.game.state, t.pile);
      if (!pl.empty() && !pl.back().face_up) columns.push_back(t.name);
    }
    if (columns.size() == 1) return turn_column(*thing_named(all, columns.front()), all, ctx);
    if (columns.empty()) return refused(cannot_turn(nullptr, Refusal::already_face_up, {}));
    ObjectDescriptor column;
    column.type = words::column;
    column.givenness = Givenness::definite;
    column.stated.givenness = true;
    return ask_for(what ? what->pointer : p.pointer + "/acted_upon", column, columns);
  }
  // A card named while face down is turned over where it lies on top of a column.
  if (fitting(*what, all, ctx.isa).empty()) {
    for (const Thing* t : fitting(*what, all, ctx.isa, true)) {
      if (t->card && t->top && t->pile.kind == PileKind::tableau)
        return turn_column(*thing_named(all, pile_id(t->pile)), all, ctx);
    }
  }
  auto found = meant(*what, all, ctx);
  if (auto* v = std::get_if<Verdict>(&found)) return *v;
  const Thing& t = *std::get<std::vector<const Thing*>>(found).front();
  if (t.type == words::column) return turn_column(t, all, ctx);
  About about;
  about.card = t.card ? &t : nullptr;
  about.to = &t;
  return refused(cannot_turn(&t, t.card ? Refusal::already_face_up : Refusal::not_a_target, about));
}

Verdict draw(const std::vector<Thing>& all, Context& ctx) {
  const bool recycle = ctx.game.state.stock.empty();
  const std::size_t had = ctx.game.state.waste.size();
  if (auto why = play(ctx.game, draw_move())) {
    About about;
    about.from = thing_named(all, pile_id(stock_pile()));
    app::Phrase p = app::phrase(outcome::Kind::cannot_draw);
    p.because.push_back(rule(*why, about));
    return refused(std::move(p));
  }
  if (recycle) return done(app::phrase(outcome::Kind::recycled));
  app::Phrase p = app::phrase(outcome::Kind::drew);
  const Pile& waste = ctx.game.state.waste;
  for (std::size_t i = had; i < waste.size(); ++i)
    p.names.push_back(short_name(waste[i].card));
  return done(std::move(p));
}

Verdict take_back(Context& ctx) {
  if (!undo(ctx.game)) return refused(app::phrase(outcome::Kind::no_move_to_undo));
  return done(app::phrase(outcome::Kind::undid));
}

Verdict serial(const Process& p, Context& ctx) {
  app::Phrase all = app::phrase(outcome::Kind::serial);
  for (const Process& step : p.steps) {
    Verdict v = run_process(step, ctx);
    if (v.status != app::Status::done) return v;
    all.parts.push_back(std::move(v.said));
  }
  return done(std::move(all));
}

Verdict conditional_step(const Process& p, Context& ctx) {
  if (!p.condition || !p.consequence)
    return failed(with_detail(outcome::Kind::bad_ntuple, p.pointer));
  auto truth = evaluate(*p.condition, ctx);
  if (auto* v = std::get_if<Verdict>(&truth)) return *v;
  Truth& t = std::get<Truth>(truth);
  if (!t.value) return done(because_of(outcome::Kind::step_skipped, std::move(t.statement)));
  Verdict v = run_process(*p.consequence, ctx);
  if (v.status != app::Status::done) return v;
  app::Phrase since = because_of(outcome::Kind::step_since, std::move(t.statement));
  since.parts.push_back(std::move(v.said));
  return done(std::move(since));
}

}  // namespace

Verdict run_process(const Process& p, Context& ctx) {
  const std::vector<Thing> all = things(ctx.game.state);
  switch (p.kind) {
    case request::ProcessKind::caused_motion:
      if (is_action(p, {words::move, words::put, words::place})) return move_card(p, all, ctx);
      if (is_action(p, {words::turn_over})) return turn_over(p, all, ctx);
      break;
    case request::ProcessKind::motion:
      if (is_action(p, {words::draw})) return draw(all, ctx);
      if (is_action(p, {words::undo})) return take_back(ctx);
      break;
    case request::ProcessKind::serial:
      return serial(p, ctx);
    case request::ProcessKind::conditional:
      return conditional_step(p, ctx);
    case request::ProcessKind::refrain:
      return done(app::phrase(outcome::Kind::wont_do));
    case request::ProcessKind::stop:
    case request::ProcessKind::turn:
      break;
  }
  return refused(app::phrase(outcome::Kind::no_template));
}

}  // namespace construe::solitaire::detail
