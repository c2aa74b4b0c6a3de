// Conduits carrying a real gas: the isentropic expansion, choking and duct flow against
// independent integrations, the perfect-gas limit, and the tabulated characteristic Phi(r, ln Z).
#include "blast/gas/RealGasConduit.h"

#include "blast/core/Error.h"
#include "blast/gas/Conduit.h"
#include "blast/gas/ConduitSolver.h"
#include "blast/gas/DensityPowerEos.h"
#include "blast/gas/FlowTables.h"
#include "blast/gas/IdealGas.h"
#include "blast/gas/NobleAbelEos.h"
#include "blast/gas/RealGasCharacteristic.h"
#include "blast/gas/RealGasDuctFlow.h"
#include "blast/gas/RealGasIsentrope.h"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace blast::gas;

namespace {

// Eq. (13) with Example 3's constants (Table 1's gamma, a, b; R = 344 J/(kg K) so that 10 GPa
// at 1600 kg/m^3 and 3300 K satisfies it).
std::shared_ptr<const EquationOfState> nitroglycerin() {
  return std::make_shared<DensityPowerEos>(1.15, 344.0, 10.99e-10, 4.0);
}
// Noble-Abel with a covolume that makes b rho = 0.64 at 1600 kg/m^3.
std::shared_ptr<const EquationOfState> nobleAbel() {
  return std::make_shared<NobleAbelEos>(1.25, 300.0, 4e-4);
}

const std::vector<double> densities = {1.0, 200.0, 800.0, 1600.0};

// The largest mass flux rho V over the isentrope, found independently of RealGasIsentrope:
// T(rho) by Gauss-Kronrod quadrature of Eq. (12) (Cv d ln T = P(rho, 1)/rho^2 drho since P is
// linear in T), V = sqrt(2 (h0 - h)), and the maximum by Brent's method.
struct Maximum {
  double massFlux;
  double pressureRatio;
};
Maximum maximumFlux(const EquationOfState &eos, double rho0, double t0) {
  using boost::math::quadrature::gauss_kronrod;
  const double cv = eos.specificHeatVolume();
  const auto temperature = [&](double rho) {
    const double logRatio = gauss_kronrod<double, 61>::integrate(
        [&](double x) { return eos.pressure(x, 1.0) / (cv * x * x); }, rho0, rho, 15, 1e-14);
    return t0 * std::exp(logRatio);
  };
  const double p0 = eos.pressure(rho0, t0);
  const double h0 = eos.internalEnergy(rho0, t0) + p0 / rho0;
  const auto negativeFlux = [&](double rho) {
    const double t = temperature(rho);
    const double h = eos.internalEnergy(rho, t) + eos.pressure(rho, t) / rho;
    return -rho * std::sqrt(std::max(2.0 * (h0 - h), 0.0));
  };
  std::uintmax_t iterations = 500;
  const auto [rho, value] =
      boost::math::tools::brent_find_minima(negativeFlux, 0.05 * rho0, rho0, 60, iterations);
  return {-value, eos.pressure(rho, temperature(rho)) / p0};
}

ConduitGeometry orifice() {
  return {1e-4, 1e-4, 0.0, 0.0, 0.0};
}

} // namespace

TEST_CASE("real-gas isentrope: the choked flux and critical pressure ratio are the maximum of rho V",
          "[gas][conduit][real-gas]") {
  for (const auto &[name, eos] :
       {std::make_pair("density-power", nitroglycerin()), std::make_pair("noble-abel", nobleAbel())}) {
    for (const double rho0 : densities) {
      const double t0 = 3300.0;
      const Maximum reference = maximumFlux(*eos, rho0, t0);
      const RealGasConduit conduit(orifice(), *eos, rho0, t0, FlowMode::consistent);
      const RealGasIsentrope &isentrope = conduit.isentrope();
      INFO(name << " at " << rho0 << " kg/m^3");
      // Brent locates the maximum to ~1e-8 relative in rho (sqrt of the precision of rho V);
      // rho V is flat there, so its value is good to ~1e-15 and P*/P0 to ~1e-8: 1e-6 is the brief's bound.
      CHECK_THAT(conduit.choking().massFlux * isentrope.referenceMassFlux(),
                 Catch::Matchers::WithinRel(reference.massFlux, 1e-6));
      CHECK_THAT(conduit.choking().backPressureRatio,
                 Catch::Matchers::WithinRel(reference.pressureRatio, 1e-6));
      // Choking is where V reaches the EOS's sound speed (to the root finder's 2^-50).
      CHECK(isentrope.sonic().mach() == Approx(1.0).epsilon(1e-12));
      CHECK(conduit.choking().inletMach == 1.0);
    }
  }
}

