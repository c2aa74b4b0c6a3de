// Speed of the gas network: the split right-hand side and the sparse Jacobian per conduit for
// N = 10 ... 10000 conduits (target <= 30 ns per conduit per right-hand side, flat in N), whole
// runs of a chain of N chambers vented to the atmosphere, a chamber and conduit added to a running
// chain (one change of a growing network), full Example 2 and Example 3 borehole runs.
#include "blast/gas/ChamberNetwork.h"
#include "blast/gas/DensityPowerEos.h"
#include "blast/gas/GasModel.h"
#include "blast/gas/IdealGas.h"
#include "blast/gas/NetworkIntegrator.h"

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

using namespace blast::gas;

namespace {
// A chain: chamber 0 at 10 bar, the others at 1-2 bar, each joined to the next by a crack-like
// duct with friction (constant area, so its table is built from closed forms: a duct with area
// change and friction costs ~16 ms to tabulate, see blast_bench_gas); the last vents to the
// atmosphere.
std::unique_ptr<ChamberNetwork> chain(int conduits) {
  auto net = std::make_unique<ChamberNetwork>(std::make_shared<IdealGas>(1.25, 300.0), FlowMode::consistent);
  for (int i = 0; i < conduits; ++i) {
    ChamberSpec spec;
    spec.name = "c" + std::to_string(i);
    spec.volume = 1e-3;
    spec.pressure = i == 0 ? 1e6 : 1e5 * (2.0 - static_cast<double>(i) / conduits);
    spec.temperature = 1500.0;
    net->addChamber(spec);
  }
  ChamberSpec air;
  air.name = "atmosphere";
  air.reservoir = true;
  const int atmosphere = net->addChamber(air);
  for (int i = 0; i < conduits; ++i) {
    ConduitSpec spec;
    spec.name = "k" + std::to_string(i);
    spec.from = i;
    spec.to = i + 1 < conduits ? i + 1 : atmosphere;
    spec.geometry = {2e-5, 2e-5, 0.05, 2e-3, 0.03};
    net->addConduit(spec);
  }
  return net;
}

void BM_NetworkImplicitRhs(benchmark::State &state) {
  const auto conduits = static_cast<int>(state.range(0));
  const auto net = chain(conduits);
  const auto y = net->initialState();
  std::vector<double> ydot(y.size());
  for (auto _ : state) {
    net->implicitRhs(0.0, y, ydot);
    benchmark::DoNotOptimize(ydot.data());
  }
  state.SetItemsProcessed(state.iterations() * conduits);
  state.counters["ns_per_conduit"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * conduits,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_NetworkExplicitRhs(benchmark::State &state) {
  const auto conduits = static_cast<int>(state.range(0));
  const auto net = chain(conduits);
  const auto y = net->initialState();
  std::vector<double> ydot(y.size());
  for (auto _ : state) {
    net->explicitRhs(0.0, y, ydot);
    benchmark::DoNotOptimize(ydot.data());
  }
  state.counters["ns_per_conduit"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * conduits,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_NetworkJacobian(benchmark::State &state) {
  const auto conduits = static_cast<int>(state.range(0));
  const auto net = chain(conduits);
  const auto y = net->initialState();
  std::vector<double> values(net->jacobianPattern().rowIndex.size());
  for (auto _ : state) {
    net->implicitJacobian(0.0, y, values);
    benchmark::DoNotOptimize(values.data());
  }
  state.counters["ns_per_conduit"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * conduits,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["nonzeros"] = static_cast<double>(values.size());
}

void BM_ChainRun(benchmark::State &state) {
  const auto conduits = static_cast<int>(state.range(0));
  IntegratorStatistics stats;
  for (auto _ : state) {
    auto net = chain(conduits);
    IntegratorOptions options;
    options.relativeTolerance = 1e-6;
    options.absoluteTolerance = 1e-8;
    NetworkIntegrator integrator(*net, options);
    integrator.advanceTo(0.02);
    stats = integrator.statistics();
  }
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["failed_steps"] = static_cast<double>(stats.failedSteps);
  state.counters["newton_iters"] = static_cast<double>(stats.newtonIterations);
  state.counters["jacobians"] = static_cast<double>(stats.jacobianEvaluations);
  state.counters["implicit_rhs"] = static_cast<double>(stats.implicitRhsEvaluations);
}

// A crack chamber and its conduit added to a running chain of N chambers: the state carried over,
// the pattern, the KLU solver and ARKODE's memory resized (O(N) per change), plus one short step.
void BM_NetworkGrowth(benchmark::State &state) {
  const auto conduits = static_cast<int>(state.range(0));
  auto net = chain(conduits);
  IntegratorOptions options;
  options.relativeTolerance = 1e-6;
  options.absoluteTolerance = 1e-8;
  NetworkIntegrator integrator(*net, options);
  double t = 1e-6;
  integrator.advanceTo(t);
  int added = 0;
  for (auto _ : state) {
    ChamberSpec crack;
    crack.name = "crack" + std::to_string(added);
    crack.volume = 1e-6;
    crack.temperature = 1500.0;
    const int chamber = net->addChamber(crack, VolumeLaw::external);
    ConduitSpec mouth;
    mouth.name = "mouth" + std::to_string(added++);
    mouth.from = 0;
    mouth.to = chamber;
    mouth.geometry = {2e-5, 2e-5, 0.05, 2e-3, 0.03};
    net->addConduit(mouth);
    integrator.restart();
    t += 1e-7;
    integrator.advanceTo(t);
  }
  state.counters["resizes"] = static_cast<double>(integrator.statistics().resizes);
}

void BM_Example2Run(benchmark::State &state) {
  const std::string model = std::string(BLAST_SOURCE_DIR) + "/models/example2-projectile.yaml";
  IntegratorStatistics stats;
  for (auto _ : state) {
    const auto root = blast::io::InputNode::loadFile(model);
    GasModel loaded = loadGasModel(root, EosRegistry::withBuiltins());
    NetworkIntegrator integrator(*loaded.network, loaded.integrator);
    integrator.advanceTo(loaded.endTime);
    stats = integrator.statistics();
  }
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["newton_iters"] = static_cast<double>(stats.newtonIterations);
}

// Example 3's borehole, gas only: 400 detonation cells (an integrator restart each), then the
// products filling the gap above the column.
void BM_Example3BoreholeRun(benchmark::State &state) {
  const std::string model = std::string(BLAST_SOURCE_DIR) + "/models/example3-borehole.yaml";
  IntegratorStatistics stats;
  for (auto _ : state) {
    const auto root = blast::io::InputNode::loadFile(model);
    GasModel loaded = loadGasModel(root, EosRegistry::withBuiltins());
    NetworkIntegrator integrator(*loaded.network, loaded.integrator);
    integrator.advanceTo(loaded.endTime);
    stats = integrator.statistics();
  }
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["restarts"] = static_cast<double>(stats.restarts);
  state.counters["newton_iters"] = static_cast<double>(stats.newtonIterations);
}

// A chain at explosion pressures (8 GPa down to 1 GPa, 3000 K) joined by orifices. range(1):
// 0 the perfect gas; 1 Eq. (13) with Example 3's constants (the real-gas hot path: Phi(Pb/P0,
// ln Z) between two tabulated columns, ln Z per chamber); 2 Eq. (13) with a = 0, i.e. the
// perfect-gas flux path with the same EOS cost as 1 (its pow per chamber): 1 vs 2 is the cost of
// the real-gas flux evaluation alone.
std::unique_ptr<ChamberNetwork> denseChain(int conduits, int variant) {
  std::shared_ptr<const EquationOfState> eos;
  if (variant == 0) {
    eos = std::make_shared<IdealGas>(1.15, 344.0);
  } else {
    eos = std::make_shared<DensityPowerEos>(1.15, 344.0, variant == 1 ? 10.99e-10 : 0.0, 4.0);
  }
  auto net = std::make_unique<ChamberNetwork>(eos, FlowMode::consistent);
  for (int i = 0; i < conduits; ++i) {
    ChamberSpec spec;
    spec.name = "c" + std::to_string(i);
    spec.volume = 1e-3;
    spec.pressure = i == 0 ? 8e9 : 1e9 * (6.0 - 5.0 * static_cast<double>(i) / conduits);
    spec.temperature = 3000.0;
    net->addChamber(spec);
  }
  ChamberSpec air;
  air.name = "atmosphere";
  air.reservoir = true;
  const int atmosphere = net->addChamber(air);
  for (int i = 0; i < conduits; ++i) {
    ConduitSpec spec;
    spec.name = "k" + std::to_string(i);
    spec.from = i;
    spec.to = i + 1 < conduits ? i + 1 : atmosphere;
    spec.geometry = {1e-6, 1e-6, 0.0, 0.0, 0.0};
    net->addConduit(spec);
  }
  return net;
}

void BM_DenseChainImplicitRhs(benchmark::State &state) {
  const auto conduits = static_cast<int>(state.range(0));
  const auto variant = static_cast<int>(state.range(1));
  const auto net = denseChain(conduits, variant);
  state.SetLabel(variant == 0 ? "perfect gas" : (variant == 1 ? "real gas (Eq. 13)" : "Eq. 13, a = 0"));
  const auto y = net->initialState();
  std::vector<double> ydot(y.size());
  net->implicitRhs(0.0, y, ydot); // builds the real-gas columns the states need
  for (auto _ : state) {
    net->implicitRhs(0.0, y, ydot);
    benchmark::DoNotOptimize(ydot.data());
  }
  state.counters["ns_per_conduit"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * conduits,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_DenseChainJacobian(benchmark::State &state) {
  const auto conduits = static_cast<int>(state.range(0));
  const auto variant = static_cast<int>(state.range(1));
  const auto net = denseChain(conduits, variant);
  state.SetLabel(variant == 0 ? "perfect gas" : (variant == 1 ? "real gas (Eq. 13)" : "Eq. 13, a = 0"));
  const auto y = net->initialState();
  std::vector<double> values(net->jacobianPattern().rowIndex.size());
  net->implicitJacobian(0.0, y, values);
  for (auto _ : state) {
    net->implicitJacobian(0.0, y, values);
    benchmark::DoNotOptimize(values.data());
  }
  state.counters["ns_per_conduit"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * conduits,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
} // namespace

BENCHMARK(BM_NetworkImplicitRhs)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000);
BENCHMARK(BM_NetworkExplicitRhs)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000);
BENCHMARK(BM_NetworkJacobian)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000);
BENCHMARK(BM_ChainRun)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_NetworkGrowth)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_Example2Run)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Example3BoreholeRun)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DenseChainImplicitRhs)->ArgsProduct({{100, 1000}, {0, 1, 2}});
BENCHMARK(BM_DenseChainJacobian)->ArgsProduct({{100, 1000}, {0, 1, 2}});
