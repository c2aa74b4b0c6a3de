// Pre-existing joints: a straight line cut as a chain of mesh edges before the run, without
// cohesion. A joint across a block splits it into two bodies that part freely.
#include "blast/core/Error.h"
#include "blast/solid/JointPath.h"
#include "blast/solid/MeshGenerator.h"
#include "blast/solid/SolidModel.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace blast::solid;

namespace {

SolidSettings jointedSettings() {
  SolidSettings s;
  s.analysis = Analysis::PlaneStrain;
  s.thickness = 1.0;
  s.material = {2400.0, 2.0e10, 0.1};
  s.joints.push_back({{0.2, 0.0}, {0.2, 0.2}}); // across the block: two halves
  return s;
}

Mesh block() {
  BlockGeometry g;
  g.width = 0.4;
  g.height = 0.2;
  g.size = 0.02;
  return MeshGenerator::block(g);
}

} // namespace

TEST_CASE("joints: a chain of mesh edges along the line splits the block", "[solid][joints]") {
  SolidModel model(block(), jointedSettings());
  const auto cracks = model.crackNetwork();
  REQUIRE(model.failedEdgeCount() == cracks.faces.size());
  REQUIRE(cracks.cracks.size() == 1);
  // The chain follows the line within an element (0.02 m); on this Delaunay mesh it is 9 % longer
  // than the line (a chain of edges zigzags); 20 % bounds it.
  const auto x = model.positions();
  double length = 0.0;
  for (const auto &face : cracks.faces) {
    length += face.length;
    const double middle =
        0.25 * (x[2 * face.sideA[0]] + x[2 * face.sideA[1]] + x[2 * face.sideB[0]] + x[2 * face.sideB[1]]);
    CHECK(std::abs(middle - 0.2) < 0.02);
    CHECK(face.separated);
  }
  CHECK(length >= 0.2 * (1.0 - 1e-12));
  CHECK(length <= 0.24);
  REQUIRE(model.fragments().size() == 2);

  // The right half moves off at 1 m/s: a rigid translation, no strain, the joint opens freely
  // (no fracture settings at all: the joint needs no cohesive law).
  const int right = model.fragments()[0].center[0] > 0.2 ? 0 : 1;
  const auto fragment = model.triangleFragments();
  const auto triangles = model.triangles();
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (fragment[t] == right) {
      for (const int n : triangles[t]) {
        model.setNodeVelocity(static_cast<std::size_t>(n), 1.0, 0.0);
      }
    }
  }
  const double kinetic = model.energies().kinetic;
  REQUIRE(kinetic == Approx(0.5 * model.fragments()[static_cast<std::size_t>(right)].mass).epsilon(1e-12));
  for (int i = 0; i < 200; ++i) {
    (void)model.step();
  }
  const auto e = model.energies();
  // Round-off only: nothing holds the halves together or strains them.
  CHECK(e.kinetic == Approx(kinetic).epsilon(1e-12));
  CHECK(e.strain < 1e-12 * kinetic);
  for (const auto &face : model.crackNetwork().faces) {
    // Each end opens by the distance travelled, projected on the face's normal (>= 0).
    CHECK(std::max(face.opening[0], face.opening[1]) > 0.0);
    CHECK(std::max(face.opening[0], face.opening[1]) <= model.time() * (1.0 + 1e-9));
  }
}

TEST_CASE("joints: ends two nodes apart, each within an element of its node", "[solid][joints]") {
  auto s = jointedSettings();
  s.joints = {{{0.2, 0.1}, {0.2001, 0.1}}};
  REQUIRE_THROWS_AS(SolidModel(block(), s), blast::Error);
  // An end far outside the block (0.3 m above its top) is a mistake, not the nearest node.
  s.joints = {{{0.2, 0.0}, {0.2, 0.5}}};
  REQUIRE_THROWS_WITH(SolidModel(block(), s), Catch::Contains("more than an element"));
}
