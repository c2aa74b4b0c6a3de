// Node-to-face penalty contact and Coulomb friction against closed forms.
#include <blast/core/Error.h>
#include <blast/solid/ContactModel.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

using blast::solid::ContactModel;
using blast::solid::ContactParameters;
using blast::solid::Face;

namespace {

// Round-off for a handful of operations on O(1) numbers; the closed forms below are exact.
constexpr double roundOff = 1.0e-12;

// Body A: a flat surface y = 0 made of the faces between consecutive `surfaceX` nodes (material
// below). Body B: a wedge whose tip (node tip) points down at (tipX, -depth), material above.
struct Scene {
  std::vector<double> positions;
  std::vector<double> velocities;
  std::vector<Face> faces;
  std::vector<int> fragment;
  int tip = -1;
  std::vector<int> wedge;

  Scene(std::vector<double> surfaceX, double tipX, double depth, double xShift = 0.0) {
    // Faces of A run in -x so that the material (on the left of b - a) is below.
    std::sort(surfaceX.begin(), surfaceX.end(), std::greater<>());
    for (double x : surfaceX) {
      positions.insert(positions.end(), {x + xShift, 0.0});
    }
    for (int i = 0; i + 1 < static_cast<int>(surfaceX.size()); ++i) {
      faces.push_back(Face{i, i + 1});
      fragment.push_back(0);
    }
    tip = static_cast<int>(surfaceX.size());
    positions.insert(positions.end(),
                     {tipX + xShift, -depth, tipX + 0.2 + xShift, 0.4, tipX - 0.2 + xShift, 0.4});
    wedge = {tip, tip + 1, tip + 2};
    faces.push_back(Face{tip, tip + 1}); // counter-clockwise wedge: material on the left
    faces.push_back(Face{tip + 1, tip + 2});
    faces.push_back(Face{tip + 2, tip});
    fragment.insert(fragment.end(), {1, 1, 1});
    velocities.assign(positions.size(), 0.0);
  }
  [[nodiscard]] std::size_t nodeCount() const { return positions.size() / 2; }
  [[nodiscard]] double x(int n) const { return positions[2 * static_cast<std::size_t>(n)]; }
  [[nodiscard]] double y(int n) const { return positions[2 * static_cast<std::size_t>(n) + 1]; }
  [[nodiscard]] double distance(int m, int n) const { return std::hypot(x(m) - x(n), y(m) - y(n)); }
  void moveWedge(double dx, double vx) {
    for (int n : wedge) {
      positions[2 * static_cast<std::size_t>(n)] += dx;
      velocities[2 * static_cast<std::size_t>(n)] = vx;
    }
  }
  std::vector<double> forces(ContactModel &contact, double dt = 1.0e-6) const {
    std::vector<double> f(positions.size(), 0.0);
    contact.addForces(positions, velocities, dt, f);
    return f;
  }
};

ContactParameters parameters(double penalty, double friction = 0.0) {
  ContactParameters p;
  p.penaltyStiffness = penalty;
  p.friction = friction;
  p.tangentialStiffnessRatio = 0.1;
  p.searchBuffer = 0.01;
  return p;
}

} // namespace