TEST_CASE("real-gas isentrope: Example 3's nitroglycerin state", "[gas][conduit][real-gas]") {
  const auto eos = nitroglycerin();
  const double gamma = 1.15;
  const double idealFlux = conduitChoking(orifice(), gamma, FlowMode::consistent).massFlux;
  const auto ratioAt = [&](double rho) {
    return RealGasConduit(orifice(), *eos, rho, 3300.0, FlowMode::consistent).choking().massFlux / idealFlux;
  };
  const RealGasConduit dense(orifice(), *eos, 1600.0, 3300.0, FlowMode::consistent);
  // The values quoted to three digits for this state: c/sqrt(gamma R T) ~ 4.5, P*/P0 = 0.331
  // (0.574 for the perfect gas), the choked flux 3.37x, 1.48x at 800 kg/m^3, 1.0001x at 50.
  CHECK(dense.isentrope().stagnation().soundSpeed / std::sqrt(gamma * 344.0 * 3300.0) ==
        Approx(4.52).margin(0.01));
  CHECK(dense.choking().backPressureRatio == Approx(0.331).margin(5e-4));
  CHECK(ratioAt(1600.0) == Approx(3.37).margin(5e-3));
  CHECK(ratioAt(800.0) == Approx(1.48).margin(5e-3));
  CHECK(ratioAt(50.0) == Approx(1.0001).margin(5e-5));
  CHECK(eos->pressure(1600.0, 3300.0) == Approx(1.0e10).epsilon(2e-3));
}

TEST_CASE("real-gas conduit: a perfect gas reproduces the closed-form solver", "[gas][conduit][real-gas]") {
  const IdealGas gas(1.25, 300.0);
  CHECK(gas.isPerfectGas());
  CHECK(DensityPowerEos(1.25, 300.0, 0.0, 4.0).isPerfectGas());
  CHECK(NobleAbelEos(1.25, 300.0, 0.0).isPerfectGas());
  CHECK_FALSE(nitroglycerin()->isPerfectGas());
  const std::vector<ConduitGeometry> geometries = {orifice(),
                                                   {2e-4, 1e-4, 0.1, 0.01, 0.0},
                                                   {1e-4, 3e-4, 0.1, 0.01, 0.0},
                                                   {1e-4, 1e-4, 1.0, 0.01, 0.02},
                                                   {2e-4, 1e-4, 1.0, 0.01, 0.02}};
  for (const auto &geometry : geometries) {
    for (const FlowMode mode : {FlowMode::consistent, FlowMode::paper}) {
      const RealGasConduit conduit(geometry, gas, 5.0, 2000.0, mode);
      const ConduitChoking closed = conduitChoking(geometry, 1.25, mode);
      INFO("A2/A1 " << geometry.outletArea / geometry.inletArea << " fL/D " << geometry.frictionParameter());
      // The duct ODE stops 1e-7 short of M = 1 (as the perfect-gas integrator does): the choking
      // flux is then exact to ~1e-11 and the choking pressure ratio to ~1e-6.
      CHECK_THAT(conduit.choking().massFlux, Catch::Matchers::WithinRel(closed.massFlux, 1e-10));
      CHECK_THAT(conduit.choking().backPressureRatio,
                 Catch::Matchers::WithinRel(closed.backPressureRatio, 2e-6));
      for (const double r : {0.2, 0.6, 0.8, 0.95, 0.999, 0.99999}) {
        const ConduitSolution real = conduit.solve(r);
        const ConduitSolution exact = solveConduit(geometry, 1.25, r, mode);
        INFO("r = " << r);
        // Both sides integrate ODEs to 1e-11 and lose ~1e-16/(1 - r) relative digits next to r = 1:
        // 1e-9 up to r = 0.999. Closer, the perfect-gas area+friction path differs by up to 1.04e-7
        // (measured at r = 0.99999) while the Fanno closed form agrees to 6e-10: 2e-7 there.
        CHECK_THAT(real.massFlux, Catch::Matchers::WithinRel(exact.massFlux, r <= 0.999 ? 1e-9 : 2e-7));
        CHECK_THAT(real.massFluxSlope, Catch::Matchers::WithinRel(exact.massFluxSlope, 1e-5));
        CHECK(real.machIn == Approx(exact.machIn).epsilon(r <= 0.999 ? 1e-8 : 2e-7));
        // A choked diverging nozzle's exit state depends on shocks the real-gas solver does not model.
        if (!(exact.choked && geometry.outletArea > geometry.inletArea)) {
          CHECK(real.machOut == Approx(exact.machOut).epsilon(1e-6));
        }
      }
    }
  }
}

