#include "blast/solid/SolidModel.h"

#include "blast/core/Error.h"
#include "blast/core/NumberText.h"
#include "blast/solid/ContactModel.h"
#include "blast/solid/CorotationalTriangle.h"
#include "blast/solid/StableTimeStep.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace blast::solid {
namespace {

constexpr double pi = 3.14159265358979323846;
// Below this many triangles a second thread gains nothing. Example 3's block (4534 triangles) is
// just above: coupled to 1 ms it takes 73 s on two threads against 77 s on one, but solid alone,
// shattered, 8.9 s against 6.4 s for 2 ms (its node copies, two thirds of its nodes, are numbered
// apart from their triangles, and the threads' force buffers then share cache lines all over).
constexpr std::size_t kSmallestThreadedMesh = 4000;

} // namespace

SolidModel::SolidModel(Mesh mesh, SolidSettings settings)
    : mesh_(std::move(mesh)), settings_(std::move(settings)) {
  mesh_.orient();
  if (mesh_.triangles.empty()) {
    throw Error("solid: the mesh has no triangles");
  }
  const auto validMaterial = [](const ElasticMaterial &m) {
    return m.density > 0.0 && m.youngsModulus > 0.0 && m.poissonRatio > -1.0 && m.poissonRatio < 0.5;
  };
  if (!validMaterial(settings_.material)) {
    throw Error("solid: the material needs density > 0, E > 0 and -1 < nu < 0.5");
  }
  if (!(settings_.timeStepSafety > 0.0 && settings_.timeStepSafety <= 1.0)) {
    throw Error("solid: the time step safety factor must be in (0, 1]");
  }
  if (!(settings_.erosionJacobian >= 0.0 && settings_.erosionJacobian < 1.0)) {
    throw Error("solid: the erosion area ratio must be in [0, 1)");
  }
  if (settings_.analysis == Analysis::Axisymmetric) {
    for (std::size_t i = 0; i < mesh_.nodeCount(); ++i) {
      if (mesh_.nodes[2 * i] < -1e-12) {
        throw Error("solid: an axisymmetric mesh needs x = r >= 0 at every node");
      }
    }
  }
  const auto n = mesh_.nodeCount();
  X_ = mesh_.nodes;
  x_ = mesh_.nodes;
  v_.assign(2 * n, 0.0);
  force_.assign(2 * n, 0.0);
  constrainedDof_.assign(2 * n, 0);
  topo_.triangles = mesh_.triangles;

  lame_.push_back(
      {settings_.material.lameLambda(), settings_.material.shearModulus(), settings_.material.density});
  material_.assign(topo_.triangles.size(), 0);
  for (const auto &[name, m] : settings_.regionMaterials) {
    const int group = mesh_.groupId(name);
    if (group < 0) {
      throw Error("solid: no region named '" + name + "' in the mesh");
    }
    if (!validMaterial(m)) {
      throw Error("solid: the material of region '" + name + "' needs density > 0, E > 0 and -1 < nu < 0.5");
    }
    lame_.push_back({m.lameLambda(), m.shearModulus(), m.density});
    for (std::size_t t = 0; t < topo_.triangles.size(); ++t) {
      if (mesh_.triangleRegion[t] == group) {
        material_[t] = static_cast<int>(lame_.size()) - 1;
      }
    }
  }
  if (settings_.fracture.enabled) {
    if (!(settings_.fracture.tensileStrength > 0.0) || !(settings_.fracture.fractureEnergy > 0.0)) {
      throw Error("solid: fracture needs a positive tensile strength and fracture energy");
    }
    stress_.assign(topo_.triangles.size(), {0.0, 0.0, 0.0});
  }
  interfaces_ = CohesiveInterfaces(settings_.fracture);
  eroded_.assign(topo_.triangles.size(), 0);
  int threads = 1;
#ifdef _OPENMP
  threads = settings_.threads > 0 ? settings_.threads : omp_get_max_threads();
  if (topo_.triangles.size() < kSmallestThreadedMesh) {
    threads = 1;
  }
#endif
  threads_ = threads;
  if (threads > 1) {
    threadForces_.assign(static_cast<std::size_t>(threads), std::vector<double>(2 * n, 0.0));
  }
  computeReferenceGeometry();
  topo_ = Topology::build(mesh_);
  recomputeMasses();
  cutJoints();
  updateFragments();
  if (settings_.contact.enabled) {
    ContactParameters p;
    p.penaltyStiffness = settings_.contact.penaltyFactor * settings_.material.youngsModulus;
    p.friction = settings_.contact.friction;
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < topo_.triangles.size(); ++t) {
      smallest = std::min(smallest, std::sqrt(2.0 * std::abs(mesh_.area(t))));
    }
    p.searchBuffer = settings_.contact.searchBuffer > 0.0 ? settings_.contact.searchBuffer : 0.2 * smallest;
    p.axisymmetric = settings_.analysis == Analysis::Axisymmetric;
    p.threads = threads_;
    contact_ = std::make_unique<ContactModel>(p);
    updateContactSurface();
  }
  updateTimeStep();
}

