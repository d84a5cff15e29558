// Push paths: A* over (cell, push direction) states. Moving a cell costs the grid step and
// is allowed only along the current direction; changing direction costs
// thresholds::kTurnPenalty and needs room for the robot on the box's far side.
#include <algorithm>
#include <array>
#include <boost/graph/astar_search.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/grid_graph.hpp>
#include <boost/property_map/function_property_map.hpp>
#include <cmath>
#include <limits>

#include "planner.hpp"
#include "thresholds.hpp"

namespace construe::solver {

namespace {

namespace th = thresholds;
using world::Footprint;
using world::Room;
using world::Vec2;

// Layers of the state grid, in counter-clockwise order so that neighbouring layers
// (with wrap-around) are quarter turns.
constexpr std::array<Heading, 4> kLayers{Heading::east, Heading::north, Heading::west,
                                         Heading::south};

using Grid3 = boost::grid_graph<3>;
using State3 = boost::graph_traits<Grid3>::vertex_descriptor;
using Edge3 = boost::graph_traits<Grid3>::edge_descriptor;

struct FoundPushGoal {};

// The box's lattice: centres at the box's start plus whole grid steps, so the start is a
// cell centre.
struct BoxLattice {
  Vec2 origin;
  std::size_t nx = 0;
  std::size_t ny = 0;
  std::vector<char> box_free;    // per cell
  std::vector<char> contact_ok;  // per cell and layer: the robot fits behind the box

  Vec2 centre(std::size_t i, std::size_t j) const {
    return origin + Vec2{static_cast<double>(i) * th::kGridResolution,
                         static_cast<double>(j) * th::kGridResolution};
  }
  std::size_t flat(std::size_t i, std::size_t j) const { return i + nx * j; }
};

struct PushMoves {
  const Grid3* grid = nullptr;
  const BoxLattice* lat = nullptr;
  bool operator()(const Edge3& e) const {
    const State3 s = source(e, *grid);
    const State3 t = target(e, *grid);
    if (s[2] != t[2]) return lat->contact_ok[4 * lat->flat(s[0], s[1]) + t[2]] != 0;
    const Vec2 dir = unit_vector(kLayers[s[2]]);
    const double dx = static_cast<double>(t[0]) - static_cast<double>(s[0]);
    const double dy = static_cast<double>(t[1]) - static_cast<double>(s[1]);
    return dx == dir.x && dy == dir.y && lat->box_free[lat->flat(t[0], t[1])] != 0;
  }
};

using PushGraph = boost::filtered_graph<Grid3, PushMoves>;

class PushHeuristic : public boost::astar_heuristic<PushGraph, double> {
 public:
  PushHeuristic(std::size_t gi, std::size_t gj) : gi_(gi), gj_(gj) {}
  double operator()(const State3& v) const {
    const auto d = [](std::size_t a, std::size_t b) {
      return static_cast<double>(a > b ? a - b : b - a);
    };
    return th::kGridResolution * (d(v[0], gi_) + d(v[1], gj_));
  }

 private:
  std::size_t gi_;
  std::size_t gj_;
};

class PushGoalVisitor : public boost::default_astar_visitor {
 public:
  PushGoalVisitor(std::size_t gi, std::size_t gj) : gi_(gi), gj_(gj) {}
  template <class Graph>
  void examine_vertex(const State3& u, const Graph&) const {
    if (u[0] == gi_ && u[1] == gj_) throw FoundPushGoal{};
  }

