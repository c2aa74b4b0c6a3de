"""Example 3 of the paper, gas and cracking solid coupled, over the first millisecond: Fig. 21 (the
column's gas while the cells detonate), Figs. 22-25 (the borehole's gas), Fig. 26 (crack patterns),
Figs. 27-29 (ref. [15]'s held pressure against the proposed coupling, first 10 us), Figs. 30-32
(effective stress); checks of the balances, the interface work and the trends the paper states."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import blastval  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

case = blastval.Case("explosion in a concrete block, gas and solid coupled, first millisecond")
proposed, held, detonation = case.history("proposed"), case.history("held"), case.history("detonation")
p_exp = 1.0e10  # Pa, Table 4 (the charge's stated explosion pressure)
cell_time = 0.526 / 7580.0 / 400  # s between cells

# --- balances ---------------------------------------------------------------------------------
for name, h in (("detonation", detonation), ("proposed", proposed), ("held", held)):
    case.check(f"{name}: gas mass balance, largest over the run", float(np.max(h.series("mass_balance_error"))), 0.0,
               1e-9, relative=False, why="detonated + added = in chambers + vented, to round-off")
    case.check(f"{name}: gas energy balance, largest over the run", float(np.max(h.series("energy_balance_error"))),
               0.0, 1e-9, relative=False, why="initial + detonated + added - vented - P dV work, to round-off")
    case.check(f"{name}: solid energy balance against the energy released, largest",
               float(np.max(h.series("solid_energy_error_of_explosion"))), 0.0, 1e-2, relative=False,
               why="explicit FEM/DEM, pressures jumping at each cell and on each crack face the gas "
                   "reaches, the block shattering: within 1 %")
# The load work is the solid's own account of what the gas's pressures did on it (its external
# work holds only them and the small preload of new cohesive faces).
load_work = float(proposed.series("interface_load_work")[-1])
case.check("proposed: load work is the solid's external work", load_work,
           float(proposed.series("solid_external_work")[-1]), 1e-3,
           why="each face's load work as the solid counts it; the rest is the cohesive faces' preload "
               "(~1e-4 of G_f per face)")
interface_error = proposed.series("interface_error")
case.check("proposed: interface work mismatch |gas P dV - solid's load work| / energy released, "
           "largest over the run", float(np.max(interface_error)), 0.0, 1e-3, relative=False,
           why="the coupling issue's criterion; see 'Interface energy' below")

# --- Fig. 21: the column's gas while the cells detonate ----------------------------------------
t = proposed.time
p_column = proposed.series("pressure", "column")
p_gap = proposed.series("pressure", "gap")
t_end = 0.526 / 7580.0  # s, the last cell
first = float(np.max(detonation.series("pressure", "column")[detonation.time <= 2e-6]))
case.check("largest column pressure over the first cells", first, p_exp, 0.3, "Pa",
           why="each cell's products start at P_exp; the 1e-6 m^3 clearance (a cell holds 1.3e-5 m^3) "
               "and the wall moving within the first macro step lower the first peaks")
p_20 = float(np.interp(2e-5, detonation.time, detonation.series("pressure", "column")))
case.check_true("the pressure falls below the explosion state while cells keep detonating (Fig. 21)",
                p_20 < 0.5 * p_exp, f"{p_20 / 1e9:.2f} GPa at 20 us, {int(2e-5 / cell_time)} cells detonated",
                why="the wall behind the front expands and the cracks take gas faster than new cells add it")
fig, ax = plt.subplots(figsize=(6.4, 4.0))
td = detonation.time
ax.plot(td * 1e6, detonation.series("pressure", "column") / 1e9, "-", lw=0.8,
        label="column (detonated part of the borehole)")
ax.plot(td * 1e6, detonation.series("pressure", "gap") / 1e9, "--", lw=1.0, label="air gap above the column")
ax.set_xlabel("time (us)")
ax.set_ylabel("pressure (GPa)")
ax.set_title("Fig. 21: borehole pressure while the cells detonate (69.4 us)")
ax.grid(True, alpha=0.3)
ax.legend()
case.figure(fig, "fig21-borehole-pressure-detonation.png", "Fig. 21: borehole pressure during the first cells")

fig = blastval.time_plot("Crack gas (proposed coupling)", "mass in crack chambers (g)",
                         [("column's cracks", t, proposed.series("crack_gas_mass", "column") * 1e3, "-"),
                          ("gap's cracks", t, proposed.series("crack_gas_mass", "gap") * 1e3, "--")],
                         xscale=1e3, xlabel="time (ms)")
case.figure(fig, "crack-gas-mass.png", "Gas in the crack chambers: each crack a chamber fed through a slit conduit")

# --- Figs. 22-25: the borehole's gas (column + gap) over the first millisecond ---------------------
mass = proposed.series("mass", "column") + proposed.series("mass", "gap")
energy = proposed.series("internal_energy", "column") + proposed.series("internal_energy", "gap")
volume = proposed.series("volume", "column") + proposed.series("volume", "gap")
density = mass / volume
# The borehole's pressure: the energy-weighted mean of its two chambers (their gas at one pressure
# once the gap has filled).
p_borehole = (p_column * proposed.series("internal_energy", "column")
              + p_gap * proposed.series("internal_energy", "gap")) / energy
fig, axes = plt.subplots(2, 2, figsize=(11, 7.5))
for ax, (values, label, title) in zip(axes.flat, (
        (p_borehole / 1e9, "pressure (GPa)", "Fig. 22: pressure within the borehole"),
        (energy / 1e6, "internal energy (MJ)", "Fig. 23: internal energy of the borehole gas"),
        (mass, "mass (kg)", "Fig. 24: mass of the borehole gas"),
        (density, "density (kg/m^3)", "Fig. 25: density of the borehole gas"))):
    ax.plot(t * 1e3, values, "-", lw=1.0)
    ax.axvline(t_end * 1e3, color="grey", lw=0.6, ls=":")
    ax.set_xlabel("time (ms)")
    ax.set_ylabel(label)
    ax.set_title(title, fontsize=9)
    ax.grid(True, alpha=0.3)
fig.tight_layout()
case.figure(fig, "fig22-25-borehole-gas.png",
            "Figs. 22-25: pressure, internal energy, mass and density of the borehole gas (column + gap; "
            "dotted: the last cell)")
# The end of detonation: the products reach the gap and the borehole's pressure drops (Fig. 22).
before = float(np.interp(t_end * 0.999, t, p_column))
after_index = int(np.searchsorted(t, t_end + 2e-5))
case.check_true("the column's pressure drops when the last cell opens it to the air gap (Fig. 22)",
                p_column[after_index] < 0.8 * before,
                f"{before / 1e9:.3f} GPa at the last cell, {p_column[after_index] / 1e9:.3f} GPa 20 us later; "
                f"gap {p_gap[after_index] / 1e9:.3f} GPa",
                why="the products expand into the 0.474 m of borehole above the column")
peak = float(np.max(p_borehole))
case.check_true("the borehole's pressure falls far faster than in Example 2 (the paper: 'remarkably fast')",
                p_borehole[-1] < 0.05 * peak,
                f"{p_borehole[-1] / 1e6:.1f} MPa at {t[-1] * 1e3:.1f} ms against a peak of {peak / 1e9:.2f} GPa; "
                "Example 2's chamber keeps ~10 % of its peak 1 ms after ignition",
                why="cracks and the expanding borehole take the gas within microseconds, the bullet's "
                    "mass held Example 2's gas for milliseconds")
vented = proposed.series("mass_vented")
case.check_true("gas escapes from the effective zone once cracks reach its edge (Figs. 22-25)",
                vented[-1] > 0.0, f"{vented[-1] * 1e3:.3f} g vented by {t[-1] * 1e3:.1f} ms",
                why="a crack leaving the zone vents its chamber to the atmosphere")

# --- Figs. 27-28: ref. [15]'s algorithm against the proposed one ----------------------------------
held_wall = held.series("wall_pressure", "column")
case.check("held: the wall carries the explosion pressure until detonation ends",
           float(np.min(held_wall[(held.time > 0) & (held.time < t_end * 0.999)])), p_exp, 1e-12, "Pa",
           why="ref. [15]'s algorithm, prescribed")
released = float(held.series("energy_detonated")[-1])
held_work = float(held.series("interface_held_work")[-1])
gas_work = {name: float(h.series("interface_gas_work")[-1]) for name, h in
            (("detonation", detonation), ("proposed", proposed))}
case.check_true("held: the held pressure does more work than the explosive has released (ref. [15] criticised)",
                held_work > released, f"{held_work / 1e6:.0f} MJ of work against {released / 1e6:.1f} MJ released",
                why="a pressure held at 10 GPa on a moving wall takes its energy from nowhere")
fig, axes = plt.subplots(1, 2, figsize=(11, 4.0))
# Both over the held run's span, the proposed coupling from the finely recorded detonation run.
for ax, h, title in ((axes[0], held, "Fig. 27: algorithm of ref. [15] (held until detonation ends)"),
                     (axes[1], detonation, "Fig. 28: proposed algorithm")):
    shown = h.time <= held.time[-1] * (1 + 1e-9)
    ax.plot(h.time[shown] * 1e6, h.series("wall_pressure", "column")[shown] / 1e9, "-",
            label="pressure on the column's wall")
    ax.plot(h.time[shown] * 1e6, h.series("pressure", "column")[shown] / 1e9, "--", label="column gas pressure")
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
    shot = at(run, held.time[-1])
    draw(ax, shot[1], shot[2], "damage", f"{title}, t = {shot[0] * 1e6:.0f} us", near)
case.figure(fig, "fig29-crack-patterns-algorithms.png",
            f"Fig. 29: cracks around the column at {held.time[-1] * 1e6:.0f} us (red: crack faces; grey: damage)")

whole = ((0.0, 2.0), (0.0, 2.0))
fig, axes = plt.subplots(1, 4, figsize=(15, 4.4))
for ax, time in zip(axes.flat, (3e-4, 5e-4, 5.5e-4, 1e-3)):
    shot = at("proposed", time)
    draw(ax, shot[1], shot[2], "damage", f"t = {shot[0] * 1e3:.2f} ms", whole)
case.figure(fig, "fig26-crack-patterns.png",
            "Fig. 26 (a-c and 1 ms): crack patterns of the whole block (red: crack faces; grey: damage)")

fig, axes = plt.subplots(1, 4, figsize=(14, 4.4))
for ax, time in zip(axes.flat, (5e-5, 1e-4, 3e-4, 5e-4)):
    shot = at("proposed", time)
    art = draw(ax, shot[1], None, "stress", f"t = {shot[0] * 1e3:.2f} ms", whole)
    fig.colorbar(art, ax=ax, shrink=0.7, label="MPa")
case.figure(fig, "fig30-32-effective-stress.png",
            "Figs. 30-32: effective (von Mises) stress spreading from the column and reflected at the edges")

held_edges = int(held.series("solid_failed_edges")[-1])
proposed_edges = int(np.interp(held.time[-1], t, proposed.series("solid_failed_edges")))
case.check_true("ref. [15]'s algorithm cracks more around the borehole (Fig. 29)", held_edges > proposed_edges,
                f"failed edges at {held.time[-1] * 1e6:.0f} us: {held_edges} held, {proposed_edges} proposed",
                why="10 GPa held on the whole borehole does more work than the coupled gas")

# Cracks from the reflected tension at the free edges (the paper's discussion of Fig. 30): the P wave
# (c_p = 2.92 km/s in Table 3's concrete) reaches the bottom and top edges, 0.5 m from the slot's
# ends, at ~0.17 ms and the sides, 1 m away, at ~0.34 ms.
def crack_points(run, time):
    shot = at(run, time)
    if not shot[2]:
        return np.zeros((0, 2)), shot[0]
    cracks = blastval.read_vtu(shot[2])
    return cracks["points"][:, :2], shot[0]


early, t_early = crack_points("proposed", 1e-4)
late, t_late = crack_points("proposed", 1e-3)
near_edge = lambda p: np.sum((np.minimum.reduce([p[:, 0], 2.0 - p[:, 0], p[:, 1], 2.0 - p[:, 1]]) < 0.1)
                             & ((np.abs(p[:, 0] - 1.0) > 0.3) | (np.abs(p[:, 1] - 1.0) > 0.8))) if len(p) else 0
case.check_true("cracks start at the borehole, and later at the free edges from reflected tension (Fig. 30)",
                near_edge(early) == 0 and near_edge(late) > 0,
                f"crack points within 0.1 m of an edge: {near_edge(early)} at {t_early * 1e3:.2f} ms, "
                f"{near_edge(late)} at {t_late * 1e3:.2f} ms",
                why="no wave has reached an edge by 0.1 ms; the compressive wave reflects from the free "
                    "edges as tension from ~0.17 ms on")

case.text(f"""
**Values the paper leaves open** (stated in `models/example3-coupled.yaml`): the effective zone is a
rectangle 0.245 m on each side of the borehole and 0.25 m beyond its ends; the explosion state is
Table 4's 1600 kg/m^3 and 10 GPa (T = 4303 K with R = 264 J/(kg K); Table 4's 3300 K is inconsistent
with Eq. 13, see docs/physics.md); the Darcy friction of the crack conduits is 0.02; the borehole
holds two chambers, the column (its wall loaded where the detonation front has passed) and the air
gap, joined when the last cell detonates.