TEST_CASE("a node pressed into a face gets the penalty force along the normal", "[solid][contact]") {
  const double penalty = 2.0e10;
  const double depth = 1.0e-3;
  Scene scene({0.0, 1.0}, 0.3, depth);
  ContactModel contact(parameters(penalty));
  contact.setSurface(scene.faces, scene.fragment, scene.nodeCount());
  const auto f = scene.forces(contact);

  // p = penalty * depth / L over the tip's tributary length (half of each wedge flank), L = 1.
  const double tributary =
      0.5 * (scene.distance(scene.tip, scene.tip + 1) + scene.distance(scene.tip, scene.tip + 2));
  const double expected = penalty * depth / 1.0 * tributary;
  const auto tip = 2 * static_cast<std::size_t>(scene.tip);
  CHECK(contact.activeContacts() == 1);
  CHECK(f[tip] == Approx(0.0).margin(roundOff * expected));
  CHECK(f[tip + 1] == Approx(expected).epsilon(roundOff));
  // Reaction on the face's nodes by the foot's parameter: the face runs from x = 1 (node 0) to
  // x = 0 (node 1), the foot is at x = 0.3, so s = 0.7.
  CHECK(f[1] == Approx(-0.3 * expected).epsilon(roundOff));
  CHECK(f[3] == Approx(-0.7 * expected).epsilon(roundOff));
  // Linear and angular momentum: the forces sum to zero and so do their moments about the origin.
  double fx = 0.0, fy = 0.0, moment = 0.0;
  for (std::size_t n = 0; n < scene.nodeCount(); ++n) {
    fx += f[2 * n];
    fy += f[2 * n + 1];
    moment += scene.positions[2 * n] * f[2 * n + 1] - scene.positions[2 * n + 1] * f[2 * n];
  }
  CHECK(std::abs(fx) <= roundOff * expected);
  CHECK(std::abs(fy) <= roundOff * expected);
  CHECK(std::abs(moment) <= roundOff * expected);
  // Stored energy of the normal spring: k d^2 / 2 with k = penalty * tributary / L.
  CHECK(contact.penaltyEnergy() == Approx(0.5 * expected * depth).epsilon(roundOff));
  CHECK(contact.frictionDissipated() == 0.0);

  SECTION("no force once separated") {
    Scene apart({0.0, 1.0}, 0.3, -1.0e-4); // tip 0.1 mm above the face
    contact.setSurface(apart.faces, apart.fragment, apart.nodeCount());
    const auto g = apart.forces(contact);
    CHECK(contact.activeContacts() == 0);
    CHECK(std::all_of(g.begin(), g.end(), [](double v) { return v == 0.0; }));
    CHECK(contact.penaltyEnergy() == 0.0);
  }
  SECTION("a node beyond the penetration cap belongs to the face's own body: no force") {
    Scene deep({0.0, 1.0}, 0.3, 0.35); // deeper than 0.3 of the face length
    contact.setSurface(deep.faces, deep.fragment, deep.nodeCount());
    const auto g = deep.forces(contact);
    CHECK(contact.activeContacts() == 0);
    CHECK(std::all_of(g.begin(), g.end(), [](double v) { return v == 0.0; }));
  }
  SECTION("a node beside a sharp corner, behind the far flank's line, is not pulled in") {
    // A's node at x = 0.5 just right of the tip (outside the wedge) lies behind the wedge's left
    // flank line with its foot inside that flank; the nearest wedge face is the right flank.
    Scene corner({0.0, 0.5, 1.0}, 0.49, depth);
    contact.setSurface(corner.faces, corner.fragment, corner.nodeCount());
    const auto g = corner.forces(contact);
    CHECK(contact.activeContacts() == 1); // only the tip in A's face
    CHECK(g[2 * static_cast<std::size_t>(corner.tip)] == Approx(0.0).margin(roundOff * expected));
  }
}

