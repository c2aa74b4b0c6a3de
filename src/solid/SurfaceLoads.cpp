#include "blast/solid/SurfaceLoads.h"

#include <cmath>
#include <utility>

namespace blast::solid {
namespace {
constexpr double pi = 3.14159265358979323846;

// No pressure area over the last step: the face swept no gas volume.
bool unloaded(const LoadAccount &account) {
  return account.previousArea[0] == 0.0 && account.previousArea[1] == 0.0;
}
// Neither force nor pressure area over the last step.
bool idle(const LoadAccount &account) {
  return unloaded(account) && account.previousForce[0] == 0.0 && account.previousForce[1] == 0.0;
}
} // namespace

void SurfaceLoads::addFaces(std::span<const std::array<int, 2>> faces) {
  int index = 0;
  for (const auto &[t, local] : faces) {
    loadFaces_.push_back({t, local, static_cast<int>(loads_.size()) - 1, index++, {}});
  }
}

void SurfaceLoads::addPressure(int group, FacePressure pressure, std::span<const std::array<int, 2>> faces) {
  Load load;
  load.group = group;
  load.pressure = std::move(pressure);
  loads_.push_back(std::move(load));
  addFaces(faces);
}

void SurfaceLoads::addTraction(int group, TimeFunction tractionX, TimeFunction tractionY,
                               std::span<const std::array<int, 2>> faces) {
  Load load;
  load.group = group;
  load.tractionX = std::move(tractionX);
  load.tractionY = std::move(tractionY);
  loads_.push_back(std::move(load));
  addFaces(faces);
}

void SurfaceLoads::setCrackPressure(FacePressure pressure) {
  crackPressure_ = std::move(pressure);
}

double SurfaceLoads::faceWeight(const State &state, int a, int b) {
  if (state.axisymmetric) {
    return pi * (state.x[2 * a] + state.x[2 * b]); // 2 pi r at the face's midpoint
  }
  return state.thickness;
}

double SurfaceLoads::sweptRate(const State &state, const LoadAccount &account, int a, int b) {
  return account.previousArea[0] * (state.v[2 * a] + state.v[2 * b]) +
         account.previousArea[1] * (state.v[2 * a + 1] + state.v[2 * b + 1]);
}

void SurfaceLoads::addForces(const State &state, bool accumulateWork, bool replace, std::span<double> force,
                             double &externalWork) {
  const double dt = state.lastStep;
  for (auto &load : loads_) {
    load.resultant = {0.0, 0.0};
  }
  // Force (fx, fy) on each node of face a-b; (ax, ay) the area vector per node it acts on when a
  // pressure loads it (else zero).
  const auto push = [&](int a, int b, double fx, double fy, double ax, double ay, LoadAccount &account) {
    if (replace) {
      for (int node : {a, b}) {
        force[2 * node] -= account.previousForce[0];
        force[2 * node + 1] -= account.previousForce[1];
      }
    }
    force[2 * a] += fx;
    force[2 * a + 1] += fy;
    force[2 * b] += fx;
    force[2 * b + 1] += fy;
    if (accumulateWork) {
      // Trapezoidal work over the drift x_{n+1} - x_n = dt v_{n+1/2}.
      const double ux = state.v[2 * a] + state.v[2 * b], uy = state.v[2 * a + 1] + state.v[2 * b + 1];
      const double work =
          0.5 * dt * ((account.previousForce[0] + fx) * ux + (account.previousForce[1] + fy) * uy);
      externalWork += work;
      account.total.work += work;
      account.total.sweptVolume +=
          0.5 * dt * ((account.previousArea[0] + ax) * ux + (account.previousArea[1] + ay) * uy);
    }
    account.previousForce = {fx, fy};
    account.previousArea = {ax, ay};
  };
  for (auto &lf : loadFaces_) {
    auto &load = loads_[lf.loadIndex];
    const auto [a, b] = state.topology.edgeNodes(lf.triangle, lf.local);
    const double dx = state.x[2 * b] - state.x[2 * a], dy = state.x[2 * b + 1] - state.x[2 * a + 1];
    const double half = 0.5 * faceWeight(state, a, b);
    double fx = 0.0, fy = 0.0, ax = 0.0, ay = 0.0;
    if (load.pressure) {
      // Pressure acts against the outward normal (dy, -dx)/L over the length L.
      const double p = load.pressure(state.time, lf.faceIndex);
      fx = -p * dy * half;
      fy = p * dx * half;
      if (p != 0.0) {
        ax = -dy * half;
        ay = dx * half;
      }
    } else {
      const double length = std::hypot(dx, dy);
      fx = load.tractionX(state.time) * length * half;
      fy = load.tractionY(state.time) * length * half;
    }
    load.resultant[0] += 2.0 * fx;
    load.resultant[1] += 2.0 * fy;
    push(a, b, fx, fy, ax, ay, lf.account);
  }
  if (crackPressure_) {
    // The faces loaded now or over the last step first, on what is read in face order (many
    // cracks hold no gas); then those, whose nodes lie scattered, with a later face's nodes fetched
    // while one computes (late in Example 3 thousands of faces hold gas at every step).
    liveCracks_.clear();
    for (std::size_t i = 0; i < state.interfaces.size(); ++i) {
      const double p = crackPressure_(state.time, static_cast<int>(i));
      if (p != 0.0 || crackHeld_[i] != 0) {
        liveCracks_.push_back({static_cast<int>(i), p});
      }
    }
    constexpr std::size_t prefetchAhead = 8;
    for (std::size_t k = 0; k < liveCracks_.size(); ++k) {
      if (k + prefetchAhead < liveCracks_.size()) {
        for (const auto &end :
             state.interfaces.ends(static_cast<std::size_t>(liveCracks_[k + prefetchAhead].face))) {
          for (const int node : end) {
            __builtin_prefetch(&state.x[2 * static_cast<std::size_t>(node)]);
            __builtin_prefetch(&state.v[2 * static_cast<std::size_t>(node)]);
            __builtin_prefetch(&force[2 * static_cast<std::size_t>(node)], 1);
          }
        }
      }
      const auto i = static_cast<std::size_t>(liveCracks_[k].face);
      const double p = liveCracks_[k].pressure;
      const auto &tri = state.topology.edgeTriangle[state.interfaces.edge(i)];
      if (state.eroded[tri[0]] != 0 || state.eroded[tri[1]] != 0) {
        continue; // no crack left there: the network reports it closed
      }
      const auto sides = state.interfaces.sides(i);
      for (int side = 0; side < 2; ++side) {
        const auto &s = sides[static_cast<std::size_t>(side)];
        const double dx = state.x[2 * s[1]] - state.x[2 * s[0]],
                     dy = state.x[2 * s[1] + 1] - state.x[2 * s[0] + 1];
        const double half = 0.5 * faceWeight(state, s[0], s[1]);
        const double loaded = p != 0.0 ? 1.0 : 0.0;
        push(s[0], s[1], -p * dy * half, p * dx * half, -loaded * dy * half, loaded * dx * half,
             crackLoads_[i][static_cast<std::size_t>(side)]);
      }
      crackHeld_[i] = idle(crackLoads_[i][0]) && idle(crackLoads_[i][1]) ? 0 : 1;
    }
  }
}

std::array<double, 2> SurfaceLoads::resultant(int group) const {
  std::array<double, 2> total{0.0, 0.0};
  for (const auto &load : loads_) {
    if (load.group == group) {
      total[0] += load.resultant[0];
      total[1] += load.resultant[1];
    }
  }
  return total;
}

std::vector<PressureWork> SurfaceLoads::pressureWork(const State &state, int group, std::size_t faces) const {
  std::vector<PressureWork> work(faces);
  for (const auto &lf : loadFaces_) {
    if (loads_[lf.loadIndex].group == group && loads_[lf.loadIndex].pressure) {
      const auto [a, b] = state.topology.edgeNodes(lf.triangle, lf.local);
      auto &face = work[lf.faceIndex];
      face.work += lf.account.total.work;
      face.sweptVolume += lf.account.total.sweptVolume;
      face.sweptRate += sweptRate(state, lf.account, a, b);
    }
  }
  return work;
}

std::vector<PressureWork> SurfaceLoads::crackPressureWork(const State &state) const {
  std::vector<PressureWork> work(state.interfaces.size());
  for (std::size_t i = 0; i < state.interfaces.size(); ++i) {
    const auto &accounts = crackLoads_[i];
    for (const auto &account : accounts) {
      work[i].work += account.total.work;
      work[i].sweptVolume += account.total.sweptVolume;
    }
    if (unloaded(accounts[0]) && unloaded(accounts[1])) {
      continue; // no area loaded: no swept rate (most faces; their nodes lie scattered)
    }
    // Each side's nodes from the face's compact ends (its state and the topology lie elsewhere).
    const auto sides = state.interfaces.sides(i);
    for (std::size_t side = 0; side < 2; ++side) {
      work[i].sweptRate += sweptRate(state, accounts[side], sides[side][0], sides[side][1]);
    }
  }
  return work;
}

void SurfaceLoads::saveState(io::RestartWriter &out, const std::string &prefix) const {
  std::vector<std::array<double, 2>> resultants;
  for (const auto &load : loads_) {
    resultants.push_back(load.resultant);
  }
  out.putRecords(prefix + ".load_resultants", resultants);
  out.putRecords(prefix + ".load_faces", loadFaces_);
  out.putRecords(prefix + ".crack_loads", crackLoads_);
}

void SurfaceLoads::restoreState(const io::RestartReader &in, const std::string &prefix, std::size_t triangles,
                                std::size_t interfaces) {
  const auto resultants = in.records<std::array<double, 2>>(prefix + ".load_resultants");
  in.expectCount(prefix + ".load_resultants", loads_.size(), resultants.size());
  auto loadFaces = in.records<LoadFace>(prefix + ".load_faces");
  in.expectCount(prefix + ".load_faces", loadFaces_.size(), loadFaces.size());
  for (const auto &face : loadFaces) {
    if (face.triangle < 0 || static_cast<std::size_t>(face.triangle) >= triangles) {
      in.fail(prefix + ".load_faces", "an index " + std::to_string(face.triangle) + " outside [0, " +
                                          std::to_string(triangles) + ")");
    }
  }
  auto crackLoads = in.records<std::array<LoadAccount, 2>>(prefix + ".crack_loads");
  in.expectCount(prefix + ".crack_loads", interfaces, crackLoads.size());
  for (std::size_t i = 0; i < loads_.size(); ++i) {
    loads_[i].resultant = resultants[i];
  }
  loadFaces_ = std::move(loadFaces);
  crackLoads_ = std::move(crackLoads);
  crackHeld_.assign(crackLoads_.size(), 0);
  for (std::size_t i = 0; i < crackLoads_.size(); ++i) {
    crackHeld_[i] = idle(crackLoads_[i][0]) && idle(crackLoads_[i][1]) ? 0 : 1;
  }
}

} // namespace blast::solid