**Measured here:** largest column pressure over the first cells {first / 1e9:.2f} GPa; {p_20 / 1e9:.2f} GPa
at 20 us; {before / 1e9:.3f} GPa at the last cell and {p_column[after_index] / 1e9:.3f} GPa 20 us later;
{p_borehole[-1] / 1e6:.1f} MPa at {t[-1] * 1e3:.1f} ms; failed edges at {held.time[-1] * 1e6:.0f} us: {held_edges} with ref. [15]'s
loading, {proposed_edges} with the proposed coupling; the held pressure's work {held_work / 1e6:.0f} MJ
against {released / 1e6:.1f} MJ released.

**Not covered here:** the paper's 15 ms (Fig. 26 d-f at 5, 10, 15 ms) are the long case
example3-coupled-15ms, which `blastfdem validate` runs only when named
(`blastfdem validate example3-coupled-15ms`): the coupled run takes about 25 s for its first
millisecond on a 2-core machine and about 5 minutes for the 15 ms, so the suite stops at 1 ms. The held algorithm is run to 10 us only: at 11 us the 10 GPa held on the wall (half
of E) crushes a triangle at the slot's bottom corner inside out, and the solid refuses to go on with
an inverted element. So Fig. 27's drop at the release (69.4 us) is not reproduced here; the sudden
expansion it shows is what `loading: held` does at `held_until`: the gas takes at once the volume the
wall has reached.

**Interface energy:** each chamber's gas volume moves by the volume its loaded walls swept (the
solid counts it face by face with the work), and the solid carries each macro step's pressures over
the whole step, so the work the solid takes from the gas loads is its own external work
({load_work / 1e6:.2f} MJ by {t[-1] * 1e3:.1f} ms) and walls the gas does not load (ahead of the
detonation front, out of the zone) do not change its volume. The gas's P dV
({gas_work["proposed"] / 1e6:.2f} MJ) differs from it by the splitting's time error:
{float(np.max(interface_error)):.1e} of the energy released at most (at
{t[int(np.argmax(interface_error))] * 1e6:.0f} us, among the first cells, when little energy is released yet),
{float(interface_error[-1]):.1e} at {t[-1] * 1e3:.1f} ms. A crack face whose sides sweep past each other
takes the gas with it for that step and then holds none until its sides part (docs/design.md).
""")

case.finish()
