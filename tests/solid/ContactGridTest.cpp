// Broad phase: the binning grid and the contact candidate search find exactly what brute force finds.
#include <blast/core/Error.h>
#include <blast/solid/ContactModel.h>
#include <blast/solid/SpatialGrid.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

using blast::solid::Box;
using blast::solid::ContactModel;
using blast::solid::ContactParameters;
using blast::solid::Face;
using blast::solid::SpatialGrid;

namespace {

std::vector<std::pair<std::size_t, std::size_t>> gridPairs(const SpatialGrid &grid,
                                                           const std::vector<double> &points) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t p = 0; p < points.size() / 2; ++p) {
    grid.forEachBoxContaining(points[2 * p], points[2 * p + 1],
                              [&](std::size_t b) { pairs.emplace_back(p, b); });
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

std::vector<std::pair<std::size_t, std::size_t>> brutePairs(const std::vector<Box> &boxes,
                                                            const std::vector<double> &points) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t p = 0; p < points.size() / 2; ++p) {
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      if (boxes[b].contains(points[2 * p], points[2 * p + 1])) {
        pairs.emplace_back(p, b);
      }
    }
  }
  return pairs;
}

} // namespace

TEST_CASE("grid point queries find exactly the boxes brute force finds", "[solid][contact][grid]") {
  std::mt19937_64 random(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const double spread : {1.0, 1.0e4}) { // compact, and fragments flown far apart (hashing)
    std::vector<Box> boxes;
    std::vector<double> points;
    for (int i = 0; i < 2000; ++i) {
      // Random faces (segments) of very different lengths, with a margin, as the contact search makes.
      const double x = spread * unit(random);
      const double y = spread * unit(random);
      const double length = 0.05 * std::pow(unit(random), 3.0);
      const double angle = 6.283185307179586 * unit(random);
      const double margin = 0.01 * unit(random);
      const double x2 = x + length * std::cos(angle);
      const double y2 = y + length * std::sin(angle);
      boxes.push_back(Box{std::min(x, x2) - margin, std::min(y, y2) - margin, std::max(x, x2) + margin,
                          std::max(y, y2) + margin});
      points.push_back(spread * unit(random));
      points.push_back(spread * unit(random));
      // Points exactly on box corners and edges (closed boxes) and near other points.
      points.push_back(boxes.back().xmax);
      points.push_back(boxes.back().ymin);
      points.push_back(x + 0.02 * (unit(random) - 0.5));
      points.push_back(y + 0.02 * (unit(random) - 0.5));
    }
    SpatialGrid grid;
    grid.build(boxes);
    const auto expected = brutePairs(boxes, points);
    const auto found = gridPairs(grid, points);
    CHECK(found.size() > points.size() / 8); // at least a quarter of the points hit: not vacuous
    CHECK(found == expected);                // exactly: no pair missed, none reported twice
    // Rebuilding with other boxes reuses the storage and still answers exactly.
    boxes.resize(500);
    grid.build(boxes);
    CHECK(gridPairs(grid, points) == brutePairs(boxes, points));
  }
}

TEST_CASE("grid point queries are exact when a few boxes are far larger than the median",
          "[solid][contact][grid]") {
  // A graded mesh's surface: most boxes small, some 10 to 1000 times larger (the far field, a
  // stretched face). The cell follows the median (or 1/16 of the largest box): large boxes are
  // binned into many cells, and each must still be reported once for every point inside it.
  std::mt19937_64 random(4242);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Box> boxes;
  std::vector<double> points;
  for (int i = 0; i < 3000; ++i) {
    const double x = unit(random);
    const double y = unit(random);
    const double size = i % 50 == 0 ? 0.01 * std::pow(10.0, 3.0 * unit(random)) : 0.001 * unit(random);
    boxes.push_back(Box{x, y, x + size * unit(random), y + size});
    points.push_back(unit(random));
    points.push_back(unit(random));
    points.push_back(boxes.back().xmax); // on the boundary: closed boxes
    points.push_back(boxes.back().ymax);
  }
  std::vector<double> extents;
  for (const Box &box : boxes) {
    extents.push_back(std::max(box.xmax - box.xmin, box.ymax - box.ymin));
  }
  std::sort(extents.begin(), extents.end());
  SpatialGrid grid;
  grid.build(boxes);
  // The documented cell: at least the median extent, doubled only as far as the entries' budget
  // needs, far below the largest box (up to 10 m), and at most 16 entries a box (plus 64).
  CHECK(grid.cellSize() >= extents[extents.size() / 2]);
  CHECK(grid.cellSize() < extents.back() / 10.0);
  CHECK(grid.entryCount() <= 16 * boxes.size() + 64);
  const auto expected = brutePairs(boxes, points);
  CHECK(expected.size() > points.size() / 4); // not vacuous
  CHECK(gridPairs(grid, points) == expected);
  // A minimum cell size still bounds it from below.
  grid.build(boxes, 0.2);
  CHECK(grid.cellSize() >= 0.2);
  CHECK(gridPairs(grid, points) == expected);
}

