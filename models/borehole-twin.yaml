title: A borehole in a concrete square, gas and solid coupled, for a twin calibration of the effective zone
# A small coupled model that runs in about a second: a 40 mm hole in the middle of a 0.6 m
# square of Table 3's concrete, plane strain, 1 m thick, cut by four joints from the hole to the
# edges. A decoupled charge (its products at 1600 kg/m^3 and 10 GPa take a tenth of the hole,
# 187 MPa once they fill it) loads the wall; the joints open, the gas enters them as crack
# chambers, and where a joint passes the effective zone (a circle around the hole) it vents to
# the atmosphere: 30 % of the gas leaves in 0.3 ms. The zone's radius and the products' gamma are what
# validation/calibration/coupled-twin recovers from the borehole pressure this model makes.
# The joints run past the zone from the start, so its vents open as the joints do, not when a
# crack's tip passes the boundary (vent_ramp, 1 cm, would smooth that); the coupling updates the
# cracks' conduits at every change (vent_update_tolerance) and the macro step is one solid step,
# so that the run moves continuously with the zone's radius.
eos:
  model: density-power     # Eq. (13), the paper's Table 1 constants for nitroglycerin
  gamma: 1.15
  gas_constant: 264.0
  a: 10.99e-10
  b: 4.0
flow_mode: consistent
chambers:
  - name: hole
    volume_from: solid
    pressure: 101325.0     # Pa, air before the charge detonates
    temperature: 300.0
  - name: atmosphere
    reservoir: true
    pressure: 101325.0
    temperature: 300.0
charges:
  - name: charge
    chamber: hole
    mass: 0.2              # kg: 1.25e-4 m^3 at 1600 kg/m^3, a tenth of the hole
    density: 1600.0
    pressure: 1.0e10       # Pa, the explosion state (density, pressure)
    time: 0.0
solid:
  analysis: plane_strain
  thickness: 1.0
  mesh:
    block:
      origin: [0.0, 0.0]
      width: 0.6
      height: 0.6
      size: 0.03
      refinement_distance: 0.12
      holes:
        - {name: hole, center: [0.3, 0.3], radius: 0.02, size: 0.008}
  material:
    density: 2400.0
    youngs_modulus: 2.0e10
    poisson_ratio: 0.1
  # Four joints from the hole's wall to the block's edges (a jointed rock mass): the gas enters
  # them, loads their faces inside the effective zone, and vents where they leave it. The intact
  # rock does not fracture here, so that the model moves continuously with its parameters.
  joints:
    - {from: [0.32, 0.3], to: [0.6, 0.3]}
    - {from: [0.3, 0.32], to: [0.3, 0.6]}
    - {from: [0.28, 0.3], to: [0.0, 0.3]}
    - {from: [0.3, 0.28], to: [0.3, 0.0]}
  contact:
    enabled: true
    penalty_factor: 10.0
    friction: 0.6
  time_step_safety: 0.5
coupling:
  splitting: strang
  solid_steps_per_macro_step: 1
  vent_update_tolerance: 1.0e-9
  chambers:
    - chamber: hole
      boundary: hole
      cracks: conduits
      vent_to: atmosphere
      vent_ramp: 0.01      # m
      crack_friction: 0.02
      effective_zone:
        circle: {center: [0.3, 0.3], radius: 0.08}
solver:
  end_time: 3.0e-4
  relative_tolerance: 1.0e-8
  absolute_tolerance: 1.0e-10
output:
  interval: 2.0e-6
  snapshot_interval: 5.0e-5
