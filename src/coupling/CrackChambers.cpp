#include "blast/coupling/CrackChambers.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace blast::coupling {
namespace {
constexpr double kSmallestFloorShare = 0.1;
} // namespace

CrackChambers::CrackChambers(int chamber, int chamberGroup, BoundaryPart part, int atmosphere,
                             EffectiveZone zone, double ventRamp, double friction, double floorVolume,
                             double updateTolerance)
    : chamber_(chamber), group_(chamberGroup), part_(part), atmosphere_(atmosphere), zone_(std::move(zone)),
      ventRamp_(ventRamp), friction_(friction), floorVolume_(floorVolume), tolerance_(updateTolerance) {}

double CrackChambers::totalVolume() const {
  double v = 0.0;
  for (const auto &c : chambers_) {
    v += c.volume;
  }
  return v;
}

double CrackChambers::reachedLength() const {
  double l = 0.0;
  for (const auto &c : chambers_) {
    l += c.length;
  }
  return l;
}

int CrackChambers::openCracks() const {
  return static_cast<int>(
      std::count_if(chambers_.begin(), chambers_.end(), [](const auto &c) { return c.open; }));
}

double CrackChambers::ventArea() const {
  double a = 0.0;
  for (const auto &c : chambers_) {
    a += c.ventOpen ? c.ventGeometry.inletArea : 0.0;
  }
  return a;
}

gas::ConduitSpec crackConduit(std::string name, int from, int to, const gas::ConduitGeometry &geometry) {
  gas::ConduitSpec conduit;
  conduit.name = std::move(name);
  conduit.from = from;
  conduit.to = to;
  conduit.geometry = geometry;
  conduit.resolution = gas::CharacteristicResolution::coarse();
  conduit.linearFlowDeficit = gas::kCrackLinearFlowDeficit;
  return conduit;
}

void CrackChambers::setGeometry(gas::ChamberNetwork &network, int conduit,
                                const gas::ConduitGeometry &geometry, gas::ConduitGeometry &last, bool &open,
                                bool wantOpen) const {
  if (!wantOpen) {
    if (open) {
      network.setConduitOpen(conduit, false);
      open = false;
    }
    return;
  }
  const auto differs = [&](double a, double b) {
    return std::abs(a - b) > tolerance_ * std::max(std::abs(b), 1e-300);
  };
  if (!open || differs(geometry.inletArea, last.inletArea) || differs(geometry.outletArea, last.outletArea) ||
      differs(geometry.length, last.length)) {
    network.setConduitGeometry(conduit, geometry);
    network.setConduitOpen(conduit, true);
    last = geometry;
    open = true;
  }
}

// The floor volume is added to the faces' (not a lower bound on it): every volume the walls sweep
// then changes the gas's, so the gas does the work its walls take also while its crack is closed
// (a bound would hold the gas still while the faces take or give work). Only faces pressed past
// the floor (penalty overlap of the order of a micron) meet the bound that keeps the gas's volume
// positive.
// A face whose sides sweep past each other (its volume at or below zero) holds no gas: the
// coupling stops loading it (holdsGas) until a later update finds its sides apart and joins it
// anew. Over the step in which they meet, the gas takes the whole volume they swept, so that it
// receives the work the solid did on it (a bound at zero would drop that work from the balance:
// 1.7e5 J of Example 3's first 0.34 ms). The sides of separated debris are not a closed pocket:
// loaded on, a face pressed shut would run far below zero and squeeze its chamber's gas into the
// floor volume while the gas pushed the faces apart without expanding.
bool CrackChambers::holdsGas(int edge) const {
  const auto k = static_cast<std::size_t>(edge);
  return edge >= 0 && k < counted_.size() && counted_[k].owner >= 0 && counted_[k].volume > 0.0;
}

double CrackChambers::gasVolume(double faceVolume) const {
  return std::max(floorVolume_ + faceVolume, kSmallestFloorShare * floorVolume_);
}

