"""Example 3 of the paper, gas and cracking solid coupled, over the paper's 15 ms: Figs. 22-25 (the
borehole's gas until its curves have converged), Fig. 26 d-f (crack patterns at 5, 10 and 15 ms),
the solid's energies as the fragments move on; checks of the balances, the interface work and the
trends the paper states for the late explosion."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import blastval  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

case = blastval.Case("explosion in a concrete block, gas and solid coupled, the paper's 15 ms")
run = case.history("long")
t = run.time
t_end = 0.526 / 7580.0  # s, the last cell
released = run.series("energy_detonated")

# --- balances over the whole run ---------------------------------------------------------------
case.check("gas mass balance, largest over the run", float(np.max(run.series("mass_balance_error"))), 0.0,
           1e-9, relative=False, why="detonated + added = in chambers + vented, to round-off")
case.check("gas energy balance, largest over the run", float(np.max(run.series("energy_balance_error"))), 0.0,
           1e-9, relative=False, why="initial + detonated + added - vented - P dV work, to round-off")
case.check("solid energy balance against the energy released, largest over the run",
           float(np.max(run.series("solid_energy_error_of_explosion"))), 0.0, 1e-2, relative=False,
           why="explicit FEM/DEM of a shattering block over 1e5 steps: within 1 %, as over the first ms")
interface_error = run.series("interface_error")
case.check("interface work mismatch |gas P dV - solid's load work| / energy released, largest over the run",
           float(np.max(interface_error)), 0.0, 1e-3, relative=False,
           why="the coupling's criterion, over the whole run")
case.check("interface work mismatch at 15 ms", float(interface_error[-1]), 0.0, 1e-3, relative=False,
           why="the splitting's error does not accumulate over 1e5 macro steps")

# --- Figs. 22-25: the borehole's gas (column + gap) over 15 ms -------------------------------------
mass = run.series("mass", "column") + run.series("mass", "gap")
energy = run.series("internal_energy", "column") + run.series("internal_energy", "gap")
volume = run.series("volume", "column") + run.series("volume", "gap")
density = mass / volume
p_column, p_gap = run.series("pressure", "column"), run.series("pressure", "gap")
# The borehole's pressure: the energy-weighted mean of its two chambers (one pressure once the gap
# has filled).
p_borehole = (p_column * run.series("internal_energy", "column")
              + p_gap * run.series("internal_energy", "gap")) / energy
crack_mass = run.series("crack_gas_mass", "column") + run.series("crack_gas_mass", "gap")
vented = run.series("mass_vented")
curves = ((p_borehole / 1e6, "pressure (MPa)", "Fig. 22: pressure within the borehole"),
          (energy / 1e6, "internal energy (MJ)", "Fig. 23: internal energy of the borehole gas"),
          (mass, "mass (kg)", "Fig. 24: mass of the borehole gas"),
          (density, "density (kg/m^3)", "Fig. 25: density of the borehole gas"))
fig, axes = plt.subplots(2, 2, figsize=(11, 7.5))
for ax, (values, label, title) in zip(axes.flat, curves):
    ax.semilogy(t[1:] * 1e3, values[1:], "-", lw=1.0)
    ax.axvline(t_end * 1e3, color="grey", lw=0.6, ls=":")
    ax.set_xlabel("time (ms)")
    ax.set_ylabel(label)
    ax.set_title(title, fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
fig.tight_layout()
case.figure(fig, "fig22-25-borehole-gas-15ms.png",
            "Figs. 22-25 over 15 ms: pressure, internal energy, mass and density of the borehole gas "
            "(column + gap; log scale; dotted: the last cell)")

fig = blastval.time_plot("Where the detonation products are", "mass (kg)",
                         [("borehole", t, mass, "-"), ("crack chambers", t, crack_mass, "--"),
                          ("vented to the atmosphere", t, vented, ":")])
case.figure(fig, "gas-mass-15ms.png", "The products' mass in the borehole, in the cracks, and vented")

# "A short time after the explosion, all curves converge to a small value" (the paper, Figs. 22-25):
# each curve at 15 ms against its peak. Small: below a tenth of it.
for values, label, title in curves:
    name = title.split(": ")[1]
    peak = float(np.max(values))
    case.check_true(f"{name} at the end has converged to a small value (Figs. 22-25)",
                    values[-1] < 0.1 * peak, f"{values[-1]:.4g} at {t[-1] * 1e3:.1f} ms, peak {peak:.4g} ({label})",
                    why="the paper: all curves converge to a small value a short time after the explosion")

# --- the solid after the gas: fragments move on ---------------------------------------------------
kinetic = run.series("solid_kinetic_energy")
strain = run.series("solid_strain_energy")
fracture = run.series("solid_fracture_dissipated")
friction = run.series("solid_friction_dissipated")
gas_energy = run.series("gas_energy")
fig = blastval.time_plot("Energies over 15 ms", "energy (MJ)",
                         [("released by the explosive", t, released / 1e6, "-"),
                          ("gas (all chambers)", t, gas_energy / 1e6, "-"),
                          ("solid kinetic", t, kinetic / 1e6, "--"),
                          ("solid strain", t, strain / 1e6, "--"),
                          ("fracture + friction dissipated", t, (fracture + friction) / 1e6, ":")])
case.figure(fig, "energies-15ms.png", "Energies: the gas's work goes into the moving fragments")
case.check_true("the fragments move on after the gas has expanded (Fig. 26 d-f)",
                kinetic[-1] > 0.5 * float(np.max(kinetic)),
                f"solid kinetic {kinetic[-1] / 1e6:.2f} MJ at {t[-1] * 1e3:.1f} ms (largest {np.max(kinetic) / 1e6:.2f} MJ), "
                f"gas {gas_energy[-1] / 1e6:.2f} MJ",
                why="the paper: fragments continue to move following their acceleration; no boundary "
                    "but the roller at the bottom takes their energy")
edges = run.series("solid_failed_edges")
at_1ms = float(np.interp(1e-3, t, edges))
case.check_true("the block goes on breaking after the first millisecond (Fig. 26 d-f)", edges[-1] > at_1ms,
                f"failed edges: {at_1ms:.0f} at 1 ms, {edges[-1]:.0f} at {t[-1] * 1e3:.1f} ms",
                why="the paper: the moving fragments cause further destruction")


# --- Fig. 26 d-f: crack patterns from the mesh snapshots ------------------------------------------
def draw(ax, solid_vtu, crack_vtu, title):
    solid = blastval.read_vtu(solid_vtu)
    points = solid["points"][:, :2]
    triangles = solid["connectivity"].reshape(-1, 3)
    ax.tripcolor(points[:, 0], points[:, 1], triangles, facecolors=solid["damage"], cmap="Greys",
                 shading="flat", vmin=0.0, vmax=1.0)
    if crack_vtu:
        cracks = blastval.read_vtu(crack_vtu)
        if cracks["points"].size:
            segments = cracks["points"][:, :2].reshape(-1, 2, 2)
            # Nearly every edge has failed: thin lines, so that the fragments stay visible.
            ax.add_collection(LineCollection(segments, colors="red", linewidths=0.15, alpha=0.6))
    ax.add_patch(plt.Rectangle((0.0, 0.0), 2.0, 2.0, fill=False, ls=":", lw=0.6, color="blue"))
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=9)
    return points


shots = blastval.snapshots(os.path.join(case.out_dir, "runs", "long"))
fig, axes = plt.subplots(1, 4, figsize=(16, 4.8))
spans = []
for ax, (label, time) in zip(axes.flat, (("", 1e-3), ("(d) ", 5e-3), ("(e) ", 1e-2), ("(f) ", 1.5e-2))):
    shot = min(shots, key=lambda s: abs(s[0] - time))
    points = draw(ax, shot[1], shot[2], f"{label}t = {shot[0] * 1e3:.2f} ms")
    spans.append((points.min(axis=0), points.max(axis=0)))
low = np.maximum(np.min([s[0] for s in spans], axis=0), -2.0)
high = np.minimum(np.max([s[1] for s in spans], axis=0), 4.0)
for ax in axes.flat:
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
case.figure(fig, "fig26d-f-crack-patterns.png",
            "Fig. 26 d-f: the block at 5, 10 and 15 ms beside 1 ms (red: crack faces; grey: damage; "
            "dotted: the block's initial outline)")

case.text(f"""
**The run:** the model of the case example3-coupled (`models/example3-coupled.yaml`) to the paper's
15 ms, records every 10 us, snapshots every ms. At 15 ms: borehole pressure {p_borehole[-1] / 1e6:.2f} MPa
(peak {np.max(p_borehole) / 1e9:.2f} GPa), {mass[-1]:.3f} kg of gas in the borehole, {crack_mass[-1]:.3f} kg in
the cracks' chambers, {vented[-1]:.3f} kg vented of {run.series("mass_detonated")[-1]:.3f} kg detonated;
{edges[-1]:.0f} failed edges; solid kinetic energy {kinetic[-1] / 1e6:.2f} MJ of {released[-1] / 1e6:.1f} MJ
released. Interface mismatch at 15 ms {interface_error[-1]:.1e} of the energy released (largest
{np.max(interface_error):.1e}).

**What the paper shows and this run does not:** the paper's Fig. 26 d-f shows distinct cracks
through an intact block; here the block is broken nearly everywhere by 1 ms (Table 3's 1 MPa tensile
strength against a 10 GPa source: the stress waves exceed it by two orders of magnitude across the
whole block, and their reflections from the free edges break what the outgoing waves left).
""")

case.finish()
