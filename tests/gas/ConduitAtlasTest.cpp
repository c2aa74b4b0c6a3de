// Crack characteristics interpolated from the shared dimensionless tables of ConduitAtlas against
// the direct conduit solve, and the atlas's node reuse.
#include "blast/gas/ConduitAtlas.h"

#include "blast/gas/ChamberNetwork.h"
#include "blast/gas/ConduitSolver.h"
#include "blast/gas/IdealGas.h"
#include "blast/gas/NetworkIntegrator.h"
#include "blast/gas/ViscousConduit.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

using blast::gas::ConduitAtlas;
using blast::gas::ConduitGeometry;
using blast::gas::FlowMode;

TEST_CASE("conduit atlas: interpolated crack characteristics match the direct solve",
          "[gas][conduit][atlas]") {
  const double gamma = 1.25;
  const ConduitAtlas atlas(gamma, FlowMode::consistent);
  double worst = 0.0;
  for (const double fld : {0.037, 0.33, 4.7, 210.0}) {
    for (const double ratio : {0.42, 0.93, 1.7}) {
      // A crack of aperture 1e-4 m (D = 2e-4 m), f = 0.03: L from fL/D.
      const double diameter = 2e-4;
      const ConduitGeometry crack{1e-6, 1e-6 * ratio, fld * diameter / 0.03, diameter, 0.03};
      REQUIRE(atlas.serves(crack));
      const auto table = atlas.characteristic(crack);
      const double choked = blast::gas::conduitChoking(crack, gamma, FlowMode::consistent).massFlux;
      double previous = std::numeric_limits<double>::infinity();
      for (int n = 0; n <= 400; ++n) {
        const double r = n / 400.0 - 1e-9 * (n % 3);
        const double fast = table->evaluate(r).massFlux;
        INFO("fL/D " << fld << " A2/A1 " << ratio << " r " << r);
        CHECK(fast <= previous);
        previous = fast;
        if (r < 1.0) {
          const double exact = blast::gas::solveConduit(crack, gamma, r, FlowMode::consistent).massFlux;
          worst = std::max(worst, std::abs(fast - exact) / choked);
        }
      }
    }
  }
  INFO("worst flux error / choked flux " << worst);
  // Bilinear in ln Phi at equal table positions on a 0.025 grid: O(h^2); measured 1.6e-4 at
  // h = 0.05 and 2.8e-5 at h = 0.02 of the choked flux (largest at the choked flux itself).
  CHECK(worst < 1e-4);
}

TEST_CASE("conduit atlas: nearby cracks share the node tables", "[gas][conduit][atlas]") {
  const ConduitAtlas atlas(1.3, FlowMode::consistent);
  const ConduitGeometry crack{2e-6, 1e-6, 0.1, 2e-5, 0.02};
  (void)atlas.characteristic(crack);
  CHECK(atlas.nodeCount() == 4);
  // The same crack opening by 1 % per step stays in its grid cell for a few steps.
  ConduitGeometry wider = crack;
  wider.hydraulicDiameter *= 1.01;
  wider.inletArea *= 1.01;
  wider.outletArea *= 1.01;
  (void)atlas.characteristic(wider);
  CHECK(atlas.nodeCount() <= 6);
  CHECK_FALSE(atlas.serves({1e-6, 1e-6, 0.1, 2e-5, 0.02})); // constant area: Fanno, exact and fast
  CHECK_FALSE(atlas.serves({2e-6, 1e-6, 0.1, 2e-5, 0.0}));  // no friction
}

TEST_CASE("conduit atlas: a network with shared crack tables follows the one with exact tables",
          "[gas][network][atlas]") {
  // A vessel venting through a tapering crack whose aperture is updated every step, as a coupled
  // run does; with and without the shared tables.
  const auto run = [](bool shared) {
    blast::gas::ChamberNetwork net(std::make_shared<blast::gas::IdealGas>(1.25, 300.0), FlowMode::consistent);
    if (shared) {
      net.shareCrackCharacteristics();
    }
    blast::gas::ChamberSpec vessel;
    vessel.name = "hole";
    vessel.volume = 1e-5;
    vessel.pressure = 5e6;
    net.addChamber(vessel);
    blast::gas::ChamberSpec outside;
    outside.name = "outside";
    outside.reservoir = true;
    net.addChamber(outside);
    const auto crack = [](double aperture) {
      return ConduitGeometry{aperture * 0.01, 0.6 * aperture * 0.01, 0.05, 2.0 * aperture, 0.03};
    };
    blast::gas::ConduitSpec spec;
    spec.name = "crack";
    spec.from = 0;
    spec.to = 1;
    spec.geometry = crack(1e-4);
    net.addConduit(spec);
    blast::gas::IntegratorOptions options;
    options.relativeTolerance = 1e-9;
    options.absoluteTolerance = 1e-12;
    blast::gas::NetworkIntegrator integrator(net, options);
    double aperture = 1e-4;
    for (int step = 1; step <= 20; ++step) {
      aperture *= 1.02;
      net.setConduitGeometry(0, crack(aperture));
      integrator.advanceTo(1e-3 * step);
    }
    const auto y = integrator.state();
    return net.chamberState(0, 2e-2, y).pressure;
  };
  const double exact = run(false);
  const double shared = run(true);
  // The vessel's pressure after 20 updates and a ~20 % blowdown: the shared tables' flux error
  // (<= 1e-4 of the choked flux, ~2e-5 here) moves it by 3e-6 relative (measured); 1e-5 bounds it.
  CHECK(shared == Approx(exact).epsilon(1e-5));
  CHECK(exact < 0.9 * 5e6); // it did vent
}

TEST_CASE("conduit atlas: a tapered crack with Reynolds friction solved on the shared tables",
          "[gas][conduit][atlas][friction]") {
  const double gamma = 1.3;
  const ConduitAtlas atlas(gamma, FlowMode::consistent);
  const ConduitGeometry crack{1e-6, 0.5e-6, 0.02, 2e-4, 0.0}; // slit w = 0.1 mm tapering to half
  const blast::gas::FrictionLaw law{blast::gas::FrictionModel::reynolds, 1e-6,
                                    blast::gas::slitLaminarConstant};
  for (const double scale : {1e2, 1e4, 1e6}) {
    for (const double r : {0.05, 0.5, 0.9, 0.999, 1.0 - 1e-8}) {
      const auto exact = blast::gas::solveViscousConduit(crack, gamma, r, FlowMode::consistent, law, scale);
      const auto fast =
          blast::gas::solveViscousConduit(crack, gamma, r, FlowMode::consistent, law, scale, &atlas);
      INFO("Re0 " << scale << " r " << r << " Re " << exact.reynolds);
      // The atlas's flux error (<= 1e-4 of the choked flux, O(h^2) relative in Phi) passes to the
      // root in ln Phi damped by 1/(1 - E eta) <= 1: measured <= 2.1e-5 relative; 2e-4 bounds it.
      CHECK(fast.flow.massFlux == Approx(exact.flow.massFlux).epsilon(2e-4));
      CHECK(fast.reynolds == Approx(exact.reynolds).epsilon(2e-4));
    }
  }
}
