#include "blast/solid/MeshGenerator.h"

#include "GmshSession.h"
#include "blast/core/Error.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <map>
#include <unordered_map>

namespace blast::solid {
namespace {

constexpr double pi = 3.14159265358979323846;

// Converts the current Gmsh model's 2D mesh: triangles of every surface, faces of every named 1D
// physical group, regions from 2D physical groups. Nodes that no triangle uses are dropped.
Mesh extractMesh(const GmshApi &gmsh) {
  Mesh mesh;
  std::vector<std::size_t> nodeTags;
  std::vector<double> coords;
  gmsh.nodes(nodeTags, coords);
  std::unordered_map<std::size_t, std::size_t> tagIndex;
  for (std::size_t i = 0; i < nodeTags.size(); ++i) {
    tagIndex[nodeTags[i]] = i;
  }
  std::vector<int> newIndex(nodeTags.size(), -1);
  const auto node = [&](std::size_t tag) {
    const auto it = tagIndex.find(tag);
    if (it == tagIndex.end()) {
      throw Error("mesh: an element refers to a node Gmsh did not return");
    }
    int &id = newIndex[it->second];
    if (id < 0) {
      id = static_cast<int>(mesh.nodes.size() / 2);
      mesh.nodes.push_back(coords[3 * it->second]);
      mesh.nodes.push_back(coords[3 * it->second + 1]);
    }
    return id;
  };
  const auto groupName = [&gmsh](int dim, int tag) {
    const std::string name = gmsh.physicalName(dim, tag);
    return name.empty() ? "group" + std::to_string(tag) : name;
  };
  for (const auto &[dim, tag] : gmsh.entities(2)) {
    const std::vector<int> physical = gmsh.physicalGroupsForEntity(dim, tag);
    const int region = physical.empty() ? -1 : mesh.addGroup(groupName(2, physical.front()));
    const std::vector<std::size_t> elementNodes = gmsh.elementNodes(2, tag);
    for (std::size_t e = 0; e + 2 < elementNodes.size(); e += 3) {
      mesh.triangles.push_back({node(elementNodes[e]), node(elementNodes[e + 1]), node(elementNodes[e + 2])});
      mesh.triangleRegion.push_back(region);
    }
  }
  if (mesh.triangles.empty()) {
    throw Error("mesh: no linear triangles (Gmsh element type 2) in the model");
  }
  for (const auto &[dim, tag] : gmsh.physicalGroups(1)) {
    const int group = mesh.addGroup(groupName(dim, tag));
    for (int entity : gmsh.entitiesForPhysicalGroup(dim, tag)) {
      const std::vector<std::size_t> elementNodes = gmsh.elementNodes(1, entity);
      for (std::size_t e = 0; e + 1 < elementNodes.size(); e += 2) {
        const auto a = tagIndex.find(elementNodes[e]), b = tagIndex.find(elementNodes[e + 1]);
        if (a == tagIndex.end() || b == tagIndex.end() || newIndex[a->second] < 0 ||
            newIndex[b->second] < 0) {
          throw Error("mesh: a face of boundary '" + mesh.groupNames[group] + "' is not on a triangle");
        }
        mesh.boundaryFaces.push_back({{newIndex[a->second], newIndex[b->second]}, group});
      }
    }
  }
  mesh.orient();
  return mesh;
}

template <class Build> Mesh runGmsh(const std::string &what, Build build) {
  try {
    const GmshSession session;
    build(session.gmsh());
    return extractMesh(session.gmsh());
  } catch (const blast::Error &) {
    throw;
  } catch (const std::exception &e) {
    throw Error("mesh: Gmsh failed to " + what + ": " + e.what());
  } catch (...) {
    throw Error("mesh: Gmsh failed to " + what);
  }
}

// A closed loop of straight lines through the given points; returns the line tags.
std::vector<int> polygon(const GmshApi &gmsh, const std::vector<std::array<double, 2>> &points, double size) {
  std::vector<int> pointTags, lines;
  for (const auto &p : points) {
    pointTags.push_back(gmsh.addPoint(p[0], p[1], 0.0, size));
  }
  for (std::size_t i = 0; i < pointTags.size(); ++i) {
    lines.push_back(gmsh.addLine(pointTags[i], pointTags[(i + 1) % pointTags.size()]));
  }
  return lines;
}

std::vector<int> circle(const GmshApi &gmsh, double cx, double cy, double radius, double size) {
  const int center = gmsh.addPoint(cx, cy, 0.0, size);
  std::vector<int> points, arcs;
  for (int k = 0; k < 4; ++k) {
    const double angle = 0.5 * pi * k;
    points.push_back(gmsh.addPoint(cx + radius * std::cos(angle), cy + radius * std::sin(angle), 0.0, size));
  }
  for (int k = 0; k < 4; ++k) {
    arcs.push_back(gmsh.addCircleArc(points[k], center, points[(k + 1) % 4]));
  }
  return arcs;
}

// Size field: the hole's size within its own boundary, growing linearly to the block size over
// `distance` (Gmsh Distance + Threshold fields, minimum over all holes).
void refineNear(const GmshApi &gmsh, const std::vector<std::pair<std::vector<int>, double>> &curvesAndSizes,
                double farSize, double distance) {
  std::vector<double> thresholds;
  for (const auto &[curves, size] : curvesAndSizes) {
    const int d = gmsh.addField("Distance");
    gmsh.setFieldNumbers(d, "CurvesList", std::vector<double>(curves.begin(), curves.end()));
    gmsh.setFieldNumber(d, "NumPointsPerCurve", 100);
    const int t = gmsh.addField("Threshold");
    gmsh.setFieldNumber(t, "InField", d);
    gmsh.setFieldNumber(t, "SizeMin", size);
    gmsh.setFieldNumber(t, "SizeMax", farSize);
    gmsh.setFieldNumber(t, "DistMin", 0.0);
    gmsh.setFieldNumber(t, "DistMax", distance);
    thresholds.push_back(t);
  }
  const int m = gmsh.addField("Min");
  gmsh.setFieldNumbers(m, "FieldsList", thresholds);
  gmsh.setBackgroundField(m);
  gmsh.setOption("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh.setOption("Mesh.MeshSizeFromPoints", 0);
  gmsh.setOption("Mesh.MeshSizeFromCurvature", 0);
}

} // namespace

Mesh MeshGenerator::block(const BlockGeometry &g) {
  if (!(g.width > 0.0) || !(g.height > 0.0) || !(g.size > 0.0)) {
    throw Error("mesh: a block needs a positive width, height and element size");
  }
  for (const auto &slot : g.slots) {
    if (slot.centerX - 0.5 * slot.width <= g.x0 || slot.centerX + 0.5 * slot.width >= g.x0 + g.width ||
        slot.centerY - 0.5 * slot.height <= g.y0 || slot.centerY + 0.5 * slot.height >= g.y0 + g.height ||
        !(slot.width > 0.0) || !(slot.height > 0.0)) {
      throw Error("mesh: slot '" + slot.name + "' must have positive sizes and lie inside the block");
    }
  }
  for (const auto &hole : g.holes) {
    if (!(hole.radius > 0.0) || hole.centerX - hole.radius <= g.x0 ||
        hole.centerX + hole.radius >= g.x0 + g.width || hole.centerY - hole.radius <= g.y0 ||
        hole.centerY + hole.radius >= g.y0 + g.height) {
      throw Error("mesh: hole '" + hole.name + "' must have a positive radius and lie inside the block");
    }
  }
  return runGmsh("mesh the block", [&](const GmshApi &gmsh) {
    gmsh.addModel("block");
    const double x1 = g.x0 + g.width, y1 = g.y0 + g.height;
    const auto outer = polygon(gmsh, {{g.x0, g.y0}, {x1, g.y0}, {x1, y1}, {g.x0, y1}}, g.size);
    std::vector<int> loops{gmsh.addCurveLoop(outer)};
    std::vector<std::pair<std::string, std::vector<int>>> named{
        {"bottom", {outer[0]}}, {"right", {outer[1]}}, {"top", {outer[2]}}, {"left", {outer[3]}}};
    std::vector<std::pair<std::vector<int>, double>> refined;
    for (const auto &slot : g.slots) {
      const double size = slot.size > 0.0 ? slot.size : g.size;
      const double hx = 0.5 * slot.width, hy = 0.5 * slot.height;
      const auto lines = polygon(gmsh,
                                 {{slot.centerX - hx, slot.centerY - hy},
                                  {slot.centerX + hx, slot.centerY - hy},
                                  {slot.centerX + hx, slot.centerY + hy},
                                  {slot.centerX - hx, slot.centerY + hy}},
                                 size);
      loops.push_back(gmsh.addCurveLoop(lines));
      named.emplace_back(slot.name, lines);
      refined.emplace_back(lines, size);
    }
    for (const auto &hole : g.holes) {
      const double size = hole.size > 0.0 ? hole.size : g.size;
      const auto arcs = circle(gmsh, hole.centerX, hole.centerY, hole.radius, size);
      loops.push_back(gmsh.addCurveLoop(arcs));
      named.emplace_back(hole.name, arcs);
      refined.emplace_back(arcs, size);
    }
    const int surface = gmsh.addPlaneSurface(loops);
    gmsh.synchronize();
    std::map<std::string, std::vector<int>> byName;
    for (const auto &[name, curves] : named) {
      auto &list = byName[name];
      list.insert(list.end(), curves.begin(), curves.end());
    }
    for (const auto &[name, curves] : byName) {
      gmsh.setPhysicalName(1, gmsh.addPhysicalGroup(1, curves), name);
    }
    gmsh.setPhysicalName(2, gmsh.addPhysicalGroup(2, {surface}), g.region);
    if (!refined.empty() && g.refinementDistance > 0.0) {
      refineNear(gmsh, refined, g.size, g.refinementDistance);
    }
    gmsh.generate(2);
  });
}

Mesh MeshGenerator::disc(double centerX, double centerY, double radius, double size) {
  if (!(radius > 0.0) || !(size > 0.0)) {
    throw Error("mesh: a disc needs a positive radius and element size");
  }
  return runGmsh("mesh the disc", [&](const GmshApi &gmsh) {
    gmsh.addModel("disc");
    const auto arcs = circle(gmsh, centerX, centerY, radius, size);
    const int surface = gmsh.addPlaneSurface({gmsh.addCurveLoop(arcs)});
    gmsh.synchronize();
    gmsh.setPhysicalName(1, gmsh.addPhysicalGroup(1, arcs), "boundary");
    gmsh.setPhysicalName(2, gmsh.addPhysicalGroup(2, {surface}), "solid");
    gmsh.generate(2);
  });
}

Mesh MeshGenerator::importFile(const std::string &path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw Error("mesh: cannot read '" + path + "' (no such file)");
  }
  // A geometry (.geo) is meshed as Gmsh would mesh it; a mesh file is read as it is.
  const bool geometry = std::filesystem::path(path).extension() == ".geo";
  return runGmsh("read '" + path + "'", [&](const GmshApi &gmsh) {
    gmsh.open(path);
    if (geometry) {
      gmsh.generate(2);
    }
  });
}

} // namespace blast::solid
