title: Example 2, projectile test with nitroglycerin (paper Section 4.2, Tables 1-2)
# Explosive compartment 295 cm^3, total volume 1913 cm^3, bullet 18 kg (paper). Not printed,
# so chosen here: a bore of 100 mm diameter (area 7.854e-3 m^2), so the bullet leaves after
# (1913 - 295) cm^3 / 78.54 cm^2 = 0.2060 m of travel; then the gun vents through the muzzle
# (the bore area, a short duct). The charge mass is set per run (5, 10, 15 g).
#
# Explosion state: stated by its energy, as in every shipped model (the convention of the
# README's `charges[]`: u_exp is the products' specific internal energy on the EOS's datum
# u = Cv T), and, as in Example 1, u_exp = the heat of explosion: Table 1's Q_exp = 6.28 MJ/kg.
# With Cv = R/(gamma-1) = 1760 J/(kg K) the products start at 3568 K. Table 1's T_exp = 4920 K
# would hold Cv T_exp = 8.66 MJ/kg, 38 % more: under this constant-Cv EOS Table 1's Q_exp and
# T_exp cannot both hold (Table 2's P_exp = rho R T_exp follow T_exp; ours are 0.725 of them).
# validation/calibration/example2/example2-energy.yaml fits u_exp to Table 2's kinetic energies
# with gamma = 1.15: 6.966 MJ/kg = 1.109 Q_exp = 0.804 Cv T_exp. To start from Table 1's T_exp
# instead, replace `specific_energy` by `temperature: 4920.0`.
eos:
  model: density-power
  gamma: 1.15            # Table 1
  gas_constant: 264.0    # J/(kg K), from Table 2 (models/eos/nitroglycerin.yaml)
  a: 10.99e-10           # Table 1
  b: 4.0                 # Table 1
flow_mode: consistent
chambers:
  - name: gun
    volume: 295.0e-6        # m^3
    pressure: 1000.0        # Pa: the compartment's air is neglected, as in the paper, whose
    temperature: 300.0      # K   Table 2 density is M_e / 295 cm^3 (1 kPa adds 0.08 % to 5 g)
  - name: atmosphere
    reservoir: true
    pressure: 101325.0
    temperature: 300.0
conduits:
  - name: muzzle
    from: gun
    to: atmosphere
    inlet_area: 7.854e-3    # m^2
    length: 0.05            # m
    hydraulic_diameter: 0.1
    friction: 0.0
    opens_on: bullet_exit
bodies:
  - name: bullet
    chamber: gun
    mass: 18.0              # kg
    bore_area: 7.854e-3     # m^2
    travel: 0.2060          # m
    friction_force: 0.0     # N
    back_pressure: 101325.0 # Pa
charges:
  - chamber: gun
    mass: 0.010             # kg (5, 10, 15 g in the paper)
    specific_energy: 6.28e6 # J/kg, Table 1's Q_exp
    time: 0.0
solver:
  end_time: 0.03            # s
  relative_tolerance: 1.0e-8
  absolute_tolerance: 1.0e-10
output:
  interval: 5.0e-5          # s
