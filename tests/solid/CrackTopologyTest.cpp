// The crack graph kept across calls (CrackTopology::extend) against one built afresh on the same
// failed edges: a block whose interior edges fail in a shuffled order, batch after batch, with the
// node splits a solid makes, so that cracks grow, merge and reach the boundaries.
#include "blast/solid/CrackTopology.h"

#include "blast/solid/MeshGenerator.h"
#include "blast/solid/Topology.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <string>

using namespace blast::solid;

namespace {

void failEdge(Topology &topo, int edge, int index) {
  topo.edgeInterface[static_cast<std::size_t>(edge)] = index;
  const auto &tri = topo.edgeTriangle[static_cast<std::size_t>(edge)];
  const auto ends = topo.edgeNodes(tri[0], topo.edgeLocal[static_cast<std::size_t>(edge)][0]);
  for (const int node : ends) {
    const auto groups = topo.fanGroups(node);
    for (std::size_t g = 1; g < groups.size(); ++g) {
      topo.moveToCopy(node, static_cast<int>(topo.meshNode.size()), groups[0], groups[g]);
    }
  }
}

void requireSame(const CrackNetwork &kept, const CrackNetwork &fresh) {
  REQUIRE(kept.faces.size() == fresh.faces.size());
  for (std::size_t i = 0; i < fresh.faces.size(); ++i) {
    REQUIRE(kept.faces[i].edge == fresh.faces[i].edge);
    REQUIRE(kept.faces[i].sideA == fresh.faces[i].sideA);
    REQUIRE(kept.faces[i].sideB == fresh.faces[i].sideB);
  }
  REQUIRE(kept.cracks.size() == fresh.cracks.size());
  for (std::size_t c = 0; c < fresh.cracks.size(); ++c) {
    REQUIRE(kept.cracks[c].faces == fresh.cracks[c].faces);
    REQUIRE(kept.cracks[c].boundaries == fresh.cracks[c].boundaries);
    REQUIRE(kept.cracks[c].orderedFaces == fresh.cracks[c].orderedFaces);
  }
}

} // namespace

TEST_CASE("crack graph: extended batch by batch it equals the graph built afresh",
          "[solid][fracture][cracks]") {
  BlockGeometry block;
  block.size = 0.05; // ~900 triangles
  block.holes.push_back({"hole", 0.5, 0.5, 0.1, 0.02});
  const Mesh mesh = MeshGenerator::block(block);
  const auto group = [&](const std::string &name) {
    return static_cast<int>(std::find(mesh.groupNames.begin(), mesh.groupNames.end(), name) -
                            mesh.groupNames.begin());
  };
  Topology topo = Topology::build(mesh);
  std::vector<int> interior;
  for (std::size_t e = 0; e < topo.edgeTriangle.size(); ++e) {
    if (topo.edgeTriangle[e][1] >= 0) {
      interior.push_back(static_cast<int>(e));
    }
  }
  std::mt19937 random(7);
  std::shuffle(interior.begin(), interior.end(), random);
  interior.resize(interior.size() / 2); // enough that most cracks merge into a few
  const std::vector<int> origins{group("top"), group("hole")};

  CrackTopology kept;
  std::vector<int> failed;
  std::size_t batch = 1, mergedAway = 0, largestCrack = 0;
  std::size_t lastCracks = 0;
  while (failed.size() < interior.size()) {
    const std::size_t end = std::min(interior.size(), failed.size() + batch);
    for (std::size_t i = failed.size(); i < end; ++i) {
      failEdge(topo, interior[i], static_cast<int>(i));
      failed.push_back(interior[i]);
    }
    const auto &network = kept.extend(failed, topo.edges(), topo.meshNode, topo.meshNodeGroups, origins);
    requireSame(network, crackTopology(failed, topo.edges(), topo.meshNode, topo.meshNodeGroups, origins));
    if (network.cracks.size() < lastCracks) {
      ++mergedAway;
    }
    lastCracks = network.cracks.size();
    for (const auto &crack : network.cracks) {
      largestCrack = std::max(largestCrack, crack.faces.size());
    }
    batch = batch % 7 + 1; // 1 to 7 edges a call
  }
  // The case exercised what it is for: cracks merged, and one grew through most failed edges.
  CHECK(mergedAway > 10);
  CHECK(largestCrack > failed.size() / 2);
  CHECK(topo.meshNode.size() > topo.meshNodeGroups.size()); // nodes were split

  // New origins order every crack anew: after a reset, the graph is the fresh one again.
  kept.reset();
  const std::vector<int> other{group("hole")};
  requireSame(kept.extend(failed, topo.edges(), topo.meshNode, topo.meshNodeGroups, other),
              crackTopology(failed, topo.edges(), topo.meshNode, topo.meshNodeGroups, other));
}
