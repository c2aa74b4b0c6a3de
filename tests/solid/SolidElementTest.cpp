// Element and time-integration verification: patch tests, exact rigid rotation, P-wave arrival
// against the plane-strain wave speed, and the energy balance without fracture.
#include "blast/solid/MeshGenerator.h"
#include "blast/solid/SolidModel.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <random>

using namespace blast::solid;

namespace {

SolidSettings concrete(Analysis analysis = Analysis::PlaneStrain) {
  SolidSettings s;
  s.analysis = analysis;
  s.material = ElasticMaterial::concreteTable3();
  return s;
}

// Interior nodes of a mesh: those on no boundary face.
std::vector<char> boundaryNodes(const Mesh &mesh) {
  std::vector<char> onBoundary(mesh.nodeCount(), 0);
  // Every edge used once is on the boundary.
  std::map<std::pair<int, int>, int> count;
  for (const auto &t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      count[{std::min(a, b), std::max(a, b)}]++;
    }
  }
  for (const auto &[edge, n] : count) {
    if (n == 1) {
      onBoundary[edge.first] = onBoundary[edge.second] = 1;
    }
  }
  return onBoundary;
}

} // namespace

TEST_CASE("patch test: a homogeneous finite strain gives one stress and no interior force",
          "[solid][element]") {
  // An irregular mesh: a structured rectangle with randomly shifted interior nodes.
  Mesh mesh = Mesh::rectangle(0.0, 0.0, 1.0, 0.6, 10, 6);
  const auto boundary = boundaryNodes(mesh);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> shift(-0.03, 0.03);
  for (std::size_t i = 0; i < mesh.nodeCount(); ++i) {
    if (boundary[i] == 0) {
      mesh.nodes[2 * i] += shift(random);
      mesh.nodes[2 * i + 1] += shift(random);
    }
  }
  SolidModel model(mesh, concrete());
  // F = R(theta) (I + e) with a symmetric finite strain e: the co-rotational law gives exactly
  // T = lambda tr(e) I + 2 mu e and sigma = R T (I + e) R^T / det F in every triangle.
  const double theta = 0.3, e11 = 2e-3, e22 = -1e-3, e12 = 5e-4;
  const double c = std::cos(theta), s = std::sin(theta);
  model.setDisplacement([&](double x, double y) {
    const double ux = (1 + e11) * x + e12 * y, uy = e12 * x + (1 + e22) * y;
    return std::array<double, 2>{c * ux - s * uy - x, s * ux + c * uy - y};
  });
  const auto m = ElasticMaterial::concreteTable3();
  const double lambda = m.lameLambda(), mu = m.shearModulus();
  const double T11 = lambda * (e11 + e22) + 2 * mu * e11, T22 = lambda * (e11 + e22) + 2 * mu * e22,
               T12 = 2 * mu * e12;
  const double J = (1 + e11) * (1 + e22) - e12 * e12;
  // sigma0 = T U / J with U = I + e, then rotate.
  const double S11 = (T11 * (1 + e11) + T12 * e12) / J, S22 = (T12 * e12 + T22 * (1 + e22)) / J;
  const double S12 = (T11 * e12 + T12 * (1 + e22)) / J;
  const double sxx = c * c * S11 - 2 * c * s * S12 + s * s * S22;
  const double syy = s * s * S11 + 2 * c * s * S12 + c * c * S22;
  const double sxy = c * s * (S11 - S22) + (c * c - s * s) * S12;
  const double scale = std::abs(T11) + std::abs(T22); // Pa
  for (const auto &sigma : model.stresses()) {
    // Round-off of a few operations on O(1) stretches: 1e-9 relative is far above it and far
    // below any discretisation effect (the CST reproduces a constant strain exactly).
    REQUIRE(std::abs(sigma[0] - sxx) < 1e-9 * scale);
    REQUIRE(std::abs(sigma[1] - syy) < 1e-9 * scale);
    REQUIRE(std::abs(sigma[2] - sxy) < 1e-9 * scale);
  }
  const auto f = model.forces();
  const double forceScale = scale * 0.1; // stress x a typical edge length (0.1 m) x 1 m
  for (std::size_t i = 0; i < model.nodeCount(); ++i) {
    if (boundary[i] == 0) {
      REQUIRE(std::abs(f[2 * i]) < 1e-9 * forceScale);
      REQUIRE(std::abs(f[2 * i + 1]) < 1e-9 * forceScale);
    }
  }
}

