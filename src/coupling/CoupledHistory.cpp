#include "blast/coupling/CoupledHistory.h"

#include <algorithm>
#include <cmath>

namespace blast::coupling {

CoupledHistory::CoupledHistory(const std::string &path, const CoupledSimulation &simulation,
                               const std::string &title)
    : simulation_(simulation), writer_(path) {
  writer_.addGlobalAttribute("title", title);
  writer_.addGlobalAttribute("source", "blastfdem coupled gas network and FEM/DEM solid");
  writer_.addGlobalAttribute("splitting",
                             simulation.settings().splitting == Splitting::lie ? "lie" : "strang");
  writer_.addGlobalAttribute("loading", simulation.settings().loading == Loading::held ? "held" : "coupled");
  gas_ = std::make_unique<gas::GasHistory>(writer_, simulation.network());
  solid_ = std::make_unique<solid::SolidHistory>(writer_, simulation.solid(), std::vector<std::string>{},
                                                 "solid_");
  std::vector<std::string> names;
  for (const auto &c : simulation.couplings()) {
    names.push_back(simulation.network().chamber(c.chamber).name);
  }
  writer_.addDimension("coupled_chamber", names.size());
  writer_.addLabels("coupled_chamber", names);
  holeVolume_ = writer_.addSeries("hole_volume", "m3",
                                  "volume enclosed by the chamber's boundary up to the crack mouths",
                                  "coupled_chamber");
  crackVolume_ = writer_.addSeries("crack_gas_volume", "m3", "volume of the cracks the chamber's gas fills",
                                   "coupled_chamber");
  crackLength_ = writer_.addSeries("crack_gas_length", "m", "length of the cracks the chamber's gas fills",
                                   "coupled_chamber");
  cracks_ = writer_.addSeries("crack_gas_cracks", "1", "cracks the chamber's gas reaches", "coupled_chamber");
  crackChambers_ = writer_.addSeries(
      "crack_chambers", "1", "crack chambers the chamber feeds (cracks: conduits)", "coupled_chamber");
  crackMass_ = writer_.addSeries("crack_gas_mass", "kg", "gas in the crack chambers (cracks: conduits)",
                                 "coupled_chamber");
  ventArea_ =
      writer_.addSeries("vent_area", "m2", "area of the cracks venting the chamber out of the effective zone",
                        "coupled_chamber");
  load_ = writer_.addSeries("wall_pressure", "Pa", "pressure the solid carries on the chamber's faces",
                            "coupled_chamber");
  solidError_ = writer_.addSeries("solid_energy_error_of_explosion", "1",
                                  "|solid energy residual| / (initial gas energy + energy detonated)");
  gasWork_ = writer_.addSeries("interface_gas_work", "J", "P dV work of the coupled chambers' gas");
  loadWork_ = writer_.addSeries("interface_load_work", "J", "work of the gas pressure loads on the solid");
  heldWork_ = writer_.addSeries("interface_held_work", "J", "work of the held pressure (loading: held)");
  mismatch_ = writer_.addSeries("interface_mismatch", "J", "gas work - load work (the splitting error)");
  mismatchError_ = writer_.addSeries("interface_error", "1",
                                     "|gas work - load work| / (initial gas energy + energy detonated)");
  stepMismatch_ = writer_.addSeries("interface_step_mismatch", "J",
                                    "largest |gas work - load work| of one macro step so far");
  writer_.endDefinition();
}

double CoupledHistory::solidEnergyError() const {
  const auto e = simulation_.solid().energies();
  const auto gas = simulation_.network().balance(simulation_.time(), simulation_.gasState());
  const double scale = std::max({std::abs(e.externalWork), e.kinetic + e.strain + e.cohesiveStored,
                                 gas.initialEnergy + gas.detonatedEnergy, 1e-300});
  return std::abs(e.residual()) / scale;
}

void CoupledHistory::record() {
  const auto &sim = simulation_;
  writer_.beginRecord(sim.time());
  gas_->write(sim.time(), sim.gasState());
  solid_->write(sim.solid());
  const auto states = sim.chambers();
  std::vector<double> hole, crack, length, count, vent, load, chambers, mass;
  for (const auto &s : states) {
    hole.push_back(s.holeVolume);
    crack.push_back(s.crackVolume);
    length.push_back(s.crackLength);
    count.push_back(static_cast<double>(s.cracks));
    vent.push_back(s.vent.area);
    load.push_back(s.load);
    chambers.push_back(static_cast<double>(s.crackChambers));
    mass.push_back(s.crackGasMass);
  }
  writer_.write(holeVolume_, hole);
  writer_.write(crackVolume_, crack);
  writer_.write(crackLength_, length);
  writer_.write(cracks_, count);
  writer_.write(crackChambers_, chambers);
  writer_.write(crackMass_, mass);
  writer_.write(ventArea_, vent);
  writer_.write(load_, load);
  const auto &b = sim.interfaceBalance();
  const auto gas = sim.network().balance(sim.time(), sim.gasState());
  writer_.write(solidError_, solidEnergyError());
  writer_.write(gasWork_, b.gasWork);
  writer_.write(loadWork_, b.loadWork);
  writer_.write(heldWork_, b.heldWork);
  writer_.write(mismatch_, b.mismatch());
  writer_.write(mismatchError_,
                std::abs(b.mismatch()) / std::max(gas.initialEnergy + gas.detonatedEnergy, 1e-300));
  writer_.write(stepMismatch_, b.largestStepMismatch);
  writer_.flush();
}

} // namespace blast::coupling
