// Contact inside the whole FEM/DEM solver: a block sliding down an incline and two colliding bodies.
#include <blast/io/InputNode.h>
#include <blast/solid/ContactModel.h>
#include <blast/solid/Fragments.h>
#include <blast/solid/Mesh.h>
#include <blast/solid/SolidModel.h>
#include <blast/solid/SolidRun.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

using namespace blast::solid;

namespace {

Mesh renamed(Mesh mesh, const std::string &prefix) {
  for (auto &name : mesh.groupNames) {
    name = prefix + name;
  }
  return mesh;
}

SolidSettings rubberySettings(double friction) {
  SolidSettings settings;
  settings.material.density = 1000.0;
  settings.material.youngsModulus = 1.0e8;
  settings.material.poissonRatio = 0.25;
  settings.contact.enabled = true;
  settings.contact.penaltyFactor = 10.0;
  settings.contact.friction = friction;
  // Penalty impacts are resolved in a few steps, where the energy error of central differences
  // grows like (omega dt)^2: at the default safety 0.5 the collisions below miss the balance by
  // 1.5-2 %, at 0.25 by < 0.5 %.
  settings.timeStepSafety = 0.25;
  return settings;
}

struct Motion {
  double mass = 0.0;
  double x = 0.0, y = 0.0;   // centre of mass
  double vx = 0.0, vy = 0.0; // its velocity
};

Motion motionOf(const SolidModel &model, std::size_t firstNode, std::size_t endNode) {
  Motion m;
  const auto x = model.positions();
  const auto v = model.velocities();
  const auto mass = model.masses();
  for (std::size_t n = firstNode; n < endNode; ++n) {
    m.mass += mass[n];
    m.x += mass[n] * x[2 * n];
    m.y += mass[n] * x[2 * n + 1];
    m.vx += mass[n] * v[2 * n];
    m.vy += mass[n] * v[2 * n + 1];
  }
  m.x /= m.mass;
  m.y /= m.mass;
  m.vx /= m.mass;
  m.vy /= m.mass;
  return m;
}

// Least-squares fit of s(t) = s0 + v0 t + a t^2 / 2; returns a.
double fittedAcceleration(const std::vector<double> &t, const std::vector<double> &s) {
  // Normal equations of the quadratic fit (3 x 3), solved by Cramer's rule.
  double S[5] = {0, 0, 0, 0, 0}, R[3] = {0, 0, 0};
  for (std::size_t i = 0; i < t.size(); ++i) {
    double p = 1.0;
    for (int k = 0; k < 5; ++k) {
      S[k] += p;
      if (k < 3) {
        R[k] += p * s[i];
      }
      p *= t[i];
    }
  }
  auto det3 = [](double a, double b, double c, double d, double e, double f, double g, double h, double k) {
    return a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g);
  };
  const double D = det3(S[0], S[1], S[2], S[1], S[2], S[3], S[2], S[3], S[4]);
  const double D2 = det3(S[0], S[1], R[0], S[1], S[2], R[1], S[2], S[3], R[2]);
  return 2.0 * D2 / D;
}

// A 0.2 m square block resting on a fixed 3 m x 0.2 m base, gravity tilted by theta: the same as
// a block on an incline of angle theta. Returns the block's fitted acceleration along the base.
struct InclineRun {
  double acceleration = 0.0;
  double travelled = 0.0;
  double travelledAtHalfTime = 0.0;
  double energyError = 0.0;
  double frictionDissipated = 0.0;
  double minimumCentreHeight = 1.0;
};

