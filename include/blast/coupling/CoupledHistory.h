#pragma once
// One history file for a coupled run: the gas network's series (GasHistory), the solid's
// (SolidHistory) and the coupling's own: per coupled chamber the volume enclosed by its boundary,
// the crack volume and length its gas reaches, the vent area and the pressure the solid carries;
// and the work across the interface.
#include "blast/coupling/CoupledSimulation.h"
#include "blast/gas/GasHistory.h"
#include "blast/io/HistoryFile.h"
#include "blast/solid/SolidHistory.h"

#include <memory>
#include <string>

namespace blast::coupling {

class CoupledHistory {
public:
  CoupledHistory(const std::string &path, const CoupledSimulation &simulation, const std::string &title);
  void record();
  // A restarted run's first records: the checkpointed run's, from its history
  // (io::HistoryWriter::copyRecords).
  void continueFrom(const std::string &previous, std::size_t records) {
    writer_.copyRecords(previous, records);
  }
  // |solid energy residual| / max(the solid's energy scale, initial gas energy + energy detonated).
  [[nodiscard]] double solidEnergyError() const;
  [[nodiscard]] std::size_t records() const { return writer_.records(); }

private:
  const CoupledSimulation &simulation_;
  io::HistoryWriter writer_;
  std::unique_ptr<gas::GasHistory> gas_;
  std::unique_ptr<solid::SolidHistory> solid_;
  int holeVolume_, crackVolume_, crackLength_, cracks_, crackChambers_, crackMass_, ventArea_, load_;
  int solidError_, gasWork_, loadWork_, heldWork_, mismatch_, mismatchError_, stepMismatch_;
};

} // namespace blast::coupling
