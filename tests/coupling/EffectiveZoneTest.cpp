#include "blast/coupling/EffectiveZone.h"

#include "blast/core/Error.h"

#include <catch2/catch.hpp>

using namespace blast::coupling;

TEST_CASE("effective zone: circle, rectangle and polygon", "[coupling][zone]") {
  const auto circle = EffectiveZone::circle({1.0, 1.0}, 0.5);
  REQUIRE(circle.contains(1.0, 1.49));
  REQUIRE_FALSE(circle.contains(1.36, 1.36)); // distance 0.509
  const auto rectangle = EffectiveZone::rectangle({0.0, 0.0}, {2.0, 1.0});
  REQUIRE(rectangle.contains(1.9, 0.1));
  REQUIRE_FALSE(rectangle.contains(1.0, 1.1));
  // An L-shaped (non-convex) polygon, clockwise.
  const auto polygon = EffectiveZone::polygon({{0, 0}, {0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 0}});
  REQUIRE(polygon.contains(0.5, 1.5));
  REQUIRE(polygon.contains(1.5, 0.5));
  REQUIRE_FALSE(polygon.contains(1.5, 1.5));
  REQUIRE(EffectiveZone::everywhere().contains(1e9, -1e9));
  REQUIRE_THROWS_AS(EffectiveZone::circle({0, 0}, 0.0), blast::Error);
  REQUIRE_THROWS_AS(EffectiveZone::polygon({{0, 0}, {1, 1}}), blast::Error);
}