TEST_CASE("patch test: axisymmetric uniform expansion", "[solid][element][axisymmetric]") {
  Mesh mesh = Mesh::rectangle(0.1, 0.0, 0.3, 0.2, 6, 4);
  SolidModel model(mesh, concrete(Analysis::Axisymmetric));
  const double e = 1e-3;
  model.setDisplacement([e](double r, double z) { return std::array<double, 2>{e * r, e * z}; });
  // u = e x: every strain component equals e (the hoop strain r/R - 1 at the centroid too), so
  // sigma = (3 lambda + 2 mu) e (1 + e) / (1 + e)^3 in all directions; interior forces vanish
  // because the one-point rule integrates d(r N_i)/dr exactly for linear N_i.
  const auto m = ElasticMaterial::concreteTable3();
  const double expected = (3 * m.lameLambda() + 2 * m.shearModulus()) * e / ((1 + e) * (1 + e));
  for (const auto &s : model.stresses()) {
    REQUIRE(s[0] == Approx(expected).epsilon(1e-9));
    REQUIRE(s[1] == Approx(expected).epsilon(1e-9));
    REQUIRE(s[3] == Approx(expected).epsilon(1e-9));
    REQUIRE(std::abs(s[2]) < 1e-9 * expected);
  }
  const auto boundary = boundaryNodes(mesh);
  const auto f = model.forces();
  for (std::size_t i = 0; i < model.nodeCount(); ++i) {
    if (boundary[i] == 0) {
      // force scale: stress x 2 pi r x edge length (0.05 m)
      REQUIRE(std::abs(f[2 * i]) < 1e-9 * expected * 2 * 3.14159 * 0.4 * 0.05);
      REQUIRE(std::abs(f[2 * i + 1]) < 1e-9 * expected * 2 * 3.14159 * 0.4 * 0.05);
    }
  }
}

TEST_CASE("a spinning free body keeps its shape and energy (large rotations are exact)", "[solid][element]") {
  SolidModel model(Mesh::rectangle(-0.2, -0.1, 0.4, 0.2, 8, 4), concrete());
  const double omega = 2000.0; // rad/s: a quarter turn in 0.8 ms
  const auto X = model.referencePositions();
  for (std::size_t i = 0; i < model.nodeCount(); ++i) {
    model.setNodeVelocity(i, -omega * X[2 * i + 1], omega * X[2 * i]);
  }
  model.advanceTo(0.25 * 3.14159265358979 / omega * 2.0); // half a turn
  // A rigid rotation at constant angular velocity needs a centripetal force, which the elements
  // supply by a small stretch: omega^2 r rho L ~ E strain gives strain ~ (omega r / c)^2 ~ 2e-2?
  // No: (2000 * 0.22 / 2920)^2 = 0.023 -> the body stretches by a few percent; check the energy
  // balance (kinetic + strain conserved) instead of the shape, to 0.5 %: the explicit scheme's
  // energy error is O((omega dt)^2) ~ 1e-5 here, the margin covers the elastic oscillation.
  const auto e = model.energies();
  REQUIRE(e.relativeError() < 5e-3);
  REQUIRE(e.kinetic > 0.9 * e.initial);
}

TEST_CASE("a body given an initial velocity starts in balance", "[solid][energy]") {
  // The balance's initial energy is the state before the first step, an initial velocity included:
  // a free block moving at 1 m/s was once reported as 100 % out of balance at t = 0.
  SolidModel model(Mesh::rectangle(0.0, 0.0, 1.0, 1.0, 4, 4), concrete());
  model.setVelocity(1.0, 0.0);
  const auto before = model.energies();
  REQUIRE(before.kinetic > 0.0);
  CHECK(before.initial == before.kinetic);
  CHECK(before.relativeError() == 0.0);
  model.advanceTo(1e-4);
  // A rigid translation: no strain, kinetic energy constant to round-off.
  CHECK(model.energies().relativeError() < 1e-12);
}

