#include "blast/gas/GasCheckpoint.h"

#include "blast/core/Error.h"

#include <array>
#include <cstdint>
#include <vector>

namespace blast::gas {
namespace {
std::vector<std::int64_t> statisticsOf(const IntegratorStatistics &s) {
  return {s.steps,
          s.failedSteps,
          s.explicitRhsEvaluations,
          s.implicitRhsEvaluations,
          s.newtonIterations,
          s.linearSetups,
          s.jacobianEvaluations,
          s.restarts,
          s.resizes};
}
std::vector<char> textOf(const std::string &text) {
  return {text.begin(), text.end()};
}

// Numbers of a chamber spec: volume, pressure, temperature; its flags: reservoir, volume law.
struct ChamberRecord {
  std::array<double, 3> values{};
  std::array<int, 2> flags{};
};
struct ConduitRecord {
  std::array<int, 3> ends{}; // from, to, friction model
  ConduitGeometry geometry;
  std::array<double, 6> values{}; // roughness, laminar constant, dv, linear deficit, intervals, grid step
};

// The network's layout: every chamber's and conduit's spec, so that chambers and conduits a run
// added (a coupling's crack chambers) can be added again in the same order.
void saveLayout(io::RestartWriter &out, const std::string &prefix, const ChamberNetwork &network) {
  std::vector<std::vector<char>> names, tableTimes, opensOn;
  std::vector<std::vector<double>> times, values;
  std::vector<ChamberRecord> chambers;
  for (int i = 0; i < network.chamberCount(); ++i) {
    const ChamberSpec &spec = network.chamber(i);
    names.push_back(textOf(spec.name));
    times.push_back(spec.volumeTableTime);
    values.push_back(spec.volumeTableValue);
    chambers.push_back({{spec.volume, spec.pressure, spec.temperature},
                        {spec.reservoir ? 1 : 0, static_cast<int>(network.volumeLaw(i))}});
  }
  out.putNested(prefix + ".chamber_names", names);
  out.putNested(prefix + ".chamber_table_times", times);
  out.putNested(prefix + ".chamber_table_volumes", values);
  out.putRecords(prefix + ".chamber_specs", chambers);
  std::vector<std::vector<char>> conduitNames;
  std::vector<ConduitRecord> conduits;
  for (int k = 0; k < network.conduitCount(); ++k) {
    const ConduitSpec &spec = network.conduit(k);
    conduitNames.push_back(textOf(spec.name));
    opensOn.push_back(textOf(spec.opensOn));
    conduits.push_back(
        {{spec.from, spec.to, static_cast<int>(spec.friction.model)},
         spec.geometry,
         {spec.friction.roughness, spec.friction.laminarConstant, spec.resolution.nonIdealitySpacing,
          spec.linearFlowDeficit, static_cast<double>(spec.resolution.intervals), spec.resolution.gridStep}});
  }
  out.putNested(prefix + ".conduit_names", conduitNames);
  out.putNested(prefix + ".conduit_opens_on", opensOn);
  out.putRecords(prefix + ".conduit_specs", conduits);
}

// Adds what the checkpointed network had beyond this one's chambers and conduits; those both have
// must carry the same names (else it is another model).
void growLayout(const io::RestartReader &in, const std::string &prefix, ChamberNetwork &network) {
  const auto names = in.nested<char>(prefix + ".chamber_names");
  const auto times = in.nested<double>(prefix + ".chamber_table_times");
  const auto values = in.nested<double>(prefix + ".chamber_table_volumes");
  const auto chambers = in.records<ChamberRecord>(prefix + ".chamber_specs");
  if (names.size() != chambers.size() || times.size() != chambers.size() ||
      values.size() != chambers.size() ||
      chambers.size() < static_cast<std::size_t>(network.chamberCount())) {
    in.fail(prefix + ".chamber_specs", "has fewer chambers than the model builds");
  }
  for (std::size_t i = 0; i < chambers.size(); ++i) {
    const std::string name(names[i].begin(), names[i].end());
    if (i < static_cast<std::size_t>(network.chamberCount())) {
      if (network.chamber(static_cast<int>(i)).name != name) {
        in.fail(prefix + ".chamber_names", "chamber " + std::to_string(i) + " is '" + name +
                                               "', the model's '" +
                                               network.chamber(static_cast<int>(i)).name + "'");
      }
      continue;
    }
    ChamberSpec spec;
    spec.name = name;
    spec.volume = chambers[i].values[0];
    spec.pressure = chambers[i].values[1];
    spec.temperature = chambers[i].values[2];
    spec.reservoir = chambers[i].flags[0] != 0;
    spec.volumeTableTime = times[i];
    spec.volumeTableValue = values[i];
    (void)network.addChamber(spec, static_cast<VolumeLaw>(chambers[i].flags[1]));
  }
  const auto conduitNames = in.nested<char>(prefix + ".conduit_names");
  const auto opensOn = in.nested<char>(prefix + ".conduit_opens_on");
  const auto conduits = in.records<ConduitRecord>(prefix + ".conduit_specs");
  if (conduitNames.size() != conduits.size() || opensOn.size() != conduits.size() ||
      conduits.size() < static_cast<std::size_t>(network.conduitCount())) {
    in.fail(prefix + ".conduit_specs", "has fewer conduits than the model builds");
  }
  for (std::size_t k = 0; k < conduits.size(); ++k) {
    const std::string name(conduitNames[k].begin(), conduitNames[k].end());
    if (k < static_cast<std::size_t>(network.conduitCount())) {
      if (network.conduit(static_cast<int>(k)).name != name) {
        in.fail(prefix + ".conduit_names", "conduit " + std::to_string(k) + " is '" + name +
                                               "', the model's '" +
                                               network.conduit(static_cast<int>(k)).name + "'");
      }
      continue;
    }
    const ConduitRecord &r = conduits[k];
    ConduitSpec spec;
    spec.name = name;
    spec.from = r.ends[0];
    spec.to = r.ends[1];
    spec.friction.model = static_cast<FrictionModel>(r.ends[2]);
    spec.geometry = r.geometry;
    spec.friction.roughness = r.values[0];
    spec.friction.laminarConstant = r.values[1];
    spec.resolution.nonIdealitySpacing = r.values[2];
    spec.linearFlowDeficit = r.values[3];
    spec.resolution.intervals = static_cast<int>(r.values[4]);
    spec.resolution.gridStep = r.values[5];
    spec.opensOn.assign(opensOn[k].begin(), opensOn[k].end());
    (void)network.addConduit(spec);
  }
}
} // namespace

void saveGasState(io::RestartWriter &out, const std::string &prefix, const ChamberNetwork &network,
                  const NetworkIntegrator &integrator) {
  const IntegratorCheckpoint c = integrator.checkpoint();
  out.put(prefix + ".time", c.time);
  out.put(prefix + ".state", c.state);
  out.put(prefix + ".step", c.step);
  out.putInteger(prefix + ".next_detonation", static_cast<std::int64_t>(c.nextDetonation));
  out.putIntegers(prefix + ".statistics", statisticsOf(c.statistics));
  saveLayout(out, prefix, network);
  const NetworkDynamicState d = network.dynamicState();
  out.putRecords(prefix + ".chambers", d.chambers);
  out.putRecords(prefix + ".chambers_added", d.chambersAdded);
  out.putRecords(prefix + ".conduits_open", d.conduitsOpen);
  out.putRecords(prefix + ".conduit_geometry", d.conduitGeometry);
  out.putRecords(prefix + ".bodies_exited", d.bodiesExited);
  out.put(prefix + ".sources", d.sources);
}

namespace {
std::unique_ptr<NetworkIntegrator> resume(const io::RestartReader &in, const std::string &prefix,
                                          ChamberNetwork &network, const IntegratorOptions &options);
} // namespace

std::unique_ptr<NetworkIntegrator> resumeGasState(const io::RestartReader &in, const std::string &prefix,
                                                  ChamberNetwork &network, const IntegratorOptions &options) {
  try {
    return resume(in, prefix, network, options);
  } catch (const InputError &) {
    throw;
  } catch (const Error &e) {
    // A network that does not take the saved state: the file is not this model's (bad input).
    throw InputError(in.path() + ": the gas state does not fit this model: " + e.what());
  }
}

namespace {
std::unique_ptr<NetworkIntegrator> resume(const io::RestartReader &in, const std::string &prefix,
                                          ChamberNetwork &network, const IntegratorOptions &options) {
  growLayout(in, prefix, network);
  NetworkDynamicState d;
  d.chambers = in.records<std::array<double, 4>>(prefix + ".chambers");
  d.chambersAdded = in.records<char>(prefix + ".chambers_added");
  d.conduitsOpen = in.records<char>(prefix + ".conduits_open");
  d.conduitGeometry = in.records<ConduitGeometry>(prefix + ".conduit_geometry");
  d.bodiesExited = in.records<char>(prefix + ".bodies_exited");
  in.expectCount(prefix + ".chambers", static_cast<std::size_t>(network.chamberCount()), d.chambers.size());
  in.expectCount(prefix + ".conduits_open", static_cast<std::size_t>(network.conduitCount()),
                 d.conduitsOpen.size());
  in.expectCount(prefix + ".bodies_exited", static_cast<std::size_t>(network.bodyCount()),
                 d.bodiesExited.size());
  const auto sources = in.reals(prefix + ".sources");
  in.expectCount(prefix + ".sources", d.sources.size(), sources.size());
  std::copy(sources.begin(), sources.end(), d.sources.begin());
  network.restoreDynamicState(d);

  IntegratorCheckpoint c;
  c.time = in.real(prefix + ".time");
  c.state = in.reals(prefix + ".state");
  in.expectCount(prefix + ".state", network.stateSize(), c.state.size());
  c.step = in.real(prefix + ".step");
  c.nextDetonation = static_cast<std::size_t>(in.integer(prefix + ".next_detonation"));
  const auto s = in.integers(prefix + ".statistics");
  in.expectCount(prefix + ".statistics", 9, s.size());
  c.statistics = {s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], s[8]};
  return std::make_unique<NetworkIntegrator>(network, options, c);
}

} // namespace

} // namespace blast::gas
