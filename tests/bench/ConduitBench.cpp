// One conduit solve (target < 1 us median) and one characteristic evaluation (target a few
// tens of ns), over the solver's paths: orifice, nozzle, Fanno pipe, area change with friction.
#include "blast/gas/ConduitCharacteristic.h"
#include "blast/gas/ConduitSolver.h"
#include "blast/gas/DensityPowerEos.h"
#include "blast/gas/RealGasCharacteristic.h"

#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <memory>
#include <string>

namespace {

using blast::gas::ConduitGeometry;
using blast::gas::FlowMode;

struct Case {
  const char *name;
  ConduitGeometry geometry;
};

const std::array<Case, 4> cases = {{{"orifice", {1e-4, 1e-4, 0.0, 0.0, 0.0}},
                                    {"converging-nozzle", {2e-4, 1e-4, 0.1, 0.01, 0.0}},
                                    {"fanno-pipe", {1e-4, 1e-4, 1.0, 0.01, 0.02}},
                                    {"converging-crack", {2e-4, 1e-4, 1.0, 0.01, 0.02}}}};

// range(0): case, range(1): 0 subsonic (r = 0.8) / 1 choked (r = 0.1), range(2): 0 consistent / 1 paper.
void BM_SolveConduit(benchmark::State &state) {
  const Case &c = cases[static_cast<std::size_t>(state.range(0))];
  const double r = state.range(1) == 0 ? 0.8 : 0.1;
  const FlowMode mode = state.range(2) == 0 ? FlowMode::consistent : FlowMode::paper;
  state.SetLabel(std::string(c.name) + (state.range(1) == 0 ? " subsonic " : " choked ") +
                 (state.range(2) == 0 ? "consistent" : "paper"));
  for (auto _ : state) {
    benchmark::DoNotOptimize(blast::gas::solveConduit(c.geometry, 1.4, r, mode));
  }
}
BENCHMARK(BM_SolveConduit)->ArgsProduct({{0, 1, 2, 3}, {0, 1}, {0, 1}});

void BM_CharacteristicEvaluate(benchmark::State &state) {
  const Case &c = cases[static_cast<std::size_t>(state.range(0))];
  const blast::gas::ConduitCharacteristic table(c.geometry, 1.4, FlowMode::consistent);
  state.SetLabel(c.name);
  // Sweep r over the subsonic and choked ranges so the branch and the table index vary.
  double r = 0.0;
  for (auto _ : state) {
    r += 0.0137;
    if (r >= 1.0) {
      r -= 1.0;
    }
    benchmark::DoNotOptimize(table.evaluate(r));
  }
}
BENCHMARK(BM_CharacteristicEvaluate)->DenseRange(0, 3);

void BM_CharacteristicBuild(benchmark::State &state) {
  const Case &c = cases[static_cast<std::size_t>(state.range(0))];
  state.SetLabel(c.name);
  for (auto _ : state) {
    benchmark::DoNotOptimize(blast::gas::ConduitCharacteristic(c.geometry, 1.4, FlowMode::consistent));
  }
}
BENCHMARK(BM_CharacteristicBuild)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

// Phi and dPhi/dr of a characteristic (the network's per-conduit call): the perfect-gas table
// (range(1) = 0) against the real-gas one (Eq. 13 with Example 3's constants, ln Z swept over
// 0 ... 1.7, i.e. 1 ... 1600 kg/m^3, the columns it needs built beforehand): 1 with the slopes
// (the Jacobian's call), 2 Phi alone (the right-hand side's).
void BM_CharacteristicFlux(benchmark::State &state) {
  const Case &c = cases[static_cast<std::size_t>(state.range(0))];
  const auto variant = state.range(1);
  state.SetLabel(std::string(c.name) +
                 (variant == 0 ? " perfect gas" : (variant == 1 ? " real gas, slopes" : " real gas, flux")));
  const blast::gas::ConduitCharacteristic ideal(c.geometry, 1.15, FlowMode::consistent);
  const blast::gas::RealGasCharacteristic real(
      c.geometry, std::make_shared<blast::gas::DensityPowerEos>(1.15, 344.0, 10.99e-10, 4.0),
      FlowMode::consistent);
  for (double v = 0.0; v < 1.8; v += 0.01) {
    benchmark::DoNotOptimize(real.evaluateFlux(0.5, v));
  }
  double r = 0.0;
  double v = 0.0;
  for (auto _ : state) {
    r += 0.0137;
    if (r >= 1.0) {
      r -= 1.0;
    }
    v += 0.0731;
    if (v >= 1.7) {
      v -= 1.7;
    }
    if (variant == 1) {
      benchmark::DoNotOptimize(real.evaluateFlux(r, v));
    } else if (variant == 2) {
      benchmark::DoNotOptimize(real.massFlux(r, v));
    } else {
      benchmark::DoNotOptimize(ideal.evaluateFlux(r));
    }
  }
}
BENCHMARK(BM_CharacteristicFlux)->ArgsProduct({{0, 3}, {0, 1, 2}});

} // namespace
