// The volume of a chamber bounded by the solid: exact for polygons under uniform expansion (plane
// strain and axisymmetric), its rate from the nodal velocities, and closed across crack mouths
// (the hole, the crack gaps and the triangles tile the block exactly).
#include "blast/coupling/ChamberEnclosure.h"

#include "blast/solid/MeshGenerator.h"
#include "blast/solid/SolidModel.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

using namespace blast;
using namespace blast::coupling;

namespace {

solid::SolidSettings concrete(solid::Analysis analysis) {
  solid::SolidSettings s;
  s.analysis = analysis;
  s.material = {2400.0, 2.0e10, 0.1}; // paper Table 3
  return s;
}

solid::Mesh blockWithHole(double x0, double cx, double cy) {
  solid::BlockGeometry g;
  g.x0 = x0;
  g.y0 = 0.0;
  g.width = 0.4;
  g.height = 0.4;
  g.size = 0.04;
  g.refinementDistance = 0.1;
  g.holes.push_back({"hole", cx, cy, 0.05, 0.01});
  return solid::MeshGenerator::block(g);
}

// Signed area of a polygon (counter-clockwise positive).
double shoelace(const std::vector<std::array<double, 2>> &v) {
  double sum = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto &a = v[i];
    const auto &b = v[(i + 1) % v.size()];
    sum += 0.5 * (a[0] * b[1] - b[0] * a[1]);
  }
  return sum;
}

} // namespace

TEST_CASE("enclosure: a hole under uniform expansion, plane strain", "[coupling][enclosure]") {
  solid::SolidModel model(blockWithHole(0.0, 0.2, 0.2), concrete(solid::Analysis::PlaneStrain));
  const ChamberEnclosure hole(model, "hole");
  const Enclosure start = hole.measure(model);
  // Before any crack the chain is the mesh polygon: the solid's own shoelace gives the same area.
  REQUIRE(start.volume == Approx(model.enclosedVolume("hole")).epsilon(1e-13));
  // The inscribed polygon of 0.01 m faces on r = 0.05 m lies within 1 % of pi r^2.
  REQUIRE(start.volume == Approx(M_PI * 0.05 * 0.05).epsilon(1e-2));
  REQUIRE(start.rate == 0.0);

  // x -> c + (1 + e)(x - c) scales every polygon's area by (1 + e)^2 exactly.
  const double e = 0.01;
  model.setDisplacement([&](double x, double y) {
    return std::array<double, 2>{e * (x - 0.2), e * (y - 0.2)};
  });
  // v = r (x - c): dA/dt = 2 r A (the time derivative of the scaling at this instant).
  const double r = 50.0;
  const auto x = model.positions();
  for (std::size_t i = 0; i < model.nodeCount(); ++i) {
    model.setNodeVelocity(i, r * (x[2 * i] - 0.2), r * (x[2 * i + 1] - 0.2));
  }
  const Enclosure expanded = hole.measure(model);
  // Round-off only: sums of ~60 products of O(0.1) coordinates.
  REQUIRE(expanded.volume == Approx((1 + e) * (1 + e) * start.volume).epsilon(1e-12));
  REQUIRE(expanded.rate == Approx(2.0 * r * expanded.volume).epsilon(1e-12));
}

TEST_CASE("enclosure: a hole under uniform expansion, axisymmetric", "[coupling][enclosure]") {
  // A ring-shaped cavity: the hole's centre at r = 0.3 m, revolved about the axis x = 0.
  solid::SolidModel model(blockWithHole(0.1, 0.3, 0.2), concrete(solid::Analysis::Axisymmetric));
  const ChamberEnclosure hole(model, "hole");
  const Enclosure start = hole.measure(model);
  REQUIRE(start.volume == Approx(model.enclosedVolume("hole")).epsilon(1e-13));
  // Pappus: 2 pi r_c x area, within the polygon's 1 %.
  REQUIRE(start.volume == Approx(2 * M_PI * 0.3 * M_PI * 0.05 * 0.05).epsilon(1e-2));
  // Scaling about the origin (on the axis) scales a revolved volume by (1 + e)^3.
  const double e = 0.02;
  model.setDisplacement([&](double x, double y) { return std::array<double, 2>{e * x, e * y}; });
  const double r = 20.0;
  const auto x = model.positions();
  for (std::size_t i = 0; i < model.nodeCount(); ++i) {
    model.setNodeVelocity(i, r * x[2 * i], r * x[2 * i + 1]);
  }
  const Enclosure expanded = hole.measure(model);
  REQUIRE(expanded.volume == Approx(std::pow(1 + e, 3) * start.volume).epsilon(1e-12));
  REQUIRE(expanded.rate == Approx(3.0 * r * expanded.volume).epsilon(1e-12));
}

