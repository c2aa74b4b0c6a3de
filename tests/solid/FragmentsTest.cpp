// Fragments: connected components of triangles over unbroken edges, and their mass and motion.
#include <blast/core/Error.h>
#include <blast/solid/Fragments.h>
#include <blast/solid/Mesh.h>
#include <blast/solid/Topology.h>

#include <catch2/catch.hpp>

#include <array>
#include <vector>

using blast::solid::Fragments;
using Triangles = std::vector<std::array<int, 3>>;
using Pairs = std::vector<std::array<int, 2>>;

namespace {

// nx x ny unit squares, each split into triangles 2k (lower right) and 2k+1 (upper left).
struct Grid {
  int nx, ny;
  Triangles triangles;
  std::vector<double> positions;
  Grid(int nx_, int ny_) : nx(nx_), ny(ny_) {
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        positions.insert(positions.end(), {double(i), double(j)});
      }
    }
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const int a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1), d = node(i, j + 1);
        triangles.push_back({a, b, c});
        triangles.push_back({a, c, d});
      }
    }
  }
  [[nodiscard]] int node(int i, int j) const { return j * (nx + 1) + i; }
  [[nodiscard]] int lower(int i, int j) const { return 2 * (j * nx + i); }
  [[nodiscard]] int upper(int i, int j) const { return 2 * (j * nx + i) + 1; }
  [[nodiscard]] std::size_t nodeCount() const { return positions.size() / 2; }
};

} // namespace

TEST_CASE("an unbroken mesh is one fragment", "[solid][fragments]") {
  const Grid grid(3, 3);
  const auto fragments = Fragments::compute(grid.triangles, {}, grid.nodeCount());
  CHECK(fragments.count() == 1);
  for (int f : fragments.triangleFragment()) {
    CHECK(f == 0);
  }
  for (int f : fragments.nodeFragment()) {
    CHECK(f == 0);
  }
}

TEST_CASE("broken edges split the mesh only when they cut it through", "[solid][fragments]") {
  const Grid grid(3, 3);
  // A vertical crack along x = 1 between the first and second columns, from the bottom upwards.
  // The triangle pairs across x = 1 in row j: lower(0, j) (right edge) and upper(1, j) (left edge).
  Pairs crack;
  for (int j = 0; j < 2; ++j) {
    crack.push_back({grid.lower(0, j), grid.upper(1, j)});
  }
  // Two of three rows broken: the column still hangs on by the top row.
  auto fragments = Fragments::compute(grid.triangles, crack, grid.nodeCount());
  CHECK(fragments.count() == 1);

  crack.push_back({grid.upper(1, 2), grid.lower(0, 2)}); // either order
  fragments = Fragments::compute(grid.triangles, crack, grid.nodeCount());
  REQUIRE(fragments.count() == 2);
  // Ids follow the lowest triangle: triangle 0 is in the left column, fragment 0.
  for (int j = 0; j < 3; ++j) {
    CHECK(fragments.ofTriangle(static_cast<std::size_t>(grid.lower(0, j))) == 0);
    CHECK(fragments.ofTriangle(static_cast<std::size_t>(grid.upper(0, j))) == 0);
    for (int i = 1; i < 3; ++i) {
      CHECK(fragments.ofTriangle(static_cast<std::size_t>(grid.lower(i, j))) == 1);
      CHECK(fragments.ofTriangle(static_cast<std::size_t>(grid.upper(i, j))) == 1);
    }
  }
  // Nodes on the crack are still shared (not split yet): they count in the lower-numbered fragment.
  CHECK(fragments.ofNode(static_cast<std::size_t>(grid.node(1, 1))) == 0);
  CHECK(fragments.ofNode(static_cast<std::size_t>(grid.node(3, 3))) == 1);

  SECTION("the same split after the crack nodes were duplicated needs no broken pairs") {
    Grid split = grid;
    // Give the right part its own copies of the nodes on x = 1.
    std::vector<int> copy(static_cast<std::size_t>(split.ny + 1));
    for (int j = 0; j <= split.ny; ++j) {
      copy[static_cast<std::size_t>(j)] = static_cast<int>(split.nodeCount());
      split.positions.insert(split.positions.end(), {1.0, double(j)});
    }
    for (int j = 0; j < 3; ++j) {
      for (int t : {split.lower(1, j), split.upper(1, j)}) {
        for (int &n : split.triangles[static_cast<std::size_t>(t)]) {
          if (n % (split.nx + 1) == 1) {
            n = copy[static_cast<std::size_t>(n / (split.nx + 1))];
          }
        }
      }
    }
    const auto separated = Fragments::compute(split.triangles, {}, split.nodeCount());
    CHECK(separated.count() == 2);
    CHECK(separated.ofNode(static_cast<std::size_t>(split.node(1, 1))) == 0);
    CHECK(separated.ofNode(static_cast<std::size_t>(copy[1])) == 1);
    // Split nodes but one face pair still held by cohesion: one body again.
    const Pairs cohesive{{split.upper(1, 1), split.lower(0, 1)}};
    CHECK(Fragments::compute(split.triangles, {}, split.nodeCount(), cohesive).count() == 1);
  }
}

TEST_CASE("triangles touching at a single node are separate fragments", "[solid][fragments]") {
  const Triangles triangles{{0, 1, 2}, {2, 3, 4}};
  const auto fragments = Fragments::compute(triangles, {}, 6); // node 5 unused
  CHECK(fragments.count() == 2);
  CHECK(fragments.ofNode(5) == -1);
}