TEST_CASE("the two sides of a crack next to its tip contact, a body's own corner does not",
          "[solid][contact]") {
  // Crack tip at the origin (node 0). Upper side: faces 0 -> 1 -> 2 (material above); lower side:
  // faces 4 -> 3 -> 0 (material below). Node 1 shares the tip with the lower side's first face.
  const double penalty = 1.0e9;
  auto scene = [](double upperY) {
    return std::vector<double>{0.0, 0.0, 1.0, upperY, 2.0, 0.005, 1.0, -0.005, 2.0, -0.005};
  };
  const std::vector<Face> faces{{0, 1}, {1, 2}, {4, 3}, {3, 0}};
  const std::vector<int> fragment{0, 0, 0, 0};
  ContactModel contact(parameters(penalty));
  contact.setSurface(faces, fragment, 5);
  const std::vector<double> v(10, 0.0);

  std::vector<double> open = scene(0.005); // open crack: no contact
  std::vector<double> f(10, 0.0);
  contact.addForces(open, v, 1.0e-6, f);
  CHECK(contact.activeContacts() == 0);

  // Closed past contact: node 1 lies 3 mm below the lower side's face 3 -> 0.
  std::vector<double> closed = scene(-0.008);
  std::fill(f.begin(), f.end(), 0.0);
  contact.addForces(closed, v, 1.0e-6, f);
  REQUIRE(contact.activeContacts() >= 1);
  // Node 1 against face 3 -> 0 (a = node 3, b = node 0): depth from the face's line, force
  // penalty * depth / L * tributary of node 1 along the outward normal (dy, -dx) / L, nearly
  // vertical. The second pass adds almost the same again: node 3 lies as deep inside face 0 -> 1
  // with its foot next to node 1 (both sides are mirror images to 1e-5): 2x within 1 %.
  const double dx = -1.0, dy = 0.005, length = std::hypot(dx, dy);
  const double depth = ((-0.008 + 0.005) * dx) / length;
  const double tributary = 0.5 * (std::hypot(1.0, -0.008) + std::hypot(1.0, 0.013));
  const double expected = penalty * depth / length * tributary;
  CHECK(depth == Approx(0.003).epsilon(1.0e-4));
  CHECK(f[3] == Approx(2.0 * expected / length).epsilon(0.01));
  double total = 0.0;
  for (double x : f) {
    total += std::abs(x);
  }
  double sumX = 0.0, sumY = 0.0;
  for (std::size_t n = 0; n < 5; ++n) {
    sumX += f[2 * n];
    sumY += f[2 * n + 1];
  }
  CHECK(std::abs(sumX) < roundOff * total);
  CHECK(std::abs(sumY) < roundOff * total);

  // A 10 degree wedge of one body (tip 0, faces 3 -> 0 -> 1 with the material between them): its
  // far node 1 lies behind face 3 -> 0 within the penetration cap, but this is the body's corner.
  const double half = 5.0 * std::numbers::pi / 180.0;
  const std::vector<double> wedge{
      0.0, 0.0, std::cos(half), -std::sin(half), 2.0, -0.2, std::cos(half), std::sin(half), 2.0, 0.2};
  ContactModel corner(parameters(penalty));
  corner.setSurface({Face{1, 0}, Face{2, 1}, Face{0, 3}, Face{3, 4}}, fragment, 5);
  std::fill(f.begin(), f.end(), 0.0);
  corner.addForces(wedge, v, 1.0e-6, f);
  CHECK(corner.activeContacts() == 0);
  CHECK(std::all_of(f.begin(), f.end(), [](double x) { return x == 0.0; }));
}

TEST_CASE("axisymmetric contact weights the tributary length by 2 pi r", "[solid][contact]") {
  const double penalty = 1.0e9;
  const double depth = 2.0e-4;
  const double shift = 1.5; // radius of the contact point, m
  Scene scene({0.0, 1.0}, 0.3, depth, shift);
  ContactParameters p = parameters(penalty);
  p.axisymmetric = true;
  ContactModel contact(p);
  contact.setSurface(scene.faces, scene.fragment, scene.nodeCount());
  const auto f = scene.forces(contact);
  // Ring area of the half flank next to the tip: 2 pi (L/2) (3 r_tip + r_other) / 4, per flank.
  double ring = 0.0;
  for (int other : {scene.tip + 1, scene.tip + 2}) {
    ring += std::numbers::pi * scene.distance(scene.tip, other) *
            (3.0 * scene.x(scene.tip) + scene.x(other)) / 4.0;
  }
  CHECK(f[2 * static_cast<std::size_t>(scene.tip) + 1] == Approx(penalty * depth * ring).epsilon(roundOff));
}

