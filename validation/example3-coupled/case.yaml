title: Example 3, the explosion in a concrete block with gas and solid coupled (paper Section 4.3), first 20 us
description: >
  The first 20 us of the paper's Example 3 (of the 69.4 us the 400 cells take to detonate): the
  column's gas as the first cells detonate and the wall and the cracks take it (Fig. 21), the
  algorithm of the paper's ref. [15] (pressure held) against the proposed coupling (Figs. 27-29),
  the effective stress around the borehole (Figs. 30-32 at these earlier times). The coupled run
  does not get further yet (the gas integration collapses at ~25 us as the cracks open at GPa
  pressures), so the figures of the later times (Figs. 22-26) are not made here.
runs:
  - {name: proposed, model: ../../models/example3-coupled.yaml,
     set: [solver.end_time=2.0e-5, output.interval=2.0e-7, output.snapshot_interval=5.0e-6]}
  - {name: held, model: ../../models/example3-coupled.yaml,
     set: [coupling.loading=held, solver.end_time=2.0e-5, output.interval=2.0e-7, output.snapshot_interval=5.0e-6]}
script: plot.py
