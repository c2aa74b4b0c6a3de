title: Example 3, gas and solid coupled, the paper's 15 ms (a long case, run by name)
description: >
  The paper's Example 3 with the gas network and the cracking solid coupled over the paper's whole
  15 ms: the borehole's gas until all its curves have converged to small values (Figs. 22-25) and the
  crack patterns at 5, 10 and 15 ms (Fig. 26 d-f), the fragments moving on after the gas has gone.
  The first millisecond, with Fig. 26 a-c and the other figures, is the case example3-coupled. This
  run takes about 5 minutes on a 2-core machine (289 s measured with its plots, 2026-12-22), so
  `blastfdem validate` runs it only when named: `blastfdem validate example3-coupled-15ms`.
long: true
runs:
  - {name: long, model: ../../models/example3-coupled.yaml,
     set: [solver.end_time=1.5e-2, output.interval=1.0e-5, output.snapshot_interval=1.0e-3]}
script: plot.py
