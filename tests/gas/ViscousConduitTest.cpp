// Reynolds-number friction and gas viscosity in conduits: the laws against their sources, the
// conduit flux against isothermal compressible Poiseuille flow in a slit, and a long crack going
// from laminar to choked flow as its upstream pressure rises.
#include "blast/gas/ViscousConduit.h"

#include "blast/gas/FrictionFactor.h"
#include "blast/gas/GasViscosity.h"

#include <boost/math/tools/roots.hpp>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

using blast::gas::ConduitGeometry;
using blast::gas::darcyFrictionFactor;
using blast::gas::FlowMode;
using blast::gas::FrictionLaw;
using blast::gas::FrictionModel;
using blast::gas::GasViscosity;
using blast::gas::solveViscousConduit;

namespace {

constexpr double gasConstant = 287.0; // J/(kg K), air
constexpr double airGamma = 1.4;
constexpr double temperature = 300.0; // K
constexpr double viscosity = 1.8e-5;  // Pa s

// Colebrook: 1/sqrt(f) = -2 log10(eps/D/3.7 + 2.51/(Re sqrt(f))), solved for f.
double colebrook(double reynolds, double relativeRoughness) {
  const auto residual = [&](double inverseRoot) {
    return inverseRoot + 2.0 * std::log10(relativeRoughness / 3.7 + 2.51 * inverseRoot / reynolds);
  };
  std::uintmax_t iterations = 200;
  const auto [a, b] = boost::math::tools::toms748_solve(
      residual, 1.0, 100.0, boost::math::tools::eps_tolerance<double>(50), iterations);
  const double inverseRoot = 0.5 * (a + b);
  return 1.0 / (inverseRoot * inverseRoot);
}

// A slit of aperture w and width W between plates: A = w W, D = 2 w.
ConduitGeometry slit(double aperture, double width, double length) {
  return {aperture * width, aperture * width, length, 2.0 * aperture, 0.0};
}

struct CrackFlow {
  double massFlow; // kg/s
  blast::gas::ViscousConduitSolution solution;
};

CrackFlow crackFlow(const ConduitGeometry &geometry, double upstream, double downstream,
                    const FrictionLaw &law) {
  const double density = upstream / (gasConstant * temperature);
  const double densitySound = density * std::sqrt(airGamma * gasConstant * temperature);
  const double scale = blast::gas::reynoldsScale(geometry, FlowMode::consistent, densitySound, viscosity);
  const auto solution =
      solveViscousConduit(geometry, airGamma, downstream / upstream, FlowMode::consistent, law, scale);
  return {solution.flow.massFlux * geometry.inletArea * densitySound, solution};
}

const FrictionLaw slitLaw{FrictionModel::reynolds, 0.0, blast::gas::slitLaminarConstant};

} // namespace

TEST_CASE("friction factor: laminar, Haaland against Colebrook, a smooth transition", "[gas][friction]") {
  // Laminar: exactly C/Re.
  CHECK(darcyFrictionFactor(1000.0, 0.0, 64.0).darcy == Approx(0.064).epsilon(1e-15));
  CHECK(darcyFrictionFactor(1000.0, 0.01, 96.0).darcy == Approx(0.096).epsilon(1e-15));
  CHECK(darcyFrictionFactor(1000.0, 0.0, 96.0).logSlope == -1.0);
  // Haaland stays within 2 % of Colebrook over the turbulent range (Haaland 1983; measured <= 1.5 %).
  for (const double reynolds : {4e3, 1e4, 1e5, 1e6, 1e8}) {
    for (const double roughness : {0.0, 1e-4, 1e-3, 1e-2, 0.05}) {
      INFO("Re " << reynolds << " eps/D " << roughness);
      CHECK(darcyFrictionFactor(reynolds, roughness, 64.0).darcy ==
            Approx(colebrook(reynolds, roughness)).epsilon(0.02));
    }
  }
  // f and d ln f / d ln Re continuous at both ends of the blend, and the slope its derivative.
  for (const double roughness : {0.0, 1e-2}) {
    for (const double edge : {blast::gas::laminarReynoldsLimit, blast::gas::turbulentReynoldsLimit}) {
      const auto below = darcyFrictionFactor(edge * (1.0 - 1e-9), roughness, 96.0);
      const auto above = darcyFrictionFactor(edge * (1.0 + 1e-9), roughness, 96.0);
      // A jump would show at O(1); the blend's own change over 2e-9 relative is ~1e-8.
      CHECK(below.darcy == Approx(above.darcy).epsilon(1e-7));
      CHECK(below.logSlope == Approx(above.logSlope).epsilon(1e-6).margin(1e-6));
    }
    for (const double reynolds : {1000.0, 2500.0, 3000.0, 3900.0, 5e4}) {
      const double h = 1e-6;
      const double numeric = (std::log(darcyFrictionFactor(reynolds * std::exp(h), roughness, 96.0).darcy) -
                              std::log(darcyFrictionFactor(reynolds * std::exp(-h), roughness, 96.0).darcy)) /
                             (2.0 * h);
      // Central difference: O(h^2) ~ 1e-12 plus round-off 1e-16/1e-6.
      CHECK(darcyFrictionFactor(reynolds, roughness, 96.0).logSlope ==
            Approx(numeric).epsilon(1e-7).margin(1e-9));
    }
  }
}

TEST_CASE("gas viscosity: constant and Sutherland's law", "[gas][friction]") {
  GasViscosity constant;
  constant.reference = 2e-5;
  CHECK(constant.at(1000.0) == 2e-5);
  GasViscosity air{blast::gas::ViscosityModel::sutherland, 1.716e-5, 273.0, 111.0};
  CHECK(air.at(273.0) == Approx(1.716e-5).epsilon(1e-15));
  // White, Viscous Fluid Flow, Table A-1: air at 300 K 1.846e-5, at 1000 K 4.152e-5 Pa s; the law
  // itself is within 2 % there.
  CHECK(air.at(300.0) == Approx(1.846e-5).epsilon(0.01));
  CHECK(air.at(1000.0) == Approx(4.152e-5).epsilon(0.02));
}