void CrackChambers::moveWalls(std::span<const double> sweptVolume) {
  for (int edge : countedEdges_) {
    if (static_cast<std::size_t>(edge) < sweptVolume.size()) {
      auto &face = counted_[static_cast<std::size_t>(edge)];
      const double volume = face.volume + sweptVolume[static_cast<std::size_t>(edge)];
      chambers_[static_cast<std::size_t>(face.owner)].faceVolume += volume - face.volume;
      face.volume = volume;
    }
  }
  for (auto &c : chambers_) {
    c.volume = gasVolume(c.faceVolume);
  }
}

void CrackChambers::update(const solid::SolidModel &solid, const solid::CrackNetwork &cracks,
                           std::span<const std::array<double, 2>> gaps, gas::ChamberNetwork &network,
                           double t, std::span<const int> claimed, std::vector<int> &faceChamber,
                           std::vector<double> &faceShare) {
  requireEndGaps(cracks, gaps);
  const auto x = solid.positions();
  const bool axisymmetric = solid.settings().analysis == solid::Analysis::Axisymmetric;
  const double thickness = solid.settings().thickness;
  const auto width = [&](double r) { return axisymmetric ? 2.0 * std::numbers::pi * r : thickness; };
  struct Reach {
    double volume = 0.0, length = 0.0, mouth = 0.0, apertureLength = 0.0, ventAperture = 0.0,
           mouthWidth = 0.0, ventWidth = 0.0, outside = 0.0;
  };
  std::vector<Reach> reach(chambers_.size());
  const auto aperture = [](const solid::CrackFace &f) {
    return 0.5 * (std::max(f.opening[0], 0.0) + std::max(f.opening[1], 0.0));
  };
  const auto middle = [&](const solid::CrackFace &f) {
    return std::array<double, 2>{
        0.25 * (x[2 * f.sideA[0]] + x[2 * f.sideA[1]] + x[2 * f.sideB[0]] + x[2 * f.sideB[1]]),
        0.25 *
            (x[2 * f.sideA[0] + 1] + x[2 * f.sideA[1] + 1] + x[2 * f.sideB[0] + 1] + x[2 * f.sideB[1] + 1])};
  };
  // Per failed-edge id (dense: the ids run from 0 up as edges fail).
  std::size_t edges = counted_.size();
  for (const auto &f : cracks.faces) {
    edges = std::max(edges, static_cast<std::size_t>(f.edge) + 1);
  }
  owner_.resize(std::max(owner_.size(), edges), -1);
  counted_.resize(edges);
  // The arrays below are kept from one update to the next (a coupled run updates after every
  // macro step), each left as a fresh one would be.
  auto &faceOfEdge = faceOfEdge_;
  faceOfEdge.assign(edges, -1);
  for (std::size_t i = 0; i < cracks.faces.size(); ++i) {
    faceOfEdge[static_cast<std::size_t>(cracks.faces[i].edge)] = static_cast<int>(i);
  }
  std::map<std::pair<int, int>, int> junction; // chambers joined by a merge -> the face where they meet
  auto &counted = countedNext_;                // faces the gas reaches now
  counted.resize(edges);
  std::vector<int> countedEdges;
  countedEdges.reserve(countedEdges_.size());
  const auto meshNode = solid.meshNodes();
  // Per mesh node, within one crack: the first owner whose face touches it, and that face.
  auto &meeting = meeting_;
  meeting.resize(std::max(meeting.size(), meshNode.size()), {-1, -1});
  auto &met = met_;
  const auto ownerOf = [&](const solid::CrackFace &f) { return owner_[static_cast<std::size_t>(f.edge)]; };
  for (const auto &crack : cracks.cracks) {
    if (!crack.touches(group_) || crack.orderedFaces.empty()) {
      continue;
    }
    // A face keeps the chamber that first reached it, also when cracks merge: the gas it holds
    // stays where it is (reassigning a merged crack's faces to one chamber would squeeze the
    // other's gas into its floor volume in one step). Chambers that a merge joins are linked by a
    // conduit through the crack.
    const auto &mouthFace = cracks.faces[crack.orderedFaces.front()];
    const auto mouthPoint = middle(mouthFace);
    const bool ours = part_.contains(mouthPoint[0], mouthPoint[1]);
    int current = ownerOf(mouthFace);
    if (current < 0) {
      for (int i : crack.orderedFaces) {
        if ((current = ownerOf(cracks.faces[i])) >= 0) {
          break;
        }
      }
    }
    if (current < 0) {
      if (!ours || aperture(mouthFace) <= 0.0) {
        continue; // another part's crack, or no gas gets in yet
      }
      // A new crack: its own chamber, with the atmosphere's state (or the ambient one).
      gas::ChamberSpec spec;
      spec.name = network.chamber(chamber_).name + "_crack_" + std::to_string(chambers_.size());
      if (atmosphere_ >= 0) {
        spec.pressure = network.chamber(atmosphere_).pressure;
        spec.temperature = network.chamber(atmosphere_).temperature;
      }
      spec.volume = floorVolume_;
      CrackChamber c;
      c.chamber = network.addChamber(spec, gas::VolumeLaw::external);
      network.setExternalVolume(c.chamber, t, floorVolume_, 0.0);
      c.volume = floorVolume_;
      c.faceVolume = 0.0;
      c.mouthEdge = mouthFace.edge;
      // Closed until its geometry is set below.
      c.conduit = network.addConduit(
          crackConduit(spec.name + "_mouth", chamber_, c.chamber, {0.0, 0.0, 1.0, 0.0, friction_}));
      current = static_cast<int>(chambers_.size());
      chambers_.push_back(c);
      reach.emplace_back();
    }
    for (const std::size_t node : met) {
      meeting[node] = {-1, -1};
    }
    met.clear();
    bool left = false;
    for (int i : crack.orderedFaces) {
      const auto &f = cracks.faces[i];
      int owner = ownerOf(f);
      if (owner < 0) {
        const auto k = static_cast<std::size_t>(i);
        if (!ours || faceChamber[k] >= 0 || (k < claimed.size() && claimed[k] >= 0)) {
          // The part whose mouth this is claims the new faces; a face another part's gas has
          // reached (now or before, through a merge) stays its.
          continue;
        }
        owner = current;
        owner_[static_cast<std::size_t>(f.edge)] = owner;
      }
      current = owner;
      // Chambers meet where faces of both share a node of the mesh (the faces' order is by hop
      // distance, not along one path, so neighbours in it need not touch).
      for (int node : {f.sideA[0], f.sideA[1]}) {
        const auto at = static_cast<std::size_t>(meshNode[static_cast<std::size_t>(node)]);
        auto &[first, firstFace] = meeting[at];
        if (first < 0) {
          first = owner;
          firstFace = i;
          met.push_back(at);
        } else if (first != owner) {
          const auto pair = std::minmax(first, owner);
          const int narrower =
              aperture(cracks.faces[static_cast<std::size_t>(firstFace)]) < aperture(f) ? firstFace : i;
          junction[pair] = narrower;
        }
      }
      auto &r = reach[static_cast<std::size_t>(owner)];
      const auto in = faceInZone(zone_, f, x, gaps[static_cast<std::size_t>(i)]);
      const double w = aperture(f);
      r.outside += (1.0 - in.share) * f.length;
      if (in.share < 1.0 && !left) {
        // The first face (in hop order from the chamber) that leaves the zone sets the vent.
        left = true;
        r.ventAperture = std::max(r.ventAperture, in.crosses ? in.edgeAperture : w);
        r.ventWidth = width(in.crosses ? in.edgeX : in.middleX);
      }
      if (!(in.share > 0.0)) {
        continue;
      }
      faceChamber[static_cast<std::size_t>(i)] = chambers_[static_cast<std::size_t>(owner)].chamber;
      faceShare[static_cast<std::size_t>(i)] = in.share;
      const double inside = in.share * f.length;
      r.length += inside;
      r.apertureLength += w * inside;
      // A face the gas did not reach at the last update joins at once with the space between its
      // sides; a face it reached then keeps the volume its walls' work gave it.
      // A face closed to zero volume joins again as a new one when its sides part.
      const auto &last = counted_[static_cast<std::size_t>(f.edge)];
      const bool kept = last.owner >= 0 && last.volume > 0.0;
      const double faceVolume = kept ? last.volume : w * inside * width(in.middleX);
      r.volume += faceVolume;
      counted[static_cast<std::size_t>(f.edge)] = {owner, faceVolume};
      countedEdges.push_back(f.edge);
    }
  }
  // Faces counted at the last update and no longer (out of the zone, closed off): the chamber
  // keeps their volume, and the gas in it (dropping it would squeeze that gas into the rest, a
  // compression no wall does; a face of flying debris can hold far more than the crack).
  for (int edge : countedEdges_) {
    const auto k = static_cast<std::size_t>(edge);
    if (counted[k].owner < 0) {
      // (a face pressed shut has none left: its volume returns, a free expansion)
      chambers_[static_cast<std::size_t>(counted_[k].owner)].retained += std::max(counted_[k].volume, 0.0);
    }
  }
  for (const std::size_t node : met) {
    meeting[node] = {-1, -1};
  }
  met.clear();
  std::swap(counted_, counted);
  for (const int edge : countedEdges_) {
    counted[static_cast<std::size_t>(edge)] = {}; // the next update's fresh array
  }
  countedEdges_ = std::move(countedEdges);
  // Each chamber's own mouth: the face it started from.
  for (std::size_t k = 0; k < chambers_.size(); ++k) {
    const int mouth = chambers_[k].mouthEdge;
    const int found = mouth >= 0 && static_cast<std::size_t>(mouth) < edges
                          ? faceOfEdge[static_cast<std::size_t>(mouth)]
                          : -1;
    if (found >= 0) {
      const auto &f = cracks.faces[static_cast<std::size_t>(found)];
      reach[k].mouth = aperture(f);
      reach[k].mouthWidth = width(middle(f)[0]);
    }
  }
  for (std::size_t k = 0; k < chambers_.size(); ++k) {
    auto &c = chambers_[k];
    const auto &r = reach[k];
    const double volume = gasVolume(r.volume + c.retained);
    c.joined = volume - c.volume;
    c.faceVolume = r.volume + c.retained;
    c.volume = volume;
    c.length = r.length;
    c.mouth = r.mouth;
    c.aperture = r.length > 0.0 ? r.apertureLength / r.length : 0.0;
    c.longest = std::max(c.longest, r.length);
    // A closed mouth still leaks, through the aperture that spreads the floor volume over the
    // longest reach: the gas a closing crack holds goes back to its chamber instead of being
    // crushed into the floor volume (GPa pockets that pushed the faces apart, step after step).
    // (a reach of at least 1 cm, so that a crack just born does not leak wide open).
    const double leak = r.mouthWidth > 0.0 ? floorVolume_ / (std::max(c.longest, 1e-2) * r.mouthWidth) : 0.0;
    // A crack open where it leaves the zone vents through at least the mouth's leak (a slit of a
    // few 1e-11 m, where a crack leaves the zone barely open, is no conduit a table can hold); the
    // ramp scales its area, not its hydraulic diameter.
    const bool vents = r.outside > 0.0 && r.ventAperture > 0.0 && r.ventWidth > 0.0;
    c.ventAperture = vents ? std::max(r.ventAperture, leak) : 0.0;
    const double ventShare = ventOpening(r.outside, ventRamp_);
    const double mouth = std::max(c.mouth, leak);
    const double reachLength = std::max(0.5 * r.length, 2.0 * mouth);
    const double meanAperture = 0.5 * (mouth + std::max(c.aperture, leak));
    // A slit of the mouth's aperture (constant area: the Fanno relations, whose characteristic is
    // quick to rebuild as the crack opens), with the crack's mean hydraulic diameter.
    const double mouthDiameter = gas::slitHydraulicDiameter(meanAperture);
    const gas::ConduitGeometry mouthGeometry{mouth * r.mouthWidth, mouth * r.mouthWidth, reachLength,
                                             mouthDiameter, friction_};
    setGeometry(network, c.conduit, mouthGeometry, c.geometry, c.open, mouth > 0.0);
    if (atmosphere_ >= 0 && c.ventAperture > 0.0 && ventShare > 0.0) {
      const double ventDiameter = gas::slitHydraulicDiameter(c.ventAperture);
      const double ventArea = ventShare * c.ventAperture * r.ventWidth;
      const gas::ConduitGeometry ventGeometry{ventArea, ventArea, reachLength, ventDiameter, friction_};
      if (c.vent < 0) {
        c.vent = network.addConduit(
            crackConduit(network.chamber(c.chamber).name + "_vent", c.chamber, atmosphere_, ventGeometry));
        c.ventGeometry = ventGeometry;
        c.ventOpen = true;
      } else {
        setGeometry(network, c.vent, ventGeometry, c.ventGeometry, c.ventOpen, true);
      }
    } else if (c.vent >= 0 && c.ventOpen) {
      network.setConduitOpen(c.vent, false);
      c.ventOpen = false;
    }
  }

  // Links between the chambers of merged cracks: a slit of the junction's aperture, as long as
  // the way between the two chambers' middles.
  for (auto &[pair, link] : links_) {
    if (link.open && junction.find(pair) == junction.end()) {
      network.setConduitOpen(link.conduit, false); // the faces between them are no longer one crack
      link.open = false;
    }
  }
  for (const auto &[pair, face] : junction) {
    const auto &f = cracks.faces[static_cast<std::size_t>(face)];
    const auto &a = chambers_[static_cast<std::size_t>(pair.first)];
    const auto &b = chambers_[static_cast<std::size_t>(pair.second)];
    const double w = aperture(f);
    const double diameter = gas::slitHydraulicDiameter(std::max(0.5 * (a.aperture + b.aperture), w));
    const double length = std::max(0.5 * (a.length + b.length), 2.0 * w);
    const double area = w * width(middle(f)[0]);
    const gas::ConduitGeometry geometry{area, area, length, diameter, friction_};
    auto &link = links_[pair];
    if (link.conduit < 0) {
      if (!(w > 0.0)) {
        continue;
      }
      link.conduit = network.addConduit(
          crackConduit(network.chamber(a.chamber).name + "_link_" + std::to_string(pair.second), a.chamber,
                       b.chamber, geometry));
      link.geometry = geometry;
      link.open = true;
      continue;
    }
    setGeometry(network, link.conduit, geometry, link.geometry, link.open, w > 0.0);
  }
}