SolidModel::~SolidModel() = default;
SolidModel::SolidModel(SolidModel &&) noexcept = default;
SolidModel &SolidModel::operator=(SolidModel &&) noexcept = default;

void SolidModel::computeReferenceGeometry() {
  const std::size_t nt = topo_.triangles.size();
  inverseShape_.resize(nt);
  volume_.resize(nt);
  inverseRadius3_.assign(nt, 0.0);
  elementTimeStep_ = std::numeric_limits<double>::infinity();
  const bool axisymmetric = settings_.analysis == Analysis::Axisymmetric;
  for (std::size_t t = 0; t < nt; ++t) {
    const auto &tri = topo_.triangles[t];
    const double x0 = X_[2 * tri[0]], y0 = X_[2 * tri[0] + 1];
    const double a11 = X_[2 * tri[1]] - x0, a21 = X_[2 * tri[1] + 1] - y0;
    const double a12 = X_[2 * tri[2]] - x0, a22 = X_[2 * tri[2] + 1] - y0;
    const double det = a11 * a22 - a12 * a21;
    inverseShape_[t] = {a22 / det, -a12 / det, -a21 / det, a11 / det};
    const double area = 0.5 * det;
    if (axisymmetric) {
      const double radius = (X_[2 * tri[0]] + X_[2 * tri[1]] + X_[2 * tri[2]]) / 3.0;
      volume_[t] = 2.0 * pi * radius * area;
      inverseRadius3_[t] = 1.0 / (3.0 * radius);
    } else {
      volume_[t] = settings_.thickness * area;
    }
    double longest = 0.0;
    for (int k = 0; k < 3; ++k) {
      const int p = tri[k], q = tri[(k + 1) % 3];
      longest = std::max(longest, std::hypot(X_[2 * q] - X_[2 * p], X_[2 * q + 1] - X_[2 * p + 1]));
    }
    const auto &m = lame_[material_[t]];
    elementTimeStep_ = std::min(elementTimeStep_, triangleTimeStep(area, longest, m[0], m[1], m[2]));
  }
}

void SolidModel::recomputeMasses() {
  const std::size_t n = topo_.nodeTriangles.size();
  mass_.assign(n, 0.0);
  for (std::size_t t = 0; t < topo_.triangles.size(); ++t) {
    const double share = lame_[material_[t]][2] * volume_[t] / 3.0;
    for (int node : topo_.triangles[t]) {
      mass_[node] += share;
    }
  }
  invMass_.resize(2 * n);
  minimumMass_ = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (!(mass_[i] > 0.0)) {
      throw Error("solid: node " + std::to_string(topo_.meshNode[i]) + " belongs to no triangle");
    }
    invMass_[2 * i] = invMass_[2 * i + 1] = 1.0 / mass_[i];
    minimumMass_ = std::min(minimumMass_, mass_[i]);
  }
}

