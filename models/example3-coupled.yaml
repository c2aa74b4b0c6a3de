title: Example 3, nitroglycerin in the borehole of a concrete block, gas and solid coupled (paper Section 4.3)
# The paper's 2 m x 2 m concrete block (Table 3), plane strain, 1 m thick, with a 1 m x 1 cm
# borehole in its middle; nitroglycerin (Table 4) fills the bottom 0.526 m of the borehole
# (1600 kg/m^3 x 0.526 m x 0.01 m x 1 m = 8.416 kg, Table 4's M_exp) and detonates in 400 cells
# at 7580 m/s from the bottom (the column is consumed at 69.4 us). The gas fills the borehole and
# the cracks that open on it within the effective zone, each crack a chamber of its own fed through
# a conduit along the crack; cracks that leave the zone vent to the atmosphere. Values the paper leaves open, chosen here:
#  - the effective zone (Fig. 19 shows it, without numbers): a rectangle 0.25 m around the borehole;
#  - the explosion state: Table 4's rho_exp = 1600 kg/m^3 and P_exp = 10 GPa (the pressure loads
#    the walls), so T = 4303 K with Table 2's R = 264 J/(kg K). Table 4 is inconsistent with
#    Eq. (13): 10 GPa at 1600 kg/m^3 and 3300 K needs R = 344 J/(kg K); with R = 264, 3300 K gives
#    7.67 GPa (models/example3-borehole.yaml has the numbers);
#  - the Darcy friction of the crack conduits, 0.02 (a rough slit);
#  - the air in the borehole at 1 atm, 300 K, carried by the products' EOS (a rho^(b-1) ~ 0).
eos:
  set: nitroglycerin       # models/eos/nitroglycerin.yaml: Eq. (13), gamma 1.15, a 10.99e-10, b 4
flow_mode: consistent
chambers:
  # The borehole slot of the solid holds two chambers: the explosive column (bottom 0.526 m, with
  # a clearance of 0.1 mm = 1e-6 m^3 of air, since a chamber needs gas before its first cell) and
  # the air gap above it. The explosive not yet detonated separates them until the last cell; then
  # the products expand into the gap (the pressure drop of Fig. 22).
  - name: column
    volume_from: solid     # the part of the borehole boundary below y = 1.0261 m
    pressure: 101325.0     # Pa, the clearance's air
    temperature: 300.0     # K
  - name: gap
    volume_from: solid     # the part above
    pressure: 101325.0
    temperature: 300.0
  - name: atmosphere
    reservoir: true
    pressure: 101325.0
    temperature: 300.0
conduits:
  - name: column_top
    from: column
    to: gap
    inlet_area: 0.01       # m^2, the borehole's section (1 cm x 1 m)
    length: 0.5            # m, from the column's middle to the gap's
    hydraulic_diameter: 0.02 # m, a slit 1 cm wide: 2 w
    friction: 0.0
    opens_on: nitroglycerin_detonated
charges:
  - name: nitroglycerin
    chamber: column
    mass: 8.416            # kg (Table 4)
    density: 1600.0        # kg/m^3 (Table 4's rho_exp): the explosive occupies its volume
    pressure: 1.0e10       # Pa (Table 4's P_exp): the explosion state is (density, pressure)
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
  # The macro step adapts: up to 8 solid steps while the driven chambers' pressures move by less
  # than 5 % of the largest one per macro step (the detonation cells hold it at one cell's interval,
  # ~1 solid step; late in the run the gas advances ~1 us at a time). Against k = 1 over the first
  # millisecond: the borehole's pressure within 4.5 %, the validation 109 s instead of 141 s.
  max_solid_steps_per_macro_step: 8
  macro_step_pressure_change: 0.05
  loading: coupled             # coupled (the paper's proposed algorithm) | held (ref. [15])
  held_pressure: 1.0e10        # Pa, with `held`: Table 4's P_exp on the borehole wall until
  held_until: -1.0             # s, the end of detonation (-1: the last cell's time)
  crack_update_interval: 1
  chambers:
    - chamber: column
      boundary: borehole
      part: {axis: y, max: 1.0261} # m: the column's top (0.5 + 0.526) and the clearance
      # The products load the wall where the front has passed (the explosive ahead is still solid).
      front: {axis: y, from: 0.5, to: 1.026, velocity: 7580.0, time: 0.0}
      cracks: conduits         # conduits (each crack a chamber + a conduit through it) | lumped | none
      vent_to: atmosphere
      crack_friction: 0.02     # Darcy f of the crack conduits and vents
      effective_zone:
        rectangle: {lower: [0.745, 0.25], upper: [1.255, 1.75]}
    - chamber: gap
      boundary: borehole
      part: {axis: y, min: 1.0261}
      cracks: conduits
      vent_to: atmosphere
      crack_friction: 0.02
      effective_zone:
        rectangle: {lower: [0.745, 0.25], upper: [1.255, 1.75]}
solver:
  end_time: 1.5e-2             # s
  relative_tolerance: 1.0e-6
  absolute_tolerance: 1.0e-8
  # The crack chambers' small masses make the gas's steps Newton-bound: stages started from the
  # extrapolated interpolant take the gas to 3 ms in 31 679 steps and 7232 Jacobians instead of
  # 146 657 and 124 376 (its time 17.4 s instead of 91.6 s).
  newton_predictor: extrapolated
output:
  interval: 1.0e-6             # s
  snapshot_interval: 5.0e-5    # s
