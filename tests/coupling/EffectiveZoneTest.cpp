#include "blast/coupling/EffectiveZone.h"

#include "blast/core/Error.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <random>
#include <vector>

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

TEST_CASE("effective zone: a polygon must be simple", "[coupling][zone]") {
  const auto refused = [](std::vector<std::array<double, 2>> vertices, const std::string &words) {
    INFO(words);
    REQUIRE_THROWS_WITH(EffectiveZone::polygon(std::move(vertices)), Catch::Contains(words));
  };
  refused({{0.7, 0.2}, {1.3, 0.2}, {0.7, 1.8}, {1.3, 1.8}}, "not simple (its edges 2"); // a bow-tie
  refused({{0, 0}, {1, 0}, {1, 0}, {0, 1}}, "coincide at (1, 0)");
  refused({{0, 0}, {1, 0}, {2, 0}}, "fold back");                  // no area: edge 3 runs back along edge 1
  refused({{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}}, "not simple"); // a vertex on another edge
  // Concave and clockwise or counter-clockwise, with a vertex on the straight line of two edges.
  CHECK_NOTHROW(EffectiveZone::polygon({{0, 0}, {2, 0}, {2, 2}, {1, 1}, {0, 2}}));
  CHECK_NOTHROW(EffectiveZone::polygon({{0, 2}, {1, 1}, {2, 2}, {2, 0}, {0, 0}}));
  CHECK_NOTHROW(EffectiveZone::polygon({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}}));
}