TEST_CASE("real-gas Fanno duct: the choking flow's friction length matches a quadrature of the Fanno line",
          "[gas][conduit][real-gas]") {
  // Independent of the ODE shooting: along a constant-area duct G = rho V is constant and
  // dx/drho = -(2D/(f G^2)) K (c^2 - V^2), K = rho - P_T/h_T, so fL*/D is a quadrature in rho
  // from the inlet density to the sonic point of the Fanno line.
  const ConduitGeometry pipe{1e-4, 1e-4, 1.0, 0.01, 0.02};
  for (const auto &eos : {nitroglycerin(), nobleAbel()}) {
    for (const double rho0 : {200.0, 1600.0}) {
      const double t0 = 3300.0;
      const RealGasConduit conduit(pipe, *eos, rho0, t0, FlowMode::consistent);
      const ConduitChoking &choking = conduit.choking();
      const RealGasIsentrope &isentrope = conduit.isentrope();
      const double g = choking.massFlux * isentrope.referenceMassFlux();
      const RealGasIsentrope::State inlet = isentrope.atMassFlux(g, Branch::subsonic);
      const RealGasDuctFlow line(*eos, pipe, isentrope.stagnation().enthalpy, g * pipe.inletArea);
      const auto excess = [&](double rho) {
        const RealGasDuctFlow::State s = line.stateAt(rho, 0.0);
        return s.velocity * s.velocity - s.soundSpeed * s.soundSpeed;
      };
      boost::math::tools::eps_tolerance<double> tolerance(50);
      std::uintmax_t iterations = 200;
      // Below rho = G / sqrt(2 h0) the kinetic energy would exceed h0; just above it T ~ 0 and V > c.
      const double lowest = g / std::sqrt(2.0 * isentrope.stagnation().enthalpy) * (1.0 + 1e-6);
      const auto [a, b] =
          boost::math::tools::toms748_solve(excess, lowest, inlet.density, tolerance, iterations);
      const double sonic = 0.5 * (a + b);
      const double cv = eos->specificHeatVolume();
      const double integral = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
          [&](double rho) {
            const RealGasDuctFlow::State s = line.stateAt(rho, 0.0);
            const double pt = eos->pressureTemperatureDerivative(rho, s.temperature);
            const double kappa = rho - pt / (cv + pt / rho);
            return kappa * (s.soundSpeed * s.soundSpeed - s.velocity * s.velocity);
          },
          sonic, inlet.density, 15, 1e-13);
      INFO(eos->name() << " at " << rho0 << " kg/m^3");
      // The shooting stops 1e-7 short of M = 1 at the exit: the missing length is O(1e-7) of it.
      CHECK(2.0 * integral / (g * g) == Approx(pipe.frictionParameter()).epsilon(1e-6));
      CHECK(choking.exitMach == Approx(1.0).epsilon(1e-6));
    }
  }
}

TEST_CASE("real-gas conduit: the dimensionless flux does not depend on the chamber temperature",
          "[gas][conduit][real-gas]") {
  // What lets one table in (Pb/P0, ln Z0) serve every chamber state.
  const auto eos = nitroglycerin();
  for (const auto &geometry : {orifice(), ConduitGeometry{2e-4, 1e-4, 1.0, 0.01, 0.02}}) {
    const RealGasConduit cold(geometry, *eos, 900.0, 800.0, FlowMode::consistent);
    const RealGasConduit hot(geometry, *eos, 900.0, 4000.0, FlowMode::consistent);
    for (const double r : {0.1, 0.5, 0.9}) {
      // Round-off and the ODE's 1e-11.
      CHECK_THAT(cold.solve(r).massFlux, Catch::Matchers::WithinRel(hot.solve(r).massFlux, 1e-9));
    }
  }
}

