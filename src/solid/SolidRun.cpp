#include "blast/solid/SolidRun.h"

#include "blast/core/Error.h"
#include "blast/core/NumberText.h"
#include "blast/core/Progress.h"
#include "blast/io/HistoryFile.h"
#include "blast/io/OutputGrid.h"
#include "blast/io/OutputLock.h"
#include "blast/io/OutputLoop.h"
#include "blast/io/RunLimits.h"
#include "blast/solid/MeshGenerator.h"
#include "blast/solid/SolidHistory.h"
#include "blast/solid/TimeTable.h"
#include "blast/solid/VtuWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace blast::solid {
namespace {

struct Box {
  double x0, y0, x1, y1;
};

// A slot (rectangle) or a hole (circle) of a meshed block, for the checks of where it lies.
struct Opening {
  std::string kind, name;
  double cx = 0.0, cy = 0.0, halfWidth = 0.0, halfHeight = 0.0, radius = 0.0; // radius > 0: a hole

  static Opening slot(const RectangularSlot &s) {
    return {"slot", s.name, s.centerX, s.centerY, 0.5 * s.width, 0.5 * s.height, 0.0};
  }
  static Opening hole(const CircularHole &h) {
    return {"hole", h.name, h.centerX, h.centerY, 0.0, 0.0, h.radius};
  }
  [[nodiscard]] bool isHole() const { return radius > 0.0; }
  [[nodiscard]] Box bounds() const {
    const double hx = isHole() ? radius : halfWidth, hy = isHole() ? radius : halfHeight;
    return {cx - hx, cy - hy, cx + hx, cy + hy};
  }
  // Distance from (x, y) to this slot's rectangle (0 inside).
  [[nodiscard]] double slotDistance(double x, double y) const {
    const double dx = std::max(std::abs(x - cx) - halfWidth, 0.0);
    const double dy = std::max(std::abs(y - cy) - halfHeight, 0.0);
    return std::hypot(dx, dy);
  }
  // Whether the two openings overlap or touch.
  [[nodiscard]] bool meets(const Opening &o) const {
    if (isHole() && o.isHole()) {
      return std::hypot(cx - o.cx, cy - o.cy) <= radius + o.radius;
    }
    if (isHole() != o.isHole()) {
      const Opening &circle = isHole() ? *this : o;
      const Opening &rectangle = isHole() ? o : *this;
      return rectangle.slotDistance(circle.cx, circle.cy) <= circle.radius;
    }
    return std::abs(cx - o.cx) <= halfWidth + o.halfWidth && std::abs(cy - o.cy) <= halfHeight + o.halfHeight;
  }
  [[nodiscard]] std::string describe() const {
    return kind + " '" + name + "' (" +
           (isHole() ? "radius " + numberText(radius) + " m"
                     : numberText(2.0 * halfWidth) + " m x " + numberText(2.0 * halfHeight) + " m") +
           " at (" + numberText(cx) + ", " + numberText(cy) + ") m)";
  }
};
constexpr long kStepsBeforeInstabilityCheck = 50;

// A key that is either a number (constant) or a table {time: [s], value: [unit]}.
TimeTable readTimeFunction(const io::InputNode &node, const std::string &key, const Range &range,
                           const std::string &unit) {
  if (node.isMapping(key)) {
    const auto table = node.child(key);
    const auto times = table.numbers("time", Range::any(), "s");
    const auto values = table.numbers("value", range, unit);
    if (times.size() != values.size() || times.empty()) {
      table.fail("value", "needs as many values as times (" + std::to_string(times.size()) + ")");
    }
    for (std::size_t i = 1; i < times.size(); ++i) {
      if (!(times[i] > times[i - 1])) {
        table.fail("time", "times must increase strictly");
      }
    }
    return TimeTable(times, values);
  }
  return TimeTable::constant(node.number(key, range, unit));
}

std::array<double, 2> readPair(const io::InputNode &node, const std::string &key, const Range &range,
                               const std::string &unit) {
  const auto values = node.numbers(key, range, unit);
  if (values.size() != 2) {
    node.fail(key, "needs two values [x, y] (" + unit + ")");
  }
  return {values[0], values[1]};
}

Mesh readMesh(const io::InputNode &solid, std::vector<std::string> &closedBoundaries) {
  const auto mesh = solid.child("mesh");
  const int kinds =
      (mesh.has("file") ? 1 : 0) + (mesh.has("block") ? 1 : 0) + (mesh.has("rectangle") ? 1 : 0);
  if (kinds != 1) {
    mesh.fail(
        "",
        "give exactly one of `file` (a Gmsh .msh or .geo), `block` (generated) or `rectangle` (structured)");
  }
  try {
    if (mesh.has("file")) {
      std::filesystem::path path = mesh.text("file");
      if (path.is_relative()) {
        path = std::filesystem::path(solid.file()).parent_path() / path;
      }
      if (!std::filesystem::is_regular_file(path)) {
        mesh.fail("file", "no such mesh file '" + path.string() + "'");
      }
      return MeshGenerator::importFile(path.string());
    }
    if (mesh.has("rectangle")) {
      const auto r = mesh.child("rectangle");
      const auto origin =
          r.has("origin") ? readPair(r, "origin", Range::any(), "m") : std::array<double, 2>{0, 0};
      const auto cells = r.numbers("cells", Range::atLeast(1), "1");
      if (cells.size() != 2) {
        r.fail("cells", "needs two counts [nx, ny]");
      }
      if (cells[0] != std::floor(cells[0]) || cells[1] != std::floor(cells[1])) {
        r.fail("cells", "needs whole numbers of cells [nx, ny]");
      }
      // Two triangles per cell: 1e7 cells (2e7 triangles, a few GB) is the most a run is let build.
      if (cells[0] * cells[1] > 1e7) {
        r.fail("cells", "nx x ny = " + std::to_string(cells[0] * cells[1]) + " cells; allowed at most 1e7");
      }
      return Mesh::rectangle(origin[0], origin[1], r.number("width", Range::positive(), "m"),
                             r.number("height", Range::positive(), "m"), static_cast<int>(cells[0]),
                             static_cast<int>(cells[1]));
    }
    const auto b = mesh.child("block");
    BlockGeometry g;
    const auto origin =
        b.has("origin") ? readPair(b, "origin", Range::any(), "m") : std::array<double, 2>{0, 0};
    g.x0 = origin[0];
    g.y0 = origin[1];
    g.width = b.number("width", Range::positive(), "m");
    g.height = b.number("height", Range::positive(), "m");
    // An element larger than the block is no mesh of it (a few triangles, and an energy balance
    // off by more than the energy); one longer than a thin strip is wide still meshes it.
    const double largest = std::max(g.width, g.height);
    g.size = b.number("size", Range::openClosed(0.0, largest), "m");
    g.refinementDistance = b.number("refinement_distance", 0.0, Range::nonNegative(), "m");
    // Openings that share a name form one boundary (several holes under one pressure); one named
    // like a block edge would merge with that edge, and a condition on it would take both.
    const std::vector<std::string> edges{"bottom", "right", "top", "left"};
    const auto uniqueName = [&edges](const io::InputNode &opening) {
      std::string name = opening.text("name");
      if (name.empty() || std::find(edges.begin(), edges.end(), name) != edges.end()) {
        opening.fail("name", "must not be empty nor a name of the block's edges (bottom, right, top, left), "
                             "which would merge the opening with that edge: not '" +
                                 name + "'");
      }
      return name;
    };
    // The openings must lie inside the block and apart from each other (Gmsh cannot mesh
    // overlapping loops): checked here, against the key that places each.
    std::vector<Opening> openings;
    const auto place = [&](const io::InputNode &node, const Opening &opening) {
      const Box block{g.x0, g.y0, g.x0 + g.width, g.y0 + g.height};
      const Box bounds = opening.bounds();
      if (!(bounds.x0 > block.x0 && bounds.y0 > block.y0 && bounds.x1 < block.x1 && bounds.y1 < block.y1)) {
        node.fail("center", opening.describe() + " must lie inside the block, [" + numberText(block.x0) +
                                ", " + numberText(block.x1) + "] x [" + numberText(block.y0) + ", " +
                                numberText(block.y1) + "] m, without touching its edges");
      }
      for (const auto &other : openings) {
        if (opening.meets(other)) {
          node.fail("center", opening.describe() + " overlaps or touches " + other.describe() +
                                  ": openings must lie apart");
        }
      }
      openings.push_back(opening);
    };
    for (const auto &s : b.optionalList("slots")) {
      RectangularSlot slot;
      slot.name = uniqueName(s);
      const auto c = readPair(s, "center", Range::any(), "m");
      slot.centerX = c[0];
      slot.centerY = c[1];
      slot.width = s.number("width", Range::positive(), "m");
      slot.height = s.number("height", Range::positive(), "m");
      slot.size = s.number("size", 0.0, Range::closed(0.0, largest), "m");
      place(s, Opening::slot(slot));
      closedBoundaries.push_back(slot.name);
      g.slots.push_back(slot);
    }
    for (const auto &h : b.optionalList("holes")) {
      CircularHole hole;
      hole.name = uniqueName(h);
      const auto c = readPair(h, "center", Range::any(), "m");
      hole.centerX = c[0];
      hole.centerY = c[1];
      hole.radius = h.number("radius", Range::positive(), "m");
      hole.size = h.number("size", 0.0, Range::closed(0.0, largest), "m");
      place(h, Opening::hole(hole));
      closedBoundaries.push_back(hole.name);
      g.holes.push_back(hole);
    }
    return MeshGenerator::block(g);
  } catch (const InputError &) {
    throw;
  } catch (const Error &e) {
    mesh.fail("", e.what());
  }
}

ElasticMaterial readMaterial(const io::InputNode &m) {
  ElasticMaterial material;
  material.density = m.number("density", Range::positive(), "kg/m^3");
  material.youngsModulus = m.number("youngs_modulus", Range::positive(), "Pa");
  material.poissonRatio = m.number("poisson_ratio", Range::open(-1.0, 0.5), "1");
  return material;
}

std::unique_ptr<SolidModel> build(const io::InputNode &solid, std::vector<std::string> &closedBoundaries) {
  SolidSettings settings;
  settings.analysis =
      solid.choice("analysis", "plane_strain", {"plane_strain", "axisymmetric"}) == "axisymmetric"
          ? Analysis::Axisymmetric
          : Analysis::PlaneStrain;
  if (settings.analysis == Analysis::Axisymmetric && solid.has("thickness")) {
    solid.fail("thickness",
               "an axisymmetric solid is revolved about the axis x = 0: it has no thickness (leave "
               "the key out, or use `analysis: plane_strain`)");
  }
  settings.thickness = solid.number("thickness", 1.0, Range::positive(), "m");
  settings.material = readMaterial(solid.child("material"));
  if (const auto f = solid.optionalChild("fracture")) {
    settings.fracture.enabled = f->flag("enabled", true);
    settings.fracture.tensileStrength = f->number("tensile_strength", Range::positive(), "Pa");
    settings.fracture.fractureEnergy = f->number("fracture_energy", Range::positive(), "J/m^2");
    settings.fracture.shearStrength = f->number("shear_strength", 0.0, Range::nonNegative(), "Pa");
    settings.fracture.softening = f->choice("softening", "linear", {"linear", "bilinear"}) == "bilinear"
                                      ? Softening::Bilinear
                                      : Softening::Linear;
    settings.fracture.penaltyFactor = f->number("penalty_factor", 10.0, Range::positive(), "1");
    settings.fracture.initiation =
        f->choice("initiation", "principal_stress", {"principal_stress", "edge_traction"}) == "edge_traction"
            ? Initiation::EdgeTraction
            : Initiation::PrincipalStress;
    settings.fracture.checkInterval =
        static_cast<int>(f->integer("check_interval", 1, Range::closed(1, 1000)));
    settings.fracture.surfaceUpdateInterval =
        static_cast<int>(f->integer("surface_update_interval", 10, Range::closed(1, 1000)));
  }
  if (const auto c = solid.optionalChild("contact")) {
    settings.contact.enabled = c->flag("enabled", true);
    settings.contact.penaltyFactor = c->number("penalty_factor", 10.0, Range::positive(), "1");
    settings.contact.friction = c->number("friction", 0.0, Range::nonNegative(), "1");
    settings.contact.searchBuffer = c->number("search_buffer", 0.0, Range::nonNegative(), "m");
  }
  settings.massDamping = solid.number("mass_damping", 0.0, Range::nonNegative(), "1/s");
  if (solid.has("gravity")) {
    settings.gravity = readPair(solid, "gravity", Range::any(), "m/s^2");
  }
  settings.timeStepSafety = solid.number("time_step_safety", 0.5, Range{0.0, 1.0, true, false}, "1");
  settings.threads = static_cast<int>(solid.integer("threads", 0, Range::closed(0, 1024)));
  if (const auto erosion = solid.optionalChild("erosion")) {
    settings.erosionJacobian = erosion->number("min_area_ratio", Range::open(0.0, 1.0), "1");
  }

  for (const auto &joint : solid.optionalList("joints")) {
    settings.joints.push_back(
        {readPair(joint, "from", Range::any(), "m"), readPair(joint, "to", Range::any(), "m")});
  }
  Mesh mesh = readMesh(solid, closedBoundaries);
  const auto conditions = solid.optionalList("boundary_conditions");
  for (const auto &bc : conditions) {
    const auto name = bc.text("boundary");
    if (mesh.groupId(name) < 0) {
      std::string known;
      for (const auto &g : mesh.groupNames) {
        known += (known.empty() ? "" : ", ") + g;
      }
      bc.fail("boundary", "no boundary named '" + name + "' in the mesh (it has: " + known + ")");
    }
  }
  std::unique_ptr<SolidModel> model;
  try {
    model = std::make_unique<SolidModel>(std::move(mesh), settings);
  } catch (const Error &e) {
    solid.fail(std::string(e.what()).rfind("joint", 0) == 0 ? "joints" : "", e.what());
  }
  for (const auto &bc : conditions) {
    const auto name = bc.text("boundary");
    const auto type = bc.choice("type", {"fixed", "roller", "velocity", "pressure", "traction"});
    try {
      if (type == "fixed") {
        model->addVelocityCondition(VelocityCondition::fixed(name));
      } else if (type == "roller") {
        model->addVelocityCondition(
            VelocityCondition::roller(name, bc.choice("normal", {"x", "y"}) == "x" ? 0 : 1));
      } else if (type == "velocity") {
        VelocityCondition c;
        c.boundary = name;
        if (bc.has("velocity_x")) {
          c.velocityX = readTimeFunction(bc, "velocity_x", Range::any(), "m/s");
        }
        if (bc.has("velocity_y")) {
          c.velocityY = readTimeFunction(bc, "velocity_y", Range::any(), "m/s");
        }
        if (!c.velocityX && !c.velocityY) {
          bc.fail("type", "a velocity condition needs velocity_x and/or velocity_y (m/s)");
        }
        model->addVelocityCondition(c);
      } else if (type == "pressure") {
        const auto table = readTimeFunction(bc, "pressure", Range::any(), "Pa");
        model->addPressure({name, [table](double t, int) { return table(t); }});
      } else {
        TractionCondition c;
        c.boundary = name;
        const auto tx = bc.has("traction_x") ? readTimeFunction(bc, "traction_x", Range::any(), "Pa")
                                             : TimeTable::constant(0);
        const auto ty = bc.has("traction_y") ? readTimeFunction(bc, "traction_y", Range::any(), "Pa")
                                             : TimeTable::constant(0);
        c.tractionX = tx;
        c.tractionY = ty;
        model->addTraction(c);
      }
    } catch (const InputError &) {
      throw;
    } catch (const Error &e) {
      bc.fail("boundary", e.what());
    }
  }
  if (solid.has("initial_velocity")) {
    const auto v = readPair(solid, "initial_velocity", Range::any(), "m/s");
    model->setVelocity(v[0], v[1]);
  }
  return model;
}

} // namespace