int SolidModel::boundaryGroup(const std::string &name) const {
  return mesh_.groupId(name);
}

std::array<int, 2> SolidModel::edgeNodes(int triangle, int local) const {
  return {topo_.triangles[triangle][local], topo_.triangles[triangle][(local + 1) % 3]};
}

// ----------------------------------------------------------------------------------------------
// set-up

void SolidModel::addVelocityCondition(const VelocityCondition &condition) {
  const int group = mesh_.groupId(condition.boundary);
  if (group < 0 || topo_.groupFaces[group].empty()) {
    throw Error("solid: no boundary named '" + condition.boundary + "' for a boundary condition");
  }
  std::array<int, 2> function{-1, -1};
  if (condition.velocityX) {
    velocityFunctions_.push_back(*condition.velocityX);
    function[0] = static_cast<int>(velocityFunctions_.size()) - 1;
  }
  if (condition.velocityY) {
    velocityFunctions_.push_back(*condition.velocityY);
    function[1] = static_cast<int>(velocityFunctions_.size()) - 1;
  }
  for (const auto &[t, local] : topo_.groupFaces[group]) {
    for (int node : edgeNodes(t, local)) {
      for (int c = 0; c < 2; ++c) {
        if (function[c] < 0) {
          continue;
        }
        const int dof = 2 * node + c;
        if (constrainedDof_[dof] != 0) {
          // A later condition on a shared corner node replaces the earlier one.
          for (auto &existing : constraints_) {
            if (existing.dof == dof) {
              existing.function = function[c];
            }
          }
          continue;
        }
        constrainedDof_[dof] = 1;
        constraints_.push_back({dof, function[c]});
      }
    }
  }
  applyConstraints(time_);
}

void SolidModel::addPressure(const PressureCondition &condition) {
  const int group = mesh_.groupId(condition.boundary);
  if (group < 0 || topo_.groupFaces[group].empty()) {
    throw Error("solid: no boundary named '" + condition.boundary + "' for a pressure");
  }
  if (!condition.pressure) {
    throw Error("solid: the pressure on '" + condition.boundary + "' has no function");
  }
  surfaceLoads_.addPressure(group, condition.pressure, topo_.groupFaces[group]);
  started_ = false;
}

void SolidModel::addTraction(const TractionCondition &condition) {
  const int group = mesh_.groupId(condition.boundary);
  if (group < 0 || topo_.groupFaces[group].empty()) {
    throw Error("solid: no boundary named '" + condition.boundary + "' for a traction");
  }
  const TimeFunction none = [](double) { return 0.0; };
  surfaceLoads_.addTraction(group, condition.tractionX ? condition.tractionX : none,
                            condition.tractionY ? condition.tractionY : none, topo_.groupFaces[group]);
  started_ = false;
}

void SolidModel::setCrackPressure(FacePressure pressure) {
  surfaceLoads_.setCrackPressure(std::move(pressure));
  started_ = false;
}

void SolidModel::setVelocity(double vx, double vy) {
  for (std::size_t i = 0; i < nodeCount(); ++i) {
    setNodeVelocity(i, vx, vy);
  }
}

void SolidModel::setNodeVelocity(std::size_t node, double vx, double vy) {
  if (node >= nodeCount()) {
    throw Error("solid: node index out of range");
  }
  v_[2 * node] = vx;
  v_[2 * node + 1] = vy;
  if (!started_ && steps_ == 0) {
    initialEnergy_ = 0.0; // recomputed at the first step
  }
}