TEST_CASE("real-gas characteristic: interpolation error in Pb/P0 and ln Z", "[gas][conduit][real-gas]") {
  const double t0 = 3300.0;
  for (const auto &eos : {nitroglycerin(), nobleAbel()}) {
    for (const auto &geometry : {orifice(), ConduitGeometry{1e-4, 3e-4, 0.1, 0.01, 0.0}}) {
      const RealGasCharacteristic table(geometry, eos, FlowMode::consistent);
      double worst = 0.0;
      double previous = 0.0;
      for (const double rho0 : {1.0, 130.0, 450.0, 1000.0, 1500.0}) {
        const double p0 = eos->pressure(rho0, t0);
        const double v = RealGasCharacteristic::nonIdeality(rho0, t0, p0, eos->gasConstant());
        const RealGasConduit exact(geometry, *eos, rho0, t0, FlowMode::consistent);
        for (int i = 0; i <= 40; ++i) {
          const double r = i / 40.0 - 1e-9 * (i % 3);
          const auto fast = table.evaluateFlux(r, v);
          const auto direct = exact.solve(r);
          INFO(eos->name() << " rho0 " << rho0 << " r " << r);
          CHECK(std::isfinite(fast.massFlux));
          if (r < 1.0 - 1e-6) {
            worst = std::max(worst, std::abs(fast.massFlux - direct.massFlux) / direct.massFlux);
          }
        }
        // Phi grows with the density at a fixed ratio (the real gas is stiffer).
        const double choked = table.evaluateFlux(0.05, v).massFlux;
        CHECK(choked > previous);
        previous = choked;
      }
      INFO(eos->name() << " A2/A1 " << geometry.outletArea / geometry.inletArea << " worst " << worst);
      // Cubic Hermite in ln Z at spacing 1/32 with central-difference slopes: O(dv^3), measured
      // <= 9e-6 (worst next to the choking kink, which moves with ln Z); 2e-5 leaves 2x.
      CHECK(worst < 2e-5);
    }
  }
}

TEST_CASE("real-gas characteristic: slopes are the derivatives of the interpolant",
          "[gas][conduit][real-gas]") {
  // The network's analytic Jacobian uses dPhi/dr and dPhi/dv.
  const auto eos = nitroglycerin();
  const RealGasCharacteristic table(ConduitGeometry{2e-4, 1e-4, 0.1, 0.01, 0.0}, eos, FlowMode::consistent);
  for (const double v : {0.3, 0.9, 1.5}) {
    for (const double r : {0.4, 0.7, 0.9, 0.99}) {
      const double h = 1e-7;
      const auto at = table.evaluateFlux(r, v);
      const double dr =
          (table.evaluateFlux(r + h, v).massFlux - table.evaluateFlux(r - h, v).massFlux) / (2 * h);
      const double dv =
          (table.evaluateFlux(r, v + h).massFlux - table.evaluateFlux(r, v - h).massFlux) / (2 * h);
      INFO("v " << v << " r " << r);
      // Central differences of a piecewise cubic: truncation ~h^2, round-off ~1e-16/h ~ 1e-9.
      CHECK(at.massFluxSlope == Approx(dr).epsilon(1e-6));
      CHECK(at.massFluxNonIdealitySlope == Approx(dv).epsilon(1e-6));
    }
  }
}

TEST_CASE("real-gas conduit: every back pressure gives finite, monotone fluxes", "[gas][conduit][real-gas]") {
  // Crack-like ducts (narrow, rough, converging or diverging) and a long pipe at borehole densities.
  const std::vector<ConduitGeometry> geometries = {{2e-6, 1e-6, 0.1, 2e-4, 0.03},
                                                   {1e-6, 2e-6, 0.1, 2e-4, 0.03},
                                                   {1e-4, 1e-4, 500.0, 0.01, 0.02},
                                                   {1e-4, 4e-4, 0.05, 0.01, 0.0}};
  for (const auto &eos : {nitroglycerin(), nobleAbel()}) {
    for (const auto &geometry : geometries) {
      for (const double rho0 : {200.0, 1600.0}) {
        const RealGasConduit conduit(geometry, *eos, rho0, 3300.0, FlowMode::consistent);
        double previous = conduit.choking().massFlux;
        for (int i = 0; i <= 60; ++i) {
          const double r = i / 60.0 - 1e-12 * (i == 60);
          const ConduitSolution solution = conduit.solve(r);
          INFO(eos->name() << " rho0 " << rho0 << " A2/A1 " << geometry.outletArea / geometry.inletArea
                           << " fL/D " << geometry.frictionParameter() << " r " << r);
          CHECK(std::isfinite(solution.massFlux));
          CHECK(std::isfinite(solution.massFluxSlope));
          CHECK(std::isfinite(solution.machIn));
          CHECK(std::isfinite(solution.machOut));
          // Nonincreasing in r up to the root finder's 2^-48 relative.
          CHECK(solution.massFlux <= previous * (1.0 + 1e-12));
          CHECK(solution.massFluxSlope <= 0.0);
          previous = solution.massFlux;
        }
      }
    }
  }
}