std::unique_ptr<SolidModel> buildSolidModel(const io::InputNode &solid) {
  std::vector<std::string> closed;
  return build(solid, closed);
}

int runSolidModel(const io::InputNode &root, const SolidRunOptions &options) {
  (void)root.text("title", "");
  const auto solid = root.child("solid");
  std::vector<std::string> closed;
  auto model = build(solid, closed);
  const auto solver = root.child("solver");
  const double endTime = solver.number("end_time", Range{0.0, io::kLongestEndTime, true, false}, "s");
  const double fixedStep = solver.number("time_step", 0.0, Range::nonNegative(), "s");
  const auto output = root.optionalChild("output");
  const double historyInterval = output
                                     ? output->number("interval", endTime / 1000.0,
                                                      Range::closed(endTime / io::kMostRecords, endTime), "s")
                                     : endTime / 1000.0;
  const double snapshotInterval = output ? output->number("snapshot_interval", endTime / 20.0,
                                                          Range::atLeast(endTime / io::kMostSnapshots), "s")
                                         : endTime / 20.0;
  root.checkUnknownKeys();

  if (fixedStep > 0.0) {
    try {
      model->setTimeStep(fixedStep);
    } catch (const Error &e) {
      solver.fail("time_step", e.what());
    }
  }
  if (options.checkOnly) {
    return 0;
  }
  const std::filesystem::path out = options.outputDirectory.empty() ? "." : options.outputDirectory;
  std::filesystem::create_directories(out);
  io::OutputGrid grid(model->time(), endTime, historyInterval, snapshotInterval);
  std::optional<io::OpenedRestart> restart;
  std::optional<io::PreviousHistory> previous;
  if (!options.checkpoint.restartFrom.empty()) {
    restart = io::openRestart(options.checkpoint.restartFrom, "solid", root, historyInterval,
                              snapshotInterval, endTime);
    model->restoreState(*restart->reader, "solid");
    grid.resume(static_cast<long>(restart->reader->integer("solid.next_record")),
                static_cast<long>(restart->reader->integer("solid.next_snapshot")));
    if (options.checkpoint.clearOutputs) {
      io::clearRunOutputs(out); // the restart file fits: what an earlier run left here goes
    }
    previous.emplace(options.checkpoint.restartFrom, out);
  }
  io::HistoryWriter history((out / "history.nc").string());
  history.addGlobalAttribute("source", "blastfdem solid (FEM/DEM)");
  SolidHistory series(history, *model, closed);
  history.endDefinition();
  VtuWriter snapshots(out.string());
  io::CheckpointSchedule checkpoints(options.checkpoint, out);

  const auto record = [&] {
    const auto e = model->energies();
    // Half of the energy unaccounted for: the explicit integration has become unstable. Not over
    // the first steps: a load applied at once, at a step near the stable one, leaves a leapfrog
    // residual of the order of the little energy put in so far (100 % at 1.5 steps, 23 % at 2.4,
    // 6 % at 5 in Example 3's block) that falls as the wave enters the block, while an
    // instability grows by a factor per step and passes any bound within a few steps more.
    if (model->steps() >= kStepsBeforeInstabilityCheck && e.relativeError() > 0.5) {
      throw SolverError("solid: the energy balance is violated by " + numberText(100.0 * e.relativeError()) +
                        " % at t = " + numberText(model->time()) + " s (unstable run)");
    }
    history.beginRecord(model->time());
    series.write(*model);
    history.flush();
  };
  // After a record and its snapshot: the state, the next record and snapshot times.
  const auto checkpoint = [&] {
    io::RestartWriter entries;
    model->saveState(entries, "solid");
    entries.putInteger("solid.next_record", grid.nextRecord());
    entries.putInteger("solid.next_snapshot", grid.nextSnapshot());
    entries.put("solid.snapshot_times", snapshots.times());
    checkpoints.write(entries, "solid", root,
                      {model->time(), history.records(), static_cast<std::size_t>(snapshots.snapshots()),
                       historyInterval, snapshotInterval});
  };
  Progress progress("solid", 0.0, endTime, options.quiet ? nullptr : stderr);
  if (restart) {
    history.copyRecords(previous->path(), restart->position.records);
    previous->copied();
    const auto times = restart->reader->reals("solid.snapshot_times");
    restart->reader->expectCount("solid.snapshot_times", restart->position.snapshots, times.size());
    snapshots.resume(times, options.checkpoint.restartFrom.parent_path().string());
  }
  io::RunSteps steps;
  steps.time = [&] { return model->time(); };
  steps.advance = [&](double target) {
    model->advanceTo(std::min(target, model->time() + 64.0 * model->timeStep()));
    if (!options.quiet) {
      progress.update(model->time(), model->steps());
    }
  };
  steps.record = record;
  steps.snapshot = [&] { snapshots.write(*model); };
  steps.checkpoint = checkpoint;
  io::runOutputLoop(grid, checkpoints, restart.has_value(), steps);
  if (!options.quiet) {
    progress.finish(model->time(), model->steps());
    // Every run reports its balance.
    const auto e = model->energies();
    std::printf("solid run to t = %.6g s: %ld steps, %zu failed edges, %zu fragments, %zu eroded triangles "
                "(%.6e J)\n",
                model->time(), model->steps(), model->failedEdgeCount(), model->fragments().size(),
                model->erodedTriangleCount(), e.eroded);
    std::printf("  energy balance: kinetic %.6e + strain %.6e + cohesive %.6e + contact %.6e + dissipated "
                "and eroded %.6e "
                "vs work %.6e + initial %.6e J; residual %.3e J, relative error %.2e\n",
                e.kinetic, e.strain, e.cohesiveStored, e.contactStored,
                e.fractureDissipated + e.frictionDissipated + e.dampingDissipated + e.eroded, e.externalWork,
                e.initial, e.residual(), e.relativeError());
    std::printf("  history: %s, snapshots: %s\n", (out / "history.nc").string().c_str(),
                snapshots.pvdPath().c_str());
    if (checkpoints.enabled()) {
      std::printf("  restart file: %s\n", checkpoints.path().string().c_str());
    }
  }
  return 0;
}

} // namespace blast::solid
