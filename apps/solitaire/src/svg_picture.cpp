// The SVG picture of a state: the top row holds stock, waste and the four foundations above
// columns 1, 2 and 4..7; the columns fan downwards.
#include <algorithm>

#include "construe/solitaire/picture.hpp"

namespace construe::solitaire {

namespace {

constexpr int kWidth = 56, kHeight = 78, kGap = 12, kMargin = 12;
constexpr int kTableauTop = kMargin + kHeight + 24;
constexpr int kDownStep = 12, kUpStep = 22, kWasteStep = 16;
constexpr std::size_t kWasteShown = 3;

int slot_x(int slot) {
  return kMargin + slot * (kWidth + kGap);
}

std::string at(int x, int y) {
  return " transform=\"translate(" + std::to_string(x) + "," + std::to_string(y) + ")\"";
}

std::string outline(const std::string& cls, const std::string& fill) {
  return "<rect class=\"" + cls + "\" width=\"" + std::to_string(kWidth) + "\" height=\"" +
         std::to_string(kHeight) + "\" rx=\"5\" fill=\"" + fill + "\" stroke=\"#333333\"/>";
}

std::string label(const std::string& text, const std::string& fill, int x, int y) {
  return "<text x=\"" + std::to_string(x) + "\" y=\"" + std::to_string(y) +
         "\" font-family=\"sans-serif\" font-size=\"14\" fill=\"" + fill + "\">" + text + "</text>";
}

std::string card_svg(const PlacedCard& pc, int x, int y) {
  if (!pc.face_up) {
    return "<g class=\"card down\" data-card=\"##\"" + at(x, y) + ">" + outline("back", "#3465a4") +
           "</g>\n";
  }
  const std::string name = short_name(pc.card);
  const std::string ink = colour(pc.card) == Colour::red ? "#cc0000" : "#000000";
  return "<g class=\"card\" data-card=\"" + name + "\"" + at(x, y) + ">" +
         outline("face", "#ffffff") + label(name, ink, 5, 17) + "</g>\n";
}

std::string empty_slot(int x, int y, const std::string& mark) {
  return "<g class=\"slot\"" + at(x, y) + ">" + outline("empty", "#2e7d32") +
         (mark.empty() ? "" : label(mark, "#a5d6a7", 22, 45)) + "</g>\n";
}

std::string top_row(const State& s) {
  std::string out;
  if (s.stock.empty()) {
    out += empty_slot(slot_x(0), kMargin, "");
  } else {
    out += card_svg(s.stock.back(), slot_x(0), kMargin);
    out += label(std::to_string(s.stock.size()), "#ffffff", slot_x(0) + 18, kMargin + kHeight + 16);
  }
  if (s.waste.empty()) out += empty_slot(slot_x(1), kMargin, "");
  const std::size_t shown = std::min(kWasteShown, s.waste.size());
  for (std::size_t i = 0; i < shown; ++i) {
    const PlacedCard& pc = s.waste[s.waste.size() - shown + i];
    out += card_svg(pc, slot_x(1) + static_cast<int>(i) * kWasteStep, kMargin);
  }
  for (std::size_t f = 0; f < s.foundations.size(); ++f) {
    const int x = slot_x(3 + static_cast<int>(f));
    const Pile& p = s.foundations[f];
    out += p.empty() ? empty_slot(x, kMargin, std::string(1, "CDHS"[f]))
                     : card_svg(p.back(), x, kMargin);
  }
  return out;
}

int column_height(const Pile& p) {
  int h = kHeight;
  for (std::size_t i = 0; i + 1 < p.size(); ++i)
    h += p[i].face_up ? kUpStep : kDownStep;
  return h;
}

}  // namespace

std::string svg_picture(const State& s) {
  int tallest = kHeight;
  for (const Pile& p : s.tableau)
    tallest = std::max(tallest, column_height(p));
  const int width = slot_x(kColumns) - kGap + kMargin;
  const int height = kTableauTop + tallest + kMargin;
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) +
                    "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " +
                    std::to_string(width) + " " + std::to_string(height) + "\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#1b5e20\"/>\n";
  out += top_row(s);
  for (std::size_t c = 0; c < s.tableau.size(); ++c) {
    const int x = slot_x(static_cast<int>(c));
    const Pile& p = s.tableau[c];
    if (p.empty()) out += empty_slot(x, kTableauTop, "");
    int y = kTableauTop;
    for (const PlacedCard& pc : p) {
      out += card_svg(pc, x, y);
      y += pc.face_up ? kUpStep : kDownStep;
    }
  }
  return out + "</svg>\n";
}

}  // namespace construe::solitaire