TEST_CASE("friction sticks below mu N and slips at mu N, dissipating mu N per unit slip",
          "[solid][contact][friction]") {
  const double penalty = 1.0e9;
  const double depth = 1.0e-3;
  const double mu = 0.4;
  const double surfaceLength = 3.0;
  Scene scene({-1.0, 2.0}, 0.3, depth);
  ContactModel contact(parameters(penalty, mu));
  contact.setSurface(scene.faces, scene.fragment, scene.nodeCount());
  const double tributary =
      0.5 * (scene.distance(scene.tip, scene.tip + 1) + scene.distance(scene.tip, scene.tip + 2));
  const double kn = penalty * tributary / surfaceLength;
  const double kt = 0.1 * kn;
  const double normal = kn * depth;
  const double stickDistance = mu * normal / kt; // 4 mm

  const double dt = 1.0e-5;
  const double v = 10.0; // m/s, 0.1 mm per step
  const auto tip = 2 * static_cast<std::size_t>(scene.tip);
  double travelled = 0.0;
  bool slipped = false;
  for (int step = 1; step <= 200; ++step) {
    scene.moveWedge(v * dt, v);
    travelled += v * dt;
    const auto f = scene.forces(contact, dt);
    REQUIRE(contact.activeContacts() == 1);
    REQUIRE(f[tip + 1] == Approx(normal).epsilon(roundOff));
    const double stickForce = kt * travelled;
    if (std::abs(stickForce - mu * normal) < 1.0e-9 * mu * normal) {
      continue; // at the limit itself round-off decides between stick and slip
    }
    if (stickForce < mu * normal) {
      // Stick: the spring force opposes the relative displacement, nothing is dissipated (the
      // trapezoidal work of a linear spring equals its energy; round-off of the ~100 J terms).
      CHECK(f[tip] == Approx(-kt * travelled).epsilon(1.0e-9));
      CHECK(std::abs(contact.frictionDissipated()) < roundOff * mu * normal * stickDistance);
    } else {
      slipped = true;
      CHECK(f[tip] == Approx(-mu * normal).epsilon(roundOff));
      if (step == 100) {
        // A second evaluation at the same positions (the solver does that after inserting a
        // crack) adds no slip: same force, same dissipation.
        const double before = contact.frictionDissipated();
        const auto again = scene.forces(contact, dt);
        CHECK(again == f);
        CHECK(contact.frictionDissipated() == before);
      }
      // Dissipated: mu N times the slip, i.e. the travel less the elastic stick displacement.
      CHECK(contact.frictionDissipated() ==
            Approx(mu * normal * (travelled - stickDistance)).epsilon(1.0e-9));
      // Stored: the normal spring and the stick spring at its limit.
      CHECK(contact.penaltyEnergy() ==
            Approx(0.5 * normal * depth + 0.5 * mu * normal * mu * normal / kt).epsilon(roundOff));
    }
  }
  REQUIRE(slipped);
  // Lifting the wedge off releases the stick spring, whose energy was the work of the stick phase,
  // mu N x stickDistance / 2: the whole frictional work, mu N (travel - stickDistance / 2), is gone.
  scene.moveWedge(0.0, 0.0);
  for (std::size_t n : {tip + 1, tip + 3, tip + 5}) {
    scene.positions[n] += 2.0 * depth;
  }
  const auto f = scene.forces(contact, dt);
  CHECK(contact.activeContacts() == 0);
  CHECK(f[tip] == 0.0);
  CHECK(contact.frictionDissipated() ==
        Approx(mu * normal * (travelled - 0.5 * stickDistance)).epsilon(1.0e-9));
  CHECK(contact.penaltyEnergy() == 0.0);
}

TEST_CASE("the stick state is kept across face joints and surface updates", "[solid][contact][friction]") {
  const double penalty = 1.0e9;
  const double depth = 1.0e-3;
  // A's surface: two faces of 1.5 m joined at x = 0.5; the tip slides from x = 0.3 to 0.7 in
  // steps that never put the joint node inside the wedge (it would then push on the flanks).
  Scene scene({-1.0, 0.5, 2.0}, 0.301, depth);
  const double tributary =
      0.5 * (scene.distance(scene.tip, scene.tip + 1) + scene.distance(scene.tip, scene.tip + 2));
  const double kn = penalty * tributary / 1.5;
  const double kt = 0.1 * kn;
  const double normal = kn * depth;
  const auto tip = 2 * static_cast<std::size_t>(scene.tip);
  const double dt = 1.0e-5;
  const double du = 2.0e-3;

  SECTION("sticking: the spring force grows linearly straight through the joint") {
    ContactModel contact(parameters(penalty, 100.0));
    contact.setSurface(scene.faces, scene.fragment, scene.nodeCount());
    double travelled = 0.0;
    for (int step = 1; step <= 200; ++step) {
      scene.moveWedge(du, du / dt);
      travelled += du;
      if (step == 120) {
        // A topology update with the same faces in another order keeps the stick springs.
        std::vector<Face> faces(scene.faces.rbegin(), scene.faces.rend());
        std::vector<int> fragment(scene.fragment.rbegin(), scene.fragment.rend());
        contact.setSurface(faces, fragment, scene.nodeCount());
      }
      const auto f = scene.forces(contact, dt);
      REQUIRE(contact.activeContacts() == 1);
      CHECK(f[tip] == Approx(-kt * travelled).epsilon(1.0e-9));
    }
    CHECK(scene.x(scene.tip) > 0.6);
    CHECK(std::abs(contact.frictionDissipated()) < roundOff * kt * travelled * travelled);
  }
  SECTION("slipping: the friction force stays mu N through the joint") {
    const double mu = 0.3;
    ContactModel contact(parameters(penalty, mu));
    contact.setSurface(scene.faces, scene.fragment, scene.nodeCount());
    for (int step = 1; step <= 200; ++step) {
      scene.moveWedge(du, du / dt);
      const auto f = scene.forces(contact, dt);
      REQUIRE(contact.activeContacts() == 1);
      if (step * du * kt > mu * normal) {
        CHECK(f[tip] == Approx(-mu * normal).epsilon(roundOff));
      }
    }
  }
}

