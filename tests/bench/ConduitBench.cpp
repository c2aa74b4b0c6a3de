// One conduit solve (target < 1 us median) and one characteristic evaluation (target a few
// tens of ns), over the solver's paths: orifice, nozzle, Fanno pipe, area change with friction;
// crack geometry updates (rebuilt vs shared tables) and crack flux solves (targets 20 us, 2 us).
#include "blast/gas/ChamberNetwork.h"
#include "blast/gas/ConduitAtlas.h"
#include "blast/gas/ConduitCharacteristic.h"
#include "blast/gas/ConduitSolver.h"
#include "blast/gas/DensityPowerEos.h"
#include "blast/gas/IdealGas.h"
#include "blast/gas/RealGasCharacteristic.h"
#include "blast/gas/ViscousConduit.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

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

// Crack geometry updates (friction and area change) and crack flux solves.
namespace crack {

using blast::gas::ChamberNetwork;

// A vessel venting through one crack of aperture w (slit, D = 2w, f = 0.03) tapering to 60 %.
ConduitGeometry crackGeometry(double aperture) {
  return {aperture * 0.01, 0.6 * aperture * 0.01, 0.05, 2.0 * aperture, 0.03};
}

std::unique_ptr<ChamberNetwork> crackNetwork(bool shared) {
  auto net = std::make_unique<ChamberNetwork>(std::make_shared<blast::gas::IdealGas>(1.25, 300.0),
                                              FlowMode::consistent);
  if (shared) {
    net->shareCrackCharacteristics();
  }
  blast::gas::ChamberSpec vessel;
  vessel.name = "hole";
  vessel.volume = 1e-3;
  vessel.pressure = 1e8;
  net->addChamber(vessel);
  blast::gas::ChamberSpec outside;
  outside.name = "outside";
  outside.reservoir = true;
  net->addChamber(outside);
  blast::gas::ConduitSpec spec;
  spec.name = "crack";
  spec.from = 0;
  spec.to = 1;
  spec.geometry = crackGeometry(1e-4);
  net->addConduit(spec);
  return net;
}

// The crack opens by 0.05 % per solid step, from 0.1 mm to 0.2 mm over ~1400 steps, and closes
// again: the shared tables are built on the way up (grid cells entered for the first time) and
// reused afterwards. Reported per update; the first pass (Iterations(1), "first opening") includes
// every node table the atlas builds, the repeated passes only the blends.
void updateSweep(ChamberNetwork &net, int steps) {
  double aperture = 1e-4;
  double growth = 1.0005;
  for (int i = 0; i < steps; ++i) {
    aperture *= growth;
    if (aperture > 2e-4 || aperture < 1e-4) {
      growth = 1.0 / growth;
    }
    net.setConduitGeometry(0, crackGeometry(aperture));
  }
}

void BM_CrackGeometryUpdateFirstOpening(benchmark::State &state) {
  const bool shared = state.range(0) == 1;
  const int steps = shared ? 1400 : 8;
  state.SetLabel(shared ? "shared tables (atlas)" : "table rebuilt from the ODE");
  for (auto _ : state) {
    state.PauseTiming();
    auto net = crackNetwork(shared);
    state.ResumeTiming();
    updateSweep(*net, steps);
  }
  // Seconds per update (printed with an SI prefix: "15u" is 15 us).
  state.counters["per_update"] =
      benchmark::Counter(static_cast<double>(steps) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CrackGeometryUpdateFirstOpening)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

// 50 cracks of apertures spread over 0.1-0.2 mm, each opening and closing over 1400 steps: the
// node tables built for one crack serve the others, so the amortised cost falls with their number.
void BM_CrackGeometryUpdateManyCracks(benchmark::State &state) {
  constexpr int cracks = 50;
  constexpr int steps = 1400;
  for (auto _ : state) {
    state.PauseTiming();
    auto net = crackNetwork(true);
    for (int k = 1; k < cracks; ++k) {
      blast::gas::ConduitSpec spec = net->conduit(0);
      spec.name = "crack" + std::to_string(k);
      net->addConduit(spec);
    }
    std::vector<double> aperture(cracks);
    std::vector<double> growth(cracks, 1.0005);
    for (int k = 0; k < cracks; ++k) {
      aperture[static_cast<std::size_t>(k)] = 1e-4 * (1.0 + static_cast<double>(k) / cracks);
    }
    state.ResumeTiming();
    for (int i = 0; i < steps; ++i) {
      for (std::size_t k = 0; k < cracks; ++k) {
        aperture[k] *= growth[k];
        if (aperture[k] > 2e-4 || aperture[k] < 1e-4) {
          growth[k] = 1.0 / growth[k];
        }
        net->setConduitGeometry(static_cast<int>(k), crackGeometry(aperture[k]));
      }
    }
  }
  state.counters["per_update"] =
      benchmark::Counter(static_cast<double>(cracks) * steps * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CrackGeometryUpdateManyCracks)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_CrackGeometryUpdateWarm(benchmark::State &state) {
  auto net = crackNetwork(true);
  updateSweep(*net, 2800); // the atlas has every node of the sweep
  double aperture = 1e-4;
  double growth = 1.0005;
  for (auto _ : state) {
    aperture *= growth;
    if (aperture > 2e-4 || aperture < 1e-4) {
      growth = 1.0 / growth;
    }
    net->setConduitGeometry(0, crackGeometry(aperture));
  }
}
BENCHMARK(BM_CrackGeometryUpdateWarm)->Unit(benchmark::kMicrosecond);

// The coupled run's case: detonation products (Eq. 13, nitroglycerin) in a borehole at a few hundred
// kg/m^3 feeding 50 slit cracks (constant area, the coupling's coarse tables blended on a grid in
// fL/D) whose lengths grow from 5 mm to 0.25 m and apertures from 0.05 to 0.2 mm over 1400 updates,
// each crack at its own phase; after every update the network's right-hand side evaluates every
// crack once, so that the table columns the flux needs are built as in a run. Per update,
// amortised over the sweep: the node tables built from the duct ODE, the blends and the
// evaluations. range(0): 1 the blended grid; 0 as before 2026-12-17, lengths rounded so that fL/D
// lies on a grid of ratio 1.05 and a table built from the duct ODE per grid value.
void BM_RealGasCrackGeometryUpdate(benchmark::State &state) {
  constexpr int cracks = 50;
  constexpr int steps = 1400;
  const bool grid = state.range(0) == 1;
  state.SetLabel(grid ? "blended from a grid in fL/D" : "lengths rounded, a table per value");
  const double growth = std::pow(50.0, 1.0 / steps); // 5 mm -> 0.25 m
  for (auto _ : state) {
    state.PauseTiming();
    auto eos = std::make_shared<blast::gas::DensityPowerEos>(1.15, 264.0, 10.99e-10, 4.0);
    ChamberNetwork net(eos, FlowMode::consistent);
    blast::gas::ChamberSpec hole;
    hole.name = "hole";
    hole.volume = 5e-3;
    hole.pressure = 6.6e8; // Pa: ~600 kg/m^3 at 3000 K (Eq. 13: rho R T (1 + a rho^3))
    hole.temperature = 3000.0;
    net.addChamber(hole);
    blast::gas::ChamberSpec outside;
    outside.name = "outside";
    outside.reservoir = true;
    net.addChamber(outside);
    auto resolution = blast::gas::CharacteristicResolution::coarse();
    if (!grid) {
      resolution.gridStep = 0.0;
    }
    const auto slit = [grid](double length, double aperture) {
      const double diameter = 2.0 * aperture;
      const double step = std::log(1.05);
      const double rounded =
          std::exp(std::round(std::log(0.02 * length / diameter) / step) * step) * diameter / 0.02;
      return ConduitGeometry{aperture, aperture, grid ? length : rounded, diameter, 0.02};
    };
    std::vector<double> length(cracks), aperture(cracks);
    for (int k = 0; k < cracks; ++k) {
      const auto i = static_cast<std::size_t>(k);
      length[i] = 5e-3 * std::pow(growth, 28.0 * k);
      aperture[i] = 5e-5 * (1.0 + 3.0 * static_cast<double>(k) / cracks);
      blast::gas::ConduitSpec spec;
      spec.name = "crack" + std::to_string(k);
      spec.from = 0;
      spec.to = 1;
      spec.geometry = slit(length[i], aperture[i]);
      spec.resolution = resolution;
      net.addConduit(spec);
    }
    const std::vector<double> y = net.initialState();
    std::vector<double> ydot(y.size());
    state.ResumeTiming();
    for (int step = 0; step < steps; ++step) {
      for (std::size_t k = 0; k < cracks; ++k) {
        length[k] = length[k] * growth > 0.25 ? 5e-3 : length[k] * growth;
        aperture[k] = std::min(aperture[k] * 1.001, 2e-4);
        net.setConduitGeometry(static_cast<int>(k), slit(length[k], aperture[k]));
      }
      net.implicitRhs(0.0, y, ydot);
      benchmark::DoNotOptimize(ydot.data());
    }
    state.counters["tables"] = static_cast<double>(net.realGasTableCount());
  }
  state.counters["per_update"] =
      benchmark::Counter(static_cast<double>(cracks) * steps * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RealGasCrackGeometryUpdate)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

// One flux solve of the crack: the direct ODE-path solve, and the network's table evaluation
// (the atlas blend evaluates like any table).
void BM_CrackFluxSolve(benchmark::State &state) {
  const ConduitGeometry geometry = crackGeometry(1.3e-4);
  const blast::gas::ConduitAtlas atlas(1.25, FlowMode::consistent);
  const auto table = atlas.characteristic(geometry);
  const int method = static_cast<int>(state.range(0));
  state.SetLabel(method == 0 ? "solveConduit (ODE path)" : "shared-table characteristic");
  double r = 0.0;
  for (auto _ : state) {
    r += 0.0137;
    if (r >= 1.0) {
      r -= 1.0;
    }
    if (method == 0) {
      benchmark::DoNotOptimize(blast::gas::solveConduit(geometry, 1.25, r, FlowMode::consistent));
    } else {
      benchmark::DoNotOptimize(table->evaluateFlux(r));
    }
  }
}
BENCHMARK(BM_CrackFluxSolve)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// A slit crack with f = 96/Re (Fanno path): the bracketed root in ln Phi over f(Re).
void BM_ViscousCrackSolve(benchmark::State &state) {
  const ConduitGeometry slit{1e-6, 1e-6, 0.05, 2e-4, 0.0};
  const blast::gas::FrictionLaw law{blast::gas::FrictionModel::reynolds, 0.0,
                                    blast::gas::slitLaminarConstant};
  double r = 0.0;
  for (auto _ : state) {
    r += 0.0137;
    if (r >= 1.0) {
      r -= 1.0;
    }
    benchmark::DoNotOptimize(blast::gas::solveViscousConduit(slit, 1.25, r, FlowMode::consistent, law, 1e4));
  }
}
BENCHMARK(BM_ViscousCrackSolve)->Unit(benchmark::kMicrosecond);

// A tapered slit crack with f(Re): range(0) 0 the ODE path, 1 the shared tables (warm).
void BM_ViscousTaperedCrackSolve(benchmark::State &state) {
  const ConduitGeometry crack{1e-6, 0.5e-6, 0.02, 2e-4, 0.0};
  const blast::gas::FrictionLaw law{blast::gas::FrictionModel::reynolds, 0.0,
                                    blast::gas::slitLaminarConstant};
  const blast::gas::ConduitAtlas atlas(1.25, FlowMode::consistent);
  const blast::gas::ConduitAtlas *shared = state.range(0) == 1 ? &atlas : nullptr;
  state.SetLabel(shared ? "shared tables" : "ODE path");
  for (int i = 0; i < 100 && shared; ++i) { // fill the nodes the sweep needs
    (void)blast::gas::solveViscousConduit(crack, 1.25, 0.0137 * i, FlowMode::consistent, law, 1e4, shared);
  }
  double r = 0.0;
  for (auto _ : state) {
    r += 0.0137;
    if (r >= 1.0) {
      r -= 1.0;
    }
    benchmark::DoNotOptimize(
        blast::gas::solveViscousConduit(crack, 1.25, r, FlowMode::consistent, law, 1e4, shared));
  }
}
BENCHMARK(BM_ViscousTaperedCrackSolve)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

} // namespace crack

} // namespace