TEST_CASE("enclosure: closed across the mouths of cracks that open on the hole", "[coupling][enclosure]") {
  auto settings = concrete(solid::Analysis::PlaneStrain);
  settings.fracture.enabled = true;
  settings.fracture.tensileStrength = 1.0e6;
  settings.fracture.fractureEnergy = 20.0;
  settings.contact.enabled = true; // closed faces do not overlap
  solid::SolidModel model(blockWithHole(0.0, 0.2, 0.2), settings);
  model.addPressure({"hole", [](double t, int) { return 4.0e7 * std::min(1.0, t / 2.0e-5); }});
  const ChamberEnclosure hole(model, "hole");
  // Run until a crack mouth has split the hole's outline (its chain no longer shares end nodes).
  const auto mouths = [&] {
    const auto faces = model.boundaryFaces("hole");
    int count = 0;
    const auto &order = hole.order();
    for (std::size_t k = 0; k < order.size(); ++k) {
      count += faces[order[k]][1] != faces[order[(k + 1) % order.size()]][0] ? 1 : 0;
    }
    return count;
  };
  while (mouths() == 0 && model.time() < 2e-4) {
    model.advanceTo(model.time() + 2e-7);
  }
  REQUIRE(mouths() > 0);
  // No junction yet (three or more copies of one node): the polygon between such copies belongs
  // to no face pair and would need the fan order to be counted. Check every state up to the first.
  const auto junction = [&] {
    std::map<int, int> copies;
    for (std::size_t n = 0; n < model.nodeCount(); ++n) {
      if (++copies[model.meshNodes()[n]] > 2) {
        return true;
      }
    }
    return false;
  };
  const auto identity = [&] {
    const auto cracks = model.crackNetwork();
    for (const auto &crack : cracks.cracks) {
      for (const char *outer : {"left", "right", "bottom", "top"}) {
        REQUIRE_FALSE(crack.touches(model.boundaryGroup(outer))); // the outer outline is still one chain
      }
    }
    const auto x = model.positions();
    const auto point = [&](int n) { return std::array<double, 2>{x[2 * n], x[2 * n + 1]}; };
    double outer = 0.0;
    for (const char *side : {"left", "bottom", "right", "top"}) {
      for (const auto &[a, b] : model.boundaryFaces(side)) {
        outer += 0.5 * (x[2 * a] * x[2 * b + 1] - x[2 * b] * x[2 * a + 1]);
      }
    }
    double triangles = 0.0;
    for (const auto &t : model.triangles()) {
      triangles += shoelace({point(t[0]), point(t[1]), point(t[2])});
    }
    double gaps = 0.0;
    for (const auto &f : cracks.faces) {
      // The gap lies on the right of side A: clockwise through a0, a1, b1, b0.
      gaps -= shoelace({point(f.sideA[0]), point(f.sideA[1]), point(f.sideB[1]), point(f.sideB[0])});
    }
    const double enclosed = hole.measure(model).volume;
    INFO("hole " << enclosed << " m^2, crack gaps " << gaps << " m^2");
    // Block = triangles + crack gaps + hole, to round-off of the 0.16 m^2 block.
    REQUIRE(enclosed + gaps + triangles == Approx(outer).epsilon(1e-13));
    return gaps;
  };
  double largestGap = 0.0;
  for (int i = 0; i < 50 && !junction(); ++i) {
    largestGap = std::max(largestGap, std::abs(identity()));
    model.advanceTo(model.time() + 2e-7);
  }
  REQUIRE(largestGap > 1e-10); // the checks saw open (or, cohesive-pressed, overlapping) cracks
  const double enclosed = hole.measure(model).volume;
  // The open-chain shoelace (the solid's enclosedArea) depends on the origin once a mouth opens.
  REQUIRE(std::abs(model.enclosedArea("hole") - enclosed) > 1e-9);
}
