#include "blast/gas/GasModel.h"

#include "blast/core/Error.h"
#include "blast/core/NumberText.h"
#include "blast/io/RunLimits.h"

#include <filesystem>
#include <map>
#include <unordered_set>

#ifndef BLAST_INSTALLED_MODELS_DIR
#define BLAST_INSTALLED_MODELS_DIR ""
#endif
#ifndef BLAST_SOURCE_MODELS_DIR
#define BLAST_SOURCE_MODELS_DIR ""
#endif

namespace blast::gas {
namespace {

constexpr double kAtmosphere = 101325.0;   // Pa
constexpr double kRoomTemperature = 300.0; // K

std::shared_ptr<const EquationOfState> readEos(const io::InputNode &root, const EosRegistry &registry) {
  const io::InputNode eos = root.child("eos");
  if (!eos.has("set")) {
    return registry.create(eos);
  }
  const std::string set = eos.text("set");
  for (const auto &directory : eosSearchPath(root.file())) {
    const std::filesystem::path candidate = std::filesystem::path(directory) / (set + ".yaml");
    if (std::filesystem::exists(candidate)) {
      const io::InputNode setRoot = io::InputNode::loadFile(candidate.string());
      auto model = registry.create(setRoot.child("eos"));
      (void)setRoot.text("source", ""); // where the set's numbers come from
      (void)setRoot.text("title", "");
      setRoot.checkUnknownKeys();
      return model;
    }
  }
  std::string searched;
  for (const auto &directory : eosSearchPath(root.file())) {
    searched += (searched.empty() ? "" : ", ") + directory;
  }
  eos.fail("set", "no EOS set '" + set + "' (looked for " + set + ".yaml in: " + searched + ")");
}

int chamberIndex(const ChamberNetwork &network, const io::InputNode &node, const std::string &key) {
  const std::string name = node.text(key);
  const int index = network.findChamber(name);
  if (index < 0) {
    node.fail(key, "no chamber named '" + name + "'");
  }
  return index;
}

void readChambers(const io::InputNode &root, ChamberNetwork &network) {
  if (root.list("chambers").empty()) {
    root.fail("chambers", "needs at least one chamber");
  }
  for (const auto &node : root.list("chambers")) {
    ChamberSpec spec;
    spec.name = node.text("name");
    spec.reservoir = node.flag("reservoir", false);
    spec.pressure = node.number("pressure", kAtmosphere, Range::positive(), "Pa");
    spec.temperature = node.number("temperature", kRoomTemperature, Range::positive(), "K");
    VolumeLaw law = VolumeLaw::constant;
    if (!spec.reservoir) {
      if (const auto table = node.optionalChild("volume_table")) {
        spec.volumeTableTime = table->numbers("time", Range::any(), "s");
        spec.volumeTableValue = table->numbers("volume", Range::positive(), "m^3");
        if (spec.volumeTableTime.size() != spec.volumeTableValue.size() || spec.volumeTableTime.size() < 2) {
          node.fail("volume_table", "needs lists `time` and `volume` of the same length (>= 2)");
        }
        for (std::size_t i = 1; i < spec.volumeTableTime.size(); ++i) {
          if (!(spec.volumeTableTime[i] > spec.volumeTableTime[i - 1])) {
            table->fail("time", "times must increase");
          }
        }
        spec.volume = spec.volumeTableValue.front();
        law = VolumeLaw::table;
      } else if (node.has("volume_from")) {
        // A coupling (a solid's boundary) gives the volume and its rate every step.
        (void)node.choice("volume_from", {"solid"});
        spec.volume = 0.0;
        law = VolumeLaw::external;
      } else {
        spec.volume = node.number("volume", Range::positive(), "m^3");
      }
    }
    try {
      network.addChamber(spec, law);
    } catch (const InputError &e) {
      node.fail("name", e.what());
    }
  }
}

GasViscosity readViscosity(const io::InputNode &node) {
  GasViscosity viscosity;
  const std::string law = node.choice("model", "constant", {"constant", "sutherland"});
  if (law == "sutherland") {
    viscosity.model = ViscosityModel::sutherland;
    viscosity.reference = node.number("value", 1.716e-5, Range::open(0.0, 1.0), "Pa s");
    viscosity.referenceTemperature = node.number("reference_temperature", 273.0, Range::positive(), "K");
    viscosity.sutherlandTemperature = node.number("sutherland_temperature", 111.0, Range::nonNegative(), "K");
  } else {
    viscosity.reference = node.number("value", 1.8e-5, Range::open(0.0, 1.0), "Pa s");
  }
  return viscosity;
}

void readConduits(const io::InputNode &root, ChamberNetwork &network) {
  for (const auto &node : root.optionalList("conduits")) {
    ConduitSpec spec;
    spec.name = node.text("name");
    spec.from = chamberIndex(network, node, "from");
    spec.to = chamberIndex(network, node, "to");
    ConduitGeometry &g = spec.geometry;
    g.inletArea = node.number("inlet_area", Range::nonNegative(), "m^2");
    g.outletArea = node.number("outlet_area", g.inletArea, Range::nonNegative(), "m^2");
    g.length = node.number("length", Range::positive(), "m");
    const double defaultDiameter = circularHydraulicDiameter(std::min(g.inletArea, g.outletArea));
    g.hydraulicDiameter = node.number("hydraulic_diameter", defaultDiameter, Range::nonNegative(), "m");
    const std::string frictionModel = node.choice("friction_model", "constant", {"constant", "reynolds"});
    if (frictionModel == "reynolds") {
      if (node.has("friction")) {
        node.fail("friction", "is the Reynolds-number law's with friction_model: reynolds; remove it");
      }
      if (!(g.hydraulicDiameter > 0.0)) {
        node.fail("hydraulic_diameter", "must be > 0 m with friction_model: reynolds");
      }
      spec.friction.model = FrictionModel::reynolds;
      spec.friction.roughness =
          node.number("roughness", 0.0, Range::closed(0.0, 0.5 * g.hydraulicDiameter), "m");
      const std::string section = node.choice("cross_section", "circular", {"circular", "slit"});
      spec.friction.laminarConstant = section == "slit" ? slitLaminarConstant : circularLaminarConstant;
    } else {
      g.darcyFriction = node.number("friction", 0.0, Range::closed(0.0, 10.0), "1");
    }
    spec.opensOn = node.text("opens_on", "");
    if (spec.from == spec.to) {
      node.fail("to", "conduit '" + spec.name + "' must join two different chambers (both ends are '" +
                          node.text("to") + "')");
    }
    try {
      network.addConduit(spec);
    } catch (const InputError &e) {
      node.fail("name", e.what());
    }
  }
}

void readBodies(const io::InputNode &root, ChamberNetwork &network) {
  for (const auto &node : root.optionalList("bodies")) {
    BodySpec body;
    body.name = node.text("name");
    body.chamber = chamberIndex(network, node, "chamber");
    body.mass = node.number("mass", Range::positive(), "kg");
    body.boreArea = node.number("bore_area", Range::positive(), "m^2");
    body.travel = node.number("travel", Range::positive(), "m");
    body.frictionForce = node.number("friction_force", 0.0, Range::nonNegative(), "N");
    body.backPressure = node.number("back_pressure", kAtmosphere, Range::nonNegative(), "Pa");
    try {
      network.addBody(body);
    } catch (const InputError &e) {
      node.fail("chamber", e.what());
    }
  }
}

// Returns the events the charges fire (`<name>_detonated`).
std::vector<std::string> readCharges(const io::InputNode &root, ChamberNetwork &network) {
  std::vector<std::string> events;
  std::map<int, double> chargedMass; // per chamber, the charges read so far
  for (const auto &node : root.optionalList("charges")) {
    ChargeSpec charge;
    charge.name = node.text("name", "");
    if (!charge.name.empty()) {
      const std::string event = charge.name + "_detonated";
      if (std::find(events.begin(), events.end(), event) != events.end()) {
        node.fail("name", "charge name '" + charge.name + "' is used twice");
      }
      events.push_back(event);
    }
    charge.chamber = chamberIndex(network, node, "chamber");
    if (network.chamberSlot(charge.chamber) < 0) {
      node.fail("chamber", "a charge must sit in a non-reservoir chamber");
    }
    charge.mass = node.number("mass", Range::positive(), "kg");
    const int stated = (node.has("specific_energy") ? 1 : 0) + (node.has("temperature") ? 1 : 0) +
                       (node.has("pressure") ? 1 : 0);
    if (stated != 1) {
      node.fail("", "give exactly one of `specific_energy` (J/kg), `temperature` (K) and `pressure` (Pa, "
                    "with `density`) for the explosion state of the products");
    }
    if (node.has("density")) {
      charge.density = node.number("density", Range::positive(), "kg/m^3");
    }
    if (node.has("specific_energy")) {
      charge.specificEnergy = node.number("specific_energy", Range::positive(), "J/kg");
    } else if (node.has("temperature")) {
      charge.temperature = node.number("temperature", Range::positive(), "K");
    } else {
      if (!node.has("density")) {
        node.fail("pressure",
                  "an explosion pressure needs the explosive's `density` (kg/m^3, > 0) beside it");
      }
      charge.pressure = node.number("pressure", Range::positive(), "Pa");
    }
    charge.time = node.number("time", 0.0, Range::nonNegative(), "s");
    if (const auto column = node.optionalChild("column")) {
      charge.columnLength = column->number("length", Range::positive(), "m");
      charge.detonationVelocity = column->number("velocity", Range::positive(), "m/s");
      charge.cells = static_cast<int>(column->integer("cells", Range::closed(1, 1e6)));
    }
    try {
      network.addCharge(charge);
    } catch (const InputError &e) {
      // What is left to fail here is the explosive's volume or its state in the EOS.
      node.fail(charge.density > 0.0 ? "density" : "chamber", e.what());
    }
    // Once all of it has detonated the chamber holds at least the charges' products: a state the
    // EOS must hold (a Noble-Abel gas is never denser than 1/covolume).
    chargedMass[charge.chamber] += charge.mass;
    const double enclosure = network.initialEnclosure(charge.chamber);
    const double maxDensity = network.eos().maxDensity();
    if (enclosure > 0.0 && !(chargedMass[charge.chamber] / enclosure < maxDensity)) {
      node.fail("mass", "the products of " + numberText(chargedMass[charge.chamber]) +
                            " kg of explosive in chamber '" + network.chamber(charge.chamber).name + "' (" +
                            numberText(enclosure) + " m^3) would be " +
                            numberText(chargedMass[charge.chamber] / enclosure) +
                            " kg/m^3, beyond the EOS's largest density " + numberText(maxDensity) +
                            " kg/m^3: allowed at most " + numberText(maxDensity * enclosure) + " kg in all");
    }
  }
  return events;
}

} // namespace

std::vector<std::string> eosSearchPath(const std::string &modelFile) {
  const std::filesystem::path directory = std::filesystem::absolute(modelFile).parent_path();
  std::vector<std::string> path{(directory / "eos").string(), (directory.parent_path() / "eos").string()};
  for (const char *extra : {BLAST_INSTALLED_MODELS_DIR, BLAST_SOURCE_MODELS_DIR}) {
    if (std::string(extra).empty()) {
      continue;
    }
    path.push_back((std::filesystem::path(extra) / "eos").string());
  }
  return path;
}

GasModel loadGasModel(const io::InputNode &root, const EosRegistry &registry,
                      const std::vector<std::string> &externalEvents) {
  GasModel model;
  model.title = root.text("title", "");
  model.eos = readEos(root, registry);
  const std::string mode = root.choice("flow_mode", "consistent", {"consistent", "paper"});
  model.network =
      std::make_unique<ChamberNetwork>(model.eos, mode == "paper" ? FlowMode::paper : FlowMode::consistent);
  if (const auto viscosity = root.optionalChild("viscosity")) {
    model.network->setViscosity(readViscosity(*viscosity));
  }
  readChambers(root, *model.network);
  readConduits(root, *model.network);
  readBodies(root, *model.network);
  const std::vector<std::string> chargeEvents = readCharges(root, *model.network);
  std::unordered_set<std::string> events(chargeEvents.begin(), chargeEvents.end());
  events.insert(externalEvents.begin(), externalEvents.end());
  for (int b = 0; b < model.network->bodyCount(); ++b) {
    events.insert(model.network->body(b).exitEvent());
  }
  for (int k = 0; k < model.network->conduitCount(); ++k) {
    const std::string &event = model.network->conduit(k).opensOn;
    if (!event.empty() && !events.contains(event)) {
      root.list("conduits")[static_cast<std::size_t>(k)].fail(
          "opens_on", "no event '" + event +
                          "'; events are <body name>_exit, <charge name>_detonated and, in a coupled "
                          "model, <piston name>_exit");
    }
  }

  const io::InputNode solver = root.child("solver");
  // At most 1e6 s (11.6 days of simulated time), at most 1e7 records: a run that could never end, or
  // whose records could not be written, is refused here rather than run.
  model.endTime = solver.number("end_time", Range{0.0, io::kLongestEndTime, true, false}, "s");
  model.integrator.relativeTolerance = solver.number("relative_tolerance", 1e-8, Range::open(0.0, 1e-2), "1");
  model.integrator.absoluteTolerance =
      solver.number("absolute_tolerance", 1e-10, Range::open(0.0, 1e-2), "1");
  model.integrator.maxStep = solver.number("max_step", 0.0, Range::nonNegative(), "s");
  model.integrator.initialStep = solver.number("initial_step", 0.0, Range::closed(0.0, model.endTime), "s");
  model.integrator.maxNewtonIterations =
      static_cast<int>(solver.integer("max_newton_iterations", 3, Range::closed(1, 50)));
  model.integrator.predictor =
      solver.choice("newton_predictor", "previous", {"previous", "extrapolated"}) == "extrapolated"
          ? gas::NewtonPredictor::extrapolated
          : gas::NewtonPredictor::previousSolution;
  model.outputInterval = model.endTime / 1000.0;
  if (const auto output = root.optionalChild("output")) {
    model.outputInterval =
        output->number("interval", model.outputInterval,
                       Range::closed(model.endTime / io::kMostRecords, model.endTime), "s");
  }
  return model;
}

} // namespace blast::gas
