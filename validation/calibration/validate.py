"""Runs the calibrations of this folder and checks what they recover."""
import csv
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import blastval  # noqa: E402

case = blastval.Case("calibration: twin experiments and Example 2")


def calibrate(relative, name):
    out = os.path.join(case.out_dir, name)
    subprocess.run([case.blastfdem, "calibrate", os.path.join(case.case_dir, relative), "-o", out, "-q"],
                   check=True)
    with open(os.path.join(out, "sensitivity.csv")) as f:
        rows = {r["parameter"]: r for r in csv.DictReader(f)}
    for image in sorted(os.listdir(out)):
        if image.endswith(".png"):
            shutil.copy(os.path.join(out, image), os.path.join(case.out_dir, f"{name}-{image}"))
    return out, rows


# Twin experiments: the reference is the model itself at gamma = 1.4, nozzle area 1e-4 m^2.
for algorithm in ("bobyqa", "direct"):
    out, rows = calibrate(f"twin/vessel-twin-{algorithm}.yaml", f"twin-{algorithm}")
    for path, known in (("eos.gamma", 1.4), ("conduits.nozzle.inlet_area", 1.0e-4)):
        # The reference CSV carries 10 significant digits and the runs rtol 1e-9: recovering
        # the known value to 1e-4 leaves a wide margin while still failing any real bias.
        case.check(f"twin ({algorithm}): {path}", float(rows[path]["value"]), known, 1e-4,
                   why="reference made by the model at the known value")
    case.text(f"Twin experiment ({algorithm}): see `{case.name}/twin-{algorithm}/report.md`.\n")

# A coupled twin: the borehole pressure of models/borehole-twin.yaml (gas network and jointed
# concrete square coupled) at an effective-zone radius of 0.08 m and gamma = 1.15, made by this
# build (so that it holds on any machine), recovered from 0.11 m and 1.5.
twin_dir = os.path.join(case.out_dir, "coupled-twin-input")
os.makedirs(twin_dir, exist_ok=True)
source = os.path.join(case.case_dir, "coupled-twin")
subprocess.run([sys.executable, os.path.join(source, "make_reference.py"), case.blastfdem, twin_dir], check=True)
with open(os.path.join(source, "borehole-twin.yaml")) as f:
    calibration = f.read().replace("model: ../../../models/borehole-twin.yaml",
                                   "model: " + os.path.abspath(os.path.join(case.case_dir, "..", "..", "models",
                                                                            "borehole-twin.yaml")))
with open(os.path.join(twin_dir, "borehole-twin.yaml"), "w") as f:
    f.write(calibration)
shutil.copy(os.path.join(case.case_dir, "plot_calibration.py"), os.path.join(case.out_dir, "plot_calibration.py"))
out, rows = calibrate(os.path.join(twin_dir, "borehole-twin.yaml"), "coupled-twin")
for path, known, start in (("coupling.chambers.0.effective_zone.circle.radius", 0.08, 0.11), ("eos.gamma", 1.15, 1.5)):
    # The bound: 1e-3 from a start at least 30 % away. The run moves continuously with
    # both (faces clipped at the zone's boundary, the vent's gap a quantity of the crack's nodes)
    # and its reference carries 17 digits, so BOBYQA lands far closer; 1e-3 still fails any bias.
    case.check(f"coupled twin: {path} (start {start}, {abs(start - known) / known:.0%} away)",
               float(rows[path]["value"]), known, 1e-3, why="reference made by the coupled model at the known value")
case.text("Coupled twin experiment (models/borehole-twin.yaml: a jointed concrete square whose gas vents where the "
          f"joints leave the effective zone): see `{case.name}/coupled-twin/report.md`.\n")

# Example 2: the explosion state's energy u_exp with gamma at Table 1's 1.15 (preferred), and
# gamma with u_exp held at Table 1's Q_exp (the alternative), side by side.
q_exp, cv_t_exp = 6.28e6, 264.0 * 4920.0 / 0.15  # J/kg: Table 1's Q_exp and Cv T_exp
fits = {}
for name, path in (("energy", "charges.0.specific_energy"), ("gamma", "eos.gamma")):
    out, rows = calibrate(f"example2/example2-{name}.yaml", f"example2-{name}")
    with open(os.path.join(out, "scalars.csv")) as f:
        scalars = list(csv.DictReader(f))
    fits[name] = (float(rows[path]["value"]), float(rows[path]["standard_error"]), scalars)
    for row in scalars:
        # Table 2's energies have 3-4 digits; one parameter fits three charges: 2 % is what a
        # model whose kinetic energy is proportional to the charge can reach against rounded data.
        case.check(f"Example 2 ({name} fit) E_max, {row['case']}", float(row["fitted"]), float(row["reference"]),
                   2e-2, "J", why="one parameter, three charges, 3-digit table")
for a, b in zip(fits["energy"][2], fits["gamma"][2]):
    # Both parameters scale the work of every charge alike, so both optima give the same
    # kinetic energies; each search stops at a relative tolerance of 1e-6.
    case.check(f"Example 2: energy fit and gamma fit agree, {a['case']}", float(a["fitted"]), float(b["fitted"]),
               1e-4, "J", why="both scale a misfit proportional to the charge; search tolerance 1e-6")
energy, energy_error, energy_rows = fits["energy"]
gamma, gamma_error, gamma_rows = fits["gamma"]


def misfits(rows, column="fitted"):
    return " / ".join(f"{(float(r[column]) - float(r['reference'])) / float(r['reference']):+.2%}" for r in rows)


case.text(f"""### Example 2: two fits of Table 2's maximum kinetic energies

The model states the explosion state by its energy, u_exp = Table 1's Q_exp = 6.28 MJ/kg (as Example 1
takes its Q), and misses Table 2 by {misfits(energy_rows, 'initial')} at the initial values. Either one
parameter fits:

| fit | held | fitted | standard error | misfit 5 / 10 / 15 g | note |
|---|---|---|---|---|---|
| u_exp (`example2-energy.yaml`, preferred) | gamma = 1.15 (Table 1) | {energy / 1e6:.4f} MJ/kg | {energy_error / 1e6:.2g} MJ/kg | {misfits(energy_rows)} | {energy / q_exp:.3f} x Q_exp, {energy / cv_t_exp:.3f} x Cv T_exp |
| gamma (`example2-gamma.yaml`, alternative) | u_exp = 6.28 MJ/kg | {gamma:.4f} | {gamma_error:.2g} | {misfits(gamma_rows)} | nitroglycerin's products: ~1.18 |

Holding T_exp = 4920 K instead of the energy, the gamma fit gives 1.405, because the energy
R T_exp / (gamma-1) then falls as gamma rises (see `validation/calibration/example2/example2-gamma.yaml`).
""")
for image in sorted(os.listdir(case.out_dir)):
    if image.endswith(".png"):
        case.sections.append(f"![{image}]({case.name}/{image})\n")
case.finish()
