// The coupled Example 3 (models/example3-coupled.yaml): the first microseconds, while the cells
// detonate and the first cracks take gas (2, 10 us), and the first 0.3 ms, while the block cracks
// and shatters (thousands of failed edges, ~90 crack chambers). Counters: wall seconds per macro step of the
// solid, of the gas (ARKODE advances, table builds) and of the coupling's own work (volumes, crack chambers
// and conduits, loads), and the coupling's share of the solid's (target <= 0.2), without and with
// the gas's advance.
#include "blast/coupling/CoupledModel.h"

#include <benchmark/benchmark.h>

#include <string>

namespace {

void BM_CoupledExample3(benchmark::State &state) {
  const std::string model = std::string(BLAST_SOURCE_DIR) + "/models/example3-coupled.yaml";
  const double endTime = static_cast<double>(state.range(0)) * 1e-6;
  double solid = 0.0, gas = 0.0, coupling = 0.0, cracks = 0.0;
  long steps = 0;
  for (auto _ : state) {
    const auto root = blast::io::InputNode::loadFile(model, {"solver.end_time=" + std::to_string(endTime)});
    auto loaded = blast::coupling::loadCoupledModel(root);
    loaded.simulation->advanceTo(endTime);
    solid = loaded.simulation->solidSeconds();
    gas = loaded.simulation->gasSeconds();
    coupling = loaded.simulation->couplingSeconds();
    cracks = loaded.simulation->crackSeconds();
    steps = loaded.simulation->macroSteps();
  }
  const auto perStep = [&](double seconds) { return seconds / static_cast<double>(steps); };
  state.counters["macro_steps"] = static_cast<double>(steps);
  state.counters["solid_us_per_step"] = 1e6 * perStep(solid);
  state.counters["gas_us_per_step"] = 1e6 * perStep(gas);
  state.counters["coupling_us_per_step"] = 1e6 * perStep(coupling);
  state.counters["cracks_us_per_step"] = 1e6 * perStep(cracks);
  state.counters["coupling_over_solid"] = coupling / solid;
  state.counters["gas_over_solid"] = gas / solid;
  state.counters["coupling_and_gas_over_solid"] = (coupling + gas) / solid;
}
BENCHMARK(BM_CoupledExample3)->Arg(2)->Arg(10)->Arg(300)->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace
