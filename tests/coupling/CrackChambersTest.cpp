// Cracks as chambers of the gas network: each crack that opens on the hole gets a chamber of its
// volume (aperture x length x thickness inside the effective zone) fed through a mouth conduit;
// cracks that merge keep their gas where it is and are linked; a crack leaving the zone vents.
// The crack network is written by hand (faces placed on mesh nodes), so each case is exact.
#include "blast/coupling/CrackChambers.h"

#include "blast/gas/IdealGas.h"
#include "blast/solid/MeshGenerator.h"
#include "blast/solid/SolidModel.h"

#include <catch2/catch.hpp>

#include <memory>

using namespace blast;
using namespace blast::coupling;

namespace {

solid::SolidModel holedBlock() {
  solid::SolidSettings s;
  s.analysis = solid::Analysis::PlaneStrain;
  s.thickness = 1.0;
  s.material = {2400.0, 2.0e10, 0.1};
  solid::BlockGeometry g;
  g.width = 0.4;
  g.height = 0.4;
  g.size = 0.04;
  g.refinementDistance = 0.1;
  g.holes.push_back({"hole", 0.2, 0.2, 0.05, 0.01});
  return {solid::MeshGenerator::block(g), s};
}

// The node nearest to (x, y): a face placed there has its middle at that node.
int nodeNear(const solid::SolidModel &model, double x, double y) {
  const auto p = model.positions();
  int best = 0;
  for (int n = 0; n < static_cast<int>(model.nodeCount()); ++n) {
    const double d = std::hypot(p[2 * n] - x, p[2 * n + 1] - y);
    const double b = std::hypot(p[2 * best] - x, p[2 * best + 1] - y);
    best = d < b ? n : best;
  }
  return best;
}

solid::CrackFace face(int edge, int node, double opening, double length) {
  solid::CrackFace f;
  f.edge = edge;
  f.sideA = {node, node};
  f.sideB = {node, node};
  f.opening = {opening, opening};
  f.length = length;
  return f;
}

// Cracks from face indices, ordered from the hole outwards.
solid::Crack crack(std::vector<int> ordered, int group) {
  solid::Crack c;
  c.faces = ordered;
  c.orderedFaces = std::move(ordered);
  c.boundaries = {group};
  return c;
}

} // namespace