TEST_CASE("real-gas characteristic: the coarse tables of crack conduits", "[gas][conduit][real-gas]") {
  // Constant-area slits with friction (a crack's mouth conduit) across the friction parameters of
  // Example 3's cracks, at Table 4's temperature scale and densities up to the explosion state.
  const auto eos = nitroglycerin();
  const auto coarse = CharacteristicResolution::coarse();
  const double t0 = 3300.0;
  for (const double frictionParameter : {0.5, 10.0, 500.0}) {
    const ConduitGeometry slit{1e-4, 1e-4, frictionParameter * 2e-4 / 0.02, 2e-4, 0.02};
    const RealGasCharacteristic table(slit, eos, FlowMode::consistent, coarse.nonIdealitySpacing,
                                      coarse.intervals);
    double worst = 0.0;
    for (const double rho0 : {1.0, 130.0, 450.0, 700.0, 1000.0, 1500.0}) {
      const double p0 = eos->pressure(rho0, t0);
      const double v = RealGasCharacteristic::nonIdeality(rho0, t0, p0, eos->gasConstant());
      const RealGasConduit exact(slit, *eos, rho0, t0, FlowMode::consistent);
      for (int i = 0; i <= 40; ++i) {
        const double r = 0.999 * i / 40.0 - 1e-9 * (i % 3);
        const double direct = exact.solve(r).massFlux;
        worst = std::max(worst, std::abs(table.evaluateFlux(r, v).massFlux - direct) / direct);
      }
    }
    INFO("fL/D " << frictionParameter << " worst " << worst);
    // Hermite in ln Z at dv = 1/8 (O(dv^3)) and 16 intervals in u: measured <= 1.6e-4 (at fL/D 0.5);
    // a crack's table is blended between two such (the next test case).
    CHECK(worst < 3e-4);
  }
}

TEST_CASE("real-gas characteristic: a crack's table blended from a grid in ln fL/D",
          "[gas][conduit][real-gas]") {
  // Between two nodes of the crack grid (ChamberNetwork, CharacteristicResolution::gridStep), the
  // geometric blend of their coarse tables against the duct ODE at the crack's own fL/D, across
  // Example 3's friction parameters (short to long slits) and densities up to the explosion state.
  const auto eos = nitroglycerin();
  auto resolution = CharacteristicResolution::coarse();
  const double step = resolution.gridStep;
  REQUIRE(step > 0.0);
  const double t0 = 3300.0;
  const auto node = [&](double frictionParameter) {
    const ConduitGeometry slit{1.0, 1.0, 1.0, 1.0, frictionParameter};
    return std::make_shared<const RealGasCharacteristic>(slit, eos, FlowMode::consistent,
                                                         resolution.nonIdealitySpacing, resolution.intervals);
  };
  for (const double cell : {-12.0, 0.0, 8.0, 20.0}) { // cells from fL/D 0.11 (short) to 38 (long)
    const double lower = std::exp(cell * step);
    const double upper = lower * std::exp(step);
    const auto a = node(lower);
    const auto b = node(upper);
    for (const double weight : {0.25, 0.5, 0.75}) {
      const double frictionParameter = lower * std::exp(weight * step);
      const RealGasCharacteristic blend({1.0, 1.0, 1.0, 1.0, frictionParameter},
                                        {{a, 1.0 - weight}, {b, weight}});
      const ConduitGeometry slit{1.0, 1.0, 1.0, 1.0, frictionParameter};
      double worst = 0.0;
      for (const double rho0 : {1.0, 130.0, 700.0, 1500.0}) {
        const double p0 = eos->pressure(rho0, t0);
        const double v = RealGasCharacteristic::nonIdeality(rho0, t0, p0, eos->gasConstant());
        const RealGasConduit exact(slit, *eos, rho0, t0, FlowMode::consistent);
        double previous = -1.0;
        for (int i = 0; i <= 40; ++i) {
          const double r = 0.999 * i / 40.0;
          const double blended = blend.evaluateFlux(r, v).massFlux;
          const double direct = exact.solve(r).massFlux;
          worst = std::max(worst, std::abs(blended - direct) / direct);
          if (previous >= 0.0) {
            CHECK(blended <= previous * (1.0 + 1e-12)); // monotone in Pb/P0, as each node table
          }
          previous = blended;
        }
      }
      INFO("fL/D " << frictionParameter << " worst " << worst);
      // The blend is exact for Phi ~ (fL/D)^n; its error is that of linear interpolation of ln Phi
      // in x = ln fL/D, h^2/8 max|d^2 ln Phi/dx^2| <= 0.182^2/8 x 1/8 = 5.2e-4 (Phi ~ (1 + c e^x)^-1/2
      // through the short-to-long transition), on the coarse tables' own <= 1.6e-4: measured
      // <= 6.1e-4 (at fL/D ~ 1, half-way between nodes).
      CHECK(worst < 1e-3);
    }
  }
}

