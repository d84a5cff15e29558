// Rendering phrases with a reply file's entries (docs/replies.md, "How a reply is made").
#include <algorithm>
#include <cstdio>

#include "construe/reply/reply.hpp"

namespace construe::reply {

namespace {

using solver::Givenness;
using solver::LocationDescriptor;
using solver::Mention;
using solver::Number;
using solver::ObjectDescriptor;
using solver::Phrase;
using Features = std::vector<std::string>;

constexpr std::size_t class_of(std::string_view name) {
  for (std::size_t i = 0; i < outcome::kEntryClasses.size(); ++i) {
    if (outcome::kEntryClasses[i] == name) return i;
  }
  return outcome::kEntryClasses.size();
}

// Rendered text, and whether it begins with an object's name (which keeps its case).
struct Text {
  std::string s;
  bool name_first = false;
};

bool holds(const Variant& v, const Features& features) {
  return std::all_of(v.features.begin(), v.features.end(), [&](const std::string& f) {
    return std::find(features.begin(), features.end(), f) != features.end();
  });
}

const Variant* pick(const Choices& choices, const Features& features) {
  const Variant* best = nullptr;
  for (const Variant& v : choices) {
    if (holds(v, features) && (!best || v.features.size() > best->features.size())) best = &v;
  }
  return best;
}

class Renderer {
 public:
  explicit Renderer(const Replies& r) : r_(r) {}

  std::string sentence(const Phrase& p) const {
    Text t = phrase(p, false);
    return finish(std::move(t));
  }

  std::string describe(const ObjectDescriptor& d) const {
    if (d.referent) return named(*d.referent).s;
    const bool plural = d.number == Number::plural;
    const Features agree = agreement(head_key(d), plural);
    std::string out;
    const auto add = [&](const std::string& w) {
      if (w.empty()) return;
      out += (out.empty() ? "" : " ") + w;
    };
    for (const std::string& part : order()) {
      const std::string said = chosen(d, part);
      if (said == "size" && d.size) add(word("adjective", size_key(d), agree));
      if (said == "color" && d.color) add(word("adjective", *d.color, agree));
      if (said == "noun") add(noun(d.type, plural));
      if (said == "location" && d.location) add(relation(*d.location, false));
      if (const auto f = d.features.find(said); f != d.features.end())
        add(word("feature", feature_key(f->first, f->second), agree, f->second));
    }
    return out;
  }

 private:
  // ---- descriptions -----------------------------------------------------------------------
  const std::vector<std::string>& order() const {
    static const std::vector<std::string> kDefaultOrder{"size", "color", "noun", "location"};
    return r_.order.empty() ? kDefaultOrder : r_.order;
  }

  static std::string feature_key(std::string_view name, std::string_view value) {
    return std::string(name) + ":" + std::string(value);
  }

  // Whether the descriptor has what a part of the order says: its noun always, a
  // qualifier or a feature when it states one.
  static bool has_part(const ObjectDescriptor& d, std::string_view part) {
    if (part == "noun") return true;
    if (part == "size") return d.size.has_value();
    if (part == "color") return d.color.has_value();
    if (part == "location") return d.location != nullptr;
    return d.features.count(std::string(part)) > 0;
  }

  // The alternative of an order part ("rank|noun") the descriptor is said with: the first
  // it has; "" when it has none.
  static std::string chosen(const ObjectDescriptor& d, std::string_view part) {
    while (true) {
      const std::size_t bar = part.find('|');
      const std::string_view alt = part.substr(0, bar);
      if (has_part(d, alt)) return std::string(alt);
      if (bar == std::string_view::npos) return "";
      part.remove_prefix(bar + 1);
    }
  }

