title: Example 3, the explosion in a concrete block with gas and solid coupled (paper Section 4.3), first millisecond
description: >
  The paper's Example 3 with the gas network and the cracking solid coupled, over its first
  millisecond: the cells detonating (Fig. 21, 69.4 us), the drop when the products reach the air
  gap, the borehole gas escaping into the cracks and out of the effective zone (Figs. 22-25), the
  crack patterns at 0.3, 0.5, 0.55 and 1 ms (Fig. 26), the algorithm of the paper's ref. [15]
  (pressure held until detonation ends) against the proposed coupling over the first 10 us (at 11 us
  the held 10 GPa turns a triangle at the slot's bottom corner inside out, and the solid stops)
  (Figs. 27-29), and the effective stress at 0.05-0.5 ms (Figs. 30-32). The paper's 15 ms, with
  Fig. 26 d-f, are the long case example3-coupled-15ms (run by name: the coupled run takes about
  25 s for its first millisecond on a 2-core machine, about 5 minutes for the 15 ms).
runs:
  # Fig. 21 needs records finer than the cells' 0.17 us; the millisecond run records every 1 us.
  - {name: detonation, model: ../../models/example3-coupled.yaml,
     set: [solver.end_time=7.0e-5, output.interval=1.0e-7, output.snapshot_interval=7.0e-5]}
  - {name: proposed, model: ../../models/example3-coupled.yaml,
     set: [solver.end_time=1.0e-3, output.interval=1.0e-6, output.snapshot_interval=5.0e-5]}
  - {name: held, model: ../../models/example3-coupled.yaml,
     set: [coupling.loading=held, solver.end_time=1.0e-5, output.interval=1.0e-7, output.snapshot_interval=2.5e-6]}
script: plot.py