void SolidModel::setTimeStep(double dt) {
  if (dt < 0.0 || !std::isfinite(dt)) {
    throw Error("solid: the time step must be finite and >= 0");
  }
  if (dt > stableTimeStep_ * (1.0 + 1e-12)) {
    throw Error("solid: the time step " + numberText(dt) + " s exceeds the stable step " +
                numberText(stableTimeStep_) + " s");
  }
  fixedTimeStep_ = dt;
}

void SolidModel::setDisplacement(
    const std::function<std::array<double, 2>(double x, double y)> &displacement) {
  for (std::size_t i = 0; i < nodeCount(); ++i) {
    const auto u = displacement(X_[2 * i], X_[2 * i + 1]);
    x_[2 * i] = X_[2 * i] + u[0];
    x_[2 * i + 1] = X_[2 * i + 1] + u[1];
  }
  updateForces();
}

void SolidModel::updateForces() {
  lastTimeStep_ = 0.0;
  computeForces(false);
  started_ = steps_ > 0;
}

double SolidModel::timeStep() const {
  return fixedTimeStep_ > 0.0 ? std::min(fixedTimeStep_, stableTimeStep_) : stableTimeStep_;
}

double SolidModel::criticalTimeStep() const {
  return stableTimeStep_ / settings_.timeStepSafety;
}

void SolidModel::updateTimeStep() {
  // Each node's row bound on the cohesive and contact springs (StableTimeStep.h), the contact's at
  // the current positions.
  springRowBound_.assign(mass_.size(), 0.0);
  interfaces_.addSpringStiffness(springRowBound_);
  if (contact_) {
    contact_->addNodalStiffness(x_, springRowBound_);
  }
  stableTimeStep_ = combinedTimeStep(settings_.timeStepSafety, elementTimeStep_,
                                     springFrequencySquared(springRowBound_, mass_));
}

// ----------------------------------------------------------------------------------------------
// forces

template <bool Axisymmetric, bool StoreStress>
SolidModel::Inversion SolidModel::elementForces(std::size_t begin, std::size_t end, double *force) {
  Inversion worst;
  const double *x = x_.data();
  const auto *tris = topo_.triangles.data();
  const auto *shape = inverseShape_.data();
  const double *volume = volume_.data();
  const int *material = material_.data();
  const auto *lame = lame_.data();
  auto *stress = StoreStress ? stress_.data() : nullptr;
  const char *eroded = eroded_.data();
  constexpr std::size_t prefetchAhead = 16;
  for (std::size_t t = begin; t < end; ++t) {
    if (t + prefetchAhead < end) {
      // Once edges fail, a triangle's nodes are copies appended far from its neighbours' nodes:
      // fetch a later triangle's positions and forces while this one computes.
      for (const int n : tris[t + prefetchAhead]) {
        __builtin_prefetch(&x[2 * static_cast<std::size_t>(n)]);
        __builtin_prefetch(&force[2 * static_cast<std::size_t>(n)], 1);
      }
    }
    if (eroded[t] != 0) {
      continue;
    }
    const int i = tris[t][0], j = tris[t][1], k = tris[t][2];
    const double x0 = x[2 * i], y0 = x[2 * i + 1];
    double hoop = 1.0;
    if constexpr (Axisymmetric) {
      hoop = (x0 + x[2 * j] + x[2 * k]) * inverseRadius3_[t];
    }
    const auto g = CorotationalTriangle::of(x[2 * j] - x0, x[2 * j + 1] - y0, x[2 * k] - x0,
                                            x[2 * k + 1] - y0, shape[t], hoop);
    const double planeJ = g.planeJacobian();
    if (planeJ < worst.jacobian) {
      worst = {planeJ, t};
    }
    const auto s = g.stress(lame[material[t]][0], 2.0 * lame[material[t]][1]);
    const double a = shape[t][0], b = shape[t][1], c = shape[t][2], d = shape[t][3];
    const double V = volume[t];
    const double f1x = -V * (s.P11 * a + s.P12 * b), f1y = -V * (s.P21 * a + s.P22 * b);
    const double f2x = -V * (s.P11 * c + s.P12 * d), f2y = -V * (s.P21 * c + s.P22 * d);
    double radial = 0.0;
    if constexpr (Axisymmetric) {
      radial = -V * s.Tzz * inverseRadius3_[t];
    }
    force[2 * i] += radial - f1x - f2x;
    force[2 * i + 1] -= f1y + f2y;
    force[2 * j] += f1x + radial;
    force[2 * j + 1] += f1y;
    force[2 * k] += f2x + radial;
    force[2 * k + 1] += f2y;
    if constexpr (StoreStress) {
      const auto sigma = g.cauchy(s);
      stress[t] = {sigma[0], sigma[1], sigma[2]};
    }
  }
  return worst;
}

