#include "blast/solid/SolidHistory.h"

#include "blast/solid/RegionMotion.h"

namespace blast::solid {

SolidHistory::SolidHistory(io::HistoryWriter &writer, const SolidModel &model,
                           std::vector<std::string> volumeBoundaries, const std::string &prefix)
    : writer_(writer), volumeBoundaries_(std::move(volumeBoundaries)) {
  kinetic_ = writer_.addSeries(prefix + "kinetic_energy", "J",
                               "kinetic energy (per m of thickness in plane strain)");
  strain_ = writer_.addSeries(prefix + "strain_energy", "J", "elastic strain energy of the triangles");
  cohesive_ = writer_.addSeries(prefix + "cohesive_energy", "J", "elastic energy stored in cohesive cracks");
  contact_ = writer_.addSeries(prefix + "contact_energy", "J", "energy stored in contact penalty springs");
  fracture_ =
      writer_.addSeries(prefix + "fracture_dissipated", "J", "energy dissipated by cohesive cracking");
  friction_ = writer_.addSeries(prefix + "friction_dissipated", "J", "energy dissipated by contact friction");
  damping_ = writer_.addSeries(prefix + "damping_dissipated", "J", "energy dissipated by mass damping");
  eroded_ = writer_.addSeries(prefix + "eroded_energy", "J", "energy that left with eroded debris");
  work_ =
      writer_.addSeries(prefix + "external_work", "J", "work of loads, prescribed velocities and gravity");
  residual_ = writer_.addSeries(prefix + "energy_residual", "J", "energy balance residual");
  relative_ = writer_.addSeries(prefix + "energy_balance_error", "1",
                                "energy balance residual relative to the energy exchanged");
  failed_ = writer_.addSeries(prefix + "failed_edges", "1", "number of failed (cracked) element edges");
  separated_ = writer_.addSeries(prefix + "separated_edges", "1", "failed edges with no cohesion left");
  crackLength_ = writer_.addSeries(prefix + "crack_length", "m", "total length of the failed edges");
  fragments_ = writer_.addSeries(prefix + "fragments", "1", "number of fragments");
  erodedTriangles_ = writer_.addSeries(prefix + "eroded_triangles", "1", "number of eroded debris triangles");
  timeStep_ = writer_.addSeries(prefix + "time_step", "s", "time step");
  // A body of several parts (a gun and its bullet): each part's motion.
  const auto regions = regionMotions(model);
  if (regions.size() > 1) {
    for (const auto &region : regions) {
      const std::string name = prefix + region.name;
      regionSeries_.push_back(
          {writer_.addSeries(name + "_kinetic_energy", "J", "kinetic energy of region " + region.name),
           writer_.addSeries(name + "_velocity_x", "m/s",
                             "mass-weighted mean x velocity of region " + region.name),
           writer_.addSeries(name + "_velocity_y", "m/s",
                             "mass-weighted mean y velocity of region " + region.name),
           writer_.addSeries(name + "_displacement_x", "m",
                             "mass-weighted mean x displacement of region " + region.name),
           writer_.addSeries(name + "_displacement_y", "m",
                             "mass-weighted mean y displacement of region " + region.name)});
    }
  }
  volumes_.reserve(volumeBoundaries_.size());
  for (const auto &name : volumeBoundaries_) {
    volumes_.push_back(
        writer_.addSeries(prefix + name + "_volume", "m^3", "volume enclosed by boundary " + name));
  }
}

void SolidHistory::write(const SolidModel &model) {
  const auto e = model.energies();
  writer_.write(kinetic_, e.kinetic);
  writer_.write(strain_, e.strain);
  writer_.write(cohesive_, e.cohesiveStored);
  writer_.write(contact_, e.contactStored);
  writer_.write(fracture_, e.fractureDissipated);
  writer_.write(friction_, e.frictionDissipated);
  writer_.write(damping_, e.dampingDissipated);
  writer_.write(eroded_, e.eroded);
  writer_.write(work_, e.externalWork);
  writer_.write(residual_, e.residual());
  writer_.write(relative_, e.relativeError());
  const auto &network = model.crackNetwork();
  double separated = 0.0;
  for (const auto &f : network.faces) {
    separated += f.separated ? 1.0 : 0.0;
  }
  writer_.write(failed_, static_cast<double>(network.faces.size()));
  writer_.write(separated_, separated);
  writer_.write(crackLength_, network.totalLength());
  writer_.write(fragments_, static_cast<double>(model.fragments().size()));
  writer_.write(erodedTriangles_, static_cast<double>(model.erodedTriangleCount()));
  writer_.write(timeStep_, model.timeStep());
  for (std::size_t i = 0; i < volumeBoundaries_.size(); ++i) {
    writer_.write(volumes_[i], model.enclosedVolume(volumeBoundaries_[i]));
  }
  if (!regionSeries_.empty()) {
    const auto regions = regionMotions(model);
    for (std::size_t r = 0; r < regionSeries_.size() && r < regions.size(); ++r) {
      const auto &series = regionSeries_[r];
      writer_.write(series[0], regions[r].kineticEnergy);
      writer_.write(series[1], regions[r].velocity[0]);
      writer_.write(series[2], regions[r].velocity[1]);
      writer_.write(series[3], regions[r].displacement[0]);
      writer_.write(series[4], regions[r].displacement[1]);
    }
  }
}

} // namespace blast::solid
