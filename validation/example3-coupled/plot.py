"""Example 3 of the paper, gas and cracking solid coupled: the first 20 us (of the 69.4 us the 400
cells take). Fig. 21 (the column's gas while the cells detonate), Figs. 27-29 (ref. [15]'s held
pressure against the proposed coupling), Figs. 30-32 (effective stress, at these earlier times);
checks of the balances, the interface work and the trends the paper states."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import blastval  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

case = blastval.Case("explosion in a concrete block, gas and solid coupled, first 20 us")
proposed, held = case.history("proposed"), case.history("held")
p_exp = 1.0e10  # Pa, Table 4 (the charge's stated explosion pressure)
cell_time = 0.526 / 7580.0 / 400  # s between cells

# --- balances ---------------------------------------------------------------------------------
for name, h in (("proposed", proposed), ("held", held)):
    case.check(f"{name}: gas mass balance, largest over the run", float(np.max(h.series("mass_balance_error"))), 0.0,
               1e-9, relative=False, why="detonated + added = in chambers + vented, to round-off")
    case.check(f"{name}: gas energy balance, largest over the run", float(np.max(h.series("energy_balance_error"))),
               0.0, 1e-9, relative=False, why="initial + detonated + added - vented - P dV work, to round-off")
    case.check(f"{name}: solid energy balance against the energy released, largest",
               float(np.max(h.series("solid_energy_error_of_explosion"))), 0.0, 1e-2, relative=False,
               why="explicit FEM/DEM, pressure jumping at each cell: within 1 %")
case.check("proposed: interface work mismatch (gas P dV - load work), largest over the run",
           float(np.max(proposed.series("interface_error"))), 0.0, 1e-3, relative=False,
           why="operator splitting: the two works agree to 1e-3 of the gas energy")

# --- Fig. 21: the column's gas while the cells detonate ----------------------------------------
t = proposed.time
p_column = proposed.series("pressure", "column")
first = float(np.max(p_column[t <= 2e-6]))
case.check("largest column pressure over the first cells", first, p_exp, 0.3, "Pa",
           why="each cell's products start at P_exp; the 1e-6 m^3 clearance (a cell holds 1.3e-5 m^3) "
               "and the wall moving within the first macro step lower the first peaks")
case.check_true("the pressure falls below the explosion state while cells keep detonating (Fig. 21)",
                p_column[-1] < 0.5 * p_exp,
                f"{p_column[-1] / 1e9:.2f} GPa at {t[-1] * 1e6:.0f} us, {int(t[-1] / cell_time)} cells detonated",
                why="the wall behind the front expands and the cracks take gas faster than new cells add it")
fig, ax = plt.subplots(figsize=(6.4, 4.0))
ax.plot(t * 1e6, p_column / 1e9, "-", lw=1.0, label="column (detonated part of the borehole)")
ax.plot(t * 1e6, proposed.series("pressure", "gap") / 1e9, "--", lw=1.0, label="air gap above the column")
ax.set_xlabel("time (us)")
ax.set_ylabel("pressure (GPa)")
ax.set_title("Fig. 21: borehole pressure while the cells detonate (first 20 us)")
ax.grid(True, alpha=0.3)
ax.legend()
case.figure(fig, "fig21-borehole-pressure-detonation.png", "Fig. 21: borehole pressure during the first cells")

fig = blastval.time_plot("Crack gas (proposed coupling)", "mass in crack chambers (g)",
                         [("column's cracks", t, proposed.series("crack_gas_mass", "column") * 1e3, "-"),
                          ("gap's cracks", t, proposed.series("crack_gas_mass", "gap") * 1e3, "--")],
                         xscale=1e6, xlabel="time (us)")
case.figure(fig, "crack-gas-mass.png", "Gas in the crack chambers: each crack a chamber fed through a slit conduit")

# --- Figs. 27-28: ref. [15]'s algorithm against the proposed one ----------------------------------
held_wall = held.series("wall_pressure", "column")
case.check("held: the wall carries the explosion pressure until detonation ends",
           float(np.min(held_wall[held.time > 0])), p_exp, 1e-12, "Pa", why="ref. [15]'s algorithm, prescribed")
released = float(held.series("energy_detonated")[-1])
held_work = float(held.series("interface_held_work")[-1])
case.check_true("held: the held pressure does more work than the explosive has released (ref. [15] criticised)",
                held_work > released, f"{held_work / 1e6:.0f} MJ of work against {released / 1e6:.1f} MJ released",
                why="a pressure held at 10 GPa on a moving wall takes its energy from nowhere")
fig, axes = plt.subplots(1, 2, figsize=(11, 4.0))
for ax, h, title in ((axes[0], held, "Fig. 27: algorithm of ref. [15] (held until detonation ends)"),
                     (axes[1], proposed, "Fig. 28: proposed algorithm")):
    ax.plot(h.time * 1e6, h.series("wall_pressure", "column") / 1e9, "-", label="pressure on the column's wall")
    ax.plot(h.time * 1e6, h.series("pressure", "column") / 1e9, "--", label="column gas pressure")
    ax.set_xlabel("time (us)")
    ax.set_ylabel("pressure (GPa)")
    ax.set_title(title, fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend()
case.figure(fig, "fig27-28-borehole-pressure-algorithms.png",
            "Figs. 27-28: borehole pressure by the algorithm of ref. [15] and by the proposed coupling")


# --- crack patterns and stress from the mesh snapshots -------------------------------------------
def draw(ax, solid_vtu, crack_vtu, field, title, window):
    solid = blastval.read_vtu(solid_vtu)
    points = solid["points"][:, :2]
    triangles = solid["connectivity"].reshape(-1, 3)
    if field == "damage":
        values, cmap = solid["damage"], "Greys"
    else:
        s = solid["stress"]  # 3x3 tensors, row-major
        sxx, syy, szz, sxy = s[:, 0], s[:, 4], s[:, 8], s[:, 1]
        values = np.sqrt(0.5 * ((sxx - syy) ** 2 + (syy - szz) ** 2 + (szz - sxx) ** 2) + 3 * sxy ** 2) / 1e6
        cmap = "jet"
    art = ax.tripcolor(points[:, 0], points[:, 1], triangles, facecolors=values, cmap=cmap, shading="flat")
    if crack_vtu:
        cracks = blastval.read_vtu(crack_vtu)
        if cracks["points"].size:
            segments = cracks["points"][:, :2].reshape(-1, 2, 2)
            ax.add_collection(LineCollection(segments, colors="red", linewidths=0.6))
    ax.set_aspect("equal")
    ax.set_xlim(*window[0])
    ax.set_ylim(*window[1])
    ax.set_title(title, fontsize=9)
    return art


def at(run, time):
    shots = blastval.snapshots(os.path.join(case.out_dir, "runs", run))
    return min(shots, key=lambda s: abs(s[0] - time))


near = ((0.8, 1.2), (0.45, 1.1))  # m: around the column
fig, axes = plt.subplots(1, 2, figsize=(9, 6.5))
for ax, run, title in ((axes[0], "held", "(a) algorithm of ref. [15]"), (axes[1], "proposed", "(b) proposed")):
    shot = at(run, 2e-5)
    draw(ax, shot[1], shot[2], "damage", f"{title}, t = {shot[0] * 1e6:.0f} us", near)
case.figure(fig, "fig29-crack-patterns-algorithms.png",
            "Fig. 29: cracks around the column at 20 us (red: crack faces; grey: damage)")

fig, axes = plt.subplots(1, 4, figsize=(14, 4.4))
for ax, time in zip(axes.flat, (5e-6, 1e-5, 1.5e-5, 2e-5)):
    shot = at("proposed", time)
    art = draw(ax, shot[1], None, "stress", f"t = {shot[0] * 1e6:.0f} us", ((0.4, 1.6), (0.2, 1.4)))
    fig.colorbar(art, ax=ax, shrink=0.7, label="MPa")
case.figure(fig, "fig30-32-effective-stress.png",
            "Figs. 30-32 (at earlier times): effective (von Mises) stress spreading from the column")

held_edges = int(held.series("solid_failed_edges")[-1])
proposed_edges = int(proposed.series("solid_failed_edges")[-1])
case.check_true("ref. [15]'s algorithm cracks more around the borehole (Fig. 29)", held_edges > proposed_edges,
                f"failed edges at 20 us: {held_edges} held, {proposed_edges} proposed",
                why="10 GPa held on the whole borehole does more work than the coupled gas")
case.text(f"""
**Values the paper leaves open** (stated in `models/example3-coupled.yaml`): the effective zone is a
rectangle 0.245 m on each side of the borehole and 0.25 m beyond its ends; the explosion state is
Table 4's 1600 kg/m^3 and 10 GPa (T = 4303 K with R = 264 J/(kg K); Table 4's 3300 K is inconsistent
with Eq. 13, see docs/physics.md); the Darcy friction of the crack conduits is 0.02; the borehole
holds two chambers, the column (its wall loaded where the detonation front has passed) and the air
gap, joined when the last cell detonates.

**Measured here:** largest column pressure over the first cells {first / 1e9:.2f} GPa; {p_column[-1] / 1e9:.2f}
GPa at 20 us; failed edges at 20 us: {held_edges} with ref. [15]'s loading, {proposed_edges} with the
proposed coupling; the held pressure's work {held_work / 1e6:.0f} MJ against {released / 1e6:.1f} MJ released.

**Not covered yet:** the coupled run stops at about 25 us (the gas integration collapses as cracks
open at GPa pressures), so the end of detonation (69.4 us), the drop when the products reach the gap
(Fig. 22), the 15 ms histories (Figs. 22-25) and the crack patterns at 0.3-15 ms (Fig. 26) are not
reproduced; `example3-borehole` shows the detonation and the gap filling with rigid walls.
""")
case.finish()