  // What the description's words agree with: the word in the noun's place, which is the
  // type's noun, or a feature's word that stands for it ("the five": `rank:five`).
  std::string head_key(const ObjectDescriptor& d) const {
    for (const std::string& part : order()) {
      if (part.find("noun") == std::string::npos) continue;
      const std::string said = chosen(d, part);
      if (const auto f = d.features.find(said); f != d.features.end())
        return feature_key(f->first, f->second);
      break;
    }
    return d.type;
  }

  // An object by its name: the file's `name` entry ("the five of hearts"), else the name,
  // which keeps its case at the start of a sentence.
  Text named(const std::string& name) const {
    const auto& table = r_.words[class_of("name")];
    if (auto it = table.find(name); it != table.end()) {
      if (const Variant* v = pick(it->second, {})) return {v->text, false};
    }
    return {name, true};
  }

  // ---- words ----------------------------------------------------------------------------
  std::string word(std::string_view cls, std::string_view key, const Features& f,
                   std::optional<std::string> fallback = std::nullopt) const {
    const auto& table = r_.words[class_of(cls)];
    if (auto it = table.find(key); it != table.end()) {
      if (const Variant* v = pick(it->second, f)) return v->text;
    }
    return fallback ? *fallback : std::string(key);
  }
  std::string setting(std::string_view name) const { return word("setting", name, {}, ""); }

  Features agreement(std::string_view type, bool plural) const {
    Features f;
    if (auto g = r_.genders.find(type); g != r_.genders.end()) f.push_back(g->second);
    if (plural) f.emplace_back("plural");
    return f;
  }

  std::string noun(const std::string& type, bool plural) const {
    const auto& nouns = r_.words[class_of("noun")];
    if (nouns.count(type)) return word("noun", type, plural ? Features{"plural"} : Features{});
    return plural ? type + setting("plural_suffix") : type;
  }

  static std::string size_key(const ObjectDescriptor& d) {
    const bool big = *d.size == solver::SizeWord::big;
    switch (d.degree) {
      case solver::Degree::superlative:
        return big ? "biggest" : "smallest";
      case solver::Degree::comparative:
        return big ? "bigger" : "smaller";
      case solver::Degree::positive:
        break;
    }
    return big ? "big" : "small";
  }

  static std::string fill(std::string pattern, std::string_view name, const std::string& value) {
    const std::string ref = "{" + std::string(name) + "}";
    for (std::size_t at = pattern.find(ref); at != std::string::npos;
         at = pattern.find(ref, at + value.size()))
      pattern.replace(at, ref.size(), value);
    return pattern;
  }

  std::string number(double v) const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    std::string s = buf;
    if (s == "-0.0") s = "0.0";
    const std::string decimal = setting("decimal");
    if (const std::size_t dot = s.find('.'); dot != std::string::npos) s.replace(dot, 1, decimal);
    return s;
  }
  std::string metres(double m) const { return fill(setting("metres"), "n", number(m)); }
  std::string point(world::Vec2 p) const {
    return fill(fill(setting("point"), "x", number(p.x)), "y", number(p.y));
  }

  std::string list(std::string_view name, const std::vector<std::string>& items) const {
    const std::string sep = word("list", name, {}, ", ");
    const std::string last = word("list", name, {"last"}, sep);
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (i > 0) out += i + 1 == items.size() ? last : sep;
      out += items[i];
    }
    return out;
  }

  // ---- noun phrases -------------------------------------------------------------------
  // With the article its givenness asks for; a landmark without one is definite.
  std::string noun_phrase(const ObjectDescriptor& d, bool landmark) const {
    if (d.referent) return named(*d.referent).s;
    const std::string words = describe(d);
    const char* article = d.givenness == Givenness::indefinite             ? "indefinite"
                          : d.givenness == Givenness::definite || landmark ? "definite"
                                                                           : nullptr;
    if (!article) return words;
    Features f = agreement(head_key(d), d.number == Number::plural);
    if (!words.empty() && std::string_view("aeiouAEIOU").find(words[0]) != std::string_view::npos)
      f.emplace_back("vowel");
    const std::string a = word("article", article, f, "");
    return a.empty() ? words : a + " " + words;
  }

