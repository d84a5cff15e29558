#include "construe/robot/scene_svg.hpp"
#include "construe/text/markup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace construe::robot {

using text::escape_markup;

namespace {

using world::Vec2;

// The room is drawn this many pixels across along its longer side (within scale limits).
constexpr double kRoomPixels = 600.0;
constexpr double kMarginLeft = 48.0, kMarginRight = 56.0, kMarginBottom = 86.0;
constexpr double kLabelFont = 12.0, kCharWidth = 7.4;  // px: DejaVu Sans' widest digits
constexpr std::size_t kLineChars = 92;                 // title and caption wrap here

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  std::string s = buf;
  if (s == "-0.0") s = "0.0";
  if (s.size() > 2 && s.substr(s.size() - 2) == ".0") s.resize(s.size() - 2);
  return s;
}

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", std::abs(v) < 5e-4 ? 0.0 : v);
  return buf;
}

// Pixel frame: x east to the right, y north up.
struct Frame {
  world::Room room;
  double scale = 48.0, left = kMarginLeft, top = 0.0;
  double px(double x) const { return left + (x - room.min_x) * scale; }
  double py(double y) const { return top + (room.max_y - y) * scale; }
  double width() const { return (room.max_x - room.min_x) * scale; }
  double height() const { return (room.max_y - room.min_y) * scale; }
};

