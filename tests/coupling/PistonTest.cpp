// A chamber closed by a piston of another body (a gun's bore and its bullet's base), meshed from a
// Gmsh geometry: the enclosure is the bore up to the piston's corner, exact for straight walls
// (pi R^2 x the base's height) with its rate from the piston's velocity, and the whole bore once
// the piston has left the muzzle.
#include "blast/core/Error.h"
#include "blast/coupling/ChamberEnclosure.h"
#include "blast/solid/MeshGenerator.h"
#include "blast/solid/SolidModel.h"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace blast;
using namespace blast::coupling;

namespace {

constexpr double kBore = 0.05;      // m, bore radius
constexpr double kBullet = 0.049;   // m, the bullet's radius: a clearance, so that its nodes are its own
constexpr double kBase = 0.04;      // m, breech to the bullet's base
constexpr double kMuzzle = 0.25;    // m, breech to the muzzle
constexpr double kBulletEnd = 0.30; // m, breech to the bullet's front

solid::Mesh gunAndBullet() {
  const auto path =
      std::filesystem::temp_directory_path() / ("blast-piston-" + std::to_string(getpid()) + ".geo");
  {
    std::ofstream geo(path);
    geo << "h = 0.01;\n"
        << "Point(1) = {0, -0.03, 0, h}; Point(2) = {0.08, -0.03, 0, h}; Point(3) = {0.08, " << kMuzzle
        << ", 0, h};\n"
        << "Point(4) = {" << kBore << ", " << kMuzzle << ", 0, h}; Point(5) = {" << kBore
        << ", 0, 0, h}; Point(6) = {0, 0, 0, h};\n"
        << "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6}; "
           "Line(6) = {6, 1};\n"
        << "Curve Loop(1) = {1, 2, 3, 4, 5, 6}; Plane Surface(1) = {1};\n"
        << "Point(11) = {0, " << kBase << ", 0, h}; Point(12) = {" << kBullet << ", " << kBase << ", 0, h};\n"
        << "Point(13) = {" << kBullet << ", " << kBulletEnd << ", 0, h}; Point(14) = {0, " << kBulletEnd
        << ", 0, h};\n"
        << "Line(11) = {11, 12}; Line(12) = {12, 13}; Line(13) = {13, 14}; Line(14) = {14, 11};\n"
        << "Curve Loop(2) = {11, 12, 13, 14}; Plane Surface(2) = {2};\n"
        << "Physical Curve(\"bore\") = {4, 5}; Physical Curve(\"base\") = {11}; Physical Curve(\"side\") = "
           "{12};\n"
        << "Physical Surface(\"gun\") = {1}; Physical Surface(\"bullet\") = {2};\n";
  }
  solid::Mesh mesh = solid::MeshGenerator::importFile(path.string());
  std::filesystem::remove(path);
  return mesh;
}

solid::SolidSettings steel() {
  solid::SolidSettings s;
  s.analysis = solid::Analysis::Axisymmetric;
  s.material = {7850.0, 2.0e11, 0.3};
  return s;
}

// Moves the bullet (every node inside its radius and above the breech) by dy at velocity vy.
void moveBullet(solid::SolidModel &model, double dy, double vy) {
  const auto inBullet = [](double x, double y) { return x <= kBullet + 1e-9 && y >= kBase - 1e-9; };
  model.setDisplacement([&](double x, double y) {
    return std::array<double, 2>{0.0, inBullet(x, y) ? dy : 0.0};
  });
  const auto reference = model.referencePositions();
  for (std::size_t i = 0; i < model.nodeCount(); ++i) {
    model.setNodeVelocity(i, 0.0, inBullet(reference[2 * i], reference[2 * i + 1]) ? vy : 0.0);
  }
}

} // namespace

TEST_CASE("piston: the bore up to the bullet's base, then the whole bore", "[coupling][enclosure][piston]") {
  solid::SolidModel model(gunAndBullet(), steel());
  const ChamberEnclosure gun(model, "bore", {}, "base");
  const double area = M_PI * kBore * kBore;
  // Straight faces: the revolved volume is exact up to round-off (sums of a few dozen terms).
  REQUIRE(gun.measure(model).volume == Approx(area * kBase).epsilon(1e-12));
  REQUIRE(gun.pistonCorner(model) == Approx(kBase).epsilon(1e-14));
  REQUIRE(gun.openEnd(model) == Approx(kMuzzle).epsilon(1e-14));

  // Half-way: the cut point lies inside a face of the bore and moves with the corner.
  const double dy = 0.5 * (kMuzzle - kBase) + 0.0037, vy = 40.0;
  moveBullet(model, dy, vy);
  const Enclosure half = gun.measure(model);
  REQUIRE(half.volume == Approx(area * (kBase + dy)).epsilon(1e-12));
  REQUIRE(half.rate == Approx(area * vy).epsilon(1e-12));

  // Past the muzzle: the bore closed across its open end.
  moveBullet(model, kMuzzle - kBase + 0.01, vy);
  const Enclosure out = gun.measure(model);
  REQUIRE(out.volume == Approx(area * kMuzzle).epsilon(1e-12));
  REQUIRE(out.rate == Approx(0.0).margin(1e-12));
}

TEST_CASE("piston: a piston that is not a chain from the axis is refused", "[coupling][enclosure][piston]") {
  solid::SolidModel model(gunAndBullet(), steel());
  REQUIRE_THROWS_AS(ChamberEnclosure(model, "bore", {}, "side"), Error);
  REQUIRE_THROWS_AS(ChamberEnclosure(model, "bore", BoundaryPart{1, 0.0, 0.1}, "base"), Error);
}
