// SolidModel's state between two steps in a restart file: every array the steps read or change
// (nodes and their copies, the topology, the interfaces, the loads' and constraints' accounts, the
// contact, erosion and the energy books), and on reading, the checks that it fits this model.
#include "blast/solid/ContactModel.h"
#include "blast/solid/SolidModel.h"

#include <string>
#include <vector>

namespace blast::solid {

void SolidModel::saveState(io::RestartWriter &out, const std::string &prefix) const {
  out.put(prefix + ".times", std::vector<double>{time_, fixedTimeStep_, stableTimeStep_, elementTimeStep_,
                                                 lastTimeStep_, minimumMass_});
  out.putIntegers(prefix + ".counters",
                  std::vector<std::int64_t>{steps_, started_ ? 1 : 0, surfaceDirty_ ? 1 : 0,
                                            nodesDuplicated_ ? 1 : 0, fragmentsDirty_ ? 1 : 0, threads_,
                                            static_cast<std::int64_t>(topo_.version)});
  out.put(prefix + ".energies",
          std::vector<double>{externalWork_, dampingDissipated_, initialEnergy_, constraintWork_,
                              interfaces_.insertionEnergy(), erodedEnergy_});
  out.put(prefix + ".reference_positions", X_);
  out.put(prefix + ".positions", x_);
  out.put(prefix + ".velocities", v_);
  out.put(prefix + ".forces", force_);
  out.put(prefix + ".masses", mass_);
  out.put(prefix + ".inverse_masses", invMass_);
  out.putRecords(prefix + ".mesh_node", topo_.meshNode);
  out.putRecords(prefix + ".constrained_dof", constrainedDof_);
  out.putRecords(prefix + ".triangles", topo_.triangles);
  out.putRecords(prefix + ".inverse_shape", inverseShape_);
  out.put(prefix + ".volume", volume_);
  out.put(prefix + ".inverse_radius3", inverseRadius3_);
  out.putRecords(prefix + ".material", material_);
  out.putRecords(prefix + ".lame", lame_);
  out.putRecords(prefix + ".stress", stress_);
  out.putRecords(prefix + ".edge_triangle", topo_.edgeTriangle);
  out.putRecords(prefix + ".edge_local", topo_.edgeLocal);
  out.putRecords(prefix + ".triangle_edge", topo_.triangleEdge);
  out.putRecords(prefix + ".edge_interface", topo_.edgeInterface);
  out.putNested(prefix + ".node_triangles", topo_.nodeTriangles);
  out.putRecords(prefix + ".boundary_edge_group", topo_.boundaryEdgeGroup);
  out.putRecords(prefix + ".interfaces", interfaces_.faces());
  out.putRecords(prefix + ".triangle_fragment", triangleFragment_);
  surfaceLoads_.saveState(out, prefix);
  out.putRecords(prefix + ".constraints", constraints_);
  out.putNested(prefix + ".group_faces", topo_.groupFaces);
  out.putNested(prefix + ".mesh_node_groups", topo_.meshNodeGroups);
  out.putRecords(prefix + ".eroded", eroded_);
  out.putRecords(prefix + ".eroded_nodes", erodedNodes_);
  out.putInteger(prefix + ".has_contact", contact_ ? 1 : 0);
  if (contact_) {
    contact_->saveState(out, prefix + ".contact");
  }
}

void SolidModel::restoreState(const io::RestartReader &in, const std::string &prefix) {
  const auto times = in.reals(prefix + ".times");
  in.expectCount(prefix + ".times", 6, times.size());
  const auto counters = in.integers(prefix + ".counters");
  in.expectCount(prefix + ".counters", 7, counters.size());
  const auto energies = in.reals(prefix + ".energies");
  in.expectCount(prefix + ".energies", 6, energies.size());
  if (counters[5] != threads_) {
    // The model may not change on restart, so the way to the checkpoint's count is the
    // environment (solid.threads: 0 takes OpenMP's default).
    in.fail(prefix + ".counters",
            "the run was checkpointed with " + std::to_string(counters[5]) + " threads, this one has " +
                std::to_string(threads_) + " (its sums depend on the count: continue it on " +
                std::to_string(counters[5]) + ", e.g. with OMP_NUM_THREADS=" + std::to_string(counters[5]) +
                " if solid.threads is 0)");
  }
  if ((in.integer(prefix + ".has_contact") != 0) != static_cast<bool>(contact_)) {
    in.fail(prefix + ".has_contact", "contact is on in one of the two runs only");
  }
  // Nodes duplicated on a constrained boundary brought constraints of their own.
  std::vector<Constraint> constraints = in.records<Constraint>(prefix + ".constraints");
  for (const auto &c : constraints) {
    if (c.function < -1 || c.function >= static_cast<int>(velocityFunctions_.size())) {
      in.fail(prefix + ".constraints", "a constraint names velocity condition " + std::to_string(c.function) +
                                           " of " + std::to_string(velocityFunctions_.size()));
    }
  }
  std::vector<std::array<int, 3>> triangles = in.records<std::array<int, 3>>(prefix + ".triangles");
  in.expectCount(prefix + ".triangles", topo_.triangles.size(), triangles.size());

  time_ = times[0];
  fixedTimeStep_ = times[1];
  stableTimeStep_ = times[2];
  elementTimeStep_ = times[3];
  lastTimeStep_ = times[4];
  minimumMass_ = times[5];
  steps_ = counters[0];
  started_ = counters[1] != 0;
  surfaceDirty_ = counters[2] != 0;
  nodesDuplicated_ = counters[3] != 0;
  fragmentsDirty_ = counters[4] != 0;
  topo_.version = static_cast<std::uint64_t>(counters[6]);
  crackTopology_.reset(); // the crack graph is rebuilt from the topology
  crackTopologyVersion_ = ~std::uint64_t{0};
  crackMeasuredAt_ = ~std::uint64_t{0};
  externalWork_ = energies[0];
  dampingDissipated_ = energies[1];
  initialEnergy_ = energies[2];
  constraintWork_ = energies[3];
  erodedEnergy_ = energies[5];
  X_ = in.reals(prefix + ".reference_positions");
  x_ = in.reals(prefix + ".positions");
  v_ = in.reals(prefix + ".velocities");
  force_ = in.reals(prefix + ".forces");
  mass_ = in.reals(prefix + ".masses");
  invMass_ = in.reals(prefix + ".inverse_masses");
  const std::size_t dofs = 2 * mass_.size();
  in.expectCount(prefix + ".positions", dofs, x_.size());
  in.expectCount(prefix + ".velocities", dofs, v_.size());
  in.expectCount(prefix + ".reference_positions", dofs, X_.size());
  in.expectCount(prefix + ".forces", dofs, force_.size());
  in.expectCount(prefix + ".inverse_masses", dofs, invMass_.size());
  // What the mesh fixes keeps its size over a run: read back, it must have the built model's.
  const auto same = [&](const std::string &name, auto &member) {
    using Element = typename std::decay_t<decltype(member)>::value_type;
    std::vector<Element> loaded;
    if constexpr (std::is_same_v<Element, double>) {
      loaded = in.reals(prefix + "." + name);
    } else {
      loaded = in.records<Element>(prefix + "." + name);
    }
    in.expectCount(prefix + "." + name, member.size(), loaded.size());
    member = std::move(loaded);
  };
  const auto sameNested = [&](const std::string &name, auto &member) {
    using Element = typename std::decay_t<decltype(member)>::value_type::value_type;
    auto loaded = in.nested<Element>(prefix + "." + name);
    in.expectCount(prefix + "." + name, member.size(), loaded.size());
    member = std::move(loaded);
  };
  same("inverse_shape", inverseShape_);
  same("volume", volume_);
  same("inverse_radius3", inverseRadius3_);
  same("material", material_);
  same("lame", lame_);
  same("stress", stress_);
  same("edge_triangle", topo_.edgeTriangle);
  same("edge_local", topo_.edgeLocal);
  same("triangle_edge", topo_.triangleEdge);
  same("edge_interface", topo_.edgeInterface);
  same("boundary_edge_group", topo_.boundaryEdgeGroup);
  same("triangle_fragment", triangleFragment_);
  same("eroded", eroded_);
  sameNested("group_faces", topo_.groupFaces);
  sameNested("mesh_node_groups", topo_.meshNodeGroups);
  topo_.meshNode = in.records<int>(prefix + ".mesh_node");
  constrainedDof_ = in.records<char>(prefix + ".constrained_dof");
  topo_.triangles = std::move(triangles);
  topo_.nodeTriangles = in.nested<int>(prefix + ".node_triangles");
  interfaces_.restore(in.records<CohesiveInterface>(prefix + ".interfaces"), energies[4]);
  erodedNodes_ = in.records<int>(prefix + ".eroded_nodes");
  constraints_ = std::move(constraints);
  const std::size_t nodes = mass_.size();
  in.expectCount(prefix + ".mesh_node", nodes, topo_.meshNode.size());
  in.expectCount(prefix + ".constrained_dof", dofs, constrainedDof_.size());
  in.expectCount(prefix + ".node_triangles", nodes, topo_.nodeTriangles.size());
  // Indices that the steps follow must point inside the arrays they index.
  const auto inside = [&](const std::string &name, long long value, std::size_t size) {
    if (value < 0 || static_cast<std::size_t>(value) >= size) {
      in.fail(prefix + "." + name,
              "an index " + std::to_string(value) + " outside [0, " + std::to_string(size) + ")");
    }
  };
  for (const auto &tri : topo_.triangles) {
    for (const int n : tri) {
      inside("triangles", n, nodes);
    }
  }
  for (const int m : topo_.meshNode) {
    inside("mesh_node", m, topo_.meshNodeGroups.size());
  }
  for (const auto &fan : topo_.nodeTriangles) {
    for (const int t : fan) {
      inside("node_triangles", t, topo_.triangles.size());
    }
  }
  for (const auto &face : interfaces_) {
    inside("interfaces", face.edge, topo_.edgeTriangle.size());
    // An inner edge, with its two sides' triangles and local edges (the faces read their nodes there).
    for (int side = 0; side < 2; ++side) {
      inside("edge_triangle", topo_.edgeTriangle[face.edge][side], topo_.triangles.size());
      inside("edge_local", topo_.edgeLocal[face.edge][side], 3);
    }
  }
  for (const int i : topo_.edgeInterface) {
    if (i >= 0) {
      inside("edge_interface", i, interfaces_.size());
    }
  }
  interfaces_.relinkAll(topo_.edges());
  for (const int n : erodedNodes_) {
    inside("eroded_nodes", n, nodes);
  }
  for (const auto &c : constraints_) {
    inside("constraints", c.dof, dofs);
  }
  surfaceLoads_.restoreState(in, prefix, topo_.triangles.size(), interfaces_.size());
  for (auto &buffer : threadForces_) {
    buffer.assign(x_.size(), 0.0);
  }
  debris_.clear();
  if (contact_) {
    contact_->restoreState(in, prefix + ".contact");
  }
}

} // namespace blast::solid