TEST_CASE("contact stiffness bound and stable step", "[solid][contact]") {
  const double penalty = 3.0e9;
  Scene scene({0.0, 1.0}, 0.3, 1.0e-3);
  ContactModel contact(parameters(penalty));
  contact.setSurface(scene.faces, scene.fragment, scene.nodeCount());
  // Gershgorin bound 4 penalty * tributary / shortest own face, largest at the wedge's top nodes.
  const double flank = scene.distance(scene.tip, scene.tip + 1);
  const double top = scene.distance(scene.tip + 1, scene.tip + 2);
  const double expected = 4.0 * penalty * 0.5 * (flank + top) / std::min(flank, top);
  CHECK(contact.maxNodalStiffness(scene.positions) == Approx(expected).epsilon(roundOff));
  CHECK(contact.maxNodalStiffness() == 0.0); // nothing evaluated yet
  (void)scene.forces(contact);
  CHECK(contact.maxNodalStiffness() == Approx(expected).epsilon(roundOff));
  // Each surface node's row bound, added to what the array holds; the largest is the bound above.
  std::vector<double> rowBound(scene.nodeCount(), 1.0);
  contact.addNodalStiffness(scene.positions, rowBound);
  CHECK(*std::max_element(rowBound.begin(), rowBound.end()) == Approx(expected + 1.0).epsilon(roundOff));
  CHECK(rowBound[static_cast<std::size_t>(scene.tip + 1)] == Approx(expected + 1.0).epsilon(roundOff));
}

TEST_CASE("contact rejects bad parameters and surfaces", "[solid][contact]") {
  CHECK_THROWS_AS(ContactModel(parameters(-1.0)), blast::Error);
  CHECK_THROWS_AS(ContactModel(parameters(1.0, -0.1)), blast::Error);
  ContactParameters p = parameters(1.0);
  p.tangentialStiffnessRatio = 0.0;
  CHECK_THROWS_AS(ContactModel(p), blast::Error);
  ContactModel contact(parameters(1.0e9));
  CHECK_THROWS_AS(contact.setSurface({Face{0, 5}}, {0}, 3), blast::Error);
  CHECK_THROWS_AS(contact.setSurface({Face{1, 1}}, {0}, 3), blast::Error);
  CHECK_THROWS_AS(contact.setSurface({Face{0, 1}}, {}, 3), blast::Error);
  contact.setSurface({Face{0, 1}, Face{2, 3}}, {0, 1}, 4);
  std::vector<double> x{0.0, 0.0, 1.0, 0.0, std::nan(""), 0.0, 1.0, 1.0};
  std::vector<double> v(8, 0.0), f(8, 0.0);
  CHECK_THROWS_AS(contact.addForces(x, v, 1.0e-6, f), blast::SolverError);
  CHECK_THROWS_AS(contact.addForces(std::span<const double>(x).first(4), v, 1.0e-6, f), blast::Error);
  // A surface large enough for the solid's threads: the message names the first bad node.
  ContactModel large(parameters(1.0e9));
  std::vector<Face> faces;
  std::vector<double> positions;
  for (int k = 0; k < 5000; ++k) {
    faces.push_back(Face{2 * k, 2 * k + 1});
    positions.insert(positions.end(), {0.01 * k, 0.0, 0.01 * k + 0.005, 0.0});
  }
  large.setSurface(faces, std::vector<int>(faces.size(), 0), 10000);
  positions[2 * 7001] = std::nan("");
  positions[2 * 3001 + 1] = std::numeric_limits<double>::infinity();
  const std::vector<double> still(positions.size(), 0.0);
  std::vector<double> forces(positions.size(), 0.0);
  CHECK_THROWS_WITH(large.addForces(positions, still, 1.0e-6, forces),
                    Catch::Contains("node 3001 has a non-finite position"));
}

