// Example 2's gun and bullet (paper Section 4.2, Fig. 11) as an axisymmetric mesh: x is the
// radius r, y the axis z (m). blastfdem meshes this file with Gmsh (`solid.mesh.file`).
//
// The paper gives the explosive compartment (295 cm^3), the total volume (1913 cm^3) and the
// bullet's mass (18 kg); the bore and the gun's walls are not printed, so chosen here as in the
// lumped model (models/example2-projectile.yaml): a bore of radius 50 mm (area 7.854e-3 m^2), so
// the bullet's base starts 295e-6 / 7.854e-3 = 37.56 mm from the breech and leaves the muzzle after
// 0.2060 m of travel. The bullet is a steel cylinder filling the bore, 0.29195 m long
// (18 kg / (7850 kg/m^3 x 7.854e-3 m^2)); its front part stands out of the muzzle. The gun's wall
// is 40 mm thick, its breech block 40 mm.
R = 0.05;              // bore radius
L0 = 295.0e-6 / (Pi * R^2); // breech to the bullet's base
Lm = L0 + 0.2060;      // breech to the muzzle
Lb = 18.0 / (7850.0 * Pi * R^2); // bullet length
Ro = 0.09;             // gun's outer radius
Lbr = 0.04;            // breech block
h = 0.0125;            // element size (paper: 41 + 8 quadrilaterals)

// The gun (material outside the bore and behind the breech).
Point(1) = {0, -Lbr, 0, h};
Point(2) = {Ro, -Lbr, 0, h};
Point(3) = {Ro, Lm, 0, h};
Point(4) = {R, Lm, 0, h};
Point(5) = {R, 0, 0, h};
Point(6) = {0, 0, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 6};
Line(6) = {6, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};

// The bullet.
Point(11) = {0, L0, 0, h};
Point(12) = {R, L0, 0, h};
Point(13) = {R, L0 + Lb, 0, h};
Point(14) = {0, L0 + Lb, 0, h};
Line(11) = {11, 12};
Line(12) = {12, 13};
Line(13) = {13, 14};
Line(14) = {14, 11};
Curve Loop(2) = {11, 12, 13, 14};
Plane Surface(2) = {2};

Physical Curve("breech_back") = {1};
Physical Curve("gun_outside") = {2, 3};
Physical Curve("bore") = {4, 5};          // bore wall and breech face: the gas chamber's wall
Physical Curve("gun_axis") = {6};
Physical Curve("bullet_base") = {11};     // the piston that closes the chamber
Physical Curve("bullet_side") = {12};
Physical Curve("bullet_front") = {13};
Physical Curve("bullet_axis") = {14};
Physical Surface("gun") = {1};
Physical Surface("bullet") = {2};