TEST_CASE("grid rejects non-finite boxes and handles empty input", "[solid][contact][grid]") {
  SpatialGrid grid;
  grid.build({});
  int visits = 0;
  grid.forEachBoxContaining(0.0, 0.0, [&](std::size_t) { ++visits; });
  CHECK(visits == 0);
  const std::vector<Box> bad{Box{0.0, 0.0, std::nan(""), 1.0}};
  CHECK_THROWS_AS(grid.build(bad), blast::SolverError);
  const std::vector<Box> points{Box{1.0, 1.0, 1.0, 1.0}, Box{1.0, 1.0, 1.0, 1.0}};
  grid.build(points);
  grid.forEachBoxContaining(1.0, 1.0, [&](std::size_t) { ++visits; });
  CHECK(visits == 2);
}

TEST_CASE("contact search keeps exactly the node-face pairs within reach (brute force)",
          "[solid][contact][grid]") {
  // Random short faces (each its own fragment, nodes not shared) in a 0.5 m square.
  std::mt19937_64 random(777);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int faceCount = 1500;
  std::vector<double> positions;
  std::vector<Face> faces;
  std::vector<int> fragment;
  for (int f = 0; f < faceCount; ++f) {
    const double x = 0.5 * unit(random);
    const double y = 0.5 * unit(random);
    const double length = 0.002 + 0.01 * unit(random);
    const double angle = 6.283185307179586 * unit(random);
    positions.insert(positions.end(), {x, y, x + length * std::cos(angle), y + length * std::sin(angle)});
    faces.push_back(Face{2 * f, 2 * f + 1});
    fragment.push_back(f);
  }
  ContactParameters parameters;
  parameters.penaltyStiffness = 1.0e9;
  parameters.searchBuffer = 0.001;
  ContactModel contact(parameters);
  contact.setSurface(faces, fragment, positions.size() / 2);
  const std::vector<double> velocities(positions.size(), 0.0);
  std::vector<double> forces(positions.size(), 0.0);
  contact.addForces(positions, velocities, 1.0e-6, forces);
  REQUIRE(contact.searches() == 1);

  // The documented reach: 2 buffer + maxPenetrationRatio (L + 2 buffer), distance to the segment.
  std::size_t expected = 0;
  for (int n = 0; n < 2 * faceCount; ++n) {
    const double px = positions[2 * static_cast<std::size_t>(n)];
    const double py = positions[2 * static_cast<std::size_t>(n) + 1];
    for (int f = 0; f < faceCount; ++f) {
      if (n / 2 == f) {
        continue; // a node is never paired with its own face (nor, here, with anything sharing a node)
      }
      const auto i = static_cast<std::size_t>(f);
      const double ax = positions[4 * i], ay = positions[4 * i + 1];
      const double dx = positions[4 * i + 2] - ax, dy = positions[4 * i + 3] - ay;
      const double length = std::hypot(dx, dy);
      const double s = std::clamp(((px - ax) * dx + (py - ay) * dy) / (length * length), 0.0, 1.0);
      const double distance = std::hypot(px - ax - s * dx, py - ay - s * dy);
      const double reach = 2.0 * parameters.searchBuffer +
                           parameters.maxPenetrationRatio * (length + 2.0 * parameters.searchBuffer);
      expected += distance <= reach ? 1 : 0;
    }
  }
  CHECK(expected > 100); // not vacuous
  CHECK(contact.candidatePairs() == expected);

  // Moving every node by less than the buffer keeps the candidates without a new search; moving
  // one node by more triggers one.
  for (std::size_t i = 0; i < positions.size(); i += 2) {
    positions[i] += 0.9 * parameters.searchBuffer;
  }
  contact.addForces(positions, velocities, 1.0e-6, forces);
  CHECK(contact.searches() == 1);
  positions[0] += 0.2 * parameters.searchBuffer;
  contact.addForces(positions, velocities, 1.0e-6, forces);
  CHECK(contact.searches() == 2);
}
