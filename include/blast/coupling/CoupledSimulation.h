#pragma once
// The explosion computed with the gas and the cracking solid together (the paper's Section 3 and
// Example 3): the gas network (blast::gas) and the FEM/DEM solid (blast::solid) advanced by
// operator splitting over macro steps of k solid steps.
//
//   Lie:    solid over [t, t+D] under the pressures at t; each chamber's volume moves by what its
//           walls swept; the gas over [t, t+D] with each volume moving linearly to the
//           new one (so the gas does its P dV work along the wall's path).           First order.
//   Strang: gas over [t, t+D/2] along the volume extrapolated from the walls' velocity; solid
//           over [t, t+D] under the half-step pressures; gas over [t+D/2, t+D] to the swept
//           volume.                                                                  Second order.
//
// The volume a wall sweeps is the work its gas pressure did on it over the solid's advance (the
// solid reports it per face) divided by that pressure, which is constant over the advance. So the
// gas gives the solid exactly the work P dV its walls took, face by face: walls it does not load
// (ahead of a detonation front, out of the effective zone) do not change its volume, and crack
// faces whose sides drift apart as debris expand it. The geometric enclosure of each boundary is
// measured beside it (CoupledChamberState::holeVolume).
//
// Each coupled chamber is a chamber of the network with VolumeLaw::external bounded by a closed
// boundary of the solid (ChamberEnclosure). The cracks that open on it take its gas up to the
// effective zone's edge, in one of two ways (CrackFlow): `conduits` (default) makes each crack a
// chamber of its own joined by a conduit through the crack (CrackChambers), added while the run
// goes on; `lumped` adds the cracks' volume to the chamber's and loads them with its pressure
// (CrackGas). Cracks that leave the zone vent to an atmosphere reservoir.
//
// Energy across the interface: the gas's work (the network's integral of P dV) and the work the
// solid took from the gas's pressure loads (its own trapezoidal load work) are accumulated side by
// side (InterfaceBalance); they differ by the splitting error (the gas's pressure varies over a
// macro step, the load does not).
//
// Loading: `coupled` is the paper's proposed algorithm (Fig. 28). `held` is the algorithm of the
// paper's ref. [15] (Fig. 27): the chambers' walls carry a prescribed pressure until detonation
// ends, the gas sees the undeformed volume until then, and the two are coupled only afterwards
// (the gas then expands at once into the volume the wall has reached: a free expansion).
#include "blast/coupling/ChamberEnclosure.h"
#include "blast/coupling/CrackChambers.h"
#include "blast/coupling/CrackGas.h"
#include "blast/coupling/EffectiveZone.h"
#include "blast/coupling/LumpedCracks.h"
#include "blast/gas/ChamberNetwork.h"
#include "blast/gas/NetworkIntegrator.h"
#include "blast/solid/SolidModel.h"

#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace blast::coupling {

enum class Splitting { lie, strang };
enum class CrackFlow { none, lumped, conduits };
enum class Loading { coupled, held };

struct ChamberCoupling {
  int chamber = -1;      // chamber of the network; its VolumeLaw must be external
  std::string boundary;  // closed boundary of the solid that encloses it
  BoundaryPart part;     // the part of that boundary (several chambers may share one boundary)
  DetonationFront front; // faces are loaded once the front has passed them (an explosive column)
  EffectiveZone zone = EffectiveZone::everywhere();
  CrackFlow cracks = CrackFlow::conduits; // how the gas enters the cracks opening on the boundary
  int atmosphere = -1;                    // reservoir that cracks leaving the zone vent to; -1: none
  double crackFriction = 0.0;             // Darcy f of the crack conduits and vents (Eq. 21)
  // m of crack beyond the zone over which a crack's vent opens to its full area (0: at once, the
  // paper's switch; > 0 makes the run continuous in the zone's size, for a calibration of it).
  double ventRamp = 0.0;
  // A moving wall of another body that closes the chamber (a bullet's base): its faces carry the
  // chamber's pressure, and the boundary's faces only behind its corner, until the corner passes
  // the boundary's open end (the muzzle); then `pistonEvent` fires (conduits waiting on it open)
  // and the boundary alone, open at its end, holds the gas (ChamberEnclosure).
  std::string piston;
  std::string pistonEvent;
};

