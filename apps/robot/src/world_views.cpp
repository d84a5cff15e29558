#include "construe/robot/world_views.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "construe/dialog/explain.hpp"
#include "construe/solver/ntuple.hpp"

namespace construe::robot {

using dialog::chat_text;
using dialog::TextFields;

namespace {

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits,
                std::abs(v) < 0.5 * std::pow(10, -digits) ? 0.0 : v);
  return buf;
}

std::string pad(std::string s, std::size_t width) {
  // Column widths count characters, not bytes (names may hold accented letters).
  std::size_t chars = 0;
  for (unsigned char c : s)
    chars += (c & 0xC0) != 0x80;
  if (chars < width) s.append(width - chars, ' ');
  return s;
}

// "red box", "caja roja": a world object's type and colour in the reply file's words.
std::string object_words(const reply::Replies& replies, const world::ObjectInfo& obj) {
  solver::ObjectDescriptor d{};
  d.type = obj.type;
  if (!obj.color.empty()) d.color = obj.color;
  return reply::describe(replies, d);
}

// A number with one decimal, a point and a length as the reply file's settings write them.
std::string number_text(const reply::Replies& replies, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  std::string text = buf;
  const std::string decimal = reply::word(replies, "setting", "decimal");
  if (const std::size_t dot = text.find('.'); dot != std::string::npos && !decimal.empty())
    text.replace(dot, 1, decimal);
  return text;
}
std::string setting_text(const reply::Replies& replies, std::string_view setting,
                         std::string_view plain, const TextFields& fields) {
  std::string text = reply::word(replies, "setting", setting);
  if (text.empty()) text = plain;
  for (const auto& [name, value] : fields) {
    const std::string slot = "{" + std::string(name) + "}";
    if (const std::size_t at = text.find(slot); at != std::string::npos)
      text.replace(at, slot.size(), value);
  }
  return text;
}
std::string pos_text(const reply::Replies& replies, double x, double y) {
  return setting_text(replies, "point", "({x}, {y})",
                      {{"x", number_text(replies, x)}, {"y", number_text(replies, y)}});
}

}  // namespace

std::string heading_text(double yaw, const reply::Replies& replies) {
  double deg = std::fmod(world::degrees(yaw), 360.0);
  if (deg < 0) deg += 360.0;
  const int point = static_cast<int>(std::lround(deg / 45.0)) % 8;
  const std::string name = reply::word(replies, "heading", std::to_string(point * 45));
  return fixed(deg, 0) + "°" + (name.empty() ? "" : " (" + name + ")");
}

std::vector<std::string> scene_legend(const reply::Replies& replies) {
  return {chat_text(replies, "legend_path"), chat_text(replies, "legend_pushed"),
          chat_text(replies, "legend_robot"), chat_text(replies, "legend_grid")};
}

std::vector<std::string> scene_axes(const reply::Replies& replies) {
  return {chat_text(replies, "axis_x"), chat_text(replies, "axis_y"),
          chat_text(replies, "compass_north")};
}

std::string world_table(const std::vector<world::ObjectInfo>& objects,
                        const reply::Replies& replies) {
  constexpr std::size_t kWidths[] = {10, 8, 8, 7, 8, 8};
  std::istringstream names(chat_text(replies, "columns"));
  std::string headings, heading;
  for (std::size_t i = 0; names >> heading; ++i)
    headings += i < std::size(kWidths) ? pad(heading, kWidths[i]) : heading + " ";
  while (!headings.empty() && headings.back() == ' ')
    headings.pop_back();
  std::ostringstream o;
  o << headings << '\n';
  for (const world::ObjectInfo& obj : objects) {
    // The world file's type and colour names, in the reply file's words where it has them.
    std::string type = reply::word(replies, "noun", obj.type);
    std::string colour = obj.color.empty() ? "-" : reply::word(replies, "adjective", obj.color);
    if (type.empty()) type = obj.type;
    if (colour.empty()) colour = obj.color;
    o << pad(obj.name, 10) << pad(type, 8) << pad(colour, 8) << pad(fixed(obj.size, 2), 7)
      << pad(fixed(obj.pose.x, 2), 8) << pad(fixed(obj.pose.y, 2), 8)
      << heading_text(obj.pose.yaw, replies) << '\n';
  }
  return o.str();
}

std::vector<std::string> banner_lines(const std::vector<world::ObjectInfo>& objects,
                                      const reply::Replies& words) {
  std::vector<std::string> lines;
  for (const world::ObjectInfo& obj : objects) {
    TextFields fields{{"name", obj.name}, {"position", pos_text(words, obj.pose.x, obj.pose.y)}};
    if (obj.body == world::BodyKind::robot) {
      fields.emplace_back("heading", heading_text(obj.pose.yaw, words));
      lines.push_back(chat_text(words, "robot_line", fields));
    } else {
      fields.emplace_back(
          "size", setting_text(words, "metres", "{n} m", {{"n", number_text(words, obj.size)}}));
      fields.emplace_back("description", object_words(words, obj));
      lines.push_back(chat_text(words, "object_line", fields));
    }
  }
  return lines;
}

}  // namespace construe::robot
