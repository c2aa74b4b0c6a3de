#pragma once
// The combined finite/discrete element solid (paper Sections 2 and 4.3; Munjiza 2004): linear
// triangles with finite-strain kinematics (F from the current and reference edges, so rigid
// rotations are exact), a co-rotational Hooke law, lumped masses and explicit central differences
// (kick-drift-kick form, so kinetic energy sits on full steps), plane strain or axisymmetric;
// extrinsic cohesive cracks inserted on element edges by a Rankine criterion with node
// duplication after Pandolfi & Ortiz (2002); frictional contact of free faces (ContactModel).
//
// Use without YAML:
//   SolidModel model(Mesh::rectangle(0, 0, 1, 0.1, 100, 10), settings);
//   model.addVelocityCondition(VelocityCondition::fixed("left"));
//   model.addPressure({"right", [](double t, int) { return 1e6 * t / 1e-3; }});
//   model.advanceTo(1e-3);
//   auto energy = model.energies();
// Node ids grow when cracks duplicate nodes; triangles keep their ids (those of the mesh).
#include "blast/io/RestartFile.h"
#include "blast/solid/BoundaryConditions.h"
#include "blast/solid/CohesiveInterfaces.h"
#include "blast/solid/CorotationalTriangle.h"
#include "blast/solid/CrackNetwork.h"
#include "blast/solid/CrackTopology.h"
#include "blast/solid/EnergyBalance.h"
#include "blast/solid/Mesh.h"
#include "blast/solid/SolidSettings.h"
#include "blast/solid/SurfaceLoads.h"
#include "blast/solid/Topology.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace blast::solid {

class ContactModel;

// Mass, centre of mass and velocity of a connected body (triangles joined by unbroken edges).
struct FragmentSummary {
  double mass = 0.0;                // kg (per metre of thickness in plane strain)
  std::array<double, 2> center{};   // m
  std::array<double, 2> velocity{}; // m/s, of the centre of mass
  std::size_t triangles = 0;
};

class SolidModel {
public:
  SolidModel(Mesh mesh, SolidSettings settings);
  ~SolidModel();
  SolidModel(const SolidModel &) = delete;
  SolidModel &operator=(const SolidModel &) = delete;
  SolidModel(SolidModel &&) noexcept;
  SolidModel &operator=(SolidModel &&) noexcept;

  // --- set-up (before the first step; throws blast::Error naming an unknown boundary) ---
  void addVelocityCondition(const VelocityCondition &condition);
  void addPressure(const PressureCondition &condition);
  void addTraction(const TractionCondition &condition);
  // Pressure on both faces of every failed edge, by index into crackNetwork().faces (the gas in
  // the cracks). Evaluated every step; pass an empty function to remove it.
  void setCrackPressure(FacePressure pressure);
  // Initial velocity of every node (rigid motion of the body), m/s.
  void setVelocity(double vx, double vy);
  void setNodeVelocity(std::size_t node, double vx, double vy);
  // A fixed step (s), at most the stable step (throws blast::Error above it); 0 returns to the
  // automatic stable step. When cracks later lower the stable step, the smaller one is used.
  void setTimeStep(double dt);
  // Moves every node to X + u(X) and re-evaluates the forces (patch tests, prestress); velocities
  // are unchanged.
  void setDisplacement(const std::function<std::array<double, 2>(double x, double y)> &displacement);
  // Re-evaluates the nodal forces of the current state (forces()) without stepping.
  void updateForces();
  // Re-reads the pressure functions (boundary and crack) at the current state and replaces their
  // forces, the others kept: after a coupling changes what they return, the next step then carries
  // the new pressures over all of it (its first half-kick too), so each face's work over the step
  // is that pressure times the volume it sweeps.
  void reloadPressures();

