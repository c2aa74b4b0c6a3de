#pragma once
// The effective zone of the paper (Section 1 and Fig. 19): the region around a borehole within
// which the detonation gas loads the faces it reaches. A crack that leaves the zone lets its gas
// escape to the atmosphere. The paper leaves its size open ("further study is required"); it is a
// plain model value here, so that a calibration can fit it.
#include "blast/solid/CrackNetwork.h"

#include <array>
#include <span>
#include <string>
#include <vector>

namespace blast::coupling {

// How a straight segment a -> b lies in the zone: the share of its length inside, and where the
// boundary crosses it (parameters along a -> b in (0, 1), increasing).
struct SegmentInZone {
  double share = 1.0;
  std::vector<double> crossings;
};

class EffectiveZone {
public:
  enum class Shape { everywhere, circle, rectangle, polygon };

  static EffectiveZone everywhere();
  static EffectiveZone circle(std::array<double, 2> center, double radius);
  static EffectiveZone rectangle(std::array<double, 2> lower, std::array<double, 2> upper);
  // A simple polygon (either orientation), at least 3 vertices.
  static EffectiveZone polygon(std::vector<std::array<double, 2>> vertices);

  [[nodiscard]] bool contains(double x, double y) const;
  // Exact for every shape (the crossings with the circle or the polygon's edges, each piece
  // between them tested at its middle), so that the share moves continuously with the zone's size:
  // a calibration of the zone sees a smooth objective, not the steps of whole faces.
  [[nodiscard]] SegmentInZone clip(std::array<double, 2> a, std::array<double, 2> b) const;
  [[nodiscard]] Shape shape() const { return shape_; }
  [[nodiscard]] std::string describe() const;

private:
  Shape shape_ = Shape::everywhere;
  std::array<double, 2> center_{};
  double radius_ = 0.0;
  std::vector<std::array<double, 2>> vertices_;             // polygon, or the rectangle's two corners
  std::array<std::array<double, 2>, 4> rectangleCorners_{}; // in order round the outline (clip's edges)
  std::array<double, 4> bounds_{}; // xmin, ymin, xmax, ymax of the shape (not everywhere)
};

// The opening at each end of each crack face as one number per pair of side nodes: the mean of the
// normal openings (>= 0) of the faces that end at that pair. Each face measures its opening
// normal to itself, so at a kink of the crack its neighbours' openings differ; this mean is shared
// (the distance between the nodes would be shared too, but counts sliding as opening).
[[nodiscard]] std::vector<std::array<double, 2>> crackEndGaps(const solid::CrackNetwork &cracks);
// Throws blast::Error unless `gaps` has one entry per face of `cracks` (crackEndGaps(cracks) given
// on to the code that reads them).
void requireEndGaps(const solid::CrackNetwork &cracks, std::span<const std::array<double, 2>> gaps);

// A crack face against the zone: the share of its midline (between the middles of its two ends)
// inside, and, if the midline crosses the boundary, the aperture where it leaves the zone from its
// inside end (linear along the face between its `endGaps`, so that the aperture at the boundary is
// continuous as the boundary moves across the faces and their kinks) and that point's x (a radius
// in axisymmetry).
struct FaceInZone {
  double share = 1.0;
  bool crosses = false;
  double edgeAperture = 0.0; // m, at the crossing (if it crosses)
  double edgeX = 0.0;        // m, the crossing's x
  double middleX = 0.0;      // m, the face's middle x
};
[[nodiscard]] FaceInZone faceInZone(const EffectiveZone &zone, const solid::CrackFace &face,
                                    std::span<const double> positions, std::array<double, 2> endGaps);

// The share of a vent's full area that is open once a crack has run `outside` (m of its length)
// beyond the zone: rising linearly over `ramp` (m; 0: fully open at once, the paper's switch).
[[nodiscard]] double ventOpening(double outside, double ramp);

} // namespace blast::coupling