TEST_CASE("real-gas characteristic: a blend reweighted is the blend built anew, bit for bit",
          "[gas][conduit][real-gas]") {
  // A crack conduit whose fL/D moves within its grid cell keeps its blend and takes new weights
  // (FlowTables): every value must be the fresh blend's, also for columns built before and after.
  const auto eos = nitroglycerin();
  const auto resolution = CharacteristicResolution::coarse();
  const auto node = [&](double frictionParameter) {
    const ConduitGeometry slit{1.0, 1.0, 1.0, 1.0, frictionParameter};
    return std::make_shared<const RealGasCharacteristic>(slit, eos, FlowMode::consistent,
                                                         resolution.nonIdealitySpacing, resolution.intervals);
  };
  const auto a = node(1.0);
  const auto b = node(std::exp(resolution.gridStep));
  const auto geometry = [&](double weight) {
    return ConduitGeometry{1.0, 1.0, 1.0, 1.0, std::exp(weight * resolution.gridStep)};
  };
  const auto sameBits = [](double x, double y) {
    std::uint64_t bx = 0, by = 0;
    std::memcpy(&bx, &x, sizeof x);
    std::memcpy(&by, &y, sizeof y);
    return bx == by;
  };
  const double t0 = 3300.0;
  RealGasCharacteristic kept(geometry(0.2), {{a, 0.8}, {b, 0.2}});
  (void)kept.evaluateFlux(0.5, 0.3); // columns of the old weights, to be blended again
  REQUIRE(kept.builtColumns() > 0);
  REQUIRE(kept.reweight(geometry(0.7), {{a, 0.3}, {b, 0.7}}));
  CHECK(kept.builtColumns() == 0);
  const RealGasCharacteristic fresh(geometry(0.7), {{a, 0.3}, {b, 0.7}});
  for (const double rho0 : {1.0, 130.0, 1500.0}) {
    const double v =
        RealGasCharacteristic::nonIdeality(rho0, t0, eos->pressure(rho0, t0), eos->gasConstant());
    for (int i = 0; i <= 20; ++i) {
      const double r = 0.999 * i / 20.0;
      const auto x = kept.evaluateFlux(r, v);
      const auto y = fresh.evaluateFlux(r, v);
      CHECK(sameBits(x.massFlux, y.massFlux));
      CHECK(sameBits(x.massFluxSlope, y.massFluxSlope));
      CHECK(sameBits(x.massFluxNonIdealitySlope, y.massFluxNonIdealitySlope));
    }
  }
  CHECK(kept.builtColumns() == fresh.builtColumns());
  // Other corners, or weights that do not sum to 1, are refused and change nothing.
  const auto c = node(std::exp(2.0 * resolution.gridStep));
  CHECK_FALSE(kept.reweight(geometry(1.5), {{b, 0.5}, {c, 0.5}}));
  CHECK_FALSE(kept.reweight(geometry(0.7), {{a, 0.5}, {b, 0.6}}));
  CHECK(sameBits(kept.massFlux(0.5, 0.3), fresh.massFlux(0.5, 0.3)));
  // A table of the duct ODE is no blend.
  RealGasCharacteristic table(geometry(0.0), eos, FlowMode::consistent, resolution.nonIdealitySpacing,
                              resolution.intervals);
  CHECK_FALSE(table.reweight(geometry(0.7), {{a, 0.3}, {b, 0.7}}));
}

