#pragma once
// Everything a SolidModel needs besides its mesh and boundary conditions. SI units.
#include "blast/solid/CohesiveLaw.h"
#include "blast/solid/ElasticMaterial.h"
#include "blast/solid/JointPath.h"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace blast::solid {

enum class Analysis { PlaneStrain, Axisymmetric }; // axisymmetric: x is the radius r >= 0, y the axis z

// Where a crack is inserted. EdgeTraction: an edge fails when the normal traction n.sigma.n (or
// the mixed-mode index) of the stress averaged from its two triangles reaches f_t. PrincipalStress:
// when the larger principal stress of that averaged stress reaches f_t, the edge of the triangle
// best aligned with the principal plane fails; on unstructured meshes this removes most of the
// mesh-orientation bias (no edge is exactly normal to sigma_1), e.g. about +30 % on the Brazilian
// test with EdgeTraction.
enum class Initiation { EdgeTraction, PrincipalStress };

struct FractureSettings {
  bool enabled = false;
  double tensileStrength = 0.0; // f_t, Pa
  double fractureEnergy = 0.0;  // G_f, J/m^2
  double shearStrength = 0.0;   // Pa; > 0 enables mixed-mode insertion and shear opening
  Softening softening = Softening::Linear;
  // Initial cohesive penalty stiffness = penaltyFactor * 2.5 mu / (edge length), mu the larger shear
  // modulus of the edge's two triangles (2.5 mu = E at nu = 0.25); it sets the end of the stiff
  // initial branch f_t / stiffness (a small fraction of the critical opening).
  double penaltyFactor = 10.0; // 1
  int checkInterval = 1;       // steps between insertion checks
  Initiation initiation = Initiation::PrincipalStress;
  // Steps between updates of the fragments and the contact surface after separations (each
  // update re-searches contact over the whole surface).
  int surfaceUpdateInterval = 10;
};

struct ContactSettings {
  bool enabled = false;
  double penaltyFactor = 10.0; // normal penalty = penaltyFactor * E (Pa, per unit face length)
  double friction = 0.0;       // Coulomb coefficient, 1
  double searchBuffer = 0.0;   // m; 0: a fifth of the smallest element size
};

struct SolidSettings {
  Analysis analysis = Analysis::PlaneStrain;
  double thickness = 1.0;                                 // m (plane strain)
  ElasticMaterial material;                               // default material of every triangle
  std::map<std::string, ElasticMaterial> regionMaterials; // by region group name (optional)
  FractureSettings fracture;
  ContactSettings contact;
  // Pre-existing cracks, cut before the run (JointPath): without cohesion, with or without fracture.
  std::vector<Joint> joints;
  double massDamping = 0.0;                // alpha in f = -alpha m v, 1/s
  std::array<double, 2> gravity{0.0, 0.0}; // m/s^2
  double timeStepSafety = 0.5;             // fraction of the stable step, (0, 1]
  // Debris erosion: a free fragment of one triangle whose area ratio det F falls to this is removed
  // (its nodes stop, its faces leave contact and the cracks, its energy is booked as eroded). Debris
  // colliding at hundreds of m/s in a crushed zone turns inside out within a few steps, which a
  // three-node triangle cannot represent. 0: never; a triangle turning inside out stops the run.
  double erosionJacobian = 0.0; // [0, 1)
  int threads = 0;              // OpenMP threads; 0: the OpenMP default
};

} // namespace blast::solid