  // --- time stepping ---
  // One step of the current time step; returns it (s).
  double step();
  // Steps until time() >= t (the last step is shortened to land on t).
  void advanceTo(double t);
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] long steps() const { return steps_; }
  [[nodiscard]] double timeStep() const;
  // Stable step bound before the safety factor: min over elements of h/c_p, and 2/omega of the
  // cohesive and contact springs (s).
  [[nodiscard]] double criticalTimeStep() const;

  // --- state ---
  [[nodiscard]] std::size_t nodeCount() const { return mass_.size(); }
  [[nodiscard]] std::size_t triangleCount() const { return topo_.triangles.size(); }
  [[nodiscard]] std::span<const double> positions() const { return x_; }  // x0, y0, ...
  [[nodiscard]] std::span<const double> velocities() const { return v_; } // at time()
  [[nodiscard]] std::span<const double> referencePositions() const { return X_; }
  [[nodiscard]] std::span<const double> masses() const { return mass_; }  // lumped, kg
  [[nodiscard]] std::span<const double> forces() const { return force_; } // last nodal forces, N
  [[nodiscard]] std::span<const std::array<int, 3>> triangles() const { return topo_.triangles; }
  // The mesh node each current node was duplicated from.
  [[nodiscard]] std::span<const int> meshNodes() const { return topo_.meshNode; }
  [[nodiscard]] const Mesh &mesh() const { return mesh_; }
  [[nodiscard]] const SolidSettings &settings() const { return settings_; }
  // OpenMP threads the steps use (SolidSettings::threads, or the OpenMP default; 1 below 4000
  // triangles).
  [[nodiscard]] int threads() const { return threads_; }
  // Cauchy stress of each triangle (xx, yy, xy, zz), Pa; zz is the out-of-plane / hoop stress.
  [[nodiscard]] std::vector<std::array<double, 4>> stresses() const;
  // Damage of each triangle: the largest damage of its failed edges (0 intact, 1 separated).
  [[nodiscard]] std::vector<double> triangleDamage() const;
  [[nodiscard]] EnergyBalance energies() const;

  // --- boundaries ---
  [[nodiscard]] int boundaryGroup(const std::string &name) const; // -1 when absent
  // The faces of a boundary now (current node ids, material on the left of b - a).
  [[nodiscard]] std::vector<std::array<int, 2>> boundaryFaces(const std::string &name) const;
  // Area enclosed by a closed boundary chain (e.g. the borehole), m^2, from the current positions.
  [[nodiscard]] double enclosedArea(const std::string &name) const;
  // Chamber volume of a closed boundary: area x thickness (plane strain) or the revolved
  // volume 2 pi r_centroid x area (axisymmetric), m^3.
  [[nodiscard]] double enclosedVolume(const std::string &name) const;
  // Reaction force of the constraints on a boundary's nodes, N (sum over its constrained nodes).
  [[nodiscard]] std::array<double, 2> reactionForce(const std::string &name) const;
  // What the pressure loads did so far on each face of a boundary (by the face index that the
  // pressure functions receive) and the crack pressure on each crack face (by failed-edge id, both
  // sides): the shares of externalWork each face's gas gave, and the volume it swept while loaded.
  [[nodiscard]] std::vector<PressureWork> pressureWork(const std::string &boundary) const;
  [[nodiscard]] std::vector<PressureWork> crackPressureWork() const;
  // Resultant of the applied pressure/traction loads on a boundary at the last step, N.
  [[nodiscard]] std::array<double, 2> appliedLoad(const std::string &name) const;

  // --- fracture and fragments ---
  [[nodiscard]] std::size_t failedEdgeCount() const { return interfaces_.size(); }
  // The cracks, measured at the current positions. The reference stays valid, its values those of
  // the last call, until the model is destroyed; call again after a step.
  [[nodiscard]] const CrackNetwork &crackNetwork() const;
  // Boundary groups that crackNetwork orders a crack's faces from, by preference (a coupling's
  // chamber walls: the gas enters a crack there, whichever boundary it touched first).
  void setCrackOrigins(std::vector<int> groups);
  // Fragment id of each triangle (connected over edges that are not fully separated).
  [[nodiscard]] const std::vector<int> &triangleFragments() const { return triangleFragment_; }
  [[nodiscard]] std::vector<FragmentSummary> fragments() const;
  [[nodiscard]] const ContactModel *contact() const { return contact_.get(); }
  // Debris removed by erosion (SolidSettings::erosionJacobian): a flag per triangle, and their count.
  [[nodiscard]] std::span<const char> erodedTriangles() const { return eroded_; }
  [[nodiscard]] std::size_t erodedTriangleCount() const { return erodedNodes_.size() / 3; }

  // The whole state between two steps (nodes, duplicated ones included, the topology, the cohesive
  // interfaces, the load and constraint accounts, the contact, erosion and the energy books) under
  // entries "<prefix>.*" of a restart file. A model built from the same input with the same loads
  // and conditions, given it, continues bit for bit (with the same thread count). Time functions
  // and pressure callbacks are the model's, not state: they are not saved.
  void saveState(io::RestartWriter &out, const std::string &prefix) const;
  void restoreState(const io::RestartReader &in, const std::string &prefix);

