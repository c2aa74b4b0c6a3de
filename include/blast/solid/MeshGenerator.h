#pragma once
// Unstructured triangle meshes through Gmsh's C++ API: a rectangular block with circular holes
// and rectangular slots (boreholes), refined near them by a distance/threshold size field; a
// disc; and import of Gmsh .msh files (format 4) whose physical groups name boundaries/regions.
#include "blast/solid/Mesh.h"

#include <string>
#include <vector>

namespace blast::solid {

struct CircularHole {
  std::string name;                                  // boundary group of its faces
  double centerX = 0.0, centerY = 0.0, radius = 0.0; // m
  double size = 0.0;                                 // element size at the hole, m (0: block size)
};

struct RectangularSlot {
  std::string name; // boundary group of its faces (e.g. "borehole")
  double centerX = 0.0, centerY = 0.0, width = 0.0, height = 0.0; // m
  double size = 0.0;                                              // element size at the slot, m
};

struct BlockGeometry {
  double x0 = 0.0, y0 = 0.0, width = 1.0, height = 1.0; // m; boundaries "left","right","bottom","top"
  double size = 0.1;                                    // far-field element size, m
  double refinementDistance = 0.0; // m over which the size grows from a hole's to the block's
  std::vector<CircularHole> holes;
  std::vector<RectangularSlot> slots;
  std::string region = "solid";
};

class MeshGenerator {
public:
  // Triangulates the block (Gmsh 2D Delaunay/Frontal). Throws blast::Error on a Gmsh failure.
  static Mesh block(const BlockGeometry &geometry);
  // A disc of `radius` centred at (cx, cy), boundary group "boundary", region "solid".
  static Mesh disc(double centerX, double centerY, double radius, double size);
  // Reads a .msh file, or meshes a Gmsh geometry (.geo) in 2D: triangles of every 2D entity,
  // boundary groups from 1D physical groups, regions from 2D physical groups. Throws blast::Error
  // when the file cannot be read.
  static Mesh importFile(const std::string &path);
};

} // namespace blast::solid
