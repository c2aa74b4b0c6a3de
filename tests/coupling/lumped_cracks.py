#!/usr/bin/env python3
"""`cracks: lumped` on the twin borehole (four joints to the block's edges, 0.3 ms): the cracks'
gas is the borehole's, so the network keeps its two chambers and its one vent, and what must hold
does:
- the gas balances close to round-off (1e-12) and the interface work to the coupling's 1e-3 (the
  conduit mode measures ~1e-7 on this model);
- the gas reaches the cracks: from the first record that has crack volume on, the borehole's gas
  volume exceeds the hole's enclosure by at least 95 % of that crack volume (the rest is the
  sweep's time integration against the mesh's measure: 0.7 % of the crack volume at most here);
- gas leaves through the joints that pass the effective zone (vented mass > 0, vent area > 0),
  and with the crack faces loaded at the borehole's pressure the gas does more work on the solid
  than with crack chambers, whose pressure falls along the crack (the same model's conduit run).
Usage: lumped_cracks.py BLASTFDEM MODEL OUTDIR"""
import re
import subprocess
import sys

import netCDF4
import numpy as np

program, model, out = sys.argv[1:4]


def run(folder, extra):
    result = subprocess.run([program, "run", model, "-o", folder] + extra, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"run failed ({result.returncode}):\n{result.stdout}\n{result.stderr}")
    return result.stdout + result.stderr


text = run(out + "/lumped", ["--set", "coupling.chambers.0.cracks=lumped"])
failures = []
if not re.search(r"gas network: 2 chambers, 1 conduits at the end", text):
    failures.append("lumped cracks added chambers or conduits to the network")
with netCDF4.Dataset(out + "/lumped/history.nc") as d:
    hole = d.variables["hole_volume"][:, 0]
    crack = d.variables["crack_gas_volume"][:, 0]
    volume = d.variables["volume"][:, 0]
    mass_error = np.max(np.abs(d.variables["mass_balance_error"][:]))
    energy_error = np.max(np.abs(d.variables["energy_balance_error"][:]))
    mismatch = np.max(np.abs(d.variables["interface_error"][:]))
    vented = float(d.variables["mass_vented"][-1])
    vent_area = float(np.max(d.variables["vent_area"][:, 0]))
    lumped_work = float(d.variables["interface_gas_work"][-1])
reached = crack > 0.0
print(f"records with crack gas: {int(reached.sum())} of {len(crack)}; crack volume at the end {crack[-1]:.4e} m^3")
print(f"balances: mass {mass_error:.2e}, energy {energy_error:.2e}; interface mismatch {mismatch:.2e}")
if mass_error > 1e-12 or energy_error > 1e-12:
    failures.append(f"gas balance errors {mass_error:.2e}, {energy_error:.2e} > 1e-12")
if mismatch > 1e-3:
    failures.append(f"interface mismatch {mismatch:.2e} > 1e-3")
if not reached.any():
    failures.append("no crack volume reached")
else:
    filled = (volume[reached] - hole[reached]) / crack[reached]
    print(f"(gas volume - hole) / crack volume: {filled.min():.4f} ... {filled.max():.4f}")
    if filled.min() < 0.95:
        failures.append(f"the gas holds only {filled.min():.3f} of the crack volume")
print(f"vented {vented:.4e} kg, largest vent area {vent_area:.4e} m^2")
if not (vented > 0.0 and vent_area > 0.0):
    failures.append("nothing vented through the cracks past the zone")
run(out + "/conduits", [])
with netCDF4.Dataset(out + "/conduits/history.nc") as d:
    conduit_work = float(d.variables["interface_gas_work"][-1])
print(f"gas work on the solid: lumped {lumped_work:.4e} J, crack conduits {conduit_work:.4e} J")
if not lumped_work > conduit_work:
    failures.append("lumped cracks did less work than crack conduits")
if failures:
    sys.exit("FAILED: " + "; ".join(failures))
print("PASS")