 private:
  std::size_t gi_;
  std::size_t gj_;
};

// Lattice index range along one axis: steps k with start + k*res inside [lo, hi].
std::pair<long, long> steps_within(double start, double lo, double hi) {
  return {static_cast<long>(std::ceil((lo - start) / th::kGridResolution - 1e-9)),
          static_cast<long>(std::floor((hi - start) / th::kGridResolution + 1e-9))};
}

std::optional<BoxLattice> make_lattice(const BoxPathRequest& r) {
  const double h = r.box.side / 2;
  const auto [xlo, xhi] = steps_within(r.box.center.x, r.room.min_x + h, r.room.max_x - h);
  const auto [ylo, yhi] = steps_within(r.box.center.y, r.room.min_y + h, r.room.max_y - h);
  if (xlo > 0 || xhi < 0 || ylo > 0 || yhi < 0) return std::nullopt;
  BoxLattice lat;
  lat.origin = r.box.center + Vec2{static_cast<double>(xlo) * th::kGridResolution,
                                   static_cast<double>(ylo) * th::kGridResolution};
  lat.nx = static_cast<std::size_t>(xhi - xlo + 1);
  lat.ny = static_cast<std::size_t>(yhi - ylo + 1);
  lat.box_free.assign(lat.nx * lat.ny, 0);
  lat.contact_ok.assign(4 * lat.nx * lat.ny, 0);
  for (std::size_t j = 0; j < lat.ny; ++j) {
    for (std::size_t i = 0; i < lat.nx; ++i) {
      const Footprint at{lat.centre(i, j), r.box.side, r.box.yaw};
      lat.box_free[lat.flat(i, j)] = box_fits(r.room, r.obstacles, at) ? 1 : 0;
      for (std::size_t l = 0; l < 4; ++l) {
        const Vec2 robot = contact_point(at, kLayers[l], r.robot_half);
        lat.contact_ok[4 * lat.flat(i, j) + l] =
            robot_fits(r.room, r.obstacles, robot, r.robot_radius) ? 1 : 0;
      }
    }
  }
  return lat;
}

// Turns the state sequence into legs, then stretches the last leg along each axis so the
// box ends on the goal itself rather than on the nearest lattice point.
std::vector<PushLeg> legs_of(const std::vector<State3>& states, Vec2 start, Vec2 goal) {
  std::vector<std::pair<Heading, double>> runs;
  for (std::size_t k = 1; k < states.size(); ++k) {
    if (states[k][2] != states[k - 1][2]) continue;  // a turn: the next move decides
    const Heading h = kLayers[states[k][2]];
    if (runs.empty() || runs.back().first != h) runs.emplace_back(h, 0.0);
    runs.back().second += th::kGridResolution;
  }
  Vec2 end = start;
  for (const auto& [h, len] : runs)
    end = end + len * unit_vector(h);
  const Vec2 rest = goal - end;
  for (auto it = runs.rbegin(); it != runs.rend(); ++it) {
    if (it->first == Heading::east || it->first == Heading::west) {
      it->second += world::dot(rest, unit_vector(it->first));
      break;
    }
  }
  for (auto it = runs.rbegin(); it != runs.rend(); ++it) {
    if (it->first == Heading::north || it->first == Heading::south) {
      it->second += world::dot(rest, unit_vector(it->first));
      break;
    }
  }
  std::vector<PushLeg> legs;
  Vec2 at = start;
  for (const auto& [h, len] : runs) {
    at = at + len * unit_vector(h);
    legs.push_back({h, at});
  }
  return legs;
}

}  // namespace

Vec2 contact_point(const Footprint& box, Heading heading, double robot_half) {
  return box.center - (box.side / 2 + robot_half + th::kPushStandoff) * unit_vector(heading);
}

bool box_fits(const Room& room, const std::vector<Footprint>& obstacles, const Footprint& box) {
  if (world::wall_clearance(room, box) < 0.0) return false;
  return std::all_of(obstacles.begin(), obstacles.end(), [&](const Footprint& f) {
    return world::distance(f, box) >= th::kBoxClearance;
  });
}

bool sweep_clear(const Room& room, const std::vector<Footprint>& obstacles, const Footprint& box,
                 Vec2 to, std::size_t* in_the_way) {
  const double length = world::norm(to - box.center);
  const auto steps = static_cast<int>(std::ceil(length / th::kSweepStep));
  for (int k = 0; k <= steps; ++k) {
    const double t = steps == 0 ? 1.0 : static_cast<double>(k) / steps;
    const Footprint at{box.center + t * (to - box.center), box.side, box.yaw};
    if (world::wall_clearance(room, at) < 0.0) return false;
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      if (world::distance(obstacles[i], at) < th::kBoxClearance) {
        if (in_the_way) *in_the_way = i;
        return false;
      }
    }
  }
  return true;
}

std::optional<std::vector<PushLeg>> plan_box_path(const BoxPathRequest& r) {
  const auto lat = make_lattice(r);
  if (!lat) return std::nullopt;
  const auto gi = std::lround((r.goal.x - lat->origin.x) / th::kGridResolution);
  const auto gj = std::lround((r.goal.y - lat->origin.y) / th::kGridResolution);
  if (gi < 0 || gj < 0 || gi >= static_cast<long>(lat->nx) || gj >= static_cast<long>(lat->ny))
    return std::nullopt;
  const auto goal_i = static_cast<std::size_t>(gi);
  const auto goal_j = static_cast<std::size_t>(gj);
  if (!lat->box_free[lat->flat(goal_i, goal_j)]) return std::nullopt;
  const auto [si, sj] = std::pair{
      static_cast<std::size_t>(std::lround((r.box.center.x - lat->origin.x) / th::kGridResolution)),
      static_cast<std::size_t>(
          std::lround((r.box.center.y - lat->origin.y) / th::kGridResolution))};

  const Grid3 grid(boost::array<std::size_t, 3>{{lat->nx, lat->ny, 4}},
                   boost::array<bool, 3>{{false, false, true}});
  const PushGraph graph(grid, PushMoves{&grid, &*lat});
  const auto index = get(boost::vertex_index, grid);
  const auto weight = boost::make_function_property_map<Edge3, double>([&grid](const Edge3& e) {
    return source(e, grid)[2] != target(e, grid)[2] ? th::kTurnPenalty : th::kGridResolution;
  });
  std::optional<std::vector<State3>> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t layer = 0; layer < 4; ++layer) {
    if (!lat->contact_ok[4 * lat->flat(si, sj) + layer]) continue;
    std::vector<State3> pred(num_vertices(grid));
    std::vector<double> dist(num_vertices(grid), std::numeric_limits<double>::infinity());
    const State3 start{{si, sj, layer}};
    try {
      boost::astar_search(
          graph, start, PushHeuristic(goal_i, goal_j),
          boost::weight_map(weight)
              .predecessor_map(boost::make_iterator_property_map(pred.begin(), index))
              .distance_map(boost::make_iterator_property_map(dist.begin(), index))
              .visitor(PushGoalVisitor(goal_i, goal_j)));
      continue;  // not reachable from this first direction
    } catch (const FoundPushGoal&) {
    }
    // The goal is reached in whichever layer was examined first; find it.
    for (std::size_t l = 0; l < 4; ++l) {
      const State3 g{{goal_i, goal_j, l}};
      const double cost = dist[get(index, g)];
      if (cost >= best_cost) continue;
      std::vector<State3> states;
      State3 v = g;
      for (std::size_t guard = 0; guard <= pred.size(); ++guard) {
        states.push_back(v);
        if (v == start) break;
        v = pred[get(index, v)];
      }
      if (states.back() != start) continue;
      std::reverse(states.begin(), states.end());
      best = states;
      best_cost = cost;
    }
  }
  if (!best) return std::nullopt;
  return legs_of(*best, r.box.center, r.goal);
}

}  // namespace construe::solver