  std::string relation(const LocationDescriptor& l, bool goal) const {
    const std::string key(solver::to_string(l.relation));
    std::string out = word("relation", key, {});
    if (goal) out = word("goal", key, {}, out);
    if (l.relation == solver::Relation::location && l.point)
      return out + " " + point(*solver::point_of(l));
    std::vector<std::string> marks;
    for (const ObjectDescriptor& m : l.landmarks)
      marks.push_back(noun_phrase(m, true));
    if (!marks.empty()) out += " " + list("and", marks);
    return out;
  }

  // A named object agrees by its own gender when the file gives one ("gender AS =
  // masculine": el as, though a card is feminine), else by its type's.
  Features named_agreement(const Mention& m) const {
    if (auto g = r_.genders.find(m.name); g != r_.genders.end()) return {g->second};
    return agreement(m.type, false);
  }

  Text mention(const Mention& m, std::string_view slot) const {
    switch (m.form) {
      case Mention::Form::name:
        return named(m.name);
      case Mention::Form::pronoun:
        return {word("pronoun", slot, named_agreement(m),
                     word("pronoun", "subject", named_agreement(m), ""))};
      case Mention::Form::description:
        return {noun_phrase(*m.descriptor, true)};
    }
    return named(m.name);
  }

  // ---- phrases ------------------------------------------------------------------------
  // The referent a phrase's agreement follows: its object, else its subject, else what
  // it describes.
  Features referent_features(const Phrase& p) const {
    const Mention* m = p.object ? &*p.object : p.subject ? &*p.subject : nullptr;
    if (m && m->descriptor && m->form == Mention::Form::description)
      return agreement(head_key(*m->descriptor), m->descriptor->number == Number::plural);
    if (m) return named_agreement(*m);
    if (p.description)
      return agreement(head_key(*p.description), p.description->number == Number::plural);
    return {};
  }

  Features features(const Phrase& p, bool other) const {
    Features f = referent_features(p);
    if (other) f.emplace_back("other");
    const Mention* m = p.object ? &*p.object : p.subject ? &*p.subject : nullptr;
    if (m && m->form == Mention::Form::pronoun) f.emplace_back("pronoun");
    return f;
  }

  Text nested(const std::vector<Phrase>& parts, const std::string& form, bool other) const {
    std::vector<std::string> texts;
    bool name_first = false;
    for (const Phrase& part : parts) {
      Text t = phrase(part, other);
      if (texts.empty()) name_first = t.name_first;
      texts.push_back(std::move(t.s));
    }
    return {list(form == "then" ? "then" : "and", texts), name_first};
  }

  Text names(const std::vector<std::string>& items, std::string_view list_name,
             const std::string& form) const {
    // Quoted items are words as said; the others are names, said as the file names them.
    std::vector<std::string> out;
    bool name_first = form != "quoted" && !items.empty();
    for (const std::string& w : items) {
      if (form == "quoted") {
        out.push_back(fill(setting("quote"), "w", w));
        continue;
      }
      Text t = named(w);
      if (out.empty()) name_first = t.name_first;
      out.push_back(std::move(t.s));
    }
    return {list(list_name, out), name_first};
  }

