# Twin experiment on a coupled model: the reference (reference-pressure.csv, made by
# make_reference.py) is the borehole pressure of models/borehole-twin.yaml itself, a jointed
# concrete square whose gas escapes through the joints beyond the effective zone, at an
# effective-zone radius of 0.08 m and gamma = 1.15. BOBYQA starts 37.5 % and 30 % away (0.11 m,
# 1.5) and must recover both. Gamma sets how fast the products' pressure falls as they expand
# (from the first microsecond); the zone's radius sets how much joint the gas fills and loads and
# how far it flows before it vents (from about 20 us on, when the joints reach it).
# Run: blastfdem calibrate validation/calibration/coupled-twin/borehole-twin.yaml -o OUT
model: ../../../models/borehole-twin.yaml
parameters:
  - path: coupling.chambers.0.effective_zone.circle.radius   # m
    lower: 0.04
    upper: 0.2
    initial: 0.11
  - path: eos.gamma
    lower: 1.05
    upper: 1.67
    initial: 1.5
targets:
  - name: borehole pressure
    csv: reference-pressure.csv
    time_column: time
    value_column: pressure
    variable: pressure
    entry: hole
algorithm: bobyqa
max_evaluations: 150
relative_tolerance: 1.0e-8
max_seconds: 600
max_run_seconds: 120
jobs: 2