TEST_CASE("a node split at a crack mouth is not paired with its twin's neighbouring face",
          "[solid][contact]") {
  // Body A: face 1 -> 0 along y = 0 (material below). Node 2 is a copy of node 1 (a crack from
  // node 1 runs down along the face 2 -> 3); it sits just behind face 0's line near node 1.
  const std::vector<Face> faces{{0, 1}, {2, 3}};
  const std::vector<int> fragment{0, 1};
  const std::vector<int> original{0, 1, 1, 3};
  const std::vector<double> v(8, 0.0);
  auto activeWith = [&](std::vector<double> positions, bool twins) {
    ContactModel contact(parameters(1.0e9));
    contact.setSurface(faces, fragment, 4, twins ? std::span<const int>(original) : std::span<const int>());
    std::vector<double> f(8, 0.0);
    contact.addForces(positions, v, 1.0e-6, f);
    return contact.activeContacts();
  };
  // At the split apex, 56 degrees off the face: being behind the face says nothing.
  const std::vector<double> atApex{1.0, 0.0, 0.0, 0.0, 0.002, -0.003, 0.0, -1.0};
  CHECK(activeWith(atApex, false) == 1); // without the original ids it is taken for a penetration
  CHECK(activeWith(atApex, true) == 0);
  // Slid 0.2 along the face, 0.3 degrees below it: a fragment's corner entering the face.
  const std::vector<double> slid{1.0, 0.0, 0.0, 0.0, 0.2, -0.001, 0.2, -1.0};
  CHECK(activeWith(slid, true) == 1);
}

TEST_CASE("a pair exposed already deep inside a face stores no energy from nothing", "[solid][contact]") {
  // The wedge's tip is 10 mm deep in A (1 % of the face, 100x a penalty penetration here) when A's
  // face comes onto the surface (a crack exposing it): only the further penetration is resisted.
  const double penalty = 2.0e10;
  const double exposedDepth = 1.0e-2;
  Scene scene({0.0, 1.0}, 0.3, exposedDepth);
  ContactModel contact(parameters(penalty));
  const std::vector<Face> wedgeFaces(scene.faces.begin() + 1, scene.faces.end());
  contact.setSurface(wedgeFaces, std::vector<int>(wedgeFaces.size(), 1), scene.nodeCount());
  scene.forces(contact);
  contact.setSurface(scene.faces, scene.fragment, scene.nodeCount());
  auto f = scene.forces(contact);
  CHECK(contact.activeContacts() == 0);
  CHECK(contact.penaltyEnergy() == 0.0);
  CHECK(std::all_of(f.begin(), f.end(), [](double x) { return x == 0.0; }));

  const double further = 1.0e-4;
  scene.positions[2 * static_cast<std::size_t>(scene.tip) + 1] -= further;
  f = scene.forces(contact);
  const double tributary =
      0.5 * (scene.distance(scene.tip, scene.tip + 1) + scene.distance(scene.tip, scene.tip + 2));
  const double expected = penalty * further / 1.0 * tributary;
  // The further depth is a difference of O(1e-2) coordinates: round-off 1e-16 / 1e-4 ~ 1e-12, so
  // 1e-9 is loose yet fails if any of the exposed 10 mm counted (100x the force).
  CHECK(contact.activeContacts() == 1);
  CHECK(f[2 * static_cast<std::size_t>(scene.tip) + 1] == Approx(expected).epsilon(1.0e-9));
  CHECK(contact.penaltyEnergy() == Approx(0.5 * expected * further).epsilon(1.0e-9));
}

