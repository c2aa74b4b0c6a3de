#!/usr/bin/python3
"""Makes the coupled twin experiment's reference curve: runs models/borehole-twin.yaml with the
known parameters (effective-zone radius 0.08 m, gamma = 1.15: the model's own values) and writes
the borehole pressure at every output record to reference-pressure.csv (in this folder, or in
the folder given as the second argument).

Usage: /usr/bin/python3 make_reference.py BLASTFDEM [OUT_DIR]   (the blastfdem executable)
"""
import os
import subprocess
import sys
import tempfile

import netCDF4

HERE = os.path.dirname(os.path.abspath(__file__))
MODEL = os.path.join(HERE, "..", "..", "..", "models", "borehole-twin.yaml")
KNOWN = {"coupling.chambers.0.effective_zone.circle.radius": 0.08, "eos.gamma": 1.15}


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    target = sys.argv[2] if len(sys.argv) == 3 else HERE
    with tempfile.TemporaryDirectory() as out:
        command = [sys.argv[1], "run", MODEL, "-o", out, "--quiet"]
        for path, value in KNOWN.items():
            command += ["--set", f"{path}={value!r}"]
        subprocess.run(command, check=True)
        with netCDF4.Dataset(os.path.join(out, "history.nc")) as history:
            names = [str(netCDF4.chartostring(n)) for n in history["chamber_name"][:]]
            hole = names.index("hole")
            time = history["time"][:]
            values = history["pressure"][:, hole]
            units = history["pressure"].units
            with open(os.path.join(target, "reference-pressure.csv"), "w") as csv:
                csv.write("# Coupled twin experiment reference: models/borehole-twin.yaml run with "
                          + ", ".join(f"{k} = {v}" for k, v in KNOWN.items()) + " (make_reference.py)\n")
                csv.write(f"time [s],pressure [{units}]\n")
                for t, v in zip(time, values):
                    csv.write(f"{t:.17g},{v:.17g}\n")


if __name__ == "__main__":
    main()