InclineRun slide(double theta, double friction, double duration, double damping = 0.0) {
  const double g = 9.81;
  Mesh mesh = Mesh::rectangle(0.0, -0.2, 3.0, 0.2, 60, 4);
  const std::size_t baseNodes = mesh.nodeCount();
  mesh.append(renamed(Mesh::rectangle(0.4, 0.0, 0.2, 0.2, 4, 4), "block_"));
  const std::size_t allNodes = mesh.nodeCount();
  SolidSettings settings = rubberySettings(friction);
  settings.gravity = {g * std::sin(theta), -g * std::cos(theta)};
  settings.massDamping = damping;
  SolidModel model(std::move(mesh), settings);
  model.addVelocityCondition(VelocityCondition::fixed("bottom"));

  InclineRun run;
  const Motion start = motionOf(model, baseNodes, allNodes);
  std::vector<double> times, along;
  const int samples = 200;
  for (int k = 1; k <= samples; ++k) {
    model.advanceTo(duration * k / samples);
    const Motion now = motionOf(model, baseNodes, allNodes);
    run.minimumCentreHeight = std::min(run.minimumCentreHeight, now.y);
    // Skip the first tenth: the block settles onto the base (a few normal oscillations).
    if (k == samples / 2) {
      run.travelledAtHalfTime = now.x - start.x;
    }
    if (k > samples / 10) {
      times.push_back(model.time());
      along.push_back(now.x - start.x);
    }
  }
  run.acceleration = fittedAcceleration(times, along);
  run.travelled = along.back();
  const auto energy = model.energies();
  run.energyError = energy.relativeError();
  run.frictionDissipated = energy.frictionDissipated;
  return run;
}

} // namespace

TEST_CASE("block sliding on an incline accelerates at g (sin theta - mu cos theta)",
          "[solid][contact][integration]") {
  const double g = 9.81;
  const double theta = std::numbers::pi / 6.0;
  const double mu = 0.3;
  const InclineRun run = slide(theta, mu, 0.25);
  const double expected = g * (std::sin(theta) - mu * std::cos(theta)); // 2.356 m/s^2
  INFO("fitted acceleration " << run.acceleration << " m/s^2, expected " << expected);
  // 2 %: the block rocks on its penalty springs and vibrates elastically (it starts unsettled),
  // which modulates the normal force; the least-squares fit over 0.225 s averages that out to
  // well below this. A friction law off by a factor (e.g. both passes adding friction twice, or
  // stick springs reset at every face joint) moves the result by more than 10 %.
  CHECK(run.acceleration == Approx(expected).epsilon(0.02));
  CHECK(run.travelled > 0.05);
  // The block rests on the base: its centre stays at its height (0.1 m) less a small penetration.
  CHECK(run.minimumCentreHeight > 0.1 - 1.0e-3);
  CHECK(run.frictionDissipated > 0.0);
  // Energy balance with friction: gravity work = kinetic + strain + contact stored + dissipated.
  CHECK(run.energyError < 0.01);
}

TEST_CASE("block on an incline without friction accelerates at g sin theta",
          "[solid][contact][integration]") {
  const double theta = 0.2;
  const InclineRun run = slide(theta, 0.0, 0.2);
  // 1 %: as above, without the friction modulation.
  CHECK(run.acceleration == Approx(9.81 * std::sin(theta)).epsilon(0.01));
  CHECK(run.frictionDissipated == 0.0);
  CHECK(run.energyError < 0.01);
}

TEST_CASE("block on an incline with friction above tan theta sticks", "[solid][contact][integration]") {
  const double theta = std::numbers::pi / 6.0; // tan theta = 0.577
  // Gravity is switched on at t = 0, so both bodies ring; undamped, that ringing unloads contacts
  // and lets the block ratchet down. Mass damping (100 1/s) lets it settle in ~20 ms; the same
  // damping with friction below tan theta still slides (the control, terminal velocity 2.4 cm/s).
  const InclineRun stuck = slide(theta, 0.8, 0.2, 100.0);
  const InclineRun control = slide(theta, 0.3, 0.2, 100.0);
  INFO("stuck: " << stuck.travelledAtHalfTime << " m at 0.1 s, " << stuck.travelled << " m at 0.2 s; control "
                 << control.travelledAtHalfTime << " m, " << control.travelled << " m");
  CHECK(control.travelled - control.travelledAtHalfTime > 2.0e-3);
  // Settling creep while the ringing decays: well under a tenth of the control's travel.
  CHECK(stuck.travelled < 0.1 * control.travelled);
  // Once settled it is held: over the second 0.1 s it moves less than 1 um (the stick springs'
  // elastic give is m g sin theta / sum k_t ~ 0.2 um), against 2.4 mm for the control.
  CHECK(std::abs(stuck.travelled - stuck.travelledAtHalfTime) < 1.0e-6);
  CHECK(stuck.energyError < 0.01);
}