private:
  struct Constraint {
    int dof = -1;               // 2 * node + component
    int function = -1;          // index into velocityFunctions_
    double previousForce = 0.0; // total force on the dof at the start of the step
    double previousVelocity = 0.0;
    double halfVelocity = 0.0;
  };

  double stepWith(double dt);
  void computeReferenceGeometry();
  void recomputeMasses();
  void computeForces(bool accumulateWork);
  struct Inversion {
    double jacobian = std::numeric_limits<double>::infinity(); // smallest in-plane det F
    std::size_t triangle = 0;
  };
  template <bool Axisymmetric, bool StoreStress>
  Inversion elementForces(std::size_t begin, std::size_t end, double *force);
  // `replace`: the state has not moved since the last evaluation; swap the loads' old forces for new.
  void loadForces(bool accumulateWork, bool replace);
  void applyConstraints(double time);
  void kick(double halfStep);
  bool insertCracks();
  // An interface on edge e (a failing edge, or a joint's); its end nodes, to be copied, go to `ends`.
  void openInterface(int e, bool joint, std::vector<std::array<int, 2>> &ends);
  void cutJoints();
  // Each end's tributary area of a new interface between nodes a and b (reference length0).
  [[nodiscard]] std::array<double, 2> endWeights(int a, int b, double length0) const;
  void duplicateNode(int node);
  void updateFragments();
  void updateContactSurface();
  void updateTimeStep();
  [[nodiscard]] double planeJacobian(std::size_t t) const;
  [[nodiscard]] std::string invertedMessage(std::size_t t, double jacobian, const std::string &why) const;
  [[nodiscard]] bool isFreeDebris(std::size_t t) const;
  void collectDebris();
  void erodeDebris();
  void freezeErodedNodes();
  // Deformation gradient, rotation and co-rotational strain of triangle t (the queries' shared
  // kinematics; the force kernel keeps its own inlined copy for speed).
  [[nodiscard]] CorotationalTriangle corotational(std::size_t t) const; // of triangle t now
  [[nodiscard]] double elementStrainEnergy(std::size_t t) const;
  [[nodiscard]] std::array<int, 2> edgeNodes(int triangle, int local) const;
  [[nodiscard]] SurfaceLoads::State loadState() const;

  Mesh mesh_;
  SolidSettings settings_;
  double time_ = 0.0;
  long steps_ = 0;
  bool started_ = false;
  double fixedTimeStep_ = 0.0;
  double stableTimeStep_ = 0.0;
  double elementTimeStep_ = 0.0;

  // nodes (interleaved x, y)
  std::vector<double> X_, x_, v_, force_, mass_, invMass_;
  std::vector<std::vector<double>> threadForces_;
  std::vector<char> constrainedDof_;
  // triangles
  std::vector<std::array<double, 4>> inverseShape_; // reference edge matrix inverse
  std::vector<double> volume_;                      // reference volume (area x thickness or 2 pi R area)
  std::vector<double> inverseRadius3_;              // 1 / (3 R_centroid) (axisymmetric)
  std::vector<int> material_;
  std::vector<std::array<double, 3>> lame_;   // lambda, mu, rho per material
  std::vector<std::array<double, 3>> stress_; // Cauchy xx, yy, xy (when fracture is on)
  Topology topo_;
  CohesiveInterfaces interfaces_{FractureSettings{}}; // set once the fracture settings are checked
  std::vector<int> triangleFragment_;
  // loads and constraints
  SurfaceLoads surfaceLoads_;
  std::vector<TimeFunction> velocityFunctions_;
  std::vector<Constraint> constraints_;
  std::unique_ptr<ContactModel> contact_;
  // What crackNetwork() returns: which faces form which crack, extended when an edge fails or a
  // node splits (topo_.version counts both), and the faces' geometry, measured in place (a copy of
  // thousands of faces per call was ~4 % of a coupled run's crack update at 300 us) once per state:
  // forceEvaluations_ counts the force evaluations, the only way positions and the interfaces'
  // damage move on (a coupled run asks at each record and again at the next macro step's start).
  std::uint64_t forceEvaluations_ = 0;
  mutable std::uint64_t crackMeasuredAt_ = ~std::uint64_t{0}; // forceEvaluations_ when measured
  mutable std::uint64_t crackTopologyVersion_ = ~std::uint64_t{0};
  mutable CrackTopology crackTopology_;
  std::vector<int> crackOrigins_;
  // energy bookkeeping
  double externalWork_ = 0.0, dampingDissipated_ = 0.0, initialEnergy_ = 0.0;
  double constraintWork_ = 0.0;
  double lastTimeStep_ = 0.0;
  bool surfaceDirty_ = false;
  bool nodesDuplicated_ = false;
  bool fragmentsDirty_ = false;
  int threads_ = 1;
  double minimumMass_ = 0.0;
  std::vector<char> flagged_;          // insertion candidates (scratch)
  std::vector<double> springRowBound_; // per node, the cohesive and contact springs' row bound (scratch)
  std::vector<char> eroded_;           // per triangle
  std::vector<int> erodedNodes_;
  std::vector<std::size_t> debris_; // free debris to erode at the end of the step
  double erodedEnergy_ = 0.0;
};

} // namespace blast::solid
