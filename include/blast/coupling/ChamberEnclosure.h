#pragma once
// The gas volume that a named boundary of the solid encloses (a borehole, a gun chamber), as a
// closed chain of its faces in the deformed configuration, and its rate from the nodal velocities.
//
// When a crack reaches the boundary, its mouth node is duplicated and the boundary's faces no
// longer share their end nodes. The chain is then closed across each mouth by the chord between
// the two copies of the node, so the enclosure is the hole up to the crack mouths; the gas in the
// crack itself is counted by CrackGas, from the crack faces. (Summing the faces alone, as a shoelace
// over an open chain, depends on the origin and goes wrong as soon as a mouth opens.)
//
// Plane strain: area x thickness. Axisymmetric (x = r): the revolved volume 2 pi \int r dA, by
// Green's theorem -2 pi \oint r^2/2 dz over the chain; a chain whose two ends lie on the axis is
// closed along it (a chamber on the axis, e.g. a gun's).
//
// A chamber closed by a moving wall of another body (a gun's bore and the bullet's base, a
// cylinder and its piston): the boundary is an open chain from its open end (the muzzle) to the
// axis (x = 0), the piston's an open chain from the axis to the corner where it meets the boundary.
// The enclosure is the piston's chain, the boundary's cut at the corner's height (y, the axis of
// travel), and the axis; once the corner has passed the boundary's open end, the boundary's chain
// closed across its open end.
#include "blast/coupling/BoundaryPart.h"
#include "blast/solid/SolidModel.h"

#include <string>
#include <vector>

namespace blast::coupling {

struct Enclosure {
  double volume = 0.0; // m^3 (plane strain: per the model's thickness)
  double rate = 0.0;   // dV/dt from the nodal velocities, m^3/s
};

class ChamberEnclosure {
public:
  // Orders the boundary's faces into one chain; throws blast::Error when the boundary does not
  // exist or is not a closed chain (or, axisymmetric, a chain from the axis to the axis).
  // With a `part`, the enclosure is the boundary's closed chain cut to that part (BoundaryPart).
  ChamberEnclosure(const solid::SolidModel &solid, std::string boundary, BoundaryPart part = {},
                   std::string piston = {});

  [[nodiscard]] Enclosure measure(const solid::SolidModel &solid) const;
  [[nodiscard]] const std::string &boundary() const { return boundary_; }
  [[nodiscard]] int group() const { return group_; }
  // The chain's faces in order, as indices into SolidModel::boundaryFaces(boundary()).
  [[nodiscard]] const std::vector<int> &order() const { return order_; }
  [[nodiscard]] const BoundaryPart &part() const { return part_; }
  // Whether face k of boundaryFaces(boundary()) belongs to the part (its reference midpoint).
  [[nodiscard]] bool ownsFace(std::size_t k) const { return owned_[k] != 0; }
  [[nodiscard]] const std::string &piston() const { return piston_; }
  // With a piston: the height (y) of its corner now, and of the boundary's open end.
  [[nodiscard]] double pistonCorner(const solid::SolidModel &solid) const;
  [[nodiscard]] double openEnd(const solid::SolidModel &solid) const;

private:
  std::string boundary_;
  int group_ = -1;
  BoundaryPart part_;
  std::vector<int> order_;
  std::vector<char> owned_;
  std::string piston_;
  std::vector<int> pistonOrder_; // the piston's faces in chain order
};

} // namespace blast::coupling
