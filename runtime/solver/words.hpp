// The words of replies: descriptors back into English noun phrases, numbers, lists.
#pragma once

#include <string>
#include <vector>

#include "construe/world/world.hpp"
#include "ntuple.hpp"

namespace construe::solver {

// The descriptor's words without an article: "small red box near the green box";
// a referent is its name: "box3".
std::string describe(const ObjectDescriptor& d);
// How a reply refers to an object the descriptor picked out: "the small red box" for a
// definite description, "it" for a pronoun, the name otherwise ("box3").
std::string mention(const ObjectDescriptor& d, const world::ObjectInfo& o);
// The phrase of a location: "near the green box", "at (1.0, 2.0)".
std::string describe(const LocationDescriptor& l);

// A descriptor inside a sentence: "the green box", "a red box", "box3".
std::string noun_phrase(const ObjectDescriptor& d);
// A goal after a verb of motion: "to the green box", "to the north side of box1",
// "behind box1", "to (1.0, 2.0)".
std::string goal_phrase(const LocationDescriptor& l);

// "(-3.0, 3.0)" (one decimal, never "-0.0").
std::string format_point(world::Vec2 p);
// "1.0 m"
std::string format_metres(double m);
// One decimal, never "-0.0".
std::string format_number(double v);
// "box1", "box1 and box2", "box1, box2 and box3".
std::string join_words(const std::vector<std::string>& words, const std::string& last = "and");
// Starts a sentence with a phrase: "the green box" -> "The green box"; names stay as
// they are ("box3").
std::string capitalize(std::string s);
// "box" -> "boxes", "entity" -> "entities".
std::string plural_noun(const std::string& noun);

}  // namespace construe::solver
