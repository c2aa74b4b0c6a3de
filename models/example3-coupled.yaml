title: Example 3, nitroglycerin in the borehole of a concrete block, gas and solid coupled (paper Section 4.3)
# The paper's 2 m x 2 m concrete block (Table 3), plane strain, 1 m thick, with a 1 m x 1 cm
# borehole in its middle; nitroglycerin (Table 4) fills the bottom 0.526 m of the borehole
# (1600 kg/m^3 x 0.526 m x 0.01 m x 1 m = 8.416 kg, Table 4's M_exp) and detonates in 400 cells
# at 7580 m/s from the bottom (the column is consumed at 69.4 us). The gas fills the borehole and
# the cracks that open on it within the effective zone, each crack a chamber of its own fed through
# a conduit along the crack; cracks that leave the zone vent to the atmosphere. Values the paper leaves open, chosen here:
#  - the effective zone (Fig. 19 shows it, without numbers): a rectangle 0.25 m around the borehole;
#  - the explosion state: Table 4's T_exp = 3300 K with Table 2's R = 264 J/(kg K) (Table 4 is
#    inconsistent with Eq. 13: 10 GPa at 1600 kg/m^3 and 3300 K needs R = 344 J/(kg K));
#  - the Darcy friction of the crack conduits, 0.02 (a rough slit);
#  - the air in the borehole at 1 atm, 300 K, carried by the products' EOS (a rho^(b-1) ~ 0).
eos:
  set: nitroglycerin       # models/eos/nitroglycerin.yaml: Eq. (13), gamma 1.15, a 10.99e-10, b 4
flow_mode: consistent
chambers:
  - name: borehole
    volume_from: solid     # the volume the borehole boundary of the solid encloses
    pressure: 101325.0     # Pa, the air before detonation
    temperature: 300.0     # K
  - name: atmosphere
    reservoir: true
    pressure: 101325.0
    temperature: 300.0
charges:
  - chamber: borehole
    mass: 8.416            # kg (Table 4)
    temperature: 3300.0    # K (Table 4)
    time: 0.0
    column: {length: 0.526, velocity: 7580.0, cells: 400}
solid:
  analysis: plane_strain
  thickness: 1.0               # m
  mesh:
    block:
      origin: [0.0, 0.0]       # m; boundaries left, right, bottom, top
      width: 2.0
      height: 2.0
      size: 0.087              # m, far field (about 4500 triangles in all, paper: 4535)
      refinement_distance: 0.5 # m
      slots:
        - name: borehole
          center: [1.0, 1.0]
          width: 0.01
          height: 1.0
          size: 0.01
  material:                    # Table 3
    density: 2400.0
    youngs_modulus: 2.0e10
    poisson_ratio: 0.1
  fracture:
    tensile_strength: 1.0e6    # Table 3 f_t
    fracture_energy: 110.0     # Table 3 G_f
    softening: bilinear        # the paper's Rankine bilinear softening
    initiation: principal_stress
  contact:
    enabled: true
    penalty_factor: 10.0
    friction: 0.6
  time_step_safety: 0.5
  boundary_conditions:
    - boundary: bottom
      type: roller
      normal: y
coupling:
  splitting: strang            # lie | strang
  solid_steps_per_macro_step: 1
  loading: coupled             # coupled (the paper's proposed algorithm) | held (ref. [15])
  held_pressure: 1.0e10        # Pa, with `held`: Table 4's P_exp on the borehole wall until
  held_until: -1.0             # s, the end of detonation (-1: the last cell's time)
  crack_update_interval: 1
  chambers:
    - chamber: borehole
      boundary: borehole
      cracks: conduits         # conduits (each crack a chamber + a conduit through it) | lumped | none
      vent_to: atmosphere
      crack_friction: 0.02     # Darcy f of the crack conduits and vents
      effective_zone:
        rectangle: {lower: [0.745, 0.25], upper: [1.255, 1.75]}
solver:
  end_time: 1.5e-2             # s
  relative_tolerance: 1.0e-6
  absolute_tolerance: 1.0e-8
output:
  interval: 1.0e-6             # s
  snapshot_interval: 5.0e-5    # s
