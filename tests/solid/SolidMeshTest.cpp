// Meshes: Gmsh block with a borehole slot refined near it, .msh import with physical groups, and
// the structured rectangle; boundary faces point their normals out of the material.
#include "blast/core/Error.h"
#include "blast/solid/MeshGenerator.h"
#include "blast/solid/SolidModel.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace blast::solid;

namespace {

// Signed area enclosed by the faces of a group when they run with the material on their left:
// positive for the outer boundary, negative around a hole.
double faceLoopArea(const Mesh &mesh, const std::string &group) {
  double area = 0.0;
  const int id = mesh.groupId(group);
  for (const auto &f : mesh.boundaryFaces) {
    if (f.group == id) {
      const double *a = &mesh.nodes[2 * f.nodes[0]], *b = &mesh.nodes[2 * f.nodes[1]];
      area += 0.5 * (a[0] * b[1] - b[0] * a[1]);
    }
  }
  return area;
}

double totalArea(const Mesh &mesh) {
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    REQUIRE(mesh.area(t) > 0.0); // counter-clockwise after orient()
    area += mesh.area(t);
  }
  return area;
}

} // namespace

TEST_CASE("Gmsh block with a borehole slot, refined at the slot", "[solid][mesh]") {
  BlockGeometry g;
  g.width = 2.0;
  g.height = 2.0;
  g.size = 0.08;
  g.refinementDistance = 0.4;
  g.slots.push_back({"borehole", 1.0, 1.0, 0.01, 1.0, 0.01});
  const Mesh mesh = MeshGenerator::block(g);
  for (const char *name : {"left", "right", "bottom", "top", "borehole", "solid"}) {
    REQUIRE(mesh.groupId(name) >= 0);
  }
  // Areas are exact for a polygonal domain (round-off only).
  REQUIRE(totalArea(mesh) == Approx(4.0 - 0.01).epsilon(1e-10));
  REQUIRE(faceLoopArea(mesh, "borehole") == Approx(-0.01).epsilon(1e-10));
  const double outer = faceLoopArea(mesh, "left") + faceLoopArea(mesh, "right") +
                       faceLoopArea(mesh, "bottom") + faceLoopArea(mesh, "top");
  REQUIRE(outer == Approx(4.0).epsilon(1e-10));
  // Refinement: triangles touching the slot are much smaller than the far field.
  double nearArea = 0.0, farArea = 0.0;
  int nearCount = 0, farCount = 0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const auto &tri = mesh.triangles[t];
    const double cx = (mesh.nodes[2 * tri[0]] + mesh.nodes[2 * tri[1]] + mesh.nodes[2 * tri[2]]) / 3.0;
    const double cy =
        (mesh.nodes[2 * tri[0] + 1] + mesh.nodes[2 * tri[1] + 1] + mesh.nodes[2 * tri[2] + 1]) / 3.0;
    if (std::abs(cx - 1.0) < 0.02 && std::abs(cy - 1.0) < 0.45) {
      nearArea += mesh.area(t);
      ++nearCount;
    } else if (std::abs(cx - 1.0) > 0.7) {
      farArea += mesh.area(t);
      ++farCount;
    }
  }
  REQUIRE(nearCount > 0);
  REQUIRE(farCount > 0);
  REQUIRE(nearArea / nearCount < 0.1 * farArea / farCount);
  // The model sees the slot as a closed chamber of 1 m x 1 cm (per metre of thickness).
  SolidSettings s;
  s.material = ElasticMaterial::concreteTable3();
  SolidModel model(mesh, s);
  REQUIRE(model.enclosedVolume("borehole") == Approx(0.01).epsilon(1e-10));
}

TEST_CASE("import of a Gmsh .msh (format 4.1) with physical groups", "[solid][mesh]") {
  const auto dir = std::filesystem::temp_directory_path() / "blast_solid_mesh_test";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "square.msh").string();
  // The unit square split along a diagonal: two triangles, a "clamp" group (left edge), a "load"
  // group (right edge) and a region "concrete".
  std::ofstream(path) << R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
3
1 1 "clamp"
1 2 "load"
2 3 "concrete"
$EndPhysicalNames
$Entities
0 2 1 0
1 0 0 0 0 1 0 1 1 2 0 0
2 1 0 0 1 1 0 1 2 2 0 0
1 0 0 0 1 1 0 1 3 0
$EndEntities
$Nodes
3 4 1 4
1 1 0 2
1
2
0 0 0
0 1 0
1 2 0 2
3
4
1 0 0
1 1 0
2 1 0 0
$EndNodes
$Elements
3 4 1 4
1 1 1 1
1 2 1
1 2 1 1
2 3 4
2 1 2 2
3 1 3 4
4 1 4 2
$EndElements
)";
  const Mesh mesh = MeshGenerator::importFile(path);
  REQUIRE(mesh.nodeCount() == 4);
  REQUIRE(mesh.triangleCount() == 2);
  REQUIRE(mesh.groupId("clamp") >= 0);
  REQUIRE(mesh.groupId("load") >= 0);
  REQUIRE(mesh.triangleRegion[0] == mesh.groupId("concrete"));
  REQUIRE(totalArea(mesh) == Approx(1.0));
  REQUIRE(faceLoopArea(mesh, "clamp") == Approx(0.0).margin(1e-14)); // x = 0: no area contribution
  // The right edge runs upward (material on its left): 0.5 (x_a y_b - x_b y_a) = 0.5.
  REQUIRE(faceLoopArea(mesh, "load") == Approx(0.5));
  REQUIRE_THROWS_AS(MeshGenerator::importFile((dir / "missing.msh").string()), blast::Error);
  std::filesystem::remove_all(dir);
}

TEST_CASE("structured rectangle and multi-body meshes", "[solid][mesh]") {
  Mesh a = Mesh::rectangle(0.0, 0.0, 1.0, 0.5, 4, 2);
  REQUIRE(a.triangleCount() == 16);
  REQUIRE(totalArea(a) == Approx(0.5));
  const Mesh b = Mesh::rectangle(2.0, 0.0, 1.0, 0.5, 4, 2);
  a.append(b);
  REQUIRE(a.triangleCount() == 32);
  REQUIRE(a.groupNames.size() == 5); // groups merged by name
  SolidSettings s;
  s.material = ElasticMaterial::concreteTable3();
  SolidModel model(a, s);
  REQUIRE(model.fragments().size() == 2);
  REQUIRE(model.fragments()[0].mass == Approx(0.5 * 2400.0));
  REQUIRE_THROWS_AS(model.addPressure({"nowhere", [](double, int) { return 1.0; }}), blast::Error);
}

// Gmsh sets the process's OpenMP thread count to its own General.NumThreads (1) when it starts: a
// solid meshed by Gmsh must still get the default thread count, as one on a structured mesh does.
// (ctest runs each case in a process of its own, where the structured model sees the default.)
TEST_CASE("a Gmsh mesh leaves the OpenMP thread count as it was", "[solid][mesh]") {
  SolidSettings s;
  s.material = {2400.0, 2.0e10, 0.1};
  const SolidModel structured(Mesh::rectangle(0.0, 0.0, 1.0, 0.5, 100, 50), s); // 10 000 triangles
  BlockGeometry g;
  g.width = 1.0;
  g.height = 0.5;
  g.size = 0.01;
  const SolidModel meshed(MeshGenerator::block(g), s);
  REQUIRE(meshed.triangleCount() >= 4000);
  CHECK(meshed.threads() == structured.threads());
}
