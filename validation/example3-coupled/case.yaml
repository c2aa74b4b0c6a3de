title: Example 3, the explosion in a concrete block with gas and solid coupled (paper Section 4.3)
description: >
  Figures 21-32 of the paper: the borehole gas while the 400 cells detonate and after, the crack
  patterns, the algorithm of the paper's ref. [15] (pressure held until detonation ends) against
  the proposed coupling, and the effective stress waves. The paper's curves exist only as images:
  the report checks the values and trends its text states, and the balances physics demands.
runs:
  # The first 0.55 ms finely recorded: Fig. 21, Figs. 26a-c, Figs. 30-32.
  - {name: early, model: ../../models/example3-coupled.yaml,
     set: [solver.end_time=5.5e-4, output.interval=5.0e-7, output.snapshot_interval=5.0e-5]}
  # The whole 15 ms: Figs. 22-26, 28.
  - {name: proposed, model: ../../models/example3-coupled.yaml,
     set: [output.interval=1.0e-5, output.snapshot_interval=5.0e-4]}
  # Ref. [15]'s algorithm to 2 ms: Figs. 27 and 29.
  - {name: held, model: ../../models/example3-coupled.yaml,
     set: [coupling.loading=held, solver.end_time=2.0e-3, output.interval=1.0e-6, output.snapshot_interval=5.0e-4]}
  # Example 2 (10 g), whose pressure falls more slowly (the paper's comparison with Fig. 12).
  - {name: example2, model: ../../models/example2-projectile.yaml, set: [charges.0.mass=0.010]}
script: plot.py
