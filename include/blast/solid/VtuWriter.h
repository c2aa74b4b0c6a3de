#pragma once
// ParaView output of a SolidModel: one VTK XML UnstructuredGrid (.vtu, raw appended binary)
// per snapshot for the triangles (point data: displacement, velocity; cell data: stress, damage,
// fragment id, failed-edge count) and one for the crack faces (line cells: opening, damage,
// separated, the gas pressure loading them), collected in a .pvd file. Every file is written to a temporary
// name and renamed, so a run killed at any moment leaves only complete files behind.
#include <span>
#include <string>
#include <vector>

namespace blast::solid {

class SolidModel;

class VtuWriter {
public:
  // `directory`/mesh/ receives the snapshots, `directory`/mesh.pvd the collection.
  explicit VtuWriter(std::string directory);
  // Writes snapshot number `snapshots()` at the model's current time and rewrites the .pvd.
  // `crackPressure`: the gas pressure on each crack face (Pa, by crackNetwork() face index);
  // faces beyond its end get 0.
  void write(const SolidModel &model, std::span<const double> crackPressure = {});
  [[nodiscard]] int snapshots() const { return static_cast<int>(times_.size()); }
  [[nodiscard]] const std::vector<double> &times() const { return times_; }
  // A restarted run: its first snapshots are those at `times` of the run that wrote them into
  // `previousDirectory` (copied from there when that is another folder; any later ones there, left
  // by the run after its checkpoint, removed when it is this one).
  void resume(std::span<const double> times, const std::string &previousDirectory);
  [[nodiscard]] const std::string &pvdPath() const { return pvdPath_; }

private:
  void writePvd() const;
  std::string directory_;
  std::string pvdPath_;
  std::vector<double> times_;
};

} // namespace blast::solid