TEST_CASE("two colliding bodies conserve momentum and do not interpenetrate",
          "[solid][contact][integration]") {
  const double v0 = 2.0;
  const double friction = GENERATE(0.0, 0.5);
  const double offset = GENERATE(0.0, 0.1); // head-on, or off-centre (corner on face)
  const int cells = 6;
  const double side = 0.3;
  const double h = side / cells;
  Mesh mesh = Mesh::rectangle(0.0, 0.0, side, side, cells, cells);
  const std::size_t first = mesh.nodeCount();
  // A gap of half an element; the second body is shifted up by `offset`.
  mesh.append(renamed(Mesh::rectangle(side + 0.5 * h, offset, side, side, cells, cells), "b_"));
  const std::size_t all = mesh.nodeCount();
  SolidModel model(std::move(mesh), rubberySettings(friction));
  for (std::size_t n = 0; n < all; ++n) {
    model.setNodeVelocity(n, n < first ? v0 : -v0, n < first ? 0.0 : 0.3 * v0);
  }
  const Motion a0 = motionOf(model, 0, first);
  const Motion b0 = motionOf(model, first, all);
  const double px0 = a0.mass * a0.vx + b0.mass * b0.vx;
  const double py0 = a0.mass * a0.vy + b0.mass * b0.vy;
  const double scale = a0.mass * v0 + b0.mass * v0; // momentum magnitude exchanged

  // Nodes of A's right side and B's left side (x = side, x = side + h/2 initially).
  const auto x0 = model.positions();
  std::vector<std::size_t> right, left;
  for (std::size_t n = 0; n < all; ++n) {
    if (n < first && std::abs(x0[2 * n] - side) < 1e-9) {
      right.push_back(n);
    }
    if (n >= first && std::abs(x0[2 * n] - side - 0.5 * h) < 1e-9) {
      left.push_back(n);
    }
  }
  REQUIRE(right.size() == cells + 1);
  double worstPenetration = 0.0;
  bool touched = false;
  const double end = 2.0 * (0.5 * h / (2.0 * v0)) + 4.0 * side / 400.0; // well past the bounce
  while (model.time() < end) {
    model.step();
    const auto x = model.positions();
    // Penetration of a node of one body into the other body's side: both sides stay nearly
    // straight and vertical during this impact, so compare a node with the other side's nodes
    // at overlapping heights (linear interpolation between the two neighbours).
    auto depthInto = [&](std::size_t node, const std::vector<std::size_t> &side_, double sign) {
      const double y = x[2 * node + 1];
      double worst = 0.0;
      for (std::size_t k = 0; k + 1 < side_.size(); ++k) {
        const double ya = x[2 * side_[k] + 1], yb = x[2 * side_[k + 1] + 1];
        if ((y - ya) * (y - yb) <= 0.0 && ya != yb) {
          const double s = (y - ya) / (yb - ya);
          const double xs = (1 - s) * x[2 * side_[k]] + s * x[2 * side_[k + 1]];
          worst = std::max(worst, sign * (x[2 * node] - xs));
        }
      }
      return worst;
    };
    for (std::size_t n : left) {
      worstPenetration = std::max(worstPenetration, depthInto(n, right, -1.0));
    }
    for (std::size_t n : right) {
      worstPenetration = std::max(worstPenetration, depthInto(n, left, 1.0));
    }
    touched = touched || model.contact()->activeContacts() > 0;
    const Motion a = motionOf(model, 0, first);
    const Motion b = motionOf(model, first, all);
    // Contact forces are equal and opposite by construction (Newton's third law per node-face
    // pair): total momentum is constant to round-off over the thousands of steps.
    REQUIRE(std::abs(a.mass * a.vx + b.mass * b.vx - px0) < 1.0e-10 * scale);
    REQUIRE(std::abs(a.mass * a.vy + b.mass * b.vy - py0) < 1.0e-10 * scale);
  }
  REQUIRE(touched);
  const Motion a = motionOf(model, 0, first);
  const Motion b = motionOf(model, first, all);
  INFO("friction " << friction << ", offset " << offset << ", worst penetration " << worstPenetration
                   << " m");
  // The first nodes to touch meet like two lumped masses m ~ rho h^2 / 2 on the two-pass penalty
  // spring 2 k_n (k_n ~ 10 E per unit thickness): overlap ~ v_rel sqrt(m / (2 k_n)) = 1e-4 m,
  // 0.2 % of an element. 1 % of an element allows 5x that and still fails if contact were lost
  // or far too soft.
  CHECK(worstPenetration < 0.01 * h);
  // They bounced: A now moves left (or at least no longer right at v0), B right.
  CHECK(a.vx < 0.5 * v0);
  CHECK(b.vx > -0.5 * v0);
  CHECK(model.energies().relativeError() < 0.01);
}