TEST_CASE("flow tables: a crack's blend is reweighted only when its conduit alone holds it",
          "[gas][conduit][real-gas]") {
  FlowTables tables(nitroglycerin(), FlowMode::consistent);
  const auto resolution = CharacteristicResolution::coarse();
  const auto slit = [&](double frictionParameter) { // D = 1, f = 1: fL/D = L
    return ConduitGeometry{1e-4, 1e-4, frictionParameter, 1.0, 1.0};
  };
  const double lower = std::exp(3.0 * resolution.gridStep); // a grid node: cell [3, 4)
  auto table = tables.realGas(slit(lower * std::exp(0.3 * resolution.gridStep)), resolution);
  const RealGasCharacteristic *first = table.get();
  (void)table->massFlux(0.5, 0.2);
  // Within its cell, held by the conduit alone: the same object, reweighted.
  table = tables.realGas(slit(lower * std::exp(0.6 * resolution.gridStep)), resolution, table);
  CHECK(table.get() == first);
  CHECK(table->builtColumns() == 0);
  // Held by someone else as well: left as it is, and a new blend returned.
  const auto held = table;
  const double before = held->massFlux(0.5, 0.2);
  const auto other = tables.realGas(slit(lower * std::exp(0.9 * resolution.gridStep)), resolution, held);
  CHECK(other.get() != held.get());
  CHECK(held->massFlux(0.5, 0.2) == before);
  // In another cell: a new blend.
  const auto moved = tables.realGas(slit(lower * std::exp(1.5 * resolution.gridStep)), resolution, other);
  CHECK(moved.get() != other.get());
}

namespace {

// An EOS valid only below `cap` (kg/m^3): the columns of a table above it cannot be built.
class CappedEos final : public EquationOfState {
public:
  CappedEos(std::shared_ptr<const EquationOfState> inner, double cap) : inner_(std::move(inner)), cap_(cap) {}
  [[nodiscard]] std::string name() const override { return "capped " + inner_->name(); }
  [[nodiscard]] double gamma() const override { return inner_->gamma(); }
  [[nodiscard]] double gasConstant() const override { return inner_->gasConstant(); }
  [[nodiscard]] double pressure(double rho, double t) const override { return inner_->pressure(rho, t); }
  [[nodiscard]] double internalEnergy(double rho, double t) const override {
    return inner_->internalEnergy(rho, t);
  }
  [[nodiscard]] double temperature(double rho, double u) const override {
    return inner_->temperature(rho, u);
  }
  [[nodiscard]] double soundSpeed(double rho, double t) const override { return inner_->soundSpeed(rho, t); }
  [[nodiscard]] double isentropeTemperature(double rho0, double t0, double rho) const override {
    return inner_->isentropeTemperature(rho0, t0, rho);
  }
  [[nodiscard]] double pressureDensityDerivative(double rho, double t) const override {
    return inner_->pressureDensityDerivative(rho, t);
  }
  [[nodiscard]] double pressureTemperatureDerivative(double rho, double t) const override {
    return inner_->pressureTemperatureDerivative(rho, t);
  }
  [[nodiscard]] double maxDensity() const override { return cap_; }

private:
  std::shared_ptr<const EquationOfState> inner_;
  double cap_;
};

} // namespace