TEST_CASE("viscous conduit: Poiseuille slit flow at low pressure difference", "[gas][friction]") {
  // Isothermal compressible laminar flow between parallel plates (no slip):
  //   mdot = w^3 W (P1^2 - P2^2) / (24 mu R T L)
  // (from dp/dx = -12 mu mdot / (rho w^3 W) with rho = P/(RT); e.g. Arkilic, Schmidt & Breuer,
  // J. Microelectromech. Syst. 6, 1997, Eq. 7 without slip). The conduit model is adiabatic with
  // an isentropic entrance; at these Mach numbers (~1e-4) T stays within 1e-8 of T0 and the
  // entrance's dynamic pressure is ~1e-8 of the pressure difference.
  const double aperture = 1e-5;
  const double width = 0.01;
  const double length = 0.1;
  const ConduitGeometry crack = slit(aperture, width, length);
  for (const double upstream : {1.001e5, 1.01e5, 1.1e5, 1.5e5}) {
    const double downstream = 1e5;
    const CrackFlow flow = crackFlow(crack, upstream, downstream, slitLaw);
    const double closedForm = std::pow(aperture, 3) * width *
                              (upstream * upstream - downstream * downstream) /
                              (24.0 * viscosity * gasConstant * temperature * length);
    INFO("P1 " << upstream << " Re " << flow.solution.reynolds);
    CHECK(flow.solution.reynolds < blast::gas::laminarReynoldsLimit);
    CHECK_FALSE(flow.solution.flow.choked);
    // Limited by the O(M^2) adiabatic-vs-isothermal and entrance terms, which grow with the pressure
    // difference: within 1e-7 at the small differences, not at P1 = 1.5 P2; 1e-5 holds for all.
    CHECK(flow.massFlow == Approx(closedForm).epsilon(1e-5));
  }
}

TEST_CASE("viscous conduit: the flux slopes match finite differences", "[gas][friction]") {
  const ConduitGeometry crack{2e-6, 1e-6, 0.02, 2e-4, 0.0};
  const FrictionLaw law{FrictionModel::reynolds, 1e-6, blast::gas::slitLaminarConstant};
  for (const double scale : {1e3, 1e5, 1e7}) {
    for (const double r : {0.2, 0.6, 0.95, 0.9999}) {
      const auto at = solveViscousConduit(crack, airGamma, r, FlowMode::consistent, law, scale);
      const double h = 1e-6 * (1.0 - r);
      const double up =
          solveViscousConduit(crack, airGamma, r + h, FlowMode::consistent, law, scale).flow.massFlux;
      const double down =
          solveViscousConduit(crack, airGamma, r - h, FlowMode::consistent, law, scale).flow.massFlux;
      const double k = 1e-6;
      const double scaled =
          solveViscousConduit(crack, airGamma, r, FlowMode::consistent, law, scale * std::exp(k))
              .flow.massFlux;
      const double unscaled =
          solveViscousConduit(crack, airGamma, r, FlowMode::consistent, law, scale * std::exp(-k))
              .flow.massFlux;
      INFO("Re0 " << scale << " r " << r << " Re " << at.reynolds << " choked " << at.flow.choked);
      // Central differences: truncation ~1e-12, round-off ~1e-13/1e-6 of the flux; the friction
      // derivative inside is a one-sided difference of 1e-6 relative: 1e-5 leaves 10x.
      if (!at.flow.choked) {
        CHECK(at.flow.massFluxSlope == Approx((up - down) / (2.0 * h)).epsilon(1e-5));
      }
      CHECK(at.scaleLogSlope == Approx(std::log(scaled / unscaled) / (2.0 * k)).epsilon(1e-5).margin(1e-7));
    }
  }
}

TEST_CASE("viscous conduit: a long crack goes from laminar to choked as the pressure rises",
          "[gas][friction]") {
  const double aperture = 2e-5;
  const ConduitGeometry crack = slit(aperture, 0.01, 0.1);
  const double downstream = 1e5;
  double previous = 0.0;
  bool sawLaminar = false;
  bool sawChoked = false;
  bool chokedBefore = false;
  for (double upstream = 1.0001e5; upstream < 1e9; upstream *= 1.5) {
    const CrackFlow flow = crackFlow(crack, upstream, downstream, slitLaw);
    INFO("P1 " << upstream << " Re " << flow.solution.reynolds << " choked " << flow.solution.flow.choked);
    CHECK(flow.massFlow > previous);
    previous = flow.massFlow;
    const bool laminar = flow.solution.reynolds < blast::gas::laminarReynoldsLimit;
    if (!flow.solution.flow.choked) {
      // Once choked, a higher upstream pressure keeps it choked.
      CHECK_FALSE(chokedBefore);
    }
    if (laminar && !flow.solution.flow.choked) {
      sawLaminar = true;
      // Below choking, laminar: within the Poiseuille flux to the compressibility of the flow.
      const double closedForm = std::pow(aperture, 3) * 0.01 *
                                (upstream * upstream - downstream * downstream) /
                                (24.0 * viscosity * gasConstant * temperature * 0.1);
      CHECK(flow.massFlow <= closedForm * (1.0 + 1e-6));
    }
    if (flow.solution.flow.choked) {
      sawChoked = true;
      chokedBefore = true;
      CHECK(flow.solution.flow.machOut == Approx(1.0));
    }
  }
  CHECK(sawLaminar);
  CHECK(sawChoked);
}
