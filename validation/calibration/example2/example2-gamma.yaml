# The paper's Example 2 (projectile test), the alternative fit: the products' effective gamma,
# with the explosion state's energy u_exp held at the model's Table 1 Q_exp = 6.28 MJ/kg, so
# that the bullet's maximum kinetic energy matches Table 2 (8.44, 16.88, 25.35 kJ for 5, 10,
# 15 g of nitroglycerin), one model run per charge. The preferred fit is example2-energy.yaml
# (u_exp with gamma at Table 1's 1.15).
#
# Why gamma can stand in for the energy. What the bullet receives is the expansion work of the
# products, ~ m u_exp f(gamma, V0/V1) with f = 1 - (V0/V1)^(gamma-1) on an ideal isentrope; a
# larger gamma turns more of the same energy into work, for every charge alike, so it fits a
# misfit proportional to the charge as well as u_exp does (the same -1.0 %, -0.06 %, +0.14 %
# for 5, 10, 15 g). Fitted: gamma = 1.169 +- 0.0004, near the ~1.18 of nitroglycerin's
# products and Table 1's 1.15. One effective exponent stands for products whose exponent
# changes along the expansion.
#
# Holding the temperature instead of the energy changes the answer: with `temperature: 4920.0`
# in the model (Table 1's T_exp) the same fit gives gamma = 1.405 +- 0.003, because at fixed T
# the energy R T_exp / (gamma-1) falls from 8.66 to 3.2 MJ/kg as gamma rises: that fit moves
# the energy through gamma, far from the products' exponent.
# The other candidate, the bullet's friction force F, removes the same work F x travel from
# every charge: a constant offset, which cannot fit a proportional misfit, and with u_exp = Q
# the model is already below Table 2 (example2-friction.yaml).
#
# Run: blastfdem calibrate validation/calibration/example2/example2-gamma.yaml -o OUT
model: ../../../models/example2-projectile.yaml
parameters:
  - path: eos.gamma
    lower: 1.10
    upper: 1.60
    initial: 1.15            # Table 1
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
