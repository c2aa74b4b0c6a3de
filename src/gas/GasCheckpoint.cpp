#include "blast/gas/GasCheckpoint.h"

#include "blast/core/Error.h"

#include <array>
#include <cstdint>
#include <vector>

namespace blast::gas {
namespace {
std::vector<std::int64_t> statisticsOf(const IntegratorStatistics &s) {
  return {s.steps,           s.failedSteps,         s.explicitRhsEvaluations, s.implicitRhsEvaluations,
          s.newtonIterations, s.linearSetups,        s.jacobianEvaluations,    s.restarts,
          s.resizes};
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
  const NetworkDynamicState d = network.dynamicState();
  out.putRecords(prefix + ".chambers", d.chambers);
  out.putRecords(prefix + ".conduits_open", d.conduitsOpen);
  out.putRecords(prefix + ".bodies_exited", d.bodiesExited);
  out.put(prefix + ".sources", d.sources);
}

std::unique_ptr<NetworkIntegrator> resumeGasState(const io::RestartReader &in, const std::string &prefix,
                                                  ChamberNetwork &network, const IntegratorOptions &options) {
  NetworkDynamicState d;
  d.chambers = in.records<std::array<double, 4>>(prefix + ".chambers");
  d.conduitsOpen = in.records<char>(prefix + ".conduits_open");
  d.bodiesExited = in.records<char>(prefix + ".bodies_exited");
  in.expectCount(prefix + ".chambers", static_cast<std::size_t>(network.chamberCount()), d.chambers.size());
  in.expectCount(prefix + ".conduits_open", static_cast<std::size_t>(network.conduitCount()),
                 d.conduitsOpen.size());
  in.expectCount(prefix + ".bodies_exited", static_cast<std::size_t>(network.bodyCount()), d.bodiesExited.size());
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

} // namespace blast::gas