void SolidModel::computeForces(bool accumulateWork) {
  ++forceEvaluations_;
  const std::size_t nt = topo_.triangles.size();
  const bool axisymmetric = settings_.analysis == Analysis::Axisymmetric;
  const bool store = settings_.fracture.enabled;
  const auto kernel = [&](std::size_t begin, std::size_t end, double *out) {
    if (axisymmetric) {
      return store ? elementForces<true, true>(begin, end, out) : elementForces<true, false>(begin, end, out);
    }
    return store ? elementForces<false, true>(begin, end, out) : elementForces<false, false>(begin, end, out);
  };
  Inversion worst;
  if (threadForces_.empty()) {
    std::fill(force_.begin(), force_.end(), 0.0);
    worst = kernel(0, nt, force_.data());
  } else {
#ifdef _OPENMP
    const int threads = static_cast<int>(threadForces_.size());
    const auto dofs = static_cast<long>(force_.size());
    CohesiveInterfaces::Changes changes;
#pragma omp parallel num_threads(threads)
    {
      const auto id = static_cast<std::size_t>(omp_get_thread_num());
      // The team may be smaller than asked (OMP_DYNAMIC, a thread limit): share by its size.
      const auto team = static_cast<std::size_t>(omp_get_num_threads());
      const std::size_t chunk = (nt + team - 1) / team;
      const std::size_t begin = std::min(nt, id * chunk), end = std::min(nt, begin + chunk);
      const Inversion local = kernel(begin, end, threadForces_[id].data());
      // The interfaces in the same pass, each thread its share into its own buffer.
      const auto faces = interfaces_.addForces(x_, threadForces_[id], id, team);
#pragma omp critical(blast_solid_inversion)
      {
        if (local.jacobian < worst.jacobian) {
          worst = local;
        }
        changes.separated = changes.separated || faces.separated;
        changes.handedOver = changes.handedOver || faces.handedOver;
      }
#pragma omp barrier
      // Race-free scatter: each thread filled its own buffer; sum and clear them here (two
      // buffers, the usual case, through plain pointers so that the loop vectorises; the same sums
      // in the same order).
      if (threads == 2) {
        double *first = threadForces_[0].data();
        double *second = threadForces_[1].data();
        double *total = force_.data();
#pragma omp for schedule(static)
        for (long i = 0; i < dofs; ++i) {
          total[i] = (0.0 + first[i]) + second[i];
          first[i] = 0.0;
          second[i] = 0.0;
        }
      } else {
#pragma omp for schedule(static)
        for (long i = 0; i < dofs; ++i) {
          double sum = 0.0;
          for (auto &buffer : threadForces_) {
            sum += buffer[i];
            buffer[i] = 0.0;
          }
          force_[i] = sum;
        }
      }
    }
    fragmentsDirty_ = fragmentsDirty_ || changes.separated;
    surfaceDirty_ = surfaceDirty_ || changes.handedOver;
#endif
  }
  if (settings_.erosionJacobian > 0.0 && !(worst.jacobian > settings_.erosionJacobian)) {
    collectDebris(); // throws for a triangle inside out that is not free debris
  } else if (!(worst.jacobian > 0.0)) {
    // A triangle turned inside out (J <= 0): its forces are meaningless and the run cannot go on.
    throw SolverError(invertedMessage(worst.triangle, worst.jacobian, ""));
  }
  if (threadForces_.empty() && !interfaces_.empty()) {
    const auto changes = interfaces_.addForces(x_, force_);
    fragmentsDirty_ = fragmentsDirty_ || changes.separated;
    surfaceDirty_ = surfaceDirty_ || changes.handedOver;
  }
  if (surfaceLoads_.active(!interfaces_.empty())) {
    loadForces(accumulateWork, false);
  }
  if (contact_) {
    contact_->addForces(x_, v_, lastTimeStep_, force_);
  }
}

