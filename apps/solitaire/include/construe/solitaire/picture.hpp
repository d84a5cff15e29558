// Pictures of a Klondike state: ASCII text for a terminal and SVG for an HTML page. Cards
// are their short names ("10H"); face-down cards are "##". Neither holds a word of any
// language, so both serve every reply language.
#pragma once

#include <string>

#include "construe/solitaire/klondike.hpp"

namespace construe::solitaire {

// Line 1: the stock ("##" and its size, or "--" empty), the waste's top three cards (top
// rightmost, "--" empty) and each foundation's top card after its suit letter ("H:5H",
// "H:--"). Line 2 numbers the columns 1..7; below, row by row, each column's cards, bottom
// first. Every line ends with a newline and carries no trailing spaces.
std::string text_picture(const State& s);

// A standalone SVG document: stock, waste and foundations on top, the columns below, each
// card a <g class="card" data-card="5H"> (face-down cards data-card="##").
std::string svg_picture(const State& s);

}  // namespace construe::solitaire