TEST_CASE("a node sliding onto a face from beside it, already behind its line, stores no energy "
          "from nothing",
          "[solid][contact]") {
  // A: one face from (1, 0) to (0, 0), material below. B: a small triangle whose tip lies 50 mm
  // behind the line of A's face (5 % of it, 500x a penalty penetration here) but beside the face,
  // so not in contact. B then slides along x under the face at that depth (a corner that got
  // behind a face where that face's neighbour does not see it). Only the depth the tip gains after
  // entering is resisted: a spring born 50 mm deep would store ~1e6 J from nothing.
  const double penalty = 2.0e10;
  std::vector<double> positions{1.0, 0.0, 0.0, 0.0, -0.05, -0.05, -0.03, -0.04, -0.07, -0.04};
  const std::vector<Face> faces{{0, 1}, {2, 3}, {3, 4}, {4, 2}};
  const std::vector<int> fragment{0, 1, 1, 1};
  const int tip = 2;
  std::vector<double> velocities(positions.size(), 0.0);
  ContactModel contact(parameters(penalty));
  contact.setSurface(faces, fragment, positions.size() / 2);
  std::vector<double> f(positions.size(), 0.0);
  contact.addForces(positions, velocities, 1.0e-6, f);
  REQUIRE(contact.activeContacts() == 0);
  for (int step = 0; step < 30; ++step) {
    for (int n = 2; n < 5; ++n) {
      positions[2 * static_cast<std::size_t>(n)] += 0.005; // 5 mm a step: below the search buffer
    }
    std::fill(f.begin(), f.end(), 0.0);
    contact.addForces(positions, velocities, 1.0e-6, f);
    CHECK(contact.penaltyEnergy() == 0.0);
    CHECK(std::all_of(f.begin(), f.end(), [](double x) { return x == 0.0; }));
  }
  REQUIRE(positions[2 * tip] > 0.05); // the whole of B is now under the face

  const double further = 1.0e-4;
  positions[2 * tip + 1] -= further;
  std::fill(f.begin(), f.end(), 0.0);
  contact.addForces(positions, velocities, 1.0e-6, f);
  const auto length = [&](int m, int n) {
    return std::hypot(positions[2 * static_cast<std::size_t>(m)] - positions[2 * static_cast<std::size_t>(n)],
                      positions[2 * static_cast<std::size_t>(m) + 1] -
                          positions[2 * static_cast<std::size_t>(n) + 1]);
  };
  const double tributary = 0.5 * (length(2, 3) + length(2, 4));
  const double expected = penalty * further / 1.0 * tributary;
  // As in the exposed-pair case above: 1e-9 is loose for the round-off of a 1e-4 difference of
  // O(1e-2) coordinates, yet fails if any of the 50 mm counted (500x the force).
  CHECK(contact.activeContacts() == 1);
  CHECK(f[2 * tip + 1] == Approx(expected).epsilon(1.0e-9));
  CHECK(contact.penaltyEnergy() == Approx(0.5 * expected * further).epsilon(1.0e-9));
}

TEST_CASE("a node deeper than the penetration cap stores no energy when the face stretches past it",
          "[solid][contact]") {
  // The tip is 0.31 of the face length behind it: beyond maxPenetrationRatio (0.3), i.e. taken as
  // the face's own body. The face then stretches by 10 % (a fragment's face lengthening as it
  // strains), so the cap grows past the tip's depth: the pair must not be born 0.31 m compressed.
  const double penalty = 2.0e10;
  const double depth = 0.31;
  Scene scene({0.0, 1.0}, 0.5, depth);
  ContactModel contact(parameters(penalty));
  REQUIRE(contact.parameters().maxPenetrationRatio == 0.3);
  contact.setSurface(scene.faces, scene.fragment, scene.nodeCount());
  scene.forces(contact);
  REQUIRE(contact.activeContacts() == 0);
  // Node 1 is A's node at x = 0 (the faces of A run in -x); pull node 0 (x = 1) out in 1 mm steps.
  for (int step = 0; step < 100; ++step) {
    scene.positions[0] += 0.001;
    const auto f = scene.forces(contact);
    CHECK(contact.penaltyEnergy() == 0.0);
    CHECK(std::all_of(f.begin(), f.end(), [](double x) { return x == 0.0; }));
  }
  REQUIRE(depth < contact.parameters().maxPenetrationRatio * scene.distance(0, 1));
}