TEST_CASE("crack chambers: volumes, merges and vents", "[coupling][cracks]") {
  const auto model = holedBlock();
  const int group = model.boundaryGroup("hole");
  gas::ChamberNetwork network(std::make_shared<gas::IdealGas>(1.4, 287.0), gas::FlowMode::consistent);
  gas::ChamberSpec hole;
  hole.name = "hole";
  hole.volume = 5e-4;
  hole.pressure = 1e7;
  const int chamber = network.addChamber(hole, gas::VolumeLaw::external);
  gas::ChamberSpec air;
  air.name = "atmosphere";
  air.reservoir = true;
  const int atmosphere = network.addChamber(air);
  // The zone: a circle of 0.1 m around the hole's centre.
  CrackChambers cracks(chamber, group, BoundaryPart{}, atmosphere, EffectiveZone::circle({0.2, 0.2}, 0.1),
                       0.0, 0.02, 1e-9, 1e-3);
  const int inside1 = nodeNear(model, 0.26, 0.2);
  const int inside2 = nodeNear(model, 0.28, 0.2);
  const int inside3 = nodeNear(model, 0.14, 0.2);
  const int outside = nodeNear(model, 0.38, 0.2);
  const double w = 1e-4;
  const double l = 0.01;
  const double floor = 1e-9; // added to every crack chamber's faces

  // Two cracks of two faces each: two chambers of 2 w l (thickness 1 m), two mouth conduits.
  solid::CrackNetwork two;
  two.faces = {face(10, inside1, w, l), face(11, inside2, w, l), face(20, inside3, w, l),
               face(21, inside3, w, l)};
  two.cracks = {crack({0, 1}, group), crack({2, 3}, group)};
  std::vector<int> loaded(two.faces.size(), -1);
  std::vector<double> share(32, 0.0);
  cracks.update(model, two, crackEndGaps(two), network, 0.0, {}, loaded, share);
  REQUIRE(cracks.chambers().size() == 2);
  CHECK(cracks.chambers()[0].volume == Approx(2 * w * l + floor).epsilon(1e-12));
  CHECK(cracks.chambers()[1].volume == Approx(2 * w * l + floor).epsilon(1e-12));
  CHECK(network.conduitCount() == 2);
  CHECK(loaded == std::vector<int>{cracks.chambers()[0].chamber, cracks.chambers()[0].chamber,
                                   cracks.chambers()[1].chamber, cracks.chambers()[1].chamber});
  CHECK(cracks.openCracks() == 2);
  CHECK(network.conduitCount() == 2); // two separate cracks: no link

  // They merge through a new face: each keeps its own faces (the second chamber's gas is not
  // squeezed into the floor volume), the new face goes to the crack it grew from, and a link joins
  // the two chambers.
  solid::CrackNetwork merged;
  // The new face runs from the first crack's tip (inside2) to the second's (inside3).
  auto bridge = face(30, inside2, w, l);
  bridge.sideA[1] = inside3;
  merged.faces = {face(10, inside1, w, l), face(11, inside2, w, l), bridge, face(21, inside3, w, l),
                  face(20, inside3, w, l)};
  merged.cracks = {crack({0, 1, 2, 3, 4}, group)};
  loaded.assign(merged.faces.size(), -1);
  cracks.update(model, merged, crackEndGaps(merged), network, 1e-6, {}, loaded, share);
  REQUIRE(cracks.chambers().size() == 2);
  CHECK(cracks.chambers()[0].volume == Approx(3 * w * l + floor).epsilon(1e-12));
  CHECK(cracks.chambers()[1].volume == Approx(2 * w * l + floor).epsilon(1e-12));
  // The new face was already open: its volume joins at once (a free expansion), not with the walls.
  CHECK(cracks.chambers()[0].joined == Approx(w * l).epsilon(1e-12));
  CHECK(cracks.chambers()[1].joined == Approx(0.0).margin(1e-18));
  REQUIRE(network.conduitCount() == 3);
  CHECK(network.conduitOpen(2));
  CHECK(network.conduit(2).from == cracks.chambers()[0].chamber);
  CHECK(network.conduit(2).to == cracks.chambers()[1].chamber);
  // Both mouths still feed their chambers.
  CHECK(network.conduitOpen(cracks.chambers()[0].conduit));
  CHECK(network.conduitOpen(cracks.chambers()[1].conduit));

  // Apart again: the link closes. The first crack now leaves the zone: its faces outside carry no
  // gas and do not count, and it vents to the atmosphere through the aperture where it leaves.
  solid::CrackNetwork vented;
  vented.faces = {face(10, inside1, w, l), face(11, inside2, w, l), face(12, outside, 2 * w, l),
                  face(20, inside3, w, l), face(21, inside3, w, l)};
  vented.cracks = {crack({0, 1, 2}, group), crack({3, 4}, group)};
  loaded.assign(vented.faces.size(), -1);
  cracks.update(model, vented, crackEndGaps(vented), network, 2e-6, {}, loaded, share);
  CHECK_FALSE(network.conduitOpen(2));
  // The bridge face is lost, but the chamber keeps its volume and the gas in it (it is not
  // squeezed into the rest); the face out of the zone never counted.
  CHECK(cracks.chambers()[0].volume == Approx(3 * w * l + floor).epsilon(1e-12));
  CHECK(cracks.chambers()[0].joined == Approx(0.0).margin(1e-18));
  CHECK(cracks.chambers()[0].retained == Approx(w * l).epsilon(1e-12));
  CHECK(loaded[2] == -1);
  REQUIRE(cracks.chambers()[0].vent >= 0);
  CHECK(network.conduitOpen(cracks.chambers()[0].vent));
  CHECK(network.conduit(cracks.chambers()[0].vent).to == atmosphere);
  CHECK(cracks.ventArea() == Approx(2 * w).epsilon(1e-12));
  CHECK(cracks.chambers()[1].vent < 0);

  // The second crack opens to twice its aperture. Its volume is not read again from the faces'
  // gap: it follows what its walls swept under the gas pressure (the coupling gives it from the
  // solid's load work), so that the gas does the work its walls take.
  solid::CrackNetwork opened = vented;
  opened.faces[3].opening = {2 * w, 2 * w};
  opened.faces[4].opening = {2 * w, 2 * w};
  loaded.assign(opened.faces.size(), -1);
  cracks.update(model, opened, crackEndGaps(opened), network, 3e-6, {}, loaded, share);
  CHECK(cracks.chambers()[1].joined == Approx(0.0).margin(1e-18));
  CHECK(cracks.chambers()[1].volume == Approx(2 * w * l + floor).epsilon(1e-12));
  std::vector<double> swept(32, 0.0); // by failed-edge id
  swept[20] = w * l;
  swept[21] = w * l;
  swept[12] = 1.0; // out of the zone: not the gas's
  cracks.moveWalls(swept);
  CHECK(cracks.chambers()[1].volume == Approx(4 * w * l + floor).epsilon(1e-12));
  CHECK(cracks.chambers()[0].volume == Approx(3 * w * l + floor).epsilon(1e-12));
  // Walls that close take the gas down to the floor volume. Faces pressed further take the gas
  // with them for that step (it receives the work their walls did on it) and then hold no gas: they
  // carry no pressure until an update finds their sides apart again.
  std::fill(swept.begin(), swept.end(), 0.0);
  swept[20] = -w * l;
  swept[21] = -w * l;
  cracks.moveWalls(swept);
  CHECK(cracks.chambers()[1].volume == Approx(2 * w * l + floor).epsilon(1e-12));
  CHECK(cracks.holdsGas(20));
  swept[20] = -(w * l + 0.25 * floor);
  swept[21] = -(w * l + 0.25 * floor);
  cracks.moveWalls(swept);
  CHECK(cracks.chambers()[1].volume == Approx(0.5 * floor).epsilon(1e-9));
  CHECK_FALSE(cracks.holdsGas(20));
  CHECK_FALSE(cracks.holdsGas(21));
  CHECK(cracks.holdsGas(10));
  CHECK_FALSE(cracks.holdsGas(12)); // out of the zone
  // The next update joins them anew with the gap between their sides (a free expansion).
  loaded.assign(opened.faces.size(), -1);
  cracks.update(model, opened, crackEndGaps(opened), network, 4e-6, {}, loaded, share);
  CHECK(cracks.chambers()[1].volume == Approx(4 * w * l + floor).epsilon(1e-12));
  CHECK(cracks.chambers()[1].joined == Approx(4 * w * l + 0.5 * floor).epsilon(1e-12));
  CHECK(cracks.holdsGas(20));
}