struct CouplingSettings {
  Splitting splitting = Splitting::strang;
  int solidStepsPerMacroStep = 1; // k; with an adaptive macro step, the smallest k
  // > solidStepsPerMacroStep: k adapts, up to this, so that the gas's pressures change over a macro
  // step by about `macroStepPressureChange` of the largest one (late in a blast, when the gas has
  // spread and its pressures change slowly, the gas advances over many solid steps at once).
  int maxSolidStepsPerMacroStep = 0;
  double macroStepPressureChange = 0.01;
  Loading loading = Loading::coupled;
  double heldPressure = 0.0;         // Pa, with Loading::held
  double heldUntil = -1.0;           // s, with Loading::held; < 0: the last detonation of the network
  int crackUpdateInterval = 1;       // macro steps between updates of the crack gas
  double ventUpdateTolerance = 0.02; // relative change of a vent's area or length that rebuilds it
};

// Work across the gas-solid interface (J, per the thickness in plane strain).
struct InterfaceBalance {
  double gasWork = 0.0;             // integral of P dV done by the coupled chambers' gas
  double loadWork = 0.0;            // work the solid took from the gas pressure loads
  double heldWork = 0.0;            // work of the held pressure (Loading::held), which no gas supplies
  double largestStepMismatch = 0.0; // largest |d gasWork - d loadWork| of one macro step
  [[nodiscard]] double mismatch() const { return gasWork - loadWork; }
};

// What the coupling knows of one chamber after the last macro step.
struct CoupledChamberState {
  double pressure = 0.0;     // Pa, the gas pressure (the load, unless held)
  double load = 0.0;         // Pa, the pressure the solid carried over the last macro step
  double holeVolume = 0.0;   // m^3, enclosed by the boundary up to the crack mouths (geometric)
  double holeRate = 0.0;     // m^3/s
  double crackVolume = 0.0;  // m^3, of the reached cracks inside the zone
  double crackLength = 0.0;  // m
  int cracks = 0;            // cracks reached (conduits: crack conduits open)
  int crackChambers = 0;     // crack chambers in the network (conduits)
  double crackGasMass = 0.0; // kg, in the crack chambers (conduits)
  CrackVent vent;            // lumped: the vent; conduits: vent.area sums the open crack vents
  int ventConduit = -1;      // lumped: conduit index in the network, or -1
  double pistonCorner = 0.0; // m, height (y) of the piston's corner (with a piston)
  bool pistonLeft = false;   // the piston's corner has passed the boundary's open end
};

class CoupledSimulation {
public:
  // The network's coupled chambers take their initial volume from the solid here, before the
  // integrator starts: build the network, then hand both over.
  CoupledSimulation(std::unique_ptr<solid::SolidModel> solid, std::unique_ptr<gas::ChamberNetwork> network,
                    const gas::IntegratorOptions &integrator, std::vector<ChamberCoupling> chambers,
                    CouplingSettings settings);
  ~CoupledSimulation();
  CoupledSimulation(const CoupledSimulation &) = delete;
  CoupledSimulation &operator=(const CoupledSimulation &) = delete;

  // One macro step; returns its length (s). `limit` (s) shortens it to land on a time.
  double macroStep(double limit);
  void advanceTo(double time);

  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] long macroSteps() const { return macroSteps_; }
  // Solid steps the next macro step takes (k, adapted with an adaptive macro step).
  [[nodiscard]] int solidStepsPerMacroStep() const { return stepsPerMacroStep_; }
  [[nodiscard]] const solid::SolidModel &solid() const { return *solid_; }
  [[nodiscard]] const gas::ChamberNetwork &network() const { return *network_; }
  [[nodiscard]] const gas::NetworkIntegrator &integrator() const { return *integrator_; }
  [[nodiscard]] std::span<const double> gasState() const;
  [[nodiscard]] const InterfaceBalance &interfaceBalance() const { return balance_; }
  [[nodiscard]] std::span<const ChamberCoupling> couplings() const { return couplings_; }
  [[nodiscard]] std::span<const CoupledChamberState> chambers() const { return states_; }
  // Pressure the solid carries on each crack face now (index into SolidModel::crackNetwork().faces).
  [[nodiscard]] std::span<const double> crackFacePressures() const;
  [[nodiscard]] const CouplingSettings &settings() const { return settings_; }
  [[nodiscard]] double heldUntil() const { return heldUntil_; }
  // Seconds of wall clock spent in the solid and in the coupling + gas, for benchmarks.
  [[nodiscard]] double solidSeconds() const { return solidSeconds_; }
  [[nodiscard]] double gasSeconds() const { return gasSeconds_; }
  [[nodiscard]] double couplingSeconds() const { return couplingSeconds_; }
  // The part of couplingSeconds() spent updating the cracks the gas reaches (their graph, their
  // chambers and conduits).
  [[nodiscard]] double crackSeconds() const { return crackSeconds_; }

  // After a record: the gas method starts afresh (gas::NetworkIntegrator::restartMethod), so that
  // a restart file written here continues as this run does.
  void restartGasMethod();
  // The whole state after restartGasMethod() (solid, gas network as it has grown, integrator,
  // cracks, loads and interface books) under entries "<prefix>.*" of a restart file, and the way
  // back into a simulation built from the same model.
  void saveState(io::RestartWriter &out, const std::string &prefix) const;
  void restoreState(const io::RestartReader &in, const std::string &prefix);