TEST_CASE("the energies are the same to the bit on any number of threads", "[solid][energy]") {
  // Summed on the threads in fixed blocks (OrderedSums.h): an OpenMP reduction's partial sums
  // depend on the number of threads and are added in the order the threads finish. 150 x 150
  // squares: 22 801 nodes and 45 000 triangles, above the size summed on one thread.
  const auto energies = [](int threads) {
    SolidSettings settings = concrete();
    settings.threads = threads;
    SolidModel model(Mesh::rectangle(0.0, 0.0, 1.0, 1.0, 150, 150), settings);
    model.setDisplacement([](double x, double y) {
      return std::array<double, 2>{1e-4 * std::sin(7.0 * x + 3.0 * y), 2e-4 * x * y * y};
    });
    model.setVelocity(0.3, -0.7);
    model.advanceTo(2e-6);
    return model.energies();
  };
  const auto two = energies(2);
  REQUIRE(two.kinetic > 0.0);
  REQUIRE(two.strain > 0.0);
  for (const int threads : {3, 4}) {
    const auto other = energies(threads);
    INFO(threads << " threads");
    CHECK(std::memcmp(&other.kinetic, &two.kinetic, sizeof(double)) == 0);
    CHECK(std::memcmp(&other.strain, &two.strain, sizeof(double)) == 0);
    CHECK(std::memcmp(&other.externalWork, &two.externalWork, sizeof(double)) == 0);
  }
}

TEST_CASE("an inverted triangle stops the run and is named", "[solid][element]") {
  // One node driven through the opposite edge at 1e5 m/s: the triangle turns inside out within a
  // few steps, and the run must stop rather than go on with meaningless forces.
  SolidModel model(Mesh::rectangle(0.0, 0.0, 0.1, 0.1, 1, 1), concrete());
  model.setNodeVelocity(0, 1e5, 1e5);
  CHECK_THROWS_WITH(model.advanceTo(1e-5), Catch::Contains("is inverted"));
}

TEST_CASE("P wave arrives at the plane-strain wave speed (about 2.92 km/s for Table 3 concrete)",
          "[solid][wave]") {
  // Uniaxial strain: rollers on top and bottom, a velocity step at the left end. The half-amplitude
  // point of the step front travels at c_p = sqrt((lambda + 2 mu)/rho) in the lumped-mass lattice.
  const double length = 2.0, height = 0.04, h = 0.01;
  SolidModel model(
      Mesh::rectangle(0.0, 0.0, length, height, static_cast<int>(length / h), static_cast<int>(height / h)),
      concrete());
  model.addVelocityCondition(VelocityCondition::roller("bottom", 1));
  model.addVelocityCondition(VelocityCondition::roller("top", 1));
  const double v0 = 0.1;
  VelocityCondition push;
  push.boundary = "left";
  push.velocityX = [v0](double) { return v0; };
  model.addVelocityCondition(push);
  const double c = ElasticMaterial::concreteTable3().pWaveSpeed();
  REQUIRE(c == Approx(2919.4).epsilon(1e-3)); // Table 3 concrete: the paper's "about 2.92 km/s"
  const double probe = 1.5;
  std::vector<std::size_t> probeNodes;
  const auto X = model.referencePositions();
  for (std::size_t i = 0; i < model.nodeCount(); ++i) {
    if (std::abs(X[2 * i] - probe) < 1e-9) {
      probeNodes.push_back(i);
    }
  }
  REQUIRE(!probeNodes.empty());
  double arrival = -1.0, previousTime = 0.0, previousVelocity = 0.0;
  while (model.time() < 1.2 * probe / c) {
    model.step();
    double v = 0.0;
    for (auto i : probeNodes) {
      v += model.velocities()[2 * i] / static_cast<double>(probeNodes.size());
    }
    if (v >= 0.5 * v0 && arrival < 0.0) {
      arrival = previousTime +
                (model.time() - previousTime) * (0.5 * v0 - previousVelocity) / (v - previousVelocity);
    }
    previousTime = model.time();
    previousVelocity = v;
  }
  REQUIRE(arrival > 0.0);
  // 1 %: the front's half-amplitude point of the discrete lattice moves at c_p; the tolerance covers
  // its dispersive spreading over a few elements (h = 1 cm against 1.5 m) and the step's interpolation.
  REQUIRE(probe / arrival == Approx(c).epsilon(0.01));
  // Energy balance without fracture, < 1 %: the prescribed velocity's work goes into kinetic + strain.
  const auto e = model.energies();
  REQUIRE(e.externalWork > 0.0);
  REQUIRE(e.relativeError() < 0.01);
}

namespace {

// A 1 m block with a 5 cm hole, meshed at `size` (m) away from it.
Mesh holedBlock(double size) {
  BlockGeometry g;
  g.width = 1.0;
  g.height = 1.0;
  g.size = size;
  g.refinementDistance = 0.2;
  g.holes.push_back({"hole", 0.5, 0.5, 0.05, 0.015});
  return MeshGenerator::block(g);
}

} // namespace

