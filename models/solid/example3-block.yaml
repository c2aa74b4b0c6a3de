# Paper Example 3 (Section 4.3): a 2 m x 2 m concrete block, 1 m thick (plane strain), with a
# 1 m x 1 cm borehole slot in its middle, about 4500 linear triangles refined at the borehole,
# Table 3 concrete. Here the borehole pressure is PRESCRIBED (solid only, no gas coupling): an
# illustrative detonation-like history that rises to 50 MPa in 20 us and decays over 2 ms
# (the paper's coupled pressure starts at 10 GPa and falls by orders of magnitude within ~0.1 ms,
# Figs. 21-22; a prescribed 10 GPa for milliseconds would crush the whole block).
title: Example 3 block, prescribed borehole pressure
solid:
  analysis: plane_strain       # plane_strain | axisymmetric
  thickness: 1.0               # m
  mesh:
    block:
      origin: [0.0, 0.0]       # m, lower-left corner; boundaries left, right, bottom, top
      width: 2.0               # m
      height: 2.0              # m
      size: 0.087              # m, far-field element size (about 4500 triangles in all)
      refinement_distance: 0.5 # m over which the size grows from the slot's to the far field's
      slots:
        - name: borehole       # boundary group of the slot's faces
          center: [1.0, 1.0]   # m
          width: 0.01          # m
          height: 1.0          # m
          size: 0.01           # m, element size at the slot
  material:                    # paper Table 3
    density: 2400.0            # kg/m^3
    youngs_modulus: 2.0e10     # Pa
    poisson_ratio: 0.1         # 1
  fracture:
    tensile_strength: 1.0e6    # Pa (Table 3 f_t)
    fracture_energy: 110.0     # J/m^2 (Table 3 G_f)
    softening: linear          # linear | bilinear (Petersson)
    initiation: principal_stress # principal_stress | edge_traction
    penalty_factor: 10.0       # 1: cohesive penalty = factor x 2.5 mu / edge length
    check_interval: 1          # steps between crack insertion checks
  contact:
    # On: crack and fragment faces handed over to contact (cohesive faces keep their own pair
    # penalty). Split nodes at crack mouths/junctions are paired with their twins' faces only along
    # the crack, and pairs exposed already deep get an allowance (ContactModel), so the energy
    # balance holds (< 0.5 % to 2 ms).
    enabled: true
    penalty_factor: 10.0       # 1: contact penalty = factor x E
    friction: 0.6              # 1 (Coulomb)
  mass_damping: 0.0            # 1/s
  time_step_safety: 0.5        # fraction of the stable step
  boundary_conditions:
    - boundary: bottom
      type: roller             # fixed | roller | velocity | pressure | traction
      normal: y                # the fixed component of a roller
    - boundary: borehole
      type: pressure
      pressure:                # Pa; a number or a table {time: [s], value: [Pa]}
        time:  [0.0, 2.0e-5, 1.0e-4, 3.0e-4, 6.0e-4, 1.0e-3, 2.0e-3]
        value: [0.0, 5.0e7,  2.5e7,  8.0e6,  3.0e6,  1.0e6,  0.0]
solver:
  end_time: 2.0e-3             # s
output:
  interval: 2.0e-5             # s between history records
  snapshot_interval: 1.0e-4    # s between VTU snapshots
