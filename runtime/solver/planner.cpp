#include "planner.hpp"

#include <algorithm>
#include <boost/graph/astar_search.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/grid_graph.hpp>
#include <cmath>
#include <functional>
#include <limits>

#include "thresholds.hpp"

namespace construe::solver {

namespace {

namespace th = thresholds;
using world::Footprint;
using world::Room;
using world::Vec2;

constexpr double kEps = 1e-9;

// Thrown by the A* visitor when the goal is examined: Boost.Graph's way to stop early.
struct FoundGoal {};

template <class Vertex>
class GoalVisitor : public boost::default_astar_visitor {
 public:
  explicit GoalVisitor(std::function<bool(const Vertex&)> is_goal) : is_goal_(std::move(is_goal)) {}
  template <class Graph>
  void examine_vertex(const Vertex& u, const Graph&) const {
    if (is_goal_(u)) throw FoundGoal{};
  }

 private:
  std::function<bool(const Vertex&)> is_goal_;
};

// Cells along x and y with centres at origin + k * resolution.
struct Lattice {
  Vec2 origin;
  std::size_t nx = 0;
  std::size_t ny = 0;

  Vec2 centre(std::size_t i, std::size_t j) const {
    return origin + Vec2{static_cast<double>(i) * th::kGridResolution,
                         static_cast<double>(j) * th::kGridResolution};
  }
  std::size_t flat(std::size_t i, std::size_t j) const { return i + nx * j; }
  // The nearest cell to p, clamped to the lattice.
  std::pair<std::size_t, std::size_t> nearest(Vec2 p) const {
    const auto axis = [](double v, double o, std::size_t n) {
      const double k = std::round((v - o) / th::kGridResolution);
      return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(n - 1)));
    };
    return {axis(p.x, origin.x, nx), axis(p.y, origin.y, ny)};
  }
};

bool segment_clear(const Room& room, const std::vector<Footprint>& obstacles, Vec2 a, Vec2 b,
                   double radius) {
  if (world::wall_clearance(room, a) < radius - kEps) return false;
  if (world::wall_clearance(room, b) < radius - kEps) return false;
  return std::all_of(obstacles.begin(), obstacles.end(),
                     [&](const Footprint& f) { return world::distance(f, a, b) >= radius - kEps; });
}

// Drops the waypoints a straight segment can skip.
std::vector<Vec2> shorten(const Room& room, const std::vector<Footprint>& obstacles,
                          const std::vector<Vec2>& points, double radius) {
  std::vector<Vec2> out{points.front()};
  std::size_t i = 0;
  while (i + 1 < points.size()) {
    // Neighbouring cells are always kept connected (their segment may graze a corner by
    // a few millimetres of the clearance margin).
    std::size_t j = i + 1;
    while (j + 1 < points.size() &&
           segment_clear(room, obstacles, points[i], points[j + 1], radius))
      ++j;
    out.push_back(points[j]);
    i = j;
  }
  return out;
}

double path_length(const std::vector<Vec2>& points) {
  double total = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i)
    total += world::norm(points[i] - points[i - 1]);
  return total;
}

using Grid2 = boost::grid_graph<2>;
using Cell2 = boost::graph_traits<Grid2>::vertex_descriptor;

struct FreeCell {
  const std::vector<char>* free = nullptr;
  const Lattice* lattice = nullptr;
  bool operator()(const Cell2& v) const { return (*free)[lattice->flat(v[0], v[1])] != 0; }
};

using FreeGrid2 = boost::filtered_graph<Grid2, boost::keep_all, FreeCell>;

class Manhattan2 : public boost::astar_heuristic<FreeGrid2, double> {
 public:
  explicit Manhattan2(Cell2 goal) : goal_(goal) {}
  double operator()(const Cell2& v) const {
    const auto d = [](std::size_t a, std::size_t b) {
      return static_cast<double>(a > b ? a - b : b - a);
    };
    return th::kGridResolution * (d(v[0], goal_[0]) + d(v[1], goal_[1]));
  }

 private:
  Cell2 goal_;
};

