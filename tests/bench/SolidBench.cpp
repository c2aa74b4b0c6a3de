// Triangle-steps per second of the explicit FEM/DEM solid: an elastic block of 1e4, 1e5, 1e6
// triangles, and the same block with fracture and contact enabled (intact, and while it breaks up
// under an initial expansion). The "triangle_steps" counter is the rate to compare with the
// targets (>= 50 M/s elastic, >= 5 M/s with fracture and contact).
#include "blast/solid/SolidModel.h"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace blast::solid;

namespace {

SolidSettings settings(bool fracture, int threads) {
  SolidSettings s;
  s.material = ElasticMaterial::concreteTable3();
  s.threads = threads;
  if (fracture) {
    s.fracture.enabled = true;
    s.fracture.tensileStrength = 1e6;
    s.fracture.fractureEnergy = 110.0;
    s.contact.enabled = true;
    s.contact.friction = 0.5;
  }
  return s;
}

// A block of about `triangles` triangles, aspect 2:1, cells of 1 cm.
Mesh block(long triangles) {
  const int ny = static_cast<int>(std::lround(std::sqrt(static_cast<double>(triangles) / 4.0)));
  const int nx = 2 * ny;
  return Mesh::rectangle(0.0, 0.0, 0.01 * nx, 0.01 * ny, nx, ny);
}

void run(benchmark::State &state, bool fracture, bool expanding) {
  SolidModel model(block(state.range(0)), settings(fracture, static_cast<int>(state.range(1))));
  if (expanding) {
    // Radial expansion at 2 /s: tension well above f_t within a few hundred steps.
    const auto X = model.referencePositions();
    double cx = 0.0, cy = 0.0;
    for (std::size_t i = 0; i < model.nodeCount(); ++i) {
      cx += X[2 * i];
      cy += X[2 * i + 1];
    }
    cx /= static_cast<double>(model.nodeCount());
    cy /= static_cast<double>(model.nodeCount());
    for (std::size_t i = 0; i < model.nodeCount(); ++i) {
      model.setNodeVelocity(i, 2.0 * (X[2 * i] - cx), 2.0 * (X[2 * i + 1] - cy));
    }
  } else {
    model.setNodeVelocity(0, 1.0, 0.0); // something to compute
  }
  model.step(); // first force evaluation outside the loop
  for (auto _ : state) {
    model.step();
  }
  const double triangleSteps =
      static_cast<double>(model.triangleCount()) * static_cast<double>(state.iterations());
  state.counters["triangle_steps"] = benchmark::Counter(triangleSteps, benchmark::Counter::kIsRate);
  state.counters["triangles"] = static_cast<double>(model.triangleCount());
  state.counters["failed_edges"] = static_cast<double>(model.failedEdgeCount());
}

void BM_Elastic(benchmark::State &state) {
  run(state, false, false);
}
void BM_FractureContactIntact(benchmark::State &state) {
  run(state, true, false);
}
void BM_FractureContactBreaking(benchmark::State &state) {
  run(state, true, true);
}

// Arguments: triangles, OpenMP threads (0: default).
BENCHMARK(BM_Elastic)->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FractureContactIntact)
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FractureContactBreaking)
    ->ArgsProduct({{5000, 10000, 20000, 100000, 1000000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(400);

} // namespace