TEST_CASE("a node pressed deep into a face keeps its normal force when it slides onto the next face",
          "[solid][contact]") {
  // The tip is 5 mm deep (above the depth from which a pair already behind a face gets an
  // allowance) in A's face [0, 1] and slides across the joint at x = 1 onto the face [1, 2]: it was
  // behind that face's line before, but its depth was being resisted by the face it came from.
  const double penalty = 2.0e10;
  const double depth = 5.0e-3;
  Scene scene({0.0, 1.0, 2.0}, 0.91, depth);
  ContactModel contact(parameters(penalty));
  contact.setSurface(scene.faces, scene.fragment, scene.nodeCount());
  const double tributary =
      0.5 * (scene.distance(scene.tip, scene.tip + 1) + scene.distance(scene.tip, scene.tip + 2));
  const double expected = penalty * depth / 1.0 * tributary;
  for (int step = 0; step < 6; ++step) {
    // 20 mm a step: the tip goes 0.91, ..., 1.01, 1.03, never within 2.5 mm of the joint, where
    // A's node at x = 1 would be inside the thin wedge.
    const auto f = scene.forces(contact);
    CHECK(contact.activeContacts() == 1);
    // Exact geometry (y = 0 faces of length 1, a translated wedge): round-off only.
    CHECK(f[2 * static_cast<std::size_t>(scene.tip) + 1] == Approx(expected).epsilon(1.0e-9));
    scene.moveWedge(0.02, 0.0);
  }
  REQUIRE(scene.x(scene.tip) > 1.0);
}

TEST_CASE("a surface change is searched around what changed and finds what a full search finds",
          "[solid][contact]") {
  // A's surface of ten 1 m faces; the wedge's tip 1 mm into the face under x = 0.5, which appears
  // with a surface change (a crack's side handed over to contact). The faces run from x = 5 down,
  // so face 4 joins x = 1 to x = 0.
  std::vector<double> surface;
  for (int i = -5; i <= 5; ++i) {
    surface.push_back(i);
  }
  Scene scene(surface, 0.5, 1.0e-3);
  const std::size_t under = 4;
  std::vector<Face> without = scene.faces;
  std::vector<int> withoutFragment = scene.fragment;
  without.erase(without.begin() + static_cast<std::ptrdiff_t>(under));
  withoutFragment.erase(withoutFragment.begin() + static_cast<std::ptrdiff_t>(under));

  ContactModel changed(parameters(1.0e9));
  changed.setSurface(without, withoutFragment, scene.nodeCount());
  (void)scene.forces(changed);
  CHECK(changed.activeContacts() == 0);
  changed.setSurface(scene.faces, scene.fragment, scene.nodeCount());
  ContactModel fresh(parameters(1.0e9));
  fresh.setSurface(scene.faces, scene.fragment, scene.nodeCount());
  // The tip pressed deeper step by step: the pair is new to both (its depth at the change is
  // allowed), and both resist what it gains from then on, with equal forces on every node.
  for (int step = 0; step < 4; ++step) {
    const auto f = scene.forces(changed);
    const auto g = scene.forces(fresh);
    CHECK(changed.activeContacts() == fresh.activeContacts());
    const double scale = std::max(1.0, *std::max_element(g.begin(), g.end(), [](double a, double b) {
                                    return std::abs(a) < std::abs(b);
                                  }));
    for (std::size_t i = 0; i < f.size(); ++i) {
      CHECK(f[i] == Approx(g[i]).margin(roundOff * std::abs(scale)));
    }
    scene.positions[2 * static_cast<std::size_t>(scene.tip) + 1] -= 1.0e-4;
  }
  CHECK(fresh.activeContacts() == 1);
  CHECK(changed.searches() == 1);        // the full search at the first call only
  CHECK(changed.partialSearches() == 1); // and one around the face that appeared
}