TEST_CASE("crack faces pushed back together do not interpenetrate", "[solid][contact][integration]") {
  // A bar pulled at its right end until it breaks through, then pushed back: the crack faces of
  // the two fragments close and must carry the compression by contact.
  const double h = 0.05;
  Mesh mesh = Mesh::rectangle(0.0, 0.0, 1.0, 0.1, 20, 2);
  SolidSettings settings;
  settings.material.density = 2400.0;
  settings.material.youngsModulus = 2.0e10;
  settings.material.poissonRatio = 0.1;
  settings.fracture.enabled = true;
  settings.fracture.tensileStrength = 1.0e6;
  settings.fracture.fractureEnergy = 10.0; // critical opening 2 G_f / f_t = 20 um
  settings.contact.enabled = true;
  settings.contact.penaltyFactor = 10.0;
  settings.timeStepSafety = 0.25;
  SolidModel model(std::move(mesh), settings);
  const double v0 = 0.1, reverse = 1.0e-3;
  model.addVelocityCondition(VelocityCondition::fixed("left"));
  VelocityCondition pull{"right", [=](double t) { return t < reverse ? v0 : -v0; }, std::nullopt};
  model.addVelocityCondition(pull);

  bool separated = false;
  double worstClosure = 0.0; // most negative opening once the faces are contact faces
  double widest = 0.0;
  double worstSliding = 0.0;
  int closingSteps = 0, contactSteps = 0; // in the last quarter, while pushed back
  while (model.time() < 2.0 * reverse) {
    model.step();
    if (model.time() > 1.5 * reverse) {
      ++closingSteps;
      contactSteps += model.contact()->activeContacts() > 0 ? 1 : 0;
    }
    for (const CrackFace &face : model.crackNetwork().faces) {
      if (face.separated) {
        separated = true;
        widest = std::max({widest, face.opening[0], face.opening[1]});
        worstClosure = std::min({worstClosure, face.opening[0], face.opening[1]});
        worstSliding = std::max({worstSliding, std::abs(face.sliding[0]), std::abs(face.sliding[1])});
      }
    }
  }
  REQUIRE(separated);
  // Fragments from the current topology: cracked edges still held by cohesion join their two
  // triangles (found by their node pairs). Separations only ever add fragments, and the solver's
  // own ids are refreshed when it rebuilds the contact surface, so they may lag behind the
  // separations of the last step: never more than the current count.
  std::map<std::pair<int, int>, int> triangleOfEdge;
  const auto triangles = model.triangles();
  auto key = [](int a, int b) { return std::pair<int, int>{std::min(a, b), std::max(a, b)}; };
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      triangleOfEdge[key(triangles[t][k], triangles[t][(k + 1) % 3])] = static_cast<int>(t);
    }
  }
  std::vector<std::array<int, 2>> cohesive;
  for (const CrackFace &face : model.crackNetwork().faces) {
    if (!face.separated) {
      cohesive.push_back({triangleOfEdge.at(key(face.sideA[0], face.sideA[1])),
                          triangleOfEdge.at(key(face.sideB[0], face.sideB[1]))});
    }
  }
  const auto fragments = Fragments::compute(triangles, {}, model.nodeCount(), cohesive);
  const auto &solverIds = model.triangleFragments();
  const auto solverCount =
      static_cast<std::size_t>(*std::max_element(solverIds.begin(), solverIds.end()) + 1);
  INFO("solver fragments " << solverCount);
  CHECK(fragments.count() >= solverCount);
  CHECK(solverCount >= 2);
  INFO("fragments " << fragments.count() << ", widest opening " << widest << " m, worst closure "
                    << worstClosure << " m, worst sliding " << worstSliding << " m, cracks "
                    << model.crackNetwork().cracks.size() << " m, contacts "
                    << model.contact()->activeContacts());
  CHECK(fragments.count() >= 2); // broke through: the crack nodes were split
  CHECK(widest > 1.0e-4);        // opened well past the critical opening before closing
  // Pressed together while pushed back: the stiff faces bounce, so contact comes and goes (active
  // in 19-24 % of the last quarter's steps as measured); a tenth fails if the faces never meet.
  INFO("contact in " << contactSteps << " of the last " << closingSteps << " steps");
  CHECK(contactSteps * 10 >= closingSteps);
  // Flat faces pressed together overlap by p h / (10 E) ~ 2e-7 m (p ~ rho c v = 0.7 MPa); the
  // worst measured, 1-2e-5 m (2-4e-4 h), is where a wedge fragment's corner meets a face end at a
  // crack branch (corner contact, resolved by one node). A thousandth of an element allows 2.5x
  // that and fails if crack faces passed through each other (opening ~ -h).
  CHECK(worstClosure > -1.0e-3 * h);
}

