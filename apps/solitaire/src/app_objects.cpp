// The game's objects as descriptors see them, and which of them a descriptor fits.
#include <algorithm>
#include <array>
#include <cctype>

#include "app_internal.hpp"

namespace construe::solitaire::detail {

namespace {

constexpr std::array<std::string_view, kRanks> kRankNames{"ace",  "two",   "three", "four", "five",
                                                          "six",  "seven", "eight", "nine", "ten",
                                                          "jack", "queen", "king"};
constexpr std::array<std::string_view, 4> kSuitNames{"clubs", "diamonds", "hearts", "spades"};

bool same_word(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

std::string_view pile_type(PileKind k) {
  switch (k) {
    case PileKind::stock:
      return words::stock;
    case PileKind::waste:
      return words::waste;
    case PileKind::foundation:
      return words::foundation;
    case PileKind::tableau:
      return words::column;
  }
  return words::column;
}

Thing card_thing(const State& s, PileRef where, std::size_t i) {
  const Pile& p = pile(s, where);
  const PlacedCard& pc = p[i];
  Thing t;
  t.name = short_name(pc.card);
  t.type = words::card;
  t.color = colour(pc.card) == Colour::red ? words::red : words::black;
  t.features.emplace(words::rank, rank_name(pc.card.rank));
  t.features.emplace(words::suit, suit_name(pc.card.suit));
  t.card = pc.card;
  t.pile = where;
  t.index = i;
  t.top = i + 1 == p.size();
  // Under the waste's top and a foundation's top a card is covered; in a column every
  // face-up card shows.
  const bool covered = !t.top && where.kind != PileKind::tableau;
  t.visible = pc.face_up && !covered;
  t.states.emplace_back(pc.face_up ? words::face_up : words::face_down);
  if (t.visible && is_free(s, pc.card)) t.states.emplace_back(words::free);
  return t;
}

Thing pile_thing(const State& s, PileRef where) {
  Thing t;
  t.name = pile_id(where);
  t.type = pile_type(where.kind);
  t.pile = where;
  if (where.kind == PileKind::foundation)
    t.features.emplace(words::suit, suit_name(kSuits[where.index]));
  if (where.kind == PileKind::tableau)
    t.features.emplace(words::position, std::to_string(where.index + 1));
  if (pile(s, where).empty()) t.states.emplace_back(words::empty);
  return t;
}

bool has_state(const Thing& t, std::string_view state) {
  return std::find(t.states.begin(), t.states.end(), state) != t.states.end();
}

bool features_fit(const ObjectDescriptor& d, const Thing& t) {
  for (const auto& [name, value] : d.features) {
    if (name == words::state) {
      if (!has_state(t, value)) return false;
      continue;
    }
    const auto it = t.features.find(name);
    if (it == t.features.end() || !same_word(it->second, value)) return false;
  }
  return true;
}

bool location_fits(const LocationDescriptor& loc, const Thing& t, const std::vector<Thing>& all,
                   const Isa& isa) {
  if (loc.landmarks.empty()) return false;
  // A landmark fits any of its candidates ("on top of a column": any column).
  for (const Thing* mark : fitting(loc.landmarks.front(), all, isa)) {
    if (related(loc.relation, t, *mark)) return true;
  }
  return false;
}

}  // namespace

bool related(Relation r, const Thing& t, const Thing& mark) {
  if (!t.card) return false;
  const bool same_pile = t.pile == mark.pile;
  if (mark.card) {  // onto, on top of a card: the one just above it
    return (r == Relation::on || r == Relation::on_top_of) && same_pile &&
           t.index == mark.index + 1;
  }
  switch (r) {
    case Relation::in:
    case Relation::on:
      return same_pile;
    case Relation::on_top_of:
      return same_pile && t.top;
    default:
      return false;
  }
}

std::string_view rank_name(Rank r) {
  return kRankNames[static_cast<std::size_t>(value(r) - 1)];
}
std::string_view suit_name(Suit s) {
  return kSuitNames[static_cast<std::size_t>(index(s))];
}

std::vector<Thing> things(const State& s) {
  std::vector<Thing> out;
  std::vector<PileRef> piles;
  for (std::uint8_t c = 0; c < kColumns; ++c)
    piles.push_back(column_pile(ColumnIndex{c}));
  for (Suit suit : kSuits)
    piles.push_back(foundation_pile(suit));
  piles.push_back(waste_pile());
  piles.push_back(stock_pile());
  for (PileRef p : piles) {
    for (std::size_t i = 0; i < pile(s, p).size(); ++i)
      out.push_back(card_thing(s, p, i));
  }
  // A card is movable when a legal move picks it up.
  for (Card c : movable_cards(s)) {
    const auto it = std::find_if(out.begin(), out.end(),
                                 [&](const Thing& t) { return t.card && *t.card == c; });
    if (it != out.end()) it->states.emplace_back(words::movable);
  }
  for (PileRef p : piles)
    out.push_back(pile_thing(s, p));
  return out;
}

const Thing* thing_named(const std::vector<Thing>& all, std::string_view name) {
  for (const Thing& t : all) {
    if (same_word(t.name, name)) return &t;
  }
  return nullptr;
}

std::vector<const Thing*> fitting(const ObjectDescriptor& d, const std::vector<Thing>& all,
                                  const Isa& isa, bool hidden) {
  std::vector<const Thing*> out;
  if (d.hearer || d.size) return out;  // nobody is spoken to, and nothing has a size
  for (const Thing& t : all) {
    if (!t.visible && !hidden) continue;
    if (!isa(t.type, d.type)) continue;
    if (d.referent && !same_word(t.name, *d.referent)) continue;
    if (d.color && !same_word(t.color, *d.color)) continue;
    if (!features_fit(d, t)) continue;
    if (d.location && !location_fits(*d.location, t, all, isa)) continue;
    out.push_back(&t);
  }
  return out;
}

Verdict refused(app::Phrase said) {
  return {app::Status::refused, std::move(said), {}, {}};
}
Verdict failed(app::Phrase said) {
  return {app::Status::error, std::move(said), {}, {}};
}
Verdict done(app::Phrase said) {
  return {app::Status::done, std::move(said), {}, {}};
}
Verdict answered(app::Phrase said, nlohmann::json answer) {
  return {app::Status::answered, std::move(said), std::move(answer), {}};
}
app::Phrase because_of(outcome::Kind k, app::Phrase reason) {
  app::Phrase p = app::phrase(k);
  p.because.push_back(std::move(reason));
  return p;
}
app::Phrase with_detail(outcome::Kind k, std::string detail) {
  app::Phrase p = app::phrase(k);
  p.detail = std::move(detail);
  return p;
}

std::variant<std::vector<const Thing*>, Verdict> meant(const ObjectDescriptor& d,
                                                       const std::vector<Thing>& all,
                                                       Context& ctx) {
  std::vector<const Thing*> fits = fitting(d, all, ctx.isa);
  if (fits.empty()) {
    // "the five of hearts" while it lies face down: it is there, but cannot be seen.
    const std::vector<const Thing*> hidden = fitting(d, all, ctx.isa, true);
    if (hidden.size() == 1 && hidden.front()->card && d.number == Number::singular) {
      app::Phrase p = app::phrase(outcome::Kind::card_hidden);
      p.subject = named(*hidden.front());
      return refused(std::move(p));
    }
    app::Phrase p = app::phrase(outcome::Kind::unknown);
    p.description = d;
    return refused(std::move(p));
  }
  if (d.number == Number::plural || d.givenness == Givenness::wh) return fits;
  if (d.givenness == Givenness::definite && fits.size() > 1) {
    std::vector<std::string> names;
    for (const Thing* t : fits)
      names.push_back(t->name);
    app::Phrase p = app::phrase(outcome::Kind::clarify);
    p.description = d;
    p.candidates = names;
    Verdict v{app::Status::clarify, std::move(p), {}, Ambiguous{d.pointer, names, d}};
    return v;
  }
  fits.erase(fits.begin() + 1, fits.end());  // the one meant, or the first an indefinite fits
  if (!d.pointer.empty()) ctx.grounded.push_back({d.pointer, fits.front()->name});
  return fits;
}

Mention named(const Thing& t) {
  return {Mention::Form::name, t.name, t.type, std::nullopt};
}

Mention mention(const ObjectDescriptor& d, const Thing& t) {
  if (d.pronoun && d.number == Number::singular)
    return {Mention::Form::pronoun, t.name, t.type, std::nullopt};
  return named(t);
}

LocationDescriptor place_of(Relation r, const Thing& landmark) {
  LocationDescriptor l;
  l.relation = r;
  ObjectDescriptor mark;
  mark.type = landmark.type;
  mark.referent = landmark.name;
  l.landmarks.push_back(std::move(mark));
  return l;
}

LocationDescriptor where_is(const Thing& card, const std::vector<Thing>& all) {
  const Thing* p = thing_named(all, pile_id(card.pile));
  Thing fallback;
  if (!p) {
    fallback.name = pile_id(card.pile);
    fallback.type = words::column;
    p = &fallback;
  }
  return place_of(card.pile.kind == PileKind::tableau ? Relation::in : Relation::on, *p);
}

}  // namespace construe::solitaire::detail
