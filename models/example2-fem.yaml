title: Example 2 as the paper ran it, the gun and the bullet as an axisymmetric FEM (paper Section 4.2, Fig. 11)
# The projectile test of models/example2-projectile.yaml with the gun and the bullet as elastic
# steel bodies (models/solid/example2-gun.geo): the gas chamber is the space between the breech,
# the bore wall and the bullet's base, its volume taken from the deformed mesh (the revolved
# enclosure, ChamberEnclosure); the gas pushes the bullet's base and the gun's walls behind it; the
# bullet slides along the bore in frictional contact; once its base passes the muzzle, the gun
# vents through the muzzle, as in the lumped model. Gas, charge and explosion state are those of
# the lumped model (Table 1; u_exp = Q_exp), so that the two differ only in what the solid adds:
# the gun's and the bullet's elasticity and the friction on the bore.
# The paper's mesh has 41 and 8 elements; this one ~400 linear triangles (0.0125 m).
eos:
  model: density-power
  gamma: 1.15            # Table 1
  gas_constant: 264.0    # J/(kg K), from Table 2
  a: 10.99e-10           # Table 1
  b: 4.0                 # Table 1
flow_mode: consistent
chambers:
  - name: gun
    volume_from: solid     # the space between breech, bore and the bullet's base (295 cm^3)
    pressure: 1000.0       # Pa, as in the lumped model
    temperature: 300.0     # K
  - name: atmosphere
    reservoir: true
    pressure: 101325.0
    temperature: 300.0
conduits:
  - name: muzzle
    from: gun
    to: atmosphere
    inlet_area: 7.854e-3   # m^2, the bore
    length: 0.05           # m
    hydraulic_diameter: 0.1
    friction: 0.0
    opens_on: bullet_exit  # the piston `bullet` below leaves the muzzle
charges:
  - chamber: gun
    mass: 0.010            # kg (5, 10, 15 g in the paper)
    specific_energy: 6.28e6 # J/kg, Table 1's Q_exp
    time: 0.0
solid:
  analysis: axisymmetric     # x is the radius, y the axis
  mesh:
    file: solid/example2-gun.geo
  material:                  # steel
    density: 7850.0          # kg/m^3: the bullet's 18 kg
    youngs_modulus: 2.0e11   # Pa
    poisson_ratio: 0.3
  # no `fracture` block: the gun and the bullet stay whole
  contact:
    enabled: true            # the bullet on the bore
    penalty_factor: 10.0
    friction: 0.0            # Coulomb coefficient on the bore (validation: 0 and 0.05)
  time_step_safety: 0.5
  boundary_conditions:
    - boundary: breech_back  # the gun is held (the lumped model's gun does not recoil)
      type: roller
      normal: y
    - boundary: gun_axis     # symmetry: no radial motion on the axis
      type: roller
      normal: x
    - boundary: bullet_axis
      type: roller
      normal: x
    - boundary: bullet_front # the atmosphere ahead of the bullet (the lumped back_pressure)
      type: pressure
      pressure: 101325.0
coupling:
  splitting: strang
  solid_steps_per_macro_step: 1
  max_solid_steps_per_macro_step: 8
  macro_step_pressure_change: 0.01
  chambers:
    - chamber: gun
      boundary: bore         # from the muzzle down the bore and across the breech to the axis
      piston:
        boundary: bullet_base
        name: bullet         # its event bullet_exit opens the muzzle
      cracks: none
solver:
  end_time: 0.012            # s (the 5 g bullet leaves at ~10 ms)
  relative_tolerance: 1.0e-8
  absolute_tolerance: 1.0e-10
output:
  interval: 5.0e-5           # s
  snapshot_interval: 1.0e-3  # s