struct Rect {
  double x0, y0, x1, y1;
  bool overlaps(const Rect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

// Darker shade of a #rrggbb colour, for outlines and tracks.
std::string darker(const std::string& hex) {
  if (hex.size() != 7 || hex[0] != '#') return "#333333";
  char out[8];
  unsigned v[3];
  for (std::size_t i = 0; i < 3; ++i) {
    v[i] = static_cast<unsigned>(std::stoul(hex.substr(1 + 2 * i, 2), nullptr, 16) * 3 / 5);
  }
  std::snprintf(out, sizeof out, "#%02x%02x%02x", v[0], v[1], v[2]);
  return out;
}

// Splits text into lines of at most kLineChars at spaces.
std::vector<std::string> wrap(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string w, line;
  while (words >> w) {
    if (!line.empty() && line.size() + 1 + w.size() > kLineChars) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + w;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

double grid_step(double scale) {
  for (double step : {1.0, 2.0, 5.0, 10.0}) {
    if (step * scale >= 28.0) return step;
  }
  return 20.0;
}

void grid(std::ostream& o, const Frame& f, const std::vector<std::string>& axes) {
  const world::Room& r = f.room;
  o << "<g class=\"grid\" stroke=\"#e3e3e3\" stroke-width=\"1\">\n";
  for (double x = std::ceil(r.min_x); x <= r.max_x; x += 1.0) {
    o << "<line x1=\"" << num(f.px(x)) << "\" y1=\"" << num(f.py(r.max_y)) << "\" x2=\""
      << num(f.px(x)) << "\" y2=\"" << num(f.py(r.min_y)) << "\"/>\n";
  }
  for (double y = std::ceil(r.min_y); y <= r.max_y; y += 1.0) {
    o << "<line x1=\"" << num(f.px(r.min_x)) << "\" y1=\"" << num(f.py(y)) << "\" x2=\""
      << num(f.px(r.max_x)) << "\" y2=\"" << num(f.py(y)) << "\"/>\n";
  }
  o << "</g>\n";
  // The origin's axes a little darker, so that coordinates can be read off.
  if (r.min_x < 0 && r.max_x > 0) {
    o << "<line stroke=\"#c4c4c4\" x1=\"" << num(f.px(0)) << "\" y1=\"" << num(f.py(r.max_y))
      << "\" x2=\"" << num(f.px(0)) << "\" y2=\"" << num(f.py(r.min_y)) << "\"/>\n";
  }
  if (r.min_y < 0 && r.max_y > 0) {
    o << "<line stroke=\"#c4c4c4\" x1=\"" << num(f.px(r.min_x)) << "\" y1=\"" << num(f.py(0))
      << "\" x2=\"" << num(f.px(r.max_x)) << "\" y2=\"" << num(f.py(0)) << "\"/>\n";
  }
  const double step = grid_step(f.scale);
  o << "<g class=\"axes\" font-size=\"10\" fill=\"#666\">\n";
  for (double x = std::ceil(r.min_x / step) * step; x <= r.max_x + 1e-9; x += step) {
    o << "<text x=\"" << num(f.px(x)) << "\" y=\"" << num(f.py(r.min_y) + 16)
      << "\" text-anchor=\"middle\">" << num(x) << "</text>\n";
  }
  for (double y = std::ceil(r.min_y / step) * step; y <= r.max_y + 1e-9; y += step) {
    o << "<text x=\"" << num(f.px(r.min_x) - 8) << "\" y=\"" << num(f.py(y) + 3.5)
      << "\" text-anchor=\"end\">" << num(y) << "</text>\n";
  }
  if (axes.size() >= 2) {
    o << "<text x=\"" << num(f.px(r.max_x)) << "\" y=\"" << num(f.py(r.min_y) + 30)
      << "\" text-anchor=\"end\">" << escape_markup(axes[0]) << "</text>\n";
    o << "<text x=\"" << num(f.px(r.min_x) - 8) << "\" y=\"" << num(f.py(r.max_y) - 8)
      << "\" text-anchor=\"start\">" << escape_markup(axes[1]) << "</text>\n";
  }
  o << "</g>\n";
  o << "<rect class=\"walls\" x=\"" << num(f.px(r.min_x)) << "\" y=\"" << num(f.py(r.max_y))
    << "\" width=\"" << num(f.width()) << "\" height=\"" << num(f.height())
    << "\" fill=\"none\" stroke=\"#3a3a3a\" stroke-width=\"4\"/>\n";
}

void compass(std::ostream& o, const Frame& f, const std::vector<std::string>& axes) {
  const double x = f.px(f.room.max_x) + 28, y = f.py(f.room.max_y) + 10;
  o << "<g class=\"compass\" font-size=\"13\" font-weight=\"bold\" fill=\"#333\">"
    << "<polygon points=\"" << num(x) << "," << num(y) << " " << num(x - 7) << "," << num(y + 22)
    << " " << num(x) << "," << num(y + 17) << " " << num(x + 7) << "," << num(y + 22) << "\"/>"
    << "<text x=\"" << num(x) << "\" y=\"" << num(y + 38) << "\" text-anchor=\"middle\">"
    << (axes.size() >= 3 ? escape_markup(axes[2]) : std::string()) << "</text></g>\n";
}

// A square footprint: the group carries the object's name and position in metres.
void object(std::ostream& o, const Frame& f, const world::ObjectInfo& obj) {
  const bool robot = obj.body == world::BodyKind::robot;
  const std::string fill = robot ? "#9a9a9a" : fill_colour(obj.color);
  const double half = obj.size * f.scale / 2;
  o << "<g class=\"object " << (robot ? "robot" : "box") << "\" data-name=\""
    << escape_markup(obj.name) << "\" data-x=\"" << metres(obj.pose.x) << "\" data-y=\""
    << metres(obj.pose.y) << "\" data-size=\"" << metres(obj.size) << "\" data-color=\""
    << escape_markup(obj.color) << "\" transform=\"translate(" << num(f.px(obj.pose.x)) << " "
    << num(f.py(obj.pose.y)) << ") rotate(" << num(-world::degrees(obj.pose.yaw)) << ")\">";
  o << "<rect x=\"" << num(-half) << "\" y=\"" << num(-half) << "\" width=\"" << num(2 * half)
    << "\" height=\"" << num(2 * half) << "\" rx=\"" << (robot ? num(half / 3) : "1")
    << "\" fill=\"" << fill << "\" stroke=\"" << darker(fill) << "\" stroke-width=\"1.5\"/>";
  if (robot) {  // the heading: a notched arrowhead, pointed enough to read at any yaw
    o << "<polygon points=\"" << num(half * 0.9) << ",0 " << num(-half * 0.6) << ","
      << num(-half * 0.6) << " " << num(-half * 0.2) << ",0 " << num(-half * 0.6) << ","
      << num(half * 0.6) << "\" fill=\"#ffffff\" stroke=\"#333\" stroke-width=\"1\"/>";
  }
  o << "</g>\n";
}

// The bounding box of a (turned) footprint, 2 px larger.
Rect footprint_rect(const Frame& f, const world::ObjectInfo& obj) {
  const double c = std::abs(std::cos(obj.pose.yaw)), s = std::abs(std::sin(obj.pose.yaw));
  const double half = obj.size * f.scale / 2 * (c + s) + 2;
  const double x = f.px(obj.pose.x), y = f.py(obj.pose.y);
  return {x - half, y - half, x + half, y + half};
}

// Puts each name where it covers no object, no track and no earlier name: inside a big
// enough box, else beside it (below, above, right, left, then the corners, then further out).
void labels(std::ostream& o, const Frame& f, const std::vector<world::ObjectInfo>& objects,
            const std::vector<Rect>& avoid) {
  std::vector<Rect> taken;  // taken[i], i < objects.size(): object i's footprint
  for (const world::ObjectInfo& obj : objects)
    taken.push_back(footprint_rect(f, obj));
  taken.insert(taken.end(), avoid.begin(), avoid.end());
  const Rect canvas{0, 0, f.left + f.width() + kMarginRight, f.top + f.height() + kMarginBottom};
  o << "<g class=\"labels\" font-size=\"" << num(kLabelFont) << "\" fill=\"#111\" stroke=\"#fff\" "
    << "stroke-width=\"3\" stroke-linejoin=\"round\" paint-order=\"stroke\">\n";
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const world::ObjectInfo& obj = objects[i];
    const double w = kCharWidth * static_cast<double>(obj.name.size()), h = 14.0;
    const double x = f.px(obj.pose.x), y = f.py(obj.pose.y), half = obj.size * f.scale / 2;
    std::vector<Vec2> centres;  // candidate centres of the label
    if (2 * half >= w + 6 && 2 * half >= h + 4) centres.push_back({x, y});
    for (double gap : {3.0, 16.0}) {
      const double dx = half + w / 2 + gap + 1, dy = half + h / 2 + gap;
      for (Vec2 d : {Vec2{0, dy}, Vec2{0, -dy}, Vec2{dx, 0}, Vec2{-dx, 0}, Vec2{dx, dy},
                     Vec2{-dx, dy}, Vec2{dx, -dy}, Vec2{-dx, -dy}}) {
        centres.push_back(Vec2{x, y} + d);
      }
    }
    Vec2 at = centres.front();
    for (const Vec2& c : centres) {
      const Rect r{c.x - w / 2, c.y - h / 2, c.x + w / 2, c.y + h / 2};
      bool free = r.x0 >= canvas.x0 && r.x1 <= canvas.x1 && r.y0 >= canvas.y0 && r.y1 <= canvas.y1;
      for (std::size_t j = 0; free && j < taken.size(); ++j) {
        if (j != i && r.overlaps(taken[j])) free = false;
      }
      if (free) {
        at = c;
        break;
      }
    }
    taken.push_back({at.x - w / 2, at.y - h / 2, at.x + w / 2, at.y + h / 2});
    o << "<text x=\"" << num(at.x) << "\" y=\"" << num(at.y + 4) << "\" text-anchor=\"middle\">"
      << escape_markup(obj.name) << "</text>\n";
  }
  o << "</g>\n";
}

void arrowhead(std::ostream& o, Vec2 tip, Vec2 dir, const std::string& colour) {
  const Vec2 perp{-dir.y, dir.x};
  const Vec2 a = tip - 11.0 * dir + 5.5 * perp, b = tip - 11.0 * dir - 5.5 * perp;
  o << "<polygon points=\"" << num(tip.x) << "," << num(tip.y) << " " << num(a.x) << "," << num(a.y)
    << " " << num(b.x) << "," << num(b.y) << "\" fill=\"" << colour << "\"/>\n";
}

// Where a moved box was when the turn began: a dashed outline under everything else.
void was_outline(std::ostream& o, const Frame& f, const Track& t, const world::ObjectInfo& obj) {
  const std::string colour = darker(fill_colour(obj.color));
  const world::Pose& s = t.poses.front();
  const double half = obj.size * f.scale / 2;
  o << "<rect class=\"was\" data-name=\"" << escape_markup(t.name) << "\" x=\"" << num(-half)
    << "\" y=\"" << num(-half) << "\" width=\"" << num(2 * half) << "\" height=\"" << num(2 * half)
    << "\" transform=\"translate(" << num(f.px(s.x)) << " " << num(f.py(s.y)) << ") rotate("
    << num(-world::degrees(s.yaw)) << ")\" fill=\"" << fill_colour(obj.color)
    << "\" fill-opacity=\"0.18\" stroke=\"" << colour
    << "\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"/>\n";
}

// A track as drawn, in pixels. A box's track runs beside it (to the left of its way, like
// a dimension line), since the robot that pushed it stands on the way itself.
struct Drawn {
  const Track* track = nullptr;
  std::string colour;
  std::vector<Vec2> pts;
  double metres = 0.0;  // how far it went
  Vec2 label;           // boxes: where the distance goes
};

// The screen normal to the left of a screen direction (world y is screen -y).
Vec2 left_of(Vec2 d) {
  return {d.y, -d.x};
}

Vec2 unit(Vec2 v) {
  const double n = world::norm(v);
  return n > 0 ? (1.0 / n) * v : Vec2{1, 0};
}

Drawn layout(const Frame& f, const Track& t, const world::ObjectInfo& obj) {
  Drawn d;
  d.track = &t;
  d.colour = t.robot ? "#222222" : darker(fill_colour(obj.color));
  for (std::size_t i = 0; i < t.poses.size(); ++i) {
    d.pts.push_back({f.px(t.poses[i].x), f.py(t.poses[i].y)});
    if (i > 0) d.metres += world::norm(t.poses[i].position() - t.poses[i - 1].position());
  }
  if (d.pts.size() < 2) return d;
  const double half = obj.size * f.scale / 2;
  if (t.robot) {  // end at the robot's back, so that the arrowhead shows
    const Vec2 last = d.pts.back(), dir = unit(last - d.pts[d.pts.size() - 2]);
    if (world::norm(last - d.pts[d.pts.size() - 2]) > half + 6)
      d.pts.back() = last - (half + 2) * dir;
    return d;
  }
  const double offset = half + 9;
  std::vector<Vec2> shifted;
  std::size_t longest = 1;
  for (std::size_t i = 0; i < d.pts.size(); ++i) {
    Vec2 n{0, 0};
    if (i > 0) n = n + left_of(unit(d.pts[i] - d.pts[i - 1]));
    if (i + 1 < d.pts.size()) n = n + left_of(unit(d.pts[i + 1] - d.pts[i]));
    shifted.push_back(d.pts[i] + offset * unit(n));
    if (i > 0 &&
        world::norm(d.pts[i] - d.pts[i - 1]) > world::norm(d.pts[longest] - d.pts[longest - 1])) {
      longest = i;
    }
  }
  d.pts = shifted;
  const Vec2 a = d.pts[longest - 1], b = d.pts[longest];
  d.label = 0.5 * (a + b) + 11.0 * left_of(unit(b - a));
  return d;
}

void draw(std::ostream& o, const Drawn& d) {
  if (d.pts.size() < 2) return;
  const Track& t = *d.track;
  const Vec2 dir = unit(d.pts.back() - d.pts[d.pts.size() - 2]);
  std::vector<Vec2> pts = d.pts;
  if (!t.robot) pts.back() = pts.back() - 6.0 * dir;  // the arrowhead's tip is the end
  o << "<polyline class=\"" << (t.robot ? "path" : "track") << "\" data-name=\""
    << escape_markup(t.name) << "\" fill=\"none\" stroke=\"" << d.colour << "\" stroke-width=\""
    << (t.robot ? "2" : "3") << "\"" << (t.robot ? " stroke-dasharray=\"7 4\"" : "")
    << " stroke-linejoin=\"round\" points=\"";
  for (std::size_t i = 0; i < pts.size(); ++i) {
    o << (i ? " " : "") << num(pts[i].x) << "," << num(pts[i].y);
  }
  o << "\"/>\n";
  if (t.robot) {
    o << "<circle cx=\"" << num(pts.front().x) << "\" cy=\"" << num(pts.front().y)
      << "\" r=\"3.5\" fill=\"#fff\" stroke=\"" << d.colour << "\" stroke-width=\"1.5\"/>\n";
  } else {
    char m[32];
    std::snprintf(m, sizeof m, "%.1f m", d.metres);
    o << "<text class=\"distance\" x=\"" << num(d.label.x) << "\" y=\"" << num(d.label.y + 4)
      << "\" text-anchor=\"middle\" font-size=\"11\" font-weight=\"bold\" fill=\"" << d.colour
      << "\" stroke=\"#fff\" stroke-width=\"3\" paint-order=\"stroke\">" << m << "</text>\n";
  }
  arrowhead(o, d.pts.back(), dir, d.colour);
}

// What a label must not cover: a track's line (sampled) and a box's distance.
void obstacles(const Drawn& d, std::vector<Rect>& out) {
  for (std::size_t i = 1; i < d.pts.size(); ++i) {
    const Vec2 a = d.pts[i - 1], b = d.pts[i];
    const int steps = static_cast<int>(world::norm(b - a) / 6.0) + 1;
    for (int k = 0; k <= steps; ++k) {
      const Vec2 p = a + (static_cast<double>(k) / steps) * (b - a);
      out.push_back({p.x - 2, p.y - 2, p.x + 2, p.y + 2});
    }
  }
  if (!d.track->robot)
    out.push_back({d.label.x - 18, d.label.y - 7, d.label.x + 18, d.label.y + 7});
  // A name next to the start of a path would seem to name the start.
  if (d.track->robot && !d.pts.empty()) {
    const Vec2 s = d.pts.front();
    out.push_back({s.x - 10, s.y - 10, s.x + 10, s.y + 10});
  }
}

void legend(std::ostream& o, const Frame& f, const std::vector<std::string>& words) {
  if (words.size() < 4) return;
  const double y = f.py(f.room.min_y) + 50, x = f.left;
  o << "<g class=\"legend\" font-size=\"11\" fill=\"#333\">\n"
    << "<circle cx=\"" << num(x + 3) << "\" cy=\"" << num(y) << "\" r=\"3.5\" fill=\"#fff\" "
    << "stroke=\"#222\" stroke-width=\"1.5\"/><line x1=\"" << num(x + 7) << "\" y1=\"" << num(y)
    << "\" x2=\"" << num(x + 36) << "\" y2=\"" << num(y) << "\" stroke=\"#222\" stroke-width=\"2\" "
    << "stroke-dasharray=\"7 4\"/>";
  arrowhead(o, {x + 44, y}, {1, 0}, "#222222");
  o << "<text x=\"" << num(x + 52) << "\" y=\"" << num(y + 4) << "\">" << escape_markup(words[0])
    << "</text>\n";
  const double x2 = x + 170;
  o << "<rect x=\"" << num(x2) << "\" y=\"" << num(y - 7) << "\" width=\"14\" height=\"14\" "
    << "fill=\"#3a72c4\" fill-opacity=\"0.18\" stroke=\"#234477\" stroke-dasharray=\"4 2\"/>"
    << "<line x1=\"" << num(x2 + 20) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x2 + 42)
    << "\" y2=\"" << num(y) << "\" stroke=\"#234477\" stroke-width=\"3\"/>";
  arrowhead(o, {x2 + 50, y}, {1, 0}, "#234477");
  o << "<text x=\"" << num(x2 + 56) << "\" y=\"" << num(y + 4) << "\" font-weight=\"bold\" "
    << "fill=\"#234477\">1.0 m</text><text x=\"" << num(x2 + 94) << "\" y=\"" << num(y + 4) << "\">"
    << escape_markup(words[1]) << "</text>\n";
  const double y2 = y + 22;
  o << "<rect x=\"" << num(x) << "\" y=\"" << num(y2 - 8) << "\" width=\"16\" height=\"16\" "
    << "rx=\"5\" fill=\"#9a9a9a\" stroke=\"#5c5c5c\"/><polygon points=\"" << num(x + 15) << ","
    << num(y2) << " " << num(x + 3) << "," << num(y2 - 5) << " " << num(x + 6) << "," << num(y2)
    << " " << num(x + 3) << "," << num(y2 + 5) << "\" fill=\"#fff\" stroke=\"#333\"/><text x=\""
    << num(x + 22) << "\" y=\"" << num(y2 + 4) << "\">" << escape_markup(words[2]) << "</text>\n"
    << "<text x=\"" << num(x + 240) << "\" y=\"" << num(y2 + 4) << "\" fill=\"#666\">"
    << escape_markup(words[3]) << "</text>\n</g>\n";
}

}  // namespace

std::string fill_colour(std::string_view word) {
  static const std::pair<std::string_view, std::string_view> kColours[] = {
      {"red", "#d8453b"},    {"blue", "#3a72c4"},   {"green", "#3f9e4c"}, {"yellow", "#e9c232"},
      {"orange", "#ee8a2a"}, {"purple", "#8e5cc2"}, {"pink", "#e88fb8"},  {"brown", "#92613a"},
      {"black", "#2b2b2b"},  {"white", "#f6f6f6"},  {"grey", "#9a9a9a"},  {"gray", "#9a9a9a"}};
  for (const auto& [name, hex] : kColours) {
    if (name == word) return std::string(hex);
  }
  return "#c0b8a8";
}

std::string scene_svg(const world::Room& room, const std::vector<world::ObjectInfo>& objects,
                      const std::vector<Track>& tracks, const SceneText& text) {
  Frame f;
  f.room = room;
  const double extent = std::max(room.max_x - room.min_x, room.max_y - room.min_y);
  f.scale = std::clamp(kRoomPixels / extent, 10.0, 80.0);
  const std::vector<std::string> title = wrap(text.title), caption = wrap(text.caption);
  f.top = 20.0 + 19.0 * static_cast<double>(title.size() + caption.size()) + 18.0;
  const double width = f.left + f.width() + kMarginRight;
  const double height = f.top + f.height() + kMarginBottom;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
    << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
    << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  double y = 24.0;
  for (const std::string& line : title) {
    o << "<text class=\"title\" x=\"" << num(f.left) << "\" y=\"" << num(y)
      << "\" font-size=\"15\" font-weight=\"bold\" fill=\"#111\">" << escape_markup(line)
      << "</text>\n";
    y += 19.0;
  }
  for (const std::string& line : caption) {
    o << "<text class=\"caption\" x=\"" << num(f.left) << "\" y=\"" << num(y)
      << "\" font-size=\"13\" fill=\"#2a5d2a\">" << escape_markup(line) << "</text>\n";
    y += 19.0;
  }
  grid(o, f, text.axes);
  compass(o, f, text.axes);
  auto info = [&](const std::string& name) -> const world::ObjectInfo* {
    for (const world::ObjectInfo& obj : objects) {
      if (obj.name == name) return &obj;
    }
    return nullptr;
  };
  for (const Track& t : tracks) {
    const world::ObjectInfo* obj = info(t.name);
    if (obj && !t.robot && !t.poses.empty()) was_outline(o, f, t, *obj);
  }
  for (const world::ObjectInfo& obj : objects)
    object(o, f, obj);
  std::vector<Rect> avoid;
  for (const Track& t : tracks) {
    const world::ObjectInfo* obj = info(t.name);
    if (!obj || t.poses.size() < 2) continue;
    const Drawn d = layout(f, t, *obj);
    draw(o, d);
    obstacles(d, avoid);  // a label may cover the faint outline of where a box was
  }
  labels(o, f, objects, avoid);
  legend(o, f, text.legend);
  o << "</svg>\n";
  return o.str();
}

}  // namespace construe::robot