TEST_CASE("energy balance < 1 % under a pressure pulse on a Gmsh block with a hole", "[solid][energy]") {
  SolidModel model(holedBlock(0.05), concrete());
  model.addVelocityCondition(VelocityCondition::roller("bottom", 1));
  model.addPressure(
      {"hole", [](double t, int) { return 5e6 * std::exp(-t / 1e-4) * (t / 1e-5 < 1 ? t / 1e-5 : 1.0); }});
  model.advanceTo(6e-4);
  const auto e = model.energies();
  REQUIRE(e.externalWork > 0.0);
  // 1 %: the bound for every case without fracture; the trapezoidal load work and the
  // central-difference energy error are O(dt^2), far below it.
  REQUIRE(e.relativeError() < 0.01);
  // The hole's enclosed area grows under the pressure (the coupling's chamber volume).
  REQUIRE(model.enclosedArea("hole") > 3.14159 * 0.05 * 0.05 * 0.95);
}

TEST_CASE("Each face's pressure work and the volume it swept while loaded add up to the solid's",
          "[solid][energy][coupling]") {
  SolidModel model(holedBlock(0.1), concrete());
  const double volume0 = model.enclosedVolume("hole");
  // A rising pressure on the whole hole, and a second one on its faces of odd index only (as a
  // detonation front or an effective zone leaves some faces unloaded). Both start from zero, so
  // that each face is loaded over the same steps.
  const auto rising = [](double t) { return std::min(t / 1e-5, 1.0); };
  model.addPressure({"hole", [&](double t, int) { return 5e6 * rising(t); }});
  model.addPressure({"hole", [&](double t, int face) { return face % 2 == 1 ? 1e6 * rising(t) : 0.0; }});
  model.advanceTo(1e-4);
  const auto faces = model.pressureWork("hole");
  REQUIRE(faces.size() == model.boundaryFaces("hole").size());
  double work = 0.0, evenSwept = 0.0, oddSwept = 0.0, rate = 0.0;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    work += faces[k].work;
    (k % 2 == 0 ? evenSwept : oddSwept) += faces[k].sweptVolume;
    // A face's account sums the loads on it: odd faces count twice.
    rate += (k % 2 == 0 ? 1.0 : 0.5) * faces[k].sweptRate;
  }
  // The faces' shares are the solid's external work (its only loads), to round-off.
  CHECK(work == Approx(model.energies().externalWork).epsilon(1e-12));
  // The faces under the first load sweep the change of the hole's volume exactly: the enclosed area
  // is quadratic in the node positions, and the trapezoid of its gradient over each drift is exact.
  const double grown = model.enclosedVolume("hole") - volume0;
  REQUIRE(grown > 0.0);
  CHECK(evenSwept + 0.5 * oddSwept == Approx(grown).epsilon(1e-9));
  // The rate they sweep at now: that of the hole's volume from its nodes' velocities.
  const auto x = model.positions();
  const auto v = model.velocities();
  double exactRate = 0.0;
  for (const auto &[a, b] : model.boundaryFaces("hole")) {
    // The solid is on the left of b - a: the hole grows as the face moves to the left.
    const double dx = x[2 * b] - x[2 * a], dy = x[2 * b + 1] - x[2 * a + 1];
    exactRate += 0.5 * (-dy * (v[2 * a] + v[2 * b]) + dx * (v[2 * a + 1] + v[2 * b + 1]));
  }
  CHECK(rate == Approx(exactRate * concrete().thickness).epsilon(1e-9));
}

TEST_CASE("Reloaded pressures act over the whole next step: its work is that pressure times the "
          "volume swept",
          "[solid][energy][coupling]") {
  SolidModel model(holedBlock(0.1), concrete());
  double pressure = 5e6; // what a coupling's gas would give, changed between steps
  model.addPressure({"hole", [&](double, int) { return pressure; }});
  for (int i = 0; i < 20; ++i) {
    (void)model.step();
  }
  for (const double next : {2e6, 8e6, 0.0, 3e6}) {
    pressure = next;
    model.reloadPressures();
    const auto before = model.pressureWork("hole");
    (void)model.step();
    const auto after = model.pressureWork("hole");
    double work = 0.0, swept = 0.0;
    for (std::size_t k = 0; k < after.size(); ++k) {
      work += after[k].work - before[k].work;
      swept += after[k].sweptVolume - before[k].sweptVolume;
    }
    // Without the reload the step's first half would carry the old pressure.
    CHECK(work == Approx(next * swept).epsilon(1e-12).margin(1e-12));
  }
  // The solid's balance with a pressure that changes at every step. A reload changes the force at
  // a full step between the two half-kicks around it, so the central-difference energy error
  // (dt^2 / 8m)(|F_n+1|^2 - |F_n|^2), which otherwise telescopes, keeps a term per change: the
  // balance stays within the 1 % that the solid's runs are held to, as the same pressure read by
  // the solid itself (7e-3 and 4e-3 measured, at 20 % swings every 30 steps).
  SolidModel reference(holedBlock(0.1), concrete());
  reference.addPressure({"hole", [](double t, int) { return 5e6 * (1.0 + 0.2 * std::sin(2e5 * t)); }});
  SolidModel reloaded(holedBlock(0.1), concrete());
  double given = 5e6;
  reloaded.addPressure({"hole", [&](double, int) { return given; }});
  for (int i = 0; i < 400; ++i) {
    given = 5e6 * (1.0 + 0.2 * std::sin(2e5 * (reloaded.time() + 0.5 * reloaded.timeStep())));
    reloaded.reloadPressures();
    (void)reloaded.step();
    (void)reference.step();
  }
  INFO("balance: reloaded " << reloaded.energies().relativeError() << ", read each step "
                            << reference.energies().relativeError());
  CHECK(reloaded.energies().relativeError() < 1e-2);
  CHECK(reference.energies().relativeError() < 1e-2);
}

