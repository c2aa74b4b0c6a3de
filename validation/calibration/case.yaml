title: Calibration, twin experiments and the paper's Example 2 (Table 2)
description: >
  `blastfdem calibrate` on the files of this folder: a twin experiment (reference made by the
  model itself at known parameters) for a local and a global algorithm, and two fits of Table 2's
  maximum kinetic energies: the products' explosion-state energy with gamma at Table 1's 1.15,
  and the effective gamma with that energy held.
script: validate.py
