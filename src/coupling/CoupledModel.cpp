#include "blast/coupling/CoupledModel.h"

#include "blast/core/Error.h"
#include "blast/gas/GasModel.h"
#include "blast/io/RunLimits.h"
#include "blast/solid/SolidRun.h"

#include <algorithm>
#include <limits>
#include <sstream>

namespace blast::coupling {
namespace {

// The nodes of a chamber's wall: its boundary's nodes on its part (a face the part's plane cuts
// is clipped there: its end beyond the plane is not the chamber's).
std::vector<std::array<double, 2>> wallNodes(const solid::SolidModel &solid, const std::string &boundary,
                                             const BoundaryPart &part) {
  const auto x = solid.positions();
  std::vector<std::array<double, 2>> nodes;
  for (const auto &[a, b] : solid.boundaryFaces(boundary)) {
    for (const int n : {a, b}) {
      const auto i = 2 * static_cast<std::size_t>(n);
      if (part.contains(x[i], x[i + 1])) {
        nodes.push_back({x[i], x[i + 1]});
      }
    }
  }
  return nodes;
}

std::string pointText(const std::array<double, 2> &p) {
  std::ostringstream out;
  out << "(" << p[0] << ", " << p[1] << ") m";
  return out.str();
}

// The zone must hold the chamber's wall: the gas loads faces and enters cracks only inside it, so a
// zone beside the wall would vent every crack at once.
void requireZoneHoldsWall(const io::InputNode &zoneNode, const EffectiveZone &zone,
                          std::span<const std::array<double, 2>> wall, const std::string &chamber) {
  for (const auto &p : wall) {
    if (!zone.contains(p[0], p[1])) {
      zoneNode.fail("", "must contain the wall of chamber '" + chamber +
                            "' (the gas loads faces and enters cracks " +
                            "only inside it), but its wall's point " + pointText(p) +
                            " lies outside the zone (" + zone.describe() + ")");
    }
  }
}

// A front that never crosses the wall would load all of it at its start (or none of it).
void requireFrontCrossesWall(const io::InputNode &frontNode, const DetonationFront &front,
                             std::span<const std::array<double, 2>> wall, const std::string &chamber) {
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (const auto &p : wall) {
    low = std::min(low, p[static_cast<std::size_t>(front.axis)]);
    high = std::max(high, p[static_cast<std::size_t>(front.axis)]);
  }
  if (std::max(front.from, front.to) < low || std::min(front.from, front.to) > high) {
    std::ostringstream message;
    message << "the front's path from " << front.from << " to " << front.to << " m along "
            << (front.axis == 0 ? "x" : "y") << " must cross the wall of chamber '" << chamber
            << "', which spans [" << low << ", " << high << "] m";
    frontNode.fail("from", message.str());
  }
}

std::array<double, 2> readPoint(const io::InputNode &node, const std::string &key) {
  const auto values = node.numbers(key, Range::any(), "m");
  if (values.size() != 2) {
    node.fail(key, "needs two coordinates [x, y] (m)");
  }
  return {values[0], values[1]};
}

} // namespace

EffectiveZone readEffectiveZone(const io::InputNode &zone) {
  const int kinds =
      (zone.has("circle") ? 1 : 0) + (zone.has("rectangle") ? 1 : 0) + (zone.has("polygon") ? 1 : 0);
  if (kinds != 1) {
    zone.fail("", "give exactly one of `circle` (center, radius), `rectangle` (lower, upper) or `polygon` "
                  "(vertices)");
  }
  try {
    if (zone.has("circle")) {
      const auto circle = zone.child("circle");
      return EffectiveZone::circle(readPoint(circle, "center"),
                                   circle.number("radius", Range::positive(), "m"));
    }
    if (zone.has("rectangle")) {
      const auto rectangle = zone.child("rectangle");
      const auto lower = readPoint(rectangle, "lower");
      const auto upper = readPoint(rectangle, "upper");
      if (!(upper[0] > lower[0] && upper[1] > lower[1])) {
        rectangle.fail("upper", "must lie above and to the right of `lower`");
      }
      return EffectiveZone::rectangle(lower, upper);
    }
    const auto polygon = zone.child("polygon");
    const auto xs = polygon.numbers("x", Range::any(), "m");
    const auto ys = polygon.numbers("y", Range::any(), "m");
    if (xs.size() != ys.size() || xs.size() < 3) {
      polygon.fail("y", "needs lists `x` and `y` of the same length (>= 3 vertices)");
    }
    std::vector<std::array<double, 2>> vertices;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      vertices.push_back({xs[i], ys[i]});
    }
    return EffectiveZone::polygon(std::move(vertices));
  } catch (const InputError &) {
    throw;
  } catch (const Error &e) {
    zone.fail("", e.what());
  }
}

