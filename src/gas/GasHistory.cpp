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
  chambers_ = chambers.size();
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
    conduits_ = conduits.size();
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
    bodies_ = bodies.size();
    writer_.addDimension("body", bodies.size());
    writer_.addLabels("body", bodies);
    position_ = writer_.addSeries("position", "m", "body travel along the bore", "body");
    velocity_ = writer_.addSeries("velocity", "m s-1", "body velocity", "body");
    kinetic_ = writer_.addSeries("kinetic_energy", "J", "body kinetic energy", "body");
  }
  massDetonated_ = writer_.addSeries("mass_detonated", "kg", "gas mass released by detonation so far");
  massVented_ = writer_.addSeries("mass_vented", "kg", "net gas mass that flowed into reservoirs");
  massAdded_ = writer_.addSeries("mass_added", "kg", "initial gas of chambers added during the run");
  energyDetonated_ = writer_.addSeries("energy_detonated", "J", "energy released by detonation so far");
  energyVented_ = writer_.addSeries("energy_vented", "J", "net stagnation enthalpy carried into reservoirs");
  energyAdded_ = writer_.addSeries("energy_added", "J", "internal energy of chambers added during the run");
  work_ = writer_.addSeries("work", "J", "P dV work done by the gas on walls and bodies");
  gasMass_ = writer_.addSeries("gas_mass", "kg", "gas mass in all non-reservoir chambers");
  gasEnergy_ = writer_.addSeries("gas_energy", "J", "internal energy in all non-reservoir chambers");
  massError_ =
      writer_.addSeries("mass_balance_error", "1",
                        "|gas - (initial + detonated + added - vented)| / (initial + detonated + added)");
  energyError_ = writer_.addSeries(
      "energy_balance_error", "1",
      "|U - (initial + detonated + added - vented - work)| / (initial + detonated + added + work)");
}

void GasHistory::write(double t, std::span<const double> y) {
  network_.observe(t, y, chamberStates_, conduitFlows_);
  auto writeColumn = [&](int series, std::size_t count, auto &&value) {
    column_.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      column_[i] = value(i);
    }
    writer_.write(series, column_);
  };
  auto dynamic = [&](std::size_t i, double value) {
    return network_.chamber(static_cast<int>(i)).reservoir ? 0.0 : value;
  };
  writeColumn(pressure_, chambers_, [&](std::size_t i) { return chamberStates_[i].pressure; });
  writeColumn(density_, chambers_, [&](std::size_t i) { return chamberStates_[i].density; });
  writeColumn(temperature_, chambers_, [&](std::size_t i) { return chamberStates_[i].temperature; });
  writeColumn(mass_, chambers_, [&](std::size_t i) { return dynamic(i, chamberStates_[i].mass); });
  writeColumn(energy_, chambers_, [&](std::size_t i) { return dynamic(i, chamberStates_[i].energy); });
  writeColumn(volume_, chambers_, [&](std::size_t i) { return dynamic(i, chamberStates_[i].volume); });
  if (massFlow_ >= 0) {
    writeColumn(massFlow_, conduits_, [&](std::size_t k) { return conduitFlows_[k].massFlow; });
    writeColumn(machIn_, conduits_, [&](std::size_t k) { return conduitFlows_[k].machIn; });
    writeColumn(machOut_, conduits_, [&](std::size_t k) { return conduitFlows_[k].machOut; });
    writeColumn(choked_, conduits_, [&](std::size_t k) { return conduitFlows_[k].choked ? 1.0 : 0.0; });
  }
  if (position_ >= 0) {
    auto slot = [&](std::size_t b) {
      return static_cast<std::size_t>(network_.bodySlot(static_cast<int>(b)));
    };
    writeColumn(position_, bodies_, [&](std::size_t b) { return y[slot(b)]; });
    writeColumn(velocity_, bodies_, [&](std::size_t b) { return y[slot(b) + 1]; });
    writeColumn(kinetic_, bodies_,
                [&](std::size_t b) { return network_.bodyKineticEnergy(static_cast<int>(b), y); });
  }
  const NetworkBalance b = network_.balance(t, y);
  writer_.write(massDetonated_, b.detonatedMass);
  writer_.write(massVented_, b.ventedMass);
  writer_.write(massAdded_, b.addedMass);
  writer_.write(energyDetonated_, b.detonatedEnergy);
  writer_.write(energyVented_, b.ventedEnergy);
  writer_.write(energyAdded_, b.addedEnergy);
  writer_.write(work_, b.work);
  writer_.write(gasMass_, b.gasMass);
  writer_.write(gasEnergy_, b.gasEnergy);
  writer_.write(massError_, b.massError());
  writer_.write(energyError_, b.energyError());
}

} // namespace blast::gas