void SolidModel::reloadPressures() {
  if (!started_) {
    return; // the first step evaluates every force
  }
  loadForces(false, true);
}

void SolidModel::loadForces(bool accumulateWork, bool replace) {
  surfaceLoads_.addForces(loadState(), accumulateWork, replace, force_, externalWork_);
}

SurfaceLoads::State SolidModel::loadState() const {
  return {topo_,
          interfaces_,
          eroded_,
          x_,
          v_,
          time_,
          lastTimeStep_,
          settings_.analysis == Analysis::Axisymmetric,
          settings_.thickness};
}

// ----------------------------------------------------------------------------------------------
// time stepping

void SolidModel::applyConstraints(double time) {
  for (const auto &c : constraints_) {
    v_[c.dof] = velocityFunctions_[c.function](time);
  }
}

void SolidModel::kick(double halfStep) {
  const auto n = static_cast<long>(mass_.size());
  const double gx = settings_.gravity[0], gy = settings_.gravity[1];
  double *v = v_.data();
  const double *f = force_.data();
  const double *im = invMass_.data();
  if (settings_.massDamping > 0.0) {
    // Exact decay of the damping term over the half step; its loss is the damping dissipation.
    const double decay = std::exp(-settings_.massDamping * halfStep);
    const char *fixed = constrainedDof_.data();
    const double *m = mass_.data();
    // Each share's loss apart, summed in share order: the same total whichever thread finishes
    // first (a run and its restart book the same dissipation).
    const int parts = threads_ > 1 && n > 4000 ? threads_ : 1;
    std::vector<double> shareLost(static_cast<std::size_t>(parts), 0.0);
#pragma omp parallel for schedule(static, 1) num_threads(parts) if (parts > 1)
    for (int part = 0; part < parts; ++part) {
      const long chunk = (n + parts - 1) / parts;
      const long begin = std::min(n, part * chunk), end = std::min(n, begin + chunk);
      double lost = 0.0;
      for (long i = begin; i < end; ++i) {
        const double vx = v[2 * i] + halfStep * (f[2 * i] * im[2 * i] + gx);
        const double vy = v[2 * i + 1] + halfStep * (f[2 * i + 1] * im[2 * i + 1] + gy);
        const double wx = fixed[2 * i] != 0 ? vx : vx * decay;
        const double wy = fixed[2 * i + 1] != 0 ? vy : vy * decay;
        lost += 0.5 * m[i] * (vx * vx - wx * wx + vy * vy - wy * wy);
        v[2 * i] = wx;
        v[2 * i + 1] = wy;
      }
      shareLost[static_cast<std::size_t>(part)] = lost;
    }
    double lost = 0.0;
    for (const double share : shareLost) {
      lost += share;
    }
    dampingDissipated_ += lost;
    return;
  }
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1 && n > 4000)
  for (long i = 0; i < n; ++i) {
    v[2 * i] += halfStep * (f[2 * i] * im[2 * i] + gx);
    v[2 * i + 1] += halfStep * (f[2 * i + 1] * im[2 * i + 1] + gy);
  }
}

double SolidModel::step() {
  return stepWith(timeStep());
}

