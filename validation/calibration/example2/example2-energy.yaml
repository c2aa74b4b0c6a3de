# The paper's Example 2 (projectile test), the preferred fit: the products' specific internal
# energy at the explosion state, u_exp, with gamma held at Table 1's 1.15, so that the bullet's
# maximum kinetic energy matches Table 2 (8.44, 16.88, 25.35 kJ for 5, 10, 15 g of
# nitroglycerin), one model run per charge.
#
# Why the energy. What the bullet receives is the expansion work of the products,
# ~ m u_exp f(gamma, V0/V1) with f = 1 - (V0/V1)^(gamma-1) on an ideal isentrope: at fixed gamma
# it is proportional to u_exp and to the charge, and the misfit of the model is the same share at
# all three charges (about -10 % with u_exp = Q_exp = 6.28 MJ/kg, +24 % with
# Cv T_exp = 264 x 4920 / 0.15 = 8.66 MJ/kg). u_exp is also the least certain value of the
# explosion state: Table 1's Q_exp and T_exp disagree by 38 % under the constant-Cv EOS, and
# the heat of explosion is measured down to products at room temperature, not on the EOS's
# 0 K datum (Q + Cv x 298 K = 6.80 MJ/kg). Gamma is kept at Table 1's 1.15, the value the
# paper uses and near what nitroglycerin's products have (~1.18); the alternative that fits
# gamma with u_exp held is example2-gamma.yaml.
#
# Run: blastfdem calibrate validation/calibration/example2/example2-energy.yaml -o OUT
model: ../../../models/example2-projectile.yaml
parameters:
  - path: charges.0.specific_energy   # J/kg
    lower: 4.0e6
    upper: 1.0e7
    initial: 6.28e6          # Table 1's Q_exp, the model's value
targets:
  - name: maximum kinetic energy of the bullet (Table 2)
    statistic: max
    variable: kinetic_energy  # J
    entry: bullet
    cases:
      - name: 5 g
        set: {charges.0.mass: 0.005}   # kg
        value: 8440.0                  # J
      - name: 10 g
        set: {charges.0.mass: 0.010}
        value: 16880.0
      - name: 15 g
        set: {charges.0.mass: 0.015}
        value: 25350.0
algorithm: bobyqa
max_evaluations: 60
relative_tolerance: 1.0e-6
max_seconds: 600
jobs: 2