TEST_CASE("a small block shattered by a borehole pulse keeps its energy balance with contact",
          "[solid][contact][integration]") {
  // Example 3 scaled down (a 0.6 m block, a 0.3 m x 1 cm slot, ~1000 triangles) under the same
  // pulse to 300 MPa in 20 us: by 0.3 ms it has hundreds of failed edges and many fragments of one
  // or two triangles, whose corners get behind the line of a face beside it or deeper than the
  // penetration cap. When such a pair came into contact at that depth (its spring born up to 0.3
  // face lengths compressed), this run missed the balance by ~150 % by 0.3 ms (0.04 % now).
  const std::string model = R"(
solid:
  analysis: plane_strain
  thickness: 1.0
  mesh:
    block:
      origin: [0.0, 0.0]
      width: 0.6
      height: 0.6
      size: 0.04
      slots:
        - {name: borehole, center: [0.3, 0.3], width: 0.01, height: 0.3, size: 0.01}
  material: {density: 2400.0, youngs_modulus: 2.0e10, poisson_ratio: 0.1}
  fracture: {tensile_strength: 1.0e6, fracture_energy: 110.0, softening: bilinear, initiation: principal_stress}
  contact: {enabled: true, penalty_factor: 10.0, friction: 0.6}
  boundary_conditions:
    - {boundary: bottom, type: roller, normal: y}
    - boundary: borehole
      type: pressure
      pressure: {time: [0.0, 2.0e-5, 1.0e-3], value: [0.0, 3.0e8, 5.0e7]}
)";
  const auto root = blast::io::InputNode::fromString(model, "shattered-block.yaml");
  const auto solid = buildSolidModel(root.child("solid"));
  double worst = 0.0;
  const double interval = 1.0e-5;
  for (int k = 1; k <= 30; ++k) {
    solid->advanceTo(k * interval);
    worst = std::max(worst, solid->energies().relativeError());
  }
  // The run must have shattered the block, or it would not test contact between fragments.
  CHECK(solid->failedEdgeCount() > 1000);
  CHECK(solid->fragments().size() > 200);
  CHECK(solid->contact()->activeContacts() > 0);
  // Central differences with penalty contact and cohesive softening keep the balance to ~0.1 %
  // here (the errors are O((omega dt)^2) per impact); 1 % is the solver's bound for a stable run.
  CHECK(worst < 0.01);
}
