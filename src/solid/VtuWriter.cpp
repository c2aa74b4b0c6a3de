#include "blast/solid/VtuWriter.h"

#include "blast/core/Error.h"
#include "blast/solid/SolidModel.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace blast::solid {
namespace {

// Collects arrays for a VTK XML file in "appended raw" encoding: each array is a 64-bit byte
// count followed by its bytes, referenced from the XML by its offset.
class AppendedData {
public:
  template <class T>
  std::string add(const std::string &name, const char *type, int components, const std::vector<T> &values) {
    std::ostringstream xml;
    xml << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << components
        << "\" format=\"appended\" offset=\"" << bytes_.size() << "\"/>\n";
    const std::uint64_t size = values.size() * sizeof(T);
    const auto *p = reinterpret_cast<const char *>(&size);
    bytes_.insert(bytes_.end(), p, p + sizeof(size));
    const auto *q = reinterpret_cast<const char *>(values.data());
    bytes_.insert(bytes_.end(), q, q + size);
    return xml.str();
  }
  [[nodiscard]] const std::vector<char> &bytes() const { return bytes_; }

private:
  std::vector<char> bytes_;
};

void writeAtomically(const std::filesystem::path &path, const std::string &xml,
                     const std::vector<char> &appended) {
  const auto temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw Error("output: cannot write '" + temporary + "'");
    }
    out << xml;
    if (!appended.empty()) {
      out << "<AppendedData encoding=\"raw\">\n_";
      out.write(appended.data(), static_cast<std::streamsize>(appended.size()));
      out << "\n</AppendedData>\n";
    }
    out << "</VTKFile>\n";
    out.flush();
    if (!out) {
      throw Error("output: writing '" + temporary + "' failed");
    }
  }
  std::filesystem::rename(temporary, path);
}

std::string header(std::size_t points, std::size_t cells) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
       "byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
    << points << "\" NumberOfCells=\"" << cells << "\">\n";
  return s.str();
}

} // namespace

VtuWriter::VtuWriter(std::string directory) : directory_(std::move(directory)) {
  std::filesystem::create_directories(std::filesystem::path(directory_) / "mesh");
  pvdPath_ = (std::filesystem::path(directory_) / "mesh.pvd").string();
}

