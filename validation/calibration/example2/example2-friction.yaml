# Example 2 with another candidate parameter, the bullet's friction force, for comparison
# with example2-energy.yaml and example2-gamma.yaml: a constant force removes the same work
# from every charge, so it cannot fit a misfit proportional to the charge; and with the
# model's u_exp = Q_exp the lossless model is already 10 % below Table 2, so the fit ends at
# F = 0 (lower bound) with -11 %, -10 %, -9.8 % left.
# Run: blastfdem calibrate validation/calibration/example2/example2-friction.yaml -o OUT
model: ../../../models/example2-projectile.yaml
parameters:
  - path: bodies.bullet.friction_force   # N
    lower: 0.0
    upper: 1.0e5
    initial: 1.0e3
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
jobs: 2
