// The `run` entry point of a solid model file: outputs, the energy balance in the history, and
// input errors that name the key.
#include "blast/solid/SolidRun.h"

#include "blast/core/Error.h"
#include "blast/io/HistoryFile.h"
#include "blast/io/InputNode.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace blast;

namespace {

const char *smallModel = R"(
title: pulled plate
solid:
  mesh:
    rectangle: {width: 0.2, height: 0.05, cells: [20, 5]}
  material: {density: 2400.0, youngs_modulus: 2.0e10, poisson_ratio: 0.1}
  boundary_conditions:
    - {boundary: left, type: fixed}
    - boundary: right
      type: traction
      traction_x: {time: [0.0, 1.0e-4], value: [0.0, 5.0e5]}
solver:
  end_time: 2.0e-4
output:
  interval: 2.0e-5
  snapshot_interval: 1.0e-4
)";

std::filesystem::path scratch(const std::string &name) {
  const auto dir = std::filesystem::temp_directory_path() / ("blast_solid_run_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

} // namespace

TEST_CASE("run of a solid model writes history and snapshots", "[solid][run]") {
  const auto out = scratch("ok");
  const auto root = io::InputNode::fromString(smallModel, "small.yaml");
  solid::SolidRunOptions options;
  options.outputDirectory = out.string();
  options.quiet = true;
  REQUIRE(solid::runSolidModel(root, options) == 0);
  REQUIRE(std::filesystem::exists(out / "mesh.pvd"));
  REQUIRE(std::filesystem::exists(out / "mesh" / "solid_00000.vtu"));
  REQUIRE(std::filesystem::exists(out / "mesh" / "solid_00002.vtu"));
  REQUIRE(std::filesystem::exists(out / "mesh" / "cracks_00002.vtu"));
  io::HistoryReader history((out / "history.nc").string());
  const auto time = history.time();
  REQUIRE(time.size() == 11);
  REQUIRE(time.back() == Approx(2e-4));
  REQUIRE(history.units("kinetic_energy") == "J");
  const auto work = history.series("external_work");
  const auto error = history.series("energy_balance_error");
  REQUIRE(work.back() > 0.0);
  REQUIRE(error.back() < 0.01); // the issue's bound without fracture
  std::filesystem::remove_all(out);
}

TEST_CASE("bad solid input names the key", "[solid][run][input]") {
  const auto out = scratch("bad");
  solid::SolidRunOptions options;
  options.outputDirectory = out.string();
  options.quiet = true;
  const auto check = [&](const std::string &text, const std::string &key) {
    const auto root = io::InputNode::fromString(text, "bad.yaml");
    try {
      solid::runSolidModel(root, options);
      FAIL("no InputError");
    } catch (const InputError &e) {
      INFO(e.what());
      REQUIRE(std::string(e.what()).find(key) != std::string::npos);
    }
  };
  std::string model = smallModel;
  check(std::string(model).replace(model.find("poisson_ratio: 0.1"), 18, "poisson_ratio: 0.7"),
        "poisson_ratio");
  check(std::string(model).replace(model.find("boundary: right"), 15, "boundary: rite"), "boundary");
  check(std::string(model).replace(model.find("title:"), 6, "colour: red\ntitle:"), "colour");
  check(std::string(model).replace(model.find("rectangle:"), 10, "file: nowhere.msh\n    rectangle:"),
        "mesh");
  // Counts of cells are whole and bounded (1.5 was truncated, 1e5 x 1e5 hung building the mesh).
  check(std::string(model).replace(model.find("cells: [20, 5]"), 14, "cells: [1.5, 5]"), "cells");
  check(std::string(model).replace(model.find("cells: [20, 5]"), 14, "cells: [100000, 100000]"), "cells");
  // A run that could never end, or whose records could not all be written, is refused.
  check(std::string(model).replace(model.find("end_time: 2.0e-4"), 16, "end_time: 1.0e308"), "end_time");
  check(std::string(model).replace(model.find("interval: 2.0e-5"), 16, "interval: 2.0e-20"), "interval");
  check(std::string(model).replace(model.find("snapshot_interval: 1.0e-4"), 25, "snapshot_interval: 1.0e-30"),
        "snapshot_interval");
  check(std::string(model).replace(model.find("interval: 2.0e-5"), 16, "interval: 1.0e-3"), "interval");
  // An axisymmetric solid has no thickness (the key was ignored).
  check(std::string(model).replace(model.find("solid:\n"), 7,
                                   "solid:\n  analysis: axisymmetric\n  thickness: 2.0\n"),
        "key 'solid.thickness': an axisymmetric solid");
  std::filesystem::remove_all(out);
}

TEST_CASE("a meshed block's openings lie inside it and apart, each with its own name",
          "[solid][run][input]") {
  // Refused before Gmsh sees them: overlapping loops made Gmsh throw past its API (an abort).
  const auto block = [](const std::string &size, const std::string &openings) {
    return "solid:\n  mesh:\n    block:\n      width: 2.0\n      height: 1.0\n      size: " + size + "\n" +
           openings +
           "  material: {density: 2400.0, youngs_modulus: 2.0e10, poisson_ratio: 0.1}\nsolver:\n  end_time: "
           "1.0e-4\n";
  };
  const auto refused = [](const std::string &text, const std::string &words) {
    INFO(text);
    const auto root = io::InputNode::fromString(text, "block.yaml");
    REQUIRE_THROWS_WITH(solid::buildSolidModel(root.child("solid")), Catch::Contains(words));
  };
  const std::string slot =
      "      slots:\n        - {name: slot, center: [1.0, 0.5], width: 0.02, height: 0.6}\n";
  refused(
      block("0.2", slot + "      holes:\n        - {name: hole, center: [1.05, 0.5], radius: 0.05}\n"),
      "block.yaml:10: key 'solid.mesh.block.holes[0].center': hole 'hole' (radius 0.05 m at (1.05, 0.5) m) "
      "overlaps or touches slot 'slot'");
  refused(block("0.2", "      holes:\n        - {name: a, center: [0.5, 0.5], radius: 0.1}\n"
                       "        - {name: b, center: [0.69, 0.5], radius: 0.1}\n"),
          "key 'solid.mesh.block.holes[1].center': hole 'b'");
  refused(block("0.2", "      slots:\n        - {name: s, center: [1.0, 0.9], width: 0.02, height: 0.3}\n"),
          "must lie inside the block, [0, 2] x [0, 1] m");
  refused(block("0.2", "      holes:\n        - {name: top, center: [0.5, 0.5], radius: 0.1}\n"),
          "key 'solid.mesh.block.holes[0].name': must not be empty nor a name of the block's edges");
  refused(block("2.5", ""), "key 'solid.mesh.block.size': value 2.5 is out of range; allowed (0, 2] [m]");
  // Apart, they mesh; two holes of one name are one boundary (one pressure on both).
  const auto root = io::InputNode::fromString(
      block("0.2", slot + "      holes:\n        - {name: hole, center: [1.5, 0.5], radius: 0.05}\n"
                          "        - {name: hole, center: [0.5, 0.5], radius: 0.05}\n"),
      "block.yaml");
  CHECK(solid::buildSolidModel(root.child("solid"))->boundaryGroup("hole") >= 0);
}