TEST_CASE("fragment mass, centre and velocity from lumped node masses", "[solid][fragments]") {
  const Grid grid(2, 1);
  // Cut between the two squares (the pair across x = 1).
  const Pairs crack{{grid.lower(0, 0), grid.upper(1, 0)}};
  // Duplicate nothing: nodes on x = 1 count in fragment 0. Give each node mass 1 + its id.
  const auto fragments = Fragments::compute(grid.triangles, crack, grid.nodeCount());
  REQUIRE(fragments.count() == 2);
  std::vector<double> mass(grid.nodeCount());
  for (std::size_t n = 0; n < mass.size(); ++n) {
    mass[n] = 1.0 + double(n);
  }
  // Fragment 0 translates at (2, -1); fragment 1 spins about (1.5, 0.5) and translates at (0, 3).
  std::vector<double> velocity(2 * grid.nodeCount());
  const double omega = 5.0;
  double spinMass = 0.0, spinX = 0.0, spinY = 0.0;
  for (std::size_t n = 0; n < grid.nodeCount(); ++n) {
    if (fragments.ofNode(n) == 0) {
      velocity[2 * n] = 2.0;
      velocity[2 * n + 1] = -1.0;
    } else {
      spinMass += mass[n];
      spinX += mass[n] * grid.positions[2 * n];
      spinY += mass[n] * grid.positions[2 * n + 1];
    }
  }
  const double cx = spinX / spinMass, cy = spinY / spinMass;
  for (std::size_t n = 0; n < grid.nodeCount(); ++n) {
    if (fragments.ofNode(n) == 1) {
      velocity[2 * n] = -omega * (grid.positions[2 * n + 1] - cy);
      velocity[2 * n + 1] = 3.0 + omega * (grid.positions[2 * n] - cx);
    }
  }
  const auto motion = fragments.motion(mass, grid.positions, velocity);
  REQUIRE(motion.size() == 2);
  // Nodes 0, 1, 3, 4 (x <= 1) are fragment 0; nodes 2 and 5 fragment 1.
  CHECK(motion[0].mass == Approx(1.0 + 2.0 + 4.0 + 5.0));
  CHECK(motion[1].mass == Approx(3.0 + 6.0));
  CHECK(motion[0].mass + motion[1].mass == Approx(21.0)); // the whole mesh, counted once
  CHECK(motion[0].nodes == 4);
  CHECK(motion[0].triangles == 2);
  CHECK(motion[0].centre[0] == Approx((0.0 * 1 + 1.0 * 2 + 0.0 * 4 + 1.0 * 5) / 12.0));
  CHECK(motion[0].centre[1] == Approx((4.0 + 5.0) / 12.0));
  CHECK(motion[0].velocity[0] == Approx(2.0));
  CHECK(motion[0].velocity[1] == Approx(-1.0));
  // A rotation about the centre of mass adds no momentum.
  CHECK(motion[1].velocity[0] == Approx(0.0).margin(1.0e-12));
  CHECK(motion[1].velocity[1] == Approx(3.0));
  CHECK(motion[1].momentum[1] == Approx(27.0));
}

TEST_CASE("fragments reject ids out of range", "[solid][fragments]") {
  const Triangles triangles{{0, 1, 2}};
  CHECK_THROWS_AS(Fragments::compute(triangles, {}, 2), blast::Error);
  const Pairs pairs{{0, 4}};
  CHECK_THROWS_AS(Fragments::compute(triangles, pairs, 3), blast::Error);
  CHECK_THROWS_AS(Fragments::compute(triangles, {}, 3, pairs), blast::Error);
  const auto fragments = Fragments::compute(triangles, {}, 3);
  const std::vector<double> mass(2, 1.0), x(6, 0.0), v(6, 0.0);
  CHECK_THROWS_AS(fragments.motion(mass, x, v), blast::Error);
}

TEST_CASE("fragments from the edge table are those from shared node ids", "[solid][fragments]") {
  using blast::solid::Mesh;
  using blast::solid::Topology;
  const auto topology = Topology::build(Mesh::rectangle(0.0, 0.0, 6.0, 4.0, 6, 4));
  const auto edges = topology.edges();
  // Edge patterns: none, every third inner edge, and a full cut along x = 3 (which splits).
  for (int pattern = 0; pattern < 3; ++pattern) {
    std::vector<char> separated(edges.edgeTriangle.size(), 0);
    Pairs broken;
    for (std::size_t e = 0; e < separated.size(); ++e) {
      const auto &pair = edges.edgeTriangle[e];
      if (pair[1] < 0) {
        continue;
      }
      const auto [a, b] = edges.nodes(pair[0], edges.edgeLocal[e][0]);
      bool cut = pattern == 1 && e % 3 == 0;
      if (pattern == 2) {
        const auto column = [](int n) { return n % 7; }; // 7 nodes per row
        cut = column(a) == 3 && column(b) == 3;
      }
      if (cut) {
        separated[e] = 1;
        broken.push_back(pair);
      }
    }
    const auto byEdges = Fragments::compute(edges, separated, topology.nodeTriangles.size());
    const auto byNodes = Fragments::compute(topology.triangles, broken, topology.nodeTriangles.size());
    REQUIRE(byEdges.count() == byNodes.count());
    if (pattern != 1) { // (every third edge: whatever the node-id way finds, checked above)
      CHECK(byEdges.count() == (pattern == 2 ? 2U : 1U));
    }
    for (std::size_t t = 0; t < topology.triangles.size(); ++t) {
      CHECK(byEdges.ofTriangle(t) == byNodes.ofTriangle(t));
    }
  }
}