CoupledModel loadCoupledModel(const io::InputNode &root) {
  CoupledModel model;
  // The pistons' events, which the gas's conduits may wait on.
  std::vector<std::string> pistonEvents;
  if (const auto coupling = root.optionalChild("coupling")) {
    for (const auto &node : coupling->optionalList("chambers")) {
      if (const auto piston = node.optionalChild("piston")) {
        pistonEvents.push_back(piston->text("name") + "_exit");
      }
    }
  }
  if (root.has("bodies")) {
    root.fail("bodies", "a coupled model moves its walls with the solid: gas `bodies` are not allowed");
  }
  gas::GasModel gas = gas::loadGasModel(root, gas::EosRegistry::withBuiltins(), pistonEvents);
  model.title = gas.title;
  model.endTime = gas.endTime;
  model.outputInterval = gas.outputInterval;
  const auto solidNode = root.child("solid");
  auto solid = solid::buildSolidModel(solidNode);
  const auto solver = root.child("solver");
  const double fixedStep = solver.number("time_step", 0.0, Range::nonNegative(), "s");
  if (fixedStep > 0.0) {
    try {
      solid->setTimeStep(fixedStep);
    } catch (const Error &e) {
      solver.fail("time_step", e.what());
    }
  }
  model.snapshotInterval = model.endTime / 20.0;
  if (const auto output = root.optionalChild("output")) {
    model.snapshotInterval = output->number("snapshot_interval", model.snapshotInterval,
                                            Range::atLeast(model.endTime / io::kMostSnapshots), "s");
  }

  const auto coupling = root.child("coupling");
  CouplingSettings settings;
  settings.splitting =
      coupling.choice("splitting", "strang", {"lie", "strang"}) == "lie" ? Splitting::lie : Splitting::strang;
  settings.solidStepsPerMacroStep =
      static_cast<int>(coupling.integer("solid_steps_per_macro_step", 1, Range::closed(1, 1000)));
  settings.maxSolidStepsPerMacroStep = static_cast<int>(coupling.integer(
      "max_solid_steps_per_macro_step", settings.solidStepsPerMacroStep, Range::closed(1, 1000)));
  if (settings.maxSolidStepsPerMacroStep < settings.solidStepsPerMacroStep) {
    coupling.fail("max_solid_steps_per_macro_step", "must be at least solid_steps_per_macro_step (" +
                                                        std::to_string(settings.solidStepsPerMacroStep) +
                                                        ")");
  }
  settings.macroStepPressureChange =
      coupling.number("macro_step_pressure_change", 0.01, Range::open(0.0, 1.0), "1");
  settings.crackUpdateInterval =
      static_cast<int>(coupling.integer("crack_update_interval", 1, Range::closed(1, 1000)));
  settings.ventUpdateTolerance = coupling.number("vent_update_tolerance", 0.02, Range::open(0.0, 1.0), "1");
  const std::string loading = coupling.choice("loading", "coupled", {"coupled", "held"});
  // Read in either case, so that one file serves both algorithms (`--set coupling.loading=held`).
  settings.heldPressure = coupling.number("held_pressure", 0.0, Range::nonNegative(), "Pa");
  settings.heldUntil = coupling.number("held_until", -1.0, Range::any(), "s");
  if (loading == "held") {
    settings.loading = Loading::held;
    if (!(settings.heldPressure > 0.0)) {
      coupling.fail("held_pressure", "`loading: held` needs the held pressure (Pa, > 0)");
    }
  }
  std::vector<ChamberCoupling> chambers;
  std::vector<std::string> coupled; // the gas chambers the couplings name
  for (const auto &node : coupling.list("chambers")) {
    ChamberCoupling c;
    const std::string name = node.text("chamber");
    c.chamber = gas.network->findChamber(name);
    if (c.chamber < 0 || gas.network->chamber(c.chamber).reservoir) {
      node.fail("chamber", "no (non-reservoir) chamber named '" + name + "' in `chambers`");
    }
    c.boundary = node.text("boundary");
    if (solid->boundaryGroup(c.boundary) < 0) {
      node.fail("boundary", "the solid has no boundary named '" + c.boundary + "'");
    }
    const std::string cracks = node.choice("cracks", "conduits", {"conduits", "lumped", "none"});
    c.cracks = cracks == "conduits" ? CrackFlow::conduits
               : cracks == "lumped" ? CrackFlow::lumped
                                    : CrackFlow::none;
    if (const auto front = node.optionalChild("front")) {
      c.front.axis = front->choice("axis", {"x", "y"}) == "x" ? 0 : 1;
      c.front.from = front->number("from", Range::any(), "m");
      c.front.to = front->number("to", Range::any(), "m");
      c.front.velocity = front->number("velocity", Range::positive(), "m/s");
      c.front.time = front->number("time", 0.0, Range::nonNegative(), "s");
    }
    if (const auto piston = node.optionalChild("piston")) {
      c.piston = piston->text("boundary");
      if (solid->boundaryGroup(c.piston) < 0) {
        piston->fail("boundary", "the solid has no boundary named '" + c.piston + "'");
      }
      const std::string pistonName = piston->text("name");
      if (pistonName.empty()) {
        piston->fail("name", "must not be empty (its exit event is named '<name>_exit')");
      }
      c.pistonEvent = pistonName + "_exit";
      if (node.has("part") || node.has("front")) {
        node.fail("piston", "a chamber closed by a piston takes its whole boundary (no `part` or `front`)");
      }
    }
    if (const auto part = node.optionalChild("part")) {
      c.part.axis = part->choice("axis", {"x", "y"}) == "x" ? 0 : 1;
      c.part.min = part->number("min", c.part.min, Range::any(), "m");
      c.part.max = part->number("max", c.part.max, Range::any(), "m");
      if (!(c.part.max > c.part.min)) {
        part->fail("max", "must be > min (m)");
      }
    }
    if (node.has("vent_to")) {
      const std::string vent = node.text("vent_to");
      c.atmosphere = gas.network->findChamber(vent);
      if (c.atmosphere < 0 || !gas.network->chamber(c.atmosphere).reservoir) {
        node.fail("vent_to", "no reservoir chamber named '" + vent + "'");
      }
    }
    c.crackFriction = node.number("crack_friction", 0.0, Range::closed(0.0, 10.0), "1");
    c.ventRamp = node.number("vent_ramp", 0.0, Range::closed(0.0, 100.0), "m");
    const auto wall = wallNodes(*solid, c.boundary, c.part);
    if (const auto front = node.optionalChild("front"); front && !wall.empty()) {
      requireFrontCrossesWall(*front, c.front, wall, name);
    }
    if (const auto zone = node.optionalChild("effective_zone")) {
      c.zone = readEffectiveZone(*zone);
      requireZoneHoldsWall(*zone, c.zone, wall, name);
    }
    chambers.push_back(std::move(c));
    coupled.push_back(name);
  }
  // A chamber takes its volume from the solid exactly when a coupling names it.
  for (const auto &node : root.list("chambers")) {
    const std::string name = node.text("name");
    const bool named = std::find(coupled.begin(), coupled.end(), name) != coupled.end();
    if (node.has("volume_from") && !named) {
      node.fail("volume_from",
                "chamber '" + name +
                    "' takes its volume from the solid, but no `coupling.chambers` entry names it");
    }
    if (named && !node.has("volume_from")) {
      node.fail(node.has("volume") ? "volume" : "name",
                "chamber '" + name +
                    "' is coupled to the solid (`coupling.chambers`): its volume comes from the "
                    "solid, so it needs `volume_from: solid` instead of a volume of its own");
    }
  }
  try {
    model.simulation = std::make_unique<CoupledSimulation>(std::move(solid), std::move(gas.network),
                                                           gas.integrator, std::move(chambers), settings);
  } catch (const InputError &) {
    throw;
  } catch (const SolverError &) {
    throw;
  } catch (const Error &e) {
    coupling.fail("chambers", e.what());
  }
  return model;
}

} // namespace blast::coupling
