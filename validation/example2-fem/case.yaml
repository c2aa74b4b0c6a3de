title: Example 2 as an axisymmetric FEM, the gun and the bullet coupled to the gas (paper Section 4.2, Fig. 11)
description: >
  The projectile test with the gun and the bullet as elastic steel bodies (models/example2-fem.yaml):
  the gas chamber between the breech, the bore and the bullet's base, its volume from the deformed
  mesh, the bullet sliding in frictional contact along the bore, the muzzle venting once its base
  passes. Compared with the lumped model (models/example2-projectile.yaml) with the same losses, and
  with Table 2 (Figs. 11-18 with both).
runs:
  - {name: fem-me05, model: ../../models/example2-fem.yaml, set: [charges.0.mass=0.005]}
  - {name: fem-me10, model: ../../models/example2-fem.yaml, set: [charges.0.mass=0.010]}
  - {name: fem-me15, model: ../../models/example2-fem.yaml, set: [charges.0.mass=0.015, output.snapshot_interval=5.0e-4]}
  - {name: fem-me05-friction, model: ../../models/example2-fem.yaml, set: [charges.0.mass=0.005, solid.contact.friction=0.05]}
  - {name: fem-me10-friction, model: ../../models/example2-fem.yaml, set: [charges.0.mass=0.010, solid.contact.friction=0.05]}
  - {name: fem-me15-friction, model: ../../models/example2-fem.yaml, set: [charges.0.mass=0.015, solid.contact.friction=0.05]}
  - {name: lumped-me05, model: ../../models/example2-projectile.yaml, set: [charges.0.mass=0.005, solver.end_time=0.012]}
  - {name: lumped-me10, model: ../../models/example2-projectile.yaml, set: [charges.0.mass=0.010, solver.end_time=0.012]}
  - {name: lumped-me15, model: ../../models/example2-projectile.yaml, set: [charges.0.mass=0.015, solver.end_time=0.012]}
script: plot.py