  Text slot(const Phrase& p, const outcome::WordingPiece& piece, bool other) const {
    using outcome::Slot;
    const Slot s = *outcome::slot_named(piece.text);
    switch (s) {
      case Slot::subject:
        return p.subject ? mention(*p.subject, piece.text) : Text{};
      case Slot::object:
        return p.object ? mention(*p.object, piece.text) : Text{};
      case Slot::other:
        return p.other ? mention(*p.other, piece.text) : Text{};
      case Slot::description:
      case Slot::actual_kind: {
        const auto& d = s == Slot::description ? p.description : p.actual_kind;
        if (!d) return {};
        return {piece.form == "bare" ? describe(*d) : noun_phrase(*d, false)};
      }
      case Slot::place:
        return p.place ? Text{relation(*p.place, piece.form == "goal")} : Text{};
      case Slot::heading:
      case Slot::side: {
        const auto& h = s == Slot::heading ? p.heading : p.side;
        return h ? Text{word("heading", solver::to_string(*h), {})} : Text{};
      }
      case Slot::distance:
        return p.distance ? Text{metres(*p.distance)} : Text{};
      case Slot::size:
        return p.size ? Text{metres(*p.size)} : Text{};
      case Slot::other_size:
        return p.other_size ? Text{metres(*p.other_size)} : Text{};
      case Slot::position:
        return p.position ? Text{point(*p.position)} : Text{};
      case Slot::names:
        return names(p.names, "and", piece.form);
      case Slot::candidates:
        return names(p.candidates, "or", piece.form);
      case Slot::count:
        return {p.count ? std::to_string(*p.count) : ""};
      case Slot::value:
      case Slot::actual:
        return {word("adjective", s == Slot::value ? p.value : p.actual, referent_features(p))};
      case Slot::detail:
        return {p.detail};
      case Slot::parts:
        return nested(p.parts, piece.form, other);
      case Slot::because:
        return nested(p.because, piece.form, other);
    }
    return {};
  }

  Text phrase(const Phrase& p, bool other) const {
    const Variant* v = pick(r_.wordings[static_cast<std::size_t>(p.kind)], features(p, other));
    if (!v) return {std::string(outcome::info(p.kind).name)};
    const bool inner_other = other || p.kind == outcome::Kind::robot_acted;
    Text out;
    for (const outcome::WordingPiece& piece : v->pieces) {
      if (!piece.slot) {
        out.s += piece.text;
        continue;
      }
      Text t = slot(p, piece, inner_other);
      if (out.s.empty()) out.name_first = t.name_first;
      out.s += t.s;
    }
    return out;
  }

  // Spaces an empty slot left, the file's contractions ("de el" -> "del"), and a capital
  // letter unless the sentence starts with a name.
  std::string finish(Text t) const {
    std::string s;
    for (char c : t.s) {
      if (c == ' ' && (s.empty() || s.back() == ' ' || s.back() == '(')) continue;
      if (std::string_view(",.?!)").find(c) != std::string_view::npos && !s.empty() &&
          s.back() == ' ')
        s.pop_back();
      s += c;
    }
    while (!s.empty() && s.back() == ' ')
      s.pop_back();
    s = " " + s + " ";
    for (const auto& [from, choices] : r_.words[class_of("contraction")]) {
      const std::string a = " " + from + " ", b = " " + choices.front().text + " ";
      for (std::size_t at = s.find(a); at != std::string::npos; at = s.find(a, at + 1))
        s.replace(at, a.size(), b);
    }
    s = s.substr(1, s.size() - 2);
    if (!t.name_first && !s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = char(s[0] - 'a' + 'A');
    return s;
  }

  const Replies& r_;
};

}  // namespace

std::string render(const Replies& replies, const std::vector<Phrase>& said) {
  const Renderer r(replies);
  std::string out;
  for (const Phrase& p : said) {
    const std::string s = r.sentence(p);
    if (s.empty()) continue;
    out += (out.empty() ? "" : " ") + s;
  }
  return out;
}

std::string word(const Replies& replies, std::string_view entry_class, std::string_view key) {
  const std::size_t c = class_of(entry_class);
  if (c >= replies.words.size()) return "";
  const auto it = replies.words[c].find(key);
  if (it == replies.words[c].end()) return "";
  const Variant* v = pick(it->second, {});
  return v ? v->text : "";
}

std::string describe(const Replies& replies, const ObjectDescriptor& d) {
  return Renderer(replies).describe(d);
}

}  // namespace construe::reply
