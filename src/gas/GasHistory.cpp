#include "blast/gas/GasHistory.h"

namespace blast::gas {

GasHistory::GasHistory(io::HistoryWriter &writer, const ChamberNetwork &network)
    : network_(network), writer_(writer) {
  writer_.addGlobalAttribute("flow_mode", network.flowMode() == FlowMode::paper ? "paper" : "consistent");
  writer_.addGlobalAttribute("eos", network.eos().name());
  std::vector<std::string> chambers;
  chambers.reserve(static_cast<std::size_t>(network.chamberCount()));
  for (int i = 0; i < network.chamberCount(); ++i) {
    chambers.push_back(network.chamber(i).name);
  }
  writer_.addDimension("chamber", chambers.size());
  writer_.addLabels("chamber", chambers);
  pressure_ = writer_.addSeries("pressure", "Pa", "chamber pressure", "chamber");
  density_ = writer_.addSeries("density", "kg m-3", "chamber gas density", "chamber");
  temperature_ = writer_.addSeries("temperature", "K", "chamber gas temperature", "chamber");
  mass_ = writer_.addSeries("mass", "kg", "chamber gas mass", "chamber");
  energy_ = writer_.addSeries("internal_energy", "J", "chamber gas internal energy U", "chamber");
  volume_ = writer_.addSeries("volume", "m3", "chamber volume", "chamber");
  if (network.conduitCount() > 0) {
    std::vector<std::string> conduits;
    conduits.reserve(static_cast<std::size_t>(network.conduitCount()));
    for (int k = 0; k < network.conduitCount(); ++k) {
      conduits.push_back(network.conduit(k).name);
    }
    writer_.addDimension("conduit", conduits.size());
    writer_.addLabels("conduit", conduits);
    massFlow_ = writer_.addSeries("mass_flow", "kg s-1", "conduit mass flow, positive from `from` to `to`",
                                  "conduit");
    machIn_ = writer_.addSeries("mach_in", "1", "Mach number at the upstream end", "conduit");
    machOut_ = writer_.addSeries("mach_out", "1", "Mach number at the downstream end", "conduit");
    choked_ = writer_.addSeries("choked", "1", "1 when the conduit is choked", "conduit");
  }
  if (network.bodyCount() > 0) {
    std::vector<std::string> bodies;
    bodies.reserve(static_cast<std::size_t>(network.bodyCount()));
    for (int b = 0; b < network.bodyCount(); ++b) {
      bodies.push_back(network.body(b).name);
    }
    writer_.addDimension("body", bodies.size());
    writer_.addLabels("body", bodies);
    position_ = writer_.addSeries("position", "m", "body travel along the bore", "body");
    velocity_ = writer_.addSeries("velocity", "m s-1", "body velocity", "body");
    kinetic_ = writer_.addSeries("kinetic_energy", "J", "body kinetic energy", "body");
  }
  massDetonated_ = writer_.addSeries("mass_detonated", "kg", "gas mass released by detonation so far");
  massVented_ = writer_.addSeries("mass_vented", "kg", "net gas mass that flowed into reservoirs");
  energyDetonated_ = writer_.addSeries("energy_detonated", "J", "energy released by detonation so far");
  energyVented_ = writer_.addSeries("energy_vented", "J", "net stagnation enthalpy carried into reservoirs");
  work_ = writer_.addSeries("work", "J", "P dV work done by the gas on walls and bodies");
  gasMass_ = writer_.addSeries("gas_mass", "kg", "gas mass in all non-reservoir chambers");
  gasEnergy_ = writer_.addSeries("gas_energy", "J", "internal energy in all non-reservoir chambers");
  massError_ = writer_.addSeries("mass_balance_error", "1",
                                 "|gas - (initial + detonated - vented)| / (initial + detonated)");
  energyError_ =
      writer_.addSeries("energy_balance_error", "1",
                        "|U - (initial + detonated - vented - work)| / (initial + detonated + work)");
}

void GasHistory::write(double t, std::span<const double> y) {
  const int n = network_.chamberCount();
  for (auto &column : scratch_) {
    column.assign(static_cast<std::size_t>(n), 0.0);
  }
  for (int i = 0; i < n; ++i) {
    const ChamberState s = network_.chamberState(i, t, y);
    const auto index = static_cast<std::size_t>(i);
    scratch_[0][index] = s.pressure;
    scratch_[1][index] = s.density;
    scratch_[2][index] = s.temperature;
    scratch_[3][index] = network_.chamber(i).reservoir ? 0.0 : s.mass;
    scratch_[4][index] = network_.chamber(i).reservoir ? 0.0 : s.energy;
    scratch_[5][index] = network_.chamber(i).reservoir ? 0.0 : s.volume;
  }
  const int chamberSeries[6] = {pressure_, density_, temperature_, mass_, energy_, volume_};
  for (int j = 0; j < 6; ++j) {
    writer_.write(chamberSeries[j], scratch_[j]);
  }
  if (massFlow_ >= 0) {
    const int m = network_.conduitCount();
    std::vector<double> flow(static_cast<std::size_t>(m));
    std::vector<double> machIn(flow.size());
    std::vector<double> machOut(flow.size());
    std::vector<double> choked(flow.size());
    for (int k = 0; k < m; ++k) {
      const ConduitFlow f = network_.conduitFlow(k, t, y);
      const auto index = static_cast<std::size_t>(k);
      flow[index] = f.massFlow;
      machIn[index] = f.machIn;
      machOut[index] = f.machOut;
      choked[index] = f.choked ? 1.0 : 0.0;
    }
    writer_.write(massFlow_, flow);
    writer_.write(machIn_, machIn);
    writer_.write(machOut_, machOut);
    writer_.write(choked_, choked);
  }
  if (position_ >= 0) {
    const int nb = network_.bodyCount();
    std::vector<double> position(static_cast<std::size_t>(nb));
    std::vector<double> velocity(position.size());
    std::vector<double> kinetic(position.size());
    for (int b = 0; b < nb; ++b) {
      const auto index = static_cast<std::size_t>(b);
      const int slot = network_.bodySlot(b);
      position[index] = y[static_cast<std::size_t>(slot)];
      velocity[index] = y[static_cast<std::size_t>(slot) + 1];
      kinetic[index] = network_.bodyKineticEnergy(b, y);
    }
    writer_.write(position_, position);
    writer_.write(velocity_, velocity);
    writer_.write(kinetic_, kinetic);
  }
  const NetworkBalance b = network_.balance(t, y);
  writer_.write(massDetonated_, b.detonatedMass);
  writer_.write(massVented_, b.ventedMass);
  writer_.write(energyDetonated_, b.detonatedEnergy);
  writer_.write(energyVented_, b.ventedEnergy);
  writer_.write(work_, b.work);
  writer_.write(gasMass_, b.gasMass);
  writer_.write(gasEnergy_, b.gasEnergy);
  writer_.write(massError_, b.massError());
  writer_.write(energyError_, b.energyError());
}

} // namespace blast::gas
