#include "words.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace construe::solver {

namespace {

const char* relation_words(Relation r) {
  switch (r) {
    case Relation::at:
    case Relation::location:
      return "at";
    case Relation::near:
      return "near";
    case Relation::next_to:
      return "next to";
    case Relation::behind:
      return "behind";
    case Relation::in_front_of:
      return "in front of";
    case Relation::left_of:
      return "to the left of";
    case Relation::right_of:
      return "to the right of";
    case Relation::between:
      return "between";
    case Relation::north_side:
      return "on the north side of";
    case Relation::south_side:
      return "on the south side of";
    case Relation::east_side:
      return "on the east side of";
    case Relation::west_side:
      return "on the west side of";
    case Relation::north_of:
      return "north of";
    case Relation::south_of:
      return "south of";
    case Relation::east_of:
      return "east of";
    case Relation::west_of:
      return "west of";
  }
  return "";
}

}  // namespace

std::string noun_phrase(const ObjectDescriptor& d) {
  if (d.referent) return *d.referent;
  const std::string words = describe(d);
  if (d.givenness == Givenness::indefinite) {
    const bool vowel = !words.empty() && std::string("aeiou").find(words[0]) != std::string::npos;
    return (vowel ? "an " : "a ") + words;
  }
  return "the " + words;
}

std::string goal_phrase(const LocationDescriptor& l) {
  switch (l.relation) {
    case Relation::at:  // "at the box" -> "to the box"
    case Relation::location:
    case Relation::north_side:  // "on the north side" -> "to the north side"
    case Relation::south_side:
    case Relation::east_side:
    case Relation::west_side:
      return "to" + describe(l).substr(2);
    default:
      return describe(l);
  }
}

std::string describe(const LocationDescriptor& l) {
  std::string out = relation_words(l.relation);
  if (l.relation == Relation::location && l.point) return out + " " + format_point(*l.point);
  for (std::size_t i = 0; i < l.landmarks.size(); ++i) {
    out += (i == 0 ? " " : " and ") + noun_phrase(l.landmarks[i]);
  }
  return out;
}

std::string describe(const ObjectDescriptor& d) {
  if (d.referent) return *d.referent;
  std::string out;
  if (d.size) {
    const bool big = *d.size == SizeWord::big;
    if (d.degree == Degree::superlative) {
      out = big ? "biggest " : "smallest ";
    } else if (d.degree == Degree::comparative) {
      out = big ? "bigger " : "smaller ";
    } else {
      out = big ? "big " : "small ";
    }
  }
  if (d.color) out += *d.color + " ";
  out += d.number == Number::plural ? plural_noun(d.type) : d.type;
  if (d.location) out += " " + describe(*d.location);
  return out;
}

std::string mention(const ObjectDescriptor& d, const world::ObjectInfo& o) {
  if (d.pronoun && d.number == Number::singular) return "it";  // "them": each by name
  if (d.referent || d.givenness == Givenness::indefinite || d.number == Number::plural ||
      d.givenness == Givenness::wh) {
    return o.name;
  }
  ObjectDescriptor singular = d;
  singular.number = Number::singular;
  return "the " + describe(singular);
}

std::string format_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  std::string s = buf;
  if (s == "-0.0") s = "0.0";
  return s;
}

std::string format_point(world::Vec2 p) {
  return "(" + format_number(p.x) + ", " + format_number(p.y) + ")";
}

std::string format_metres(double m) {
  return format_number(m) + " m";
}

std::string join_words(const std::vector<std::string>& words, const std::string& last) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += i + 1 == words.size() ? " " + last + " " : ", ";
    out += words[i];
  }
  return out;
}

std::string capitalize(std::string s) {
  const bool article = s.rfind("the ", 0) == 0 || s.rfind("a ", 0) == 0 || s.rfind("an ", 0) == 0 ||
                       s.rfind("it ", 0) == 0 || s == "it";
  if (article) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

std::string plural_noun(const std::string& noun) {
  if (noun.empty()) return noun;
  const auto ends = [&](const std::string& tail) {
    return noun.size() >= tail.size() &&
           noun.compare(noun.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (ends("s") || ends("x") || ends("z") || ends("sh") || ends("ch")) return noun + "es";
  if (ends("y") && noun.size() > 1 &&
      std::string("aeiou").find(noun[noun.size() - 2]) == std::string::npos)
    return noun.substr(0, noun.size() - 1) + "ies";
  return noun + "s";
}

}  // namespace construe::solver
