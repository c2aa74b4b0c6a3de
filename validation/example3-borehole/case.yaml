title: Example 3's borehole, gas only (paper Section 4.3, Table 4, Figs. 21-22)
description: >
  The nitroglycerin column of 0.526 m (8.416 kg, 400 cells, VOD 7580 m/s) in the rigid 1 m x
  1 cm borehole: each cell's products at the explosion state (1600 kg/m^3, 10 GPa) in the volume
  its explosive held, then the expansion into the 0.474 m of air above the column when the
  front reaches its end (the pressure drop of Fig. 22).
runs:
  - name: borehole
    model: ../../models/example3-borehole.yaml
script: plot.py