private:
  struct Loads; // the pressures the solid's load callbacks read

  // What each coupled chamber's pressure did on the solid so far, and the pressure on each crack
  // face (by failed-edge id).
  struct WallWork {
    std::vector<solid::PressureWork> chamber;
    std::vector<solid::PressureWork> crackFace;
  };
  // What the walls swept under their pressures over one advance of the solid.
  struct Sweep {
    std::vector<double> driven;    // m^3, per driven chamber
    std::vector<double> crackFace; // m^3, per crack face (by failed-edge id)
    double work = 0.0;             // J, the work of all the gas loads
  };

  [[nodiscard]] bool holding(double t) const;
  // Whether a crack face (by failed-edge id) the gas reached holds gas (a positive volume).
  [[nodiscard]] bool faceHoldsGas(int face) const;
  void updateCracks(double t);
  // Updates the cracks at time t and sets the volumes the faces joined give, at once.
  void joinCracks(double t);
  [[nodiscard]] WallWork wallWork() const;
  // Per network chamber: its index among the driven chambers, or -1.
  [[nodiscard]] std::vector<int> drivenIndex() const;
  [[nodiscard]] Sweep sweep(const WallWork &before, const WallWork &after) const;
  // m^3/s each driven chamber's loaded walls sweep now (Strang's prediction of the half step).
  [[nodiscard]] std::vector<double> sweptRates() const;
  // Each crack chamber's volume into its place among the driven chambers' `volumes`.
  void takeCrackVolumes(std::vector<double> &volumes) const;
  // The geometric volume the coupled chambers' boundaries enclose now (CoupledChamberState).
  void measureEnclosures();
  // Fires the event of each piston whose corner has passed its boundary's open end.
  void releasePistons();
  // Reads the pressure of every network chamber now (pressures_, CoupledChamberState).
  void readGas();
  // Reads them and sets the loads the solid carries over its next advance.
  void loadSolid();
  void advanceGas(double from, double to, std::span<const double> volumeFrom,
                  std::span<const double> volumeTo);
  [[nodiscard]] double gasWork() const;
  // The next macro step's k from how far the driven chambers' pressures moved over the last one,
  // which was `share` of its planned k steps long.
  void adaptMacroStep(std::span<const double> pressuresBefore, double share);

  std::unique_ptr<solid::SolidModel> solid_;
  std::unique_ptr<gas::ChamberNetwork> network_;
  std::unique_ptr<gas::NetworkIntegrator> integrator_;
  gas::IntegratorOptions integratorOptions_;
  std::vector<ChamberCoupling> couplings_;
  std::vector<ChamberEnclosure> enclosures_;
  std::vector<CoupledChamberState> states_;
  CouplingSettings settings_;
  std::shared_ptr<Loads> loads_;
  InterfaceBalance balance_;
  double time_ = 0.0;
  double heldUntil_ = -1.0;
  long macroSteps_ = 0;
  int stepsPerMacroStep_ = 1;
  std::vector<std::unique_ptr<CrackChambers>> crackChambers_; // per coupling (CrackFlow::conduits)
  std::vector<int> driven_;                                   // network chambers whose volume the solid gives
  std::vector<double> volumes_;                               // their gas volume at time_
  std::vector<double> pressures_;                             // Pa, of every network chamber at time_
  std::vector<std::vector<int>> ownedFaces_; // per coupling: the faces of its boundary it loads
  WallWork wallWork_;                        // the faces' accounts at the end of the last advance
  // Lumped cracks, per coupling: the volume of each reached face (by failed-edge id), and what
  // the last update joined (+) or lost (-) at once.
  // Ordered: sums over a face map go in one order, in a run and in one resumed from its restart file.
  std::vector<LumpedCracks> lumped_; // per coupling, with `cracks: lumped`
  std::vector<double> heldVolumes_;  // Loading::held: the volume the gas keeps until coupling
  double solidSeconds_ = 0.0, gasSeconds_ = 0.0, couplingSeconds_ = 0.0, crackSeconds_ = 0.0;
};

} // namespace blast::coupling