double SolidModel::stepWith(double dt) {
  if (!started_) {
    lastTimeStep_ = 0.0;
    computeForces(false);
    if (steps_ == 0) {
      initialEnergy_ = 0.0;
      const auto e = energies();
      initialEnergy_ = e.kinetic + e.strain;
    }
    started_ = true;
  }
  if (!(dt > 0.0)) {
    throw SolverError("solid: no positive time step");
  }
  lastTimeStep_ = dt;
  const double g[2] = {settings_.gravity[0], settings_.gravity[1]};
  for (auto &c : constraints_) {
    c.previousForce = force_[c.dof] + mass_[c.dof / 2] * g[c.dof % 2];
    c.previousVelocity = v_[c.dof];
  }
  kick(0.5 * dt);
  freezeErodedNodes();
  applyConstraints(time_ + 0.5 * dt);
  for (auto &c : constraints_) {
    c.halfVelocity = v_[c.dof];
  }
  // Edges fail on the stresses of the last force evaluation, here between the kicks: the half kick
  // just done used the forces of the mesh they were computed on, and the drift and the next force
  // evaluation see the new faces, so no force is evaluated twice. A node's copies take its position
  // and half-step velocity; momentum and kinetic energy are unchanged.
  // (The stresses are those at the end of step steps_: checked after every checkInterval steps, never
  // on the initial state.)
  if (settings_.fracture.enabled && steps_ > 0 &&
      steps_ % std::max(1, settings_.fracture.checkInterval) == 0 && insertCracks()) {
    // Duplicated nodes invalidate the contact surface's node ids: renew it at once (a stale face
    // would pair a node with a face it no longer belongs to). New stiff cohesive springs, new
    // contact faces and smaller node masses change the stable step from the next step on.
    const bool renewContact = contact_ != nullptr && nodesDuplicated_;
    nodesDuplicated_ = false;
    if (renewContact) {
      updateContactSurface();
    }
    updateTimeStep();
  }
  const auto dofs = static_cast<long>(x_.size());
  double *x = x_.data();
  const double *v = v_.data();
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1 && dofs > 8000)
  for (long i = 0; i < dofs; ++i) {
    x[i] += dt * v[i];
  }
  time_ += dt;
  computeForces(true);
  if (!std::isfinite(force_[0]) || !std::isfinite(x_[0])) {
    throw SolverError("solid: the state became non-finite at t = " + numberText(time_) + " s");
  }
  ++steps_;
  if (fragmentsDirty_) {
    fragmentsDirty_ = false;
    updateFragments();
  }
  // The contact surface follows hand-overs in batches: a face handed over a few steps ago cannot
  // have travelled far, and each update re-searches the whole surface.
  if (surfaceDirty_ && (steps_ % std::max(1, settings_.fracture.surfaceUpdateInterval) == 0 || !contact_)) {
    surfaceDirty_ = false;
    updateContactSurface();
    updateTimeStep();
  }
  kick(0.5 * dt);
  freezeErodedNodes();
  applyConstraints(time_);
  for (const auto &c : constraints_) {
    const double m = mass_[c.dof / 2];
    const double total = force_[c.dof] + m * g[c.dof % 2];
    const double kineticChange = 0.5 * m * (v_[c.dof] * v_[c.dof] - c.previousVelocity * c.previousVelocity);
    constraintWork_ += kineticChange - 0.5 * (c.previousForce + total) * dt * c.halfVelocity;
  }
  if (!debris_.empty()) {
    erodeDebris();
  }
  return dt;
}

void SolidModel::advanceTo(double t) {
  while (time_ < t * (1.0 - 1e-14)) {
    double dt = timeStep();
    if (time_ + 1.5 * dt > t) {
      // Land exactly on t without a tiny last step.
      dt = time_ + dt >= t ? t - time_ : 0.5 * (t - time_);
    }
    stepWith(dt);
  }
}

} // namespace blast::solid