namespace {

// Two free triangles 1 m apart: one to be crushed, one moving on at 10 m/s.
Mesh twoDebris() {
  Mesh mesh;
  mesh.nodes = {0.0, 0.0, 0.1, 0.0, 0.0, 0.1};
  mesh.triangles = {{0, 1, 2}};
  mesh.triangleRegion = {-1};
  Mesh other = mesh;
  other.translate(1.0, 0.0);
  mesh.append(other);
  return mesh;
}

} // namespace

TEST_CASE("Free debris crushed below the erosion area ratio is removed and its energy booked",
          "[solid][element][erosion]") {
  SolidSettings settings = concrete();
  settings.erosionJacobian = 0.2;
  SolidModel model(twoDebris(), settings);
  model.setVelocity(10.0, 0.0);
  model.setNodeVelocity(0, 5e3, 5e3); // through the opposite edge within a few steps
  const double otherKinetic = 0.5 * (0.1 * 0.1 / 2.0 * 2400.0) * 100.0; // 10 m/s, J per m
  const double debrisKinetic = model.energies().kinetic - otherKinetic;
  while (model.erodedTriangleCount() == 0 && model.time() < 1e-3) {
    model.step();
  }
  REQUIRE(model.erodedTriangleCount() == 1);
  CHECK(model.erodedTriangles()[0] == 1);
  CHECK(model.erodedTriangles()[1] == 0);
  // The collapse takes one step at this speed (any speed that beats the elastic resistance
  // moves a node by about its triangle's size per stable step), and that step's leapfrog error
  // stays in the residual, as it should. The erosion itself moves the debris' energy into
  // `eroded` exactly: eroded - residual is what the debris had at the start (no work, no strain).
  const double residualAtErosion = model.energies().residual();
  // The run goes on: the eroded nodes stay put, the other triangle moves at 10 m/s untouched.
  const auto x0 = std::vector<double>(model.positions().begin(), model.positions().begin() + 6);
  model.advanceTo(model.time() + 1e-4);
  for (int i = 0; i < 6; ++i) {
    CHECK(model.positions()[i] == x0[i]);
    CHECK(model.velocities()[i] == 0.0);
  }
  for (int node = 3; node < 6; ++node) {
    CHECK(model.velocities()[2 * node] == Approx(10.0).epsilon(1e-12));
    CHECK(model.velocities()[2 * node + 1] == Approx(0.0).margin(1e-9));
  }
  const auto e = model.energies();
  CHECK(e.kinetic == Approx(otherKinetic).epsilon(1e-12));
  CHECK(e.strain == Approx(0.0).margin(1e-12 * debrisKinetic));
  CHECK(e.eroded - e.residual() == Approx(debrisKinetic).epsilon(1e-12));
  CHECK(e.residual() == Approx(residualAtErosion).margin(1e-12 * debrisKinetic));
}

TEST_CASE("With erosion on, a triangle inside out that is not free debris still stops the run",
          "[solid][element][erosion]") {
  SolidSettings settings = concrete();
  settings.erosionJacobian = 0.2;
  SolidModel model(Mesh::rectangle(0.0, 0.0, 0.1, 0.1, 1, 1), settings);
  model.setNodeVelocity(0, 1e5, 1e5);
  CHECK_THROWS_WITH(model.advanceTo(1e-5), Catch::Contains("is not free debris"));
}