// A free cell next to p (p's own first) whose centre p can reach in a straight line.
std::optional<Cell2> entry_cell(const Lattice& lat, const std::vector<char>& free, const Room& room,
                                const std::vector<Footprint>& obstacles, Vec2 p, double radius) {
  const auto [ci, cj] = lat.nearest(p);
  std::optional<Cell2> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (int di = -1; di <= 1; ++di) {
    for (int dj = -1; dj <= 1; ++dj) {
      const long i = static_cast<long>(ci) + di;
      const long j = static_cast<long>(cj) + dj;
      if (i < 0 || j < 0 || i >= static_cast<long>(lat.nx) || j >= static_cast<long>(lat.ny))
        continue;
      const auto ui = static_cast<std::size_t>(i);
      const auto uj = static_cast<std::size_t>(j);
      if (!free[lat.flat(ui, uj)]) continue;
      const double d = world::norm(lat.centre(ui, uj) - p);
      const bool near_enough = d < th::kGridResolution / 2 + kEps;
      if (d < best_d &&
          (near_enough || segment_clear(room, obstacles, p, lat.centre(ui, uj), radius))) {
        best = Cell2{{ui, uj}};
        best_d = d;
      }
    }
  }
  return best;
}

}  // namespace

bool robot_fits(const Room& room, const std::vector<Footprint>& obstacles, Vec2 p, double radius) {
  if (world::wall_clearance(room, p) < radius - kEps) return false;
  return std::all_of(obstacles.begin(), obstacles.end(),
                     [&](const Footprint& f) { return world::distance(f, p) >= radius - kEps; });
}

std::optional<RobotPath> plan_robot_path(const Room& room, const std::vector<Footprint>& obstacles,
                                         Vec2 start, Vec2 goal, double radius) {
  if (!robot_fits(room, obstacles, goal, radius)) return std::nullopt;
  if (segment_clear(room, obstacles, start, goal, radius)) {
    return RobotPath{{start, goal}, world::norm(goal - start)};
  }
  Lattice lat;
  lat.origin = Vec2{room.min_x + th::kGridResolution / 2, room.min_y + th::kGridResolution / 2};
  lat.nx = static_cast<std::size_t>(std::floor((room.max_x - room.min_x) / th::kGridResolution));
  lat.ny = static_cast<std::size_t>(std::floor((room.max_y - room.min_y) / th::kGridResolution));
  std::vector<char> free(lat.nx * lat.ny);
  for (std::size_t j = 0; j < lat.ny; ++j)
    for (std::size_t i = 0; i < lat.nx; ++i)
      free[lat.flat(i, j)] = robot_fits(room, obstacles, lat.centre(i, j), radius) ? 1 : 0;
  const auto from = entry_cell(lat, free, room, obstacles, start, radius);
  const auto to = entry_cell(lat, free, room, obstacles, goal, radius);
  if (!from || !to) return std::nullopt;

  const Grid2 grid(boost::array<std::size_t, 2>{{lat.nx, lat.ny}});
  const FreeGrid2 graph(grid, boost::keep_all(), FreeCell{&free, &lat});
  const auto index = get(boost::vertex_index, grid);
  std::vector<Cell2> pred(num_vertices(grid));
  std::vector<double> dist(num_vertices(grid), std::numeric_limits<double>::infinity());
  const Cell2 target = *to;
  try {
    boost::astar_search(
        graph, *from, Manhattan2(target),
        boost::weight_map(boost::static_property_map<double>(th::kGridResolution))
            .predecessor_map(boost::make_iterator_property_map(pred.begin(), index))
            .distance_map(boost::make_iterator_property_map(dist.begin(), index))
            .visitor(GoalVisitor<Cell2>([&](const Cell2& v) { return v == target; })));
    return std::nullopt;  // the search ran out of cells
  } catch (const FoundGoal&) {
  }
  std::vector<Vec2> points{goal};
  Cell2 v = target;
  for (std::size_t guard = 0; guard <= pred.size(); ++guard) {
    points.push_back(lat.centre(v[0], v[1]));
    if (v == *from) break;
    v = pred[get(index, v)];
  }
  points.push_back(start);
  std::reverse(points.begin(), points.end());
  RobotPath path;
  path.waypoints = shorten(room, obstacles, points, radius);
  path.length = path_length(path.waypoints);
  return path;
}

}  // namespace construe::solver