namespace {
struct LinkRecord {
  std::array<int, 3> key{}; // the two crack chambers and the conduit joining them
  int open = 0;
  gas::ConduitGeometry geometry;
};
} // namespace

void CrackChambers::saveState(io::RestartWriter &out, const std::string &prefix) const {
  out.putRecords(prefix + ".chambers", chambers_);
  out.putRecords(prefix + ".owner", owner_);
  out.putRecords(prefix + ".counted", counted_);
  out.putRecords(prefix + ".counted_edges", countedEdges_);
  std::vector<LinkRecord> links;
  for (const auto &[key, link] : links_) {
    links.push_back({{key.first, key.second, link.conduit}, link.open ? 1 : 0, link.geometry});
  }
  out.putRecords(prefix + ".links", links);
}

void CrackChambers::restoreState(const io::RestartReader &in, const std::string &prefix) {
  chambers_ = in.records<CrackChamber>(prefix + ".chambers");
  owner_ = in.records<int>(prefix + ".owner");
  counted_ = in.records<Counted>(prefix + ".counted");
  countedEdges_ = in.records<int>(prefix + ".counted_edges");
  const auto owned = [&](int owner) { return owner >= -1 && owner < static_cast<int>(chambers_.size()); };
  bool fits = counted_.size() >= countedEdges_.size();
  for (const int owner : owner_) {
    fits = fits && owned(owner);
  }
  for (const auto &c : counted_) {
    fits = fits && owned(c.owner);
  }
  for (const int edge : countedEdges_) {
    fits = fits && edge >= 0 && static_cast<std::size_t>(edge) < counted_.size();
  }
  if (!fits) {
    in.fail(prefix, "its crack chambers do not fit together (a damaged file)");
  }
  links_.clear();
  for (const auto &record : in.records<LinkRecord>(prefix + ".links")) {
    links_[{record.key[0], record.key[1]}] = Link{record.key[2], record.open != 0, record.geometry};
  }
}

} // namespace blast::coupling
