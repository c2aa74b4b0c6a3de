#pragma once
// The loads on a solid's surface: pressures and tractions on named boundaries, and a pressure on
// both faces of every failed edge (the gas in the cracks). A pressure p on a face of current
// length L and outward normal n gives each of its two nodes -p n L w / 2 (w the thickness, or
// 2 pi r at the face's middle in axisymmetry), re-evaluated at every step on the deformed
// surface (a follower load). Each face keeps the trapezoidal work of its load over the drifts
// x_{n+1} - x_n = dt v_{n+1/2}, and for a pressure the volume it swept (the same trapezoid of its
// area vector, so that work = p x swept for a constant p): what a coupled gas needs to give the
// solid exactly the P dV its walls take.
#include "blast/io/RestartFile.h"
#include "blast/solid/BoundaryConditions.h"
#include "blast/solid/CohesiveInterfaces.h"
#include "blast/solid/Topology.h"

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace blast::solid {

// What a pressure has done on one face so far: its work on the solid (J), and the volume the face
// swept while loaded (m^3, positive into the solid; both trapezoidal over the steps, as the
// solid's energy balance counts them); and the rate it sweeps at now, if still loaded (m^3/s).
struct PressureWork {
  double work = 0.0;
  double sweptVolume = 0.0;
  double sweptRate = 0.0;
};

// The trapezoidal work of a face's load, and for a pressure the volume the face swept while
// loaded.
struct LoadAccount {
  std::array<double, 2> previousForce{}; // per node, N
  std::array<double, 2> previousArea{};  // per node, m^2 (zero while unloaded)
  PressureWork total;
};

class SurfaceLoads {
public:
  // What the loads act on, at one evaluation.
  struct State {
    const Topology &topology;
    const CohesiveInterfaces &interfaces;
    std::span<const char> eroded; // per triangle: its faces carry no crack pressure
    std::span<const double> x, v;
    double time = 0.0;
    double lastStep = 0.0; // s, the drift the work accumulates over
    bool axisymmetric = false;
    double thickness = 1.0; // m, plane strain
  };

  // On the faces of boundary `group` ((triangle, local edge) each).
  void addPressure(int group, FacePressure pressure, std::span<const std::array<int, 2>> faces);
  void addTraction(int group, TimeFunction tractionX, TimeFunction tractionY,
                   std::span<const std::array<int, 2>> faces);
  void setCrackPressure(FacePressure pressure);
  // A new cohesive interface: the accounts of the crack pressure on its two sides.
  void addCrackFaces() {
    crackLoads_.emplace_back();
    crackHeld_.push_back(0);
  }

  [[nodiscard]] bool active(bool anyInterface) const {
    return !loadFaces_.empty() || (crackPressure_ && anyInterface);
  }
  // Adds the loads' nodal forces to `force`; `replace`: the state has not moved since the last
  // evaluation, so each load's old forces are swapped for the new ones. With `accumulateWork`,
  // each face's work (also added to `externalWork`, J) and swept volume over the last drift.
  void addForces(const State &state, bool accumulateWork, bool replace, std::span<double> force,
                 double &externalWork);

  // Resultant of the pressure and traction loads on `group` at the last evaluation, N.
  [[nodiscard]] std::array<double, 2> resultant(int group) const;
  // Per face of `group` (of `faces` in all), by the index the pressure function receives.
  [[nodiscard]] std::vector<PressureWork> pressureWork(const State &state, int group,
                                                       std::size_t faces) const;
  // Per cohesive interface, both sides.
  [[nodiscard]] std::vector<PressureWork> crackPressureWork(const State &state) const;

  // The accounts, under entries "<prefix>.*" (the load functions are the model's, not state).
  void saveState(io::RestartWriter &out, const std::string &prefix) const;
  // Read and checked against the loads already added and the model's triangles and interfaces.
  void restoreState(const io::RestartReader &in, const std::string &prefix, std::size_t triangles,
                    std::size_t interfaces);

private:
  struct LoadFace {
    int triangle = -1;
    int local = 0;
    int loadIndex = -1;
    int faceIndex = 0; // index within its boundary
    LoadAccount account;
  };
  struct Load {
    int group = -1;
    FacePressure pressure;             // set for a pressure
    TimeFunction tractionX, tractionY; // set for a traction
    std::array<double, 2> resultant{};
  };
  void addFaces(std::span<const std::array<int, 2>> faces);
  [[nodiscard]] static double faceWeight(const State &state, int a, int b);
  [[nodiscard]] static double sweptRate(const State &state, const LoadAccount &account, int a, int b);

  std::vector<Load> loads_;
  std::vector<LoadFace> loadFaces_;
  FacePressure crackPressure_;
  std::vector<std::array<LoadAccount, 2>> crackLoads_; // per interface: the crack pressure on its sides
  // Per interface: a side's account holds a force or an area from the last step. The scan over
  // every interface each step reads this byte, not the two accounts' 96 (most faces hold no gas).
  std::vector<char> crackHeld_;
  struct LiveCrack {
    int face = -1;
    double pressure = 0.0;
  };
  std::vector<LiveCrack> liveCracks_; // addForces' scratch: the interfaces loaded now or at the last step
};

} // namespace blast::solid