// A face across the zone's boundary counts by its share inside: its volume, its length and the
// pressure it carries; the vent takes the aperture where the face leaves the zone and opens over
// the ramp length of crack beyond it.
TEST_CASE("crack chambers: a face clipped at the effective zone", "[coupling][cracks][zone]") {
  const auto model = holedBlock();
  const int group = model.boundaryGroup("hole");
  const int atmosphere = 1;
  const int from = nodeNear(model, 0.26, 0.2);
  const int to = nodeNear(model, 0.38, 0.2);
  const auto p = model.positions();
  const std::array<double, 2> a{p[2 * from], p[2 * from + 1]};
  const std::array<double, 2> b{p[2 * to], p[2 * to + 1]};
  const auto zone = EffectiveZone::circle({0.2, 0.2}, 0.1);
  const double expected = zone.clip(a, b).share;
  REQUIRE(expected > 0.1);
  REQUIRE(expected < 0.9);
  const double w = 1e-4;
  solid::CrackFace f = face(5, from, w, std::hypot(b[0] - a[0], b[1] - a[1]));
  f.sideA = {from, to};
  f.sideB = {from, to};
  f.opening = {w, 3 * w}; // along the face: w(t) = w (1 + 2 t)
  solid::CrackNetwork one;
  one.faces = {f};
  one.cracks = {crack({0}, group)};
  const double outside = (1.0 - expected) * f.length;
  for (const double ramp : {0.0, 2.0 * outside}) {
    gas::ChamberNetwork network(std::make_shared<gas::IdealGas>(1.4, 287.0), gas::FlowMode::consistent);
    gas::ChamberSpec hole;
    hole.name = "hole";
    hole.volume = 5e-4;
    hole.pressure = 1e7;
    const int chamber = network.addChamber(hole, gas::VolumeLaw::external);
    gas::ChamberSpec air;
    air.name = "atmosphere";
    air.reservoir = true;
    REQUIRE(network.addChamber(air) == atmosphere);
    CrackChambers cracks(chamber, group, BoundaryPart{}, atmosphere, zone, ramp, 0.02, 1e-9, 1e-3);
    std::vector<int> loaded(1, -1);
    std::vector<double> share(1, 0.0);
    cracks.update(model, one, crackEndGaps(one), network, 0.0, {}, loaded, share);
    REQUIRE(cracks.chambers().size() == 1);
    const auto &c = cracks.chambers()[0];
    CHECK(loaded[0] == c.chamber);
    CHECK(share[0] == Approx(expected).epsilon(1e-14));
    CHECK(c.length == Approx(expected * f.length).epsilon(1e-14));
    CHECK(c.volume == Approx(2 * w * expected * f.length + 1e-9).epsilon(1e-12));
    // The full vent (no ramp) or half of it (a ramp of twice the crack beyond the zone): the
    // aperture where the face leaves the zone, w (1 + 2 t), over the whole thickness.
    const double t = zone.clip(a, b).crossings.front();
    const double full = w * (1.0 + 2.0 * t);
    CHECK(faceInZone(zone, f, model.positions(), crackEndGaps(one)[0]).edgeAperture ==
          Approx(full).epsilon(1e-12));
    CHECK(cracks.ventArea() == Approx((ramp > 0.0 ? 0.5 : 1.0) * full).epsilon(1e-12));
  }
}