// The share of a segment inside the zone is exact (the crossings with the boundary, each piece
// between them tested at its middle) and moves continuously with the zone's size.
TEST_CASE("effective zone: the share of a segment inside it", "[coupling][zone]") {
  const auto circle = EffectiveZone::circle({0.0, 0.0}, 1.0);
  auto clip = circle.clip({0.0, 0.0}, {2.0, 0.0});
  CHECK(clip.share == Approx(0.5).epsilon(1e-14));
  REQUIRE(clip.crossings.size() == 1);
  CHECK(clip.crossings[0] == Approx(0.5).epsilon(1e-14));
  // A chord at height 0.6: 1.6 m of 4 m.
  clip = circle.clip({-2.0, 0.6}, {2.0, 0.6});
  CHECK(clip.share == Approx(0.4).epsilon(1e-14));
  REQUIRE(clip.crossings.size() == 2);
  CHECK(clip.crossings[0] == Approx(0.3).epsilon(1e-14));
  CHECK(clip.crossings[1] == Approx(0.7).epsilon(1e-14));
  CHECK(circle.clip({3.0, 0.0}, {4.0, 0.0}).share == 0.0);
  CHECK(circle.clip({0.1, 0.0}, {0.2, 0.3}).share == 1.0);
  // Continuous in the radius: a unit segment from the centre has the share R.
  for (const double radius : {0.3, 0.41, 0.5, 0.6999}) {
    CHECK(EffectiveZone::circle({0.0, 0.0}, radius).clip({0.0, 0.0}, {1.0, 0.0}).share ==
          Approx(radius).epsilon(1e-13));
  }

  const auto rectangle = EffectiveZone::rectangle({0.0, 0.0}, {2.0, 1.0});
  CHECK(rectangle.clip({1.0, 0.5}, {3.0, 0.5}).share == Approx(0.5).epsilon(1e-14));
  // A diagonal through a corner region: x, y = -1 + 4 t, inside for t in [0.25, 0.5].
  CHECK(rectangle.clip({-1.0, -1.0}, {3.0, 3.0}).share == Approx(0.25).epsilon(1e-14));

  // A U-shaped (non-convex) polygon: a line across both prongs is inside over 2 m of 5 m.
  const auto u = EffectiveZone::polygon({{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  clip = u.clip({-1.0, 1.5}, {4.0, 1.5});
  CHECK(clip.share == Approx(0.4).epsilon(1e-14));
  CHECK(clip.crossings.size() == 4);
  // Through the inner corner (1, 1) only: inside on both sides, the corner counted once.
  const auto l = EffectiveZone::polygon({{0, 0}, {0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 0}});
  CHECK(l.clip({1.5, 0.5}, {0.5, 1.5}).share == Approx(1.0).epsilon(1e-14));
  CHECK(l.clip({0.2, 1.8}, {1.8, 1.8}).share == Approx(0.5).epsilon(1e-14));
  CHECK(EffectiveZone::everywhere().clip({0.0, 0.0}, {1e9, 0.0}).share == 1.0);
}

TEST_CASE("effective zone: random segments near and far, against a sampled share", "[coupling][zone]") {
  // Most faces of a shattered block lie far from the zone (clip skips them by the shape's box) or
  // inside it: every segment's share must match the fraction of 20 000 samples along it inside the
  // zone (to 2e-4, the sampling's resolution with margin), and one clear of the shape's box has no
  // crossing.
  std::mt19937_64 random(99);
  std::uniform_real_distribution<double> coordinate(-1.0, 4.0);
  const std::vector<EffectiveZone> zones{
      EffectiveZone::circle({1.0, 1.0}, 0.7), EffectiveZone::rectangle({0.5, 0.2}, {2.0, 1.5}),
      EffectiveZone::polygon({{0, 0}, {0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 0}})};
  // Each shape's box (xmin, ymin, xmax, ymax).
  const std::vector<std::array<double, 4>> boxes{
      {0.3, 0.3, 1.7, 1.7}, {0.5, 0.2, 2.0, 1.5}, {0.0, 0.0, 2.0, 2.0}};
  int far = 0, across = 0;
  for (std::size_t z = 0; z < zones.size(); ++z) {
    const auto &zone = zones[z];
    const auto &box = boxes[z];
    for (int k = 0; k < 600; ++k) {
      const std::array<double, 2> a{coordinate(random), coordinate(random)};
      const std::array<double, 2> b{a[0] + 0.3 * (coordinate(random) - 1.5),
                                    a[1] + 0.3 * (coordinate(random) - 1.5)};
      constexpr int samples = 20000;
      int inside = 0;
      for (int i = 0; i < samples; ++i) {
        const double t = (i + 0.5) / samples;
        inside += zone.contains(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])) ? 1 : 0;
      }
      const auto clipped = zone.clip(a, b);
      INFO("segment (" << a[0] << ", " << a[1] << ") - (" << b[0] << ", " << b[1] << ")");
      CHECK(clipped.share == Approx(static_cast<double>(inside) / samples).margin(2e-4));
      if (std::max(a[0], b[0]) < box[0] || std::max(a[1], b[1]) < box[1] || std::min(a[0], b[0]) > box[2] ||
          std::min(a[1], b[1]) > box[3]) {
        CHECK(clipped.share == 0.0); // clear of the shape's box: exactly outside
        CHECK(clipped.crossings.empty());
        ++far;
      }
      across += clipped.crossings.empty() ? 0 : 1;
    }
  }
  CHECK(far > 500);    // not vacuous: many segments lie away from the shapes
  CHECK(across > 100); // and many cross their boundaries
}

TEST_CASE("effective zone: a crack face across its boundary, and the vent's opening", "[coupling][zone]") {
  // A face along y = 0.001 from x = 0 to 1 (sides at y = 0 and 0.002) whose ends open 1 mm and 3 mm.
  const std::vector<double> positions{0.0, 0.0, 1.0, 0.0, 0.0, 0.002, 1.0, 0.002};
  blast::solid::CrackFace face;
  face.sideA = {0, 1};
  face.sideB = {2, 3};
  face.opening = {1e-3, 3e-3};
  face.length = 1.0;
  const std::array<double, 2> gaps{1e-3, 3e-3};
  // The zone holds the first end: the face leaves it at x = 0.25, where the aperture is 1.5 mm.
  auto in = faceInZone(EffectiveZone::circle({0.0, 0.001}, 0.25), face, positions, gaps);
  CHECK(in.share == Approx(0.25).epsilon(1e-12));
  REQUIRE(in.crosses);
  CHECK(in.edgeAperture == Approx(1.5e-3).epsilon(1e-12));
  CHECK(in.edgeX == Approx(0.25).epsilon(1e-12));
  CHECK(in.middleX == Approx(0.5).epsilon(1e-14));
  // The zone holds the second end: the face leaves it at x = 0.75 (2.5 mm).
  in = faceInZone(EffectiveZone::circle({1.0, 0.001}, 0.25), face, positions, gaps);
  CHECK(in.share == Approx(0.25).epsilon(1e-12));
  CHECK(in.edgeAperture == Approx(2.5e-3).epsilon(1e-12));
  CHECK(in.edgeX == Approx(0.75).epsilon(1e-12));
  in = faceInZone(EffectiveZone::everywhere(), face, positions, gaps);
  CHECK(in.share == 1.0);
  CHECK_FALSE(in.crosses);

  // Two faces meeting at a kink share the opening at their common node pair (the mean of their
  // normal openings there); a pressed end counts 0.
  blast::solid::CrackNetwork kinked;
  kinked.faces.resize(2);
  kinked.faces[0].sideA = {0, 1};
  kinked.faces[0].sideB = {5, 4};
  kinked.faces[0].opening = {1e-3, 2e-3};
  kinked.faces[1].sideA = {4, 7}; // the other side first: the pair is (1, 4) still
  kinked.faces[1].sideB = {1, 6};
  kinked.faces[1].opening = {3e-3, -1e-6};
  const auto shared = crackEndGaps(kinked);
  CHECK(shared[0][0] == Approx(1e-3).epsilon(1e-14));
  CHECK(shared[0][1] == Approx(2.5e-3).epsilon(1e-14));
  CHECK(shared[1][0] == Approx(2.5e-3).epsilon(1e-14));
  CHECK(shared[1][1] == 0.0);

  CHECK(ventOpening(0.0, 0.01) == 0.0);
  CHECK(ventOpening(0.005, 0.01) == Approx(0.5).epsilon(1e-14));
  CHECK(ventOpening(0.02, 0.01) == 1.0);
  CHECK(ventOpening(1e-9, 0.0) == 1.0); // no ramp: open at once
}
