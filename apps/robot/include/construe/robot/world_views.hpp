// The box world in the dialog's words: the `:world` table, the banner's lines, headings as
// compass points, and the picture's legend and axes, all from the reply file (docs/replies.md).
#pragma once

#include <string>
#include <vector>

#include "construe/reply/reply.hpp"
#include "construe/world/world.hpp"

namespace construe::robot {

// One row per object: name, type, colour, size, x, y, heading (its compass point in the
// words of `replies`), under the headings of the reply file's `chat columns`.
std::string world_table(const std::vector<world::ObjectInfo>& objects,
                        const reply::Replies& replies);
// One line per object for the chat's banner: a robot with its place and heading, another
// object with its place, size and description (the reply file's `chat robot_line` and
// `chat object_line`).
std::vector<std::string> banner_lines(const std::vector<world::ObjectInfo>& objects,
                                      const reply::Replies& replies);
// The scene legend's texts (SceneText::legend) in the words of `replies`.
std::vector<std::string> scene_legend(const reply::Replies& replies);
// The pictures' axis labels and the compass's north (SceneText::axes) in the reply file's words.
std::vector<std::string> scene_axes(const reply::Replies& replies);
// A heading as degrees and the nearest compass point, e.g. "63° (northeast)": the point is
// the reply file's `heading` entry for its angle (0, 45, ... 315, counter-clockwise from
// east); just the degrees when the file has none.
std::string heading_text(double yaw, const reply::Replies& replies);

}  // namespace construe::robot