TEST_CASE("real-gas characteristic: a column that cannot be built fails as read one by one",
          "[gas][conduit][real-gas]") {
  // An evaluation in column 4 reads columns 4, 3, 5, 6 (its own, its neighbours for dPhi/dv, the
  // next one's upper neighbour). With the EOS valid only below column 4's density, column 4 fails
  // first: the table must not keep column 3, which was built beside it but would not have been
  // reached, and it must go on serving the columns below.
  const auto coarse = CharacteristicResolution::coarse();
  const double dv = coarse.nonIdealitySpacing;
  const ConduitGeometry slit{1e-4, 1e-4, 0.5, 2e-4, 0.02};
  const RealGasCharacteristic probe(slit, nitroglycerin(), FlowMode::consistent, dv, coarse.intervals);
  const double cap = 0.5 * (probe.densityAt(3.0 * dv) + probe.densityAt(4.0 * dv));
  const RealGasCharacteristic table(slit, std::make_shared<const CappedEos>(nitroglycerin(), cap),
                                    FlowMode::consistent, dv, coarse.intervals);
  CHECK_THROWS_AS(table.massFlux(0.5, 4.5 * dv), blast::SolverError);
  CHECK(table.builtColumns() == 0);
  // Column 1 reads columns 0 to 3, all below the cap.
  CHECK(table.massFlux(0.5, 1.5 * dv) > 0.0);
  CHECK(table.builtColumns() == 4);
  CHECK_THROWS_AS(table.massFlux(0.5, 4.5 * dv), blast::SolverError);
  CHECK(table.builtColumns() == 4);
}

TEST_CASE("real-gas characteristic: a table is the same on one thread as on several",
          "[gas][conduit][real-gas]") {
  // A column's nodes are solved on OpenMP's threads, each into its own slot, and the columns an
  // evaluation lacks (its own, or a blend's corners') are built together: the fluxes and their
  // slopes must not depend on the number of threads, to the bit (a coupled run's history does not
  // depend on the machine's core count), nor may more columns be built.
  const auto eos = nitroglycerin();
  const auto coarse = CharacteristicResolution::coarse();
  const ConduitGeometry slit{1e-4, 1e-4, 0.5, 2e-4, 0.02};
  const auto sample = [&](const RealGasCharacteristic &table) {
    std::vector<double> out;
    for (const double rho0 : {1.0, 450.0, 1500.0}) {
      const double t0 = 3300.0;
      const double v =
          RealGasCharacteristic::nonIdeality(rho0, t0, eos->pressure(rho0, t0), eos->gasConstant());
      for (int i = 0; i <= 20; ++i) {
        const auto flux = table.evaluateFlux(0.999 * i / 20.0, v);
        out.insert(out.end(), {flux.massFlux, flux.massFluxSlope, flux.massFluxNonIdealitySlope});
      }
    }
    return out;
  };
#if defined(_OPENMP)
  // A table, and a blend of two that shares none of its columns, on `threads`: the values sampled
  // and the columns built (the table's, the blend's, its corners').
  const auto build = [&](int threads) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    const RealGasCharacteristic table(slit, eos, FlowMode::consistent, coarse.nonIdealitySpacing,
                                      coarse.intervals);
    auto values = sample(table);
    std::vector<std::shared_ptr<const RealGasCharacteristic>> corners;
    for (const double frictionParameter : {0.4, 0.4 * std::exp(coarse.gridStep)}) {
      const ConduitGeometry corner{1e-4, 1e-4, frictionParameter / 0.02 * 2e-4, 2e-4, 0.02};
      corners.push_back(std::make_shared<const RealGasCharacteristic>(
          corner, eos, FlowMode::consistent, coarse.nonIdealitySpacing, coarse.intervals));
    }
    const RealGasCharacteristic blend(slit, {{corners[0], 0.35}, {corners[1], 0.65}});
    const auto blended = sample(blend);
    values.insert(values.end(), blended.begin(), blended.end());
    const std::vector<int> built{table.builtColumns(), blend.builtColumns(), corners[0]->builtColumns(),
                                 corners[1]->builtColumns()};
    omp_set_num_threads(before);
    return std::make_pair(values, built);
  };
  const auto [one, builtOne] = build(1);
  const auto [several, builtSeveral] = build(std::max(omp_get_max_threads(), 3));
  CHECK(builtSeveral == builtOne);
  REQUIRE(one.size() == several.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    INFO("value " << k);
    CHECK(std::memcmp(&one[k], &several[k], sizeof(double)) == 0);
  }
#else
  // Built without OpenMP the nodes are solved in order: two builds give the same table.
  const RealGasCharacteristic first(slit, eos, FlowMode::consistent, coarse.nonIdealitySpacing,
                                    coarse.intervals);
  const RealGasCharacteristic second(slit, eos, FlowMode::consistent, coarse.nonIdealitySpacing,
                                     coarse.intervals);
  CHECK(sample(first) == sample(second));
#endif
}
