// A top-down picture of the box world as SVG: the room's walls and a metre grid (x east,
// y north, north up), every box in its colour and size, every robot with its heading, and
// the ways things went during a turn (the robot's path, each moved box's track from a
// dashed outline of where it was). Every object is one <g class="object ..."> carrying
// its name and position in metres as data-* attributes, so tests and tools can read the
// picture back.
#pragma once

#include <string>
#include <vector>

#include "construe/robot/recorder.hpp"
#include "construe/world/world.hpp"

namespace construe::robot {

struct SceneText {
  std::string title;    // above the room, e.g. "3 · Robot1, push the blue box East!"
  std::string caption;  // below it, e.g. the robot's reply
  // The legend's four texts (a robot's path, a pushed box, a robot, the grid), in the
  // dialog's language (robot::scene_legend); fewer: no legend.
  std::vector<std::string> legend;
  // The x axis's label, the y axis's and the compass's letter for north, in the dialog's
  // language (robot::scene_axes); fewer: the axes and the compass are unlabelled.
  std::vector<std::string> axes = {};
};

std::string scene_svg(const world::Room& room, const std::vector<world::ObjectInfo>& objects,
                      const std::vector<Track>& tracks, const SceneText& text);

// A fill colour for a colour word (unknown words get a neutral grey).
std::string fill_colour(std::string_view colour_word);

}  // namespace construe::robot