void VtuWriter::write(const SolidModel &model, std::span<const double> crackPressure) {
  const int index = snapshots();
  char name[64];
  const auto n = model.nodeCount();
  const auto x = model.positions();
  const auto X = model.referencePositions();
  const auto v = model.velocities();
  {
    AppendedData data;
    std::ostringstream xml;
    xml << header(n, model.triangleCount());
    std::vector<double> points(3 * n), displacement(3 * n, 0.0), velocity(3 * n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      points[3 * i] = x[2 * i];
      points[3 * i + 1] = x[2 * i + 1];
      points[3 * i + 2] = 0.0;
      displacement[3 * i] = x[2 * i] - X[2 * i];
      displacement[3 * i + 1] = x[2 * i + 1] - X[2 * i + 1];
      velocity[3 * i] = v[2 * i];
      velocity[3 * i + 1] = v[2 * i + 1];
    }
    xml << "<PointData Vectors=\"displacement\">\n"
        << data.add("displacement", "Float64", 3, displacement)
        << data.add("velocity", "Float64", 3, velocity) << "</PointData>\n";
    const auto stress = model.stresses();
    const auto damage = model.triangleDamage();
    const auto &fragment = model.triangleFragments();
    std::vector<double> stressTensor(9 * stress.size());
    for (std::size_t t = 0; t < stress.size(); ++t) {
      const auto &s = stress[t];
      const double tensor[9] = {s[0], s[2], 0.0, s[2], s[1], 0.0, 0.0, 0.0, s[3]};
      std::copy(tensor, tensor + 9, stressTensor.begin() + static_cast<std::ptrdiff_t>(9 * t));
    }
    std::vector<std::int32_t> fragments(fragment.begin(), fragment.end());
    const auto erodedFlags = model.erodedTriangles();
    const std::vector<std::uint8_t> eroded(erodedFlags.begin(), erodedFlags.end());
    xml << "<CellData Tensors=\"stress\" Scalars=\"damage\">\n"
        << data.add("stress", "Float64", 9, stressTensor) << data.add("damage", "Float64", 1, damage)
        << data.add("fragment", "Int32", 1, fragments) << data.add("eroded", "UInt8", 1, eroded)
        << "</CellData>\n";
    xml << "<Points>\n" << data.add("points", "Float64", 3, points) << "</Points>\n";
    std::vector<std::int64_t> connectivity, offsets;
    std::vector<std::uint8_t> types(model.triangleCount(), 5); // VTK_TRIANGLE
    for (const auto &tri : model.triangles()) {
      connectivity.insert(connectivity.end(), {tri[0], tri[1], tri[2]});
      offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    }
    xml << "<Cells>\n"
        << data.add("connectivity", "Int64", 1, connectivity) << data.add("offsets", "Int64", 1, offsets)
        << data.add("types", "UInt8", 1, types) << "</Cells>\n</Piece>\n</UnstructuredGrid>\n";
    std::snprintf(name, sizeof(name), "solid_%05d.vtu", index);
    writeAtomically(std::filesystem::path(directory_) / "mesh" / name, xml.str(), data.bytes());
  }
  {
    // Crack faces: one line cell per face side, at the current positions.
    const auto &network = model.crackNetwork();
    AppendedData data;
    std::ostringstream xml;
    const std::size_t faces = network.faces.size();
    xml << header(4 * faces, 2 * faces);
    std::vector<double> points;
    std::vector<double> opening, damage, pressure;
    std::vector<std::int32_t> separated, crack(2 * faces, -1);
    std::vector<std::int64_t> connectivity, offsets;
    for (std::size_t c = 0; c < network.cracks.size(); ++c) {
      for (int f : network.cracks[c].faces) {
        crack[2 * f] = crack[2 * f + 1] = static_cast<std::int32_t>(c);
      }
    }
    for (const auto &face : network.faces) {
      for (const auto &side : {face.sideA, face.sideB}) {
        for (int node : side) {
          points.insert(points.end(), {x[2 * node], x[2 * node + 1], 0.0});
        }
        connectivity.push_back(static_cast<std::int64_t>(points.size() / 3 - 2));
        connectivity.push_back(static_cast<std::int64_t>(points.size() / 3 - 1));
        offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
        opening.push_back(0.5 * (face.opening[0] + face.opening[1]));
        damage.push_back(face.damage);
        separated.push_back(face.separated ? 1 : 0);
        const auto i = static_cast<std::size_t>(&face - network.faces.data());
        pressure.push_back(i < crackPressure.size() ? crackPressure[i] : 0.0);
      }
    }
    std::vector<std::uint8_t> types(2 * faces, 3); // VTK_LINE
    xml << "<CellData Scalars=\"damage\">\n"
        << data.add("opening", "Float64", 1, opening) << data.add("damage", "Float64", 1, damage)
        << data.add("separated", "Int32", 1, separated) << data.add("crack", "Int32", 1, crack)
        << data.add("gas_pressure", "Float64", 1, pressure) << "</CellData>\n";
    xml << "<Points>\n" << data.add("points", "Float64", 3, points) << "</Points>\n";
    xml << "<Cells>\n"
        << data.add("connectivity", "Int64", 1, connectivity) << data.add("offsets", "Int64", 1, offsets)
        << data.add("types", "UInt8", 1, types) << "</Cells>\n</Piece>\n</UnstructuredGrid>\n";
    std::snprintf(name, sizeof(name), "cracks_%05d.vtu", index);
    writeAtomically(std::filesystem::path(directory_) / "mesh" / name, xml.str(), data.bytes());
  }
  times_.push_back(model.time());
  writePvd();
}

void VtuWriter::resume(std::span<const double> times, const std::string &previousDirectory) {
  namespace fs = std::filesystem;
  const fs::path from = fs::path(previousDirectory) / "mesh";
  const fs::path to = fs::path(directory_) / "mesh";
  std::error_code error;
  const bool sameFolder = fs::equivalent(from, to, error);
  char name[64];
  for (std::size_t i = 0; i < times.size(); ++i) {
    for (const char *part : {"solid", "cracks"}) {
      std::snprintf(name, sizeof(name), "%s_%05zu.vtu", part, i);
      if (!fs::exists(from / name)) {
        throw InputError("--restart: the snapshot " + (from / name).string() +
                         " of the checkpointed run is missing");
      }
      if (!sameFolder) {
        fs::copy_file(from / name, to / name, fs::copy_options::overwrite_existing);
      }
    }
  }
  if (sameFolder) {
    for (std::size_t i = times.size();; ++i) {
      bool any = false;
      for (const char *part : {"solid", "cracks"}) {
        std::snprintf(name, sizeof(name), "%s_%05zu.vtu", part, i);
        any = fs::remove(to / name, error) || any;
      }
      if (!any) {
        break;
      }
    }
  }
  times_.assign(times.begin(), times.end());
  writePvd();
}

void VtuWriter::writePvd() const {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" "
         "byte_order=\"LittleEndian\">\n"
         "<Collection>\n";
  char name[64];
  xml.precision(17);
  for (std::size_t i = 0; i < times_.size(); ++i) {
    std::snprintf(name, sizeof(name), "mesh/solid_%05zu.vtu", i);
    xml << "<DataSet timestep=\"" << times_[i] << "\" part=\"0\" file=\"" << name << "\"/>\n";
    std::snprintf(name, sizeof(name), "mesh/cracks_%05zu.vtu", i);
    xml << "<DataSet timestep=\"" << times_[i] << "\" part=\"1\" file=\"" << name << "\"/>\n";
  }
  xml << "</Collection>\n";
  writeAtomically(pvdPath_, xml.str(), {});
}

} // namespace blast::solid
