"""Example 3 of the paper: nitroglycerin in the borehole of a concrete block, gas and cracking
solid coupled. Figures 21-32; checks of the balances and of the trends the paper states."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import blastval  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

case = blastval.Case("explosion in a concrete block, gas and solid coupled (Figs. 21-32)")
early, proposed, held, ex2 = (case.history(r) for r in ("early", "proposed", "held", "example2"))
t_detonation = 0.526 / 7580.0  # s: the column consumed (400 cells at the VOD)
charge = 8.416                  # kg (Table 4)


def borehole(h, name):
    return h.series(name, "borehole")


# --- balances ---------------------------------------------------------------------------------
for name, h in (("early", early), ("proposed", proposed), ("held", held)):
    # Mass: the vented mass and the chambers' gas are integrated together: round-off only.
    case.check(f"{name}: gas mass balance, largest over the run", float(np.max(h.series("mass_balance_error"))), 0.0,
               1e-9, relative=False, why="detonated = in chambers + vented, to round-off")
    case.check(f"{name}: gas energy balance, largest over the run", float(np.max(h.series("energy_balance_error"))),
               0.0, 1e-9, relative=False, why="initial + detonated - vented - P dV work, to round-off")
    case.check(f"{name}: solid energy balance, largest over the run",
               float(np.max(h.series("solid_energy_balance_error"))), 0.0, 1e-2, relative=False,
               why="explicit FEM/DEM with contact: within 1 % (issue target)")
for name, h in (("early", early), ("proposed", proposed)):
    case.check(f"{name}: interface work mismatch (gas P dV - load work), largest over the run",
               float(np.max(h.series("interface_error"))), 0.0, 1e-3, relative=False,
               why="operator splitting: the two works agree to 1e-3 of the gas energy")
    energy = h.series("energy_detonated")[-1] + h.series("internal_energy", "borehole")[0]
    case.check(f"{name}: largest single macro step's interface mismatch",
               float(h.series("interface_step_mismatch")[-1] / energy), 0.0, 1e-3, relative=False,
               why="each macro step within 1e-3 of the gas energy")
t = early.time
detonated = early.series("mass_detonated")
done = t[np.argmax(detonated >= charge * (1 - 1e-12))]
case.check("time the 400th cell detonates", done, t_detonation, 1e-6 / t_detonation, "s",
           why="records every 0.5 us: the first record at or after 69.39 us")

# --- Fig. 21: the borehole pressure while the cells detonate ------------------------------------
p = borehole(early, "pressure")
fig, ax = plt.subplots(figsize=(6.4, 4.0))
window = t <= 1.5 * t_detonation
ax.plot(t[window] * 1e6, p[window] / 1e6, "-", lw=1.0)
ax.axvline(t_detonation * 1e6, color="gray", ls=":", label="column consumed (69.4 us)")
ax.set_xlabel("time (us)")
ax.set_ylabel("borehole pressure (MPa)")
ax.set_title("Fig. 21: borehole pressure during the detonation of the cells")
ax.grid(True, alpha=0.3)
ax.legend()
case.figure(fig, "fig21-borehole-pressure-detonation.png", "Fig. 21: borehole pressure while the 400 cells detonate")

# The end of detonation: the pressure stops gaining from new cells and falls faster after it.
before = (t >= t_detonation - 5e-6) & (t <= t_detonation)
after = (t >= t_detonation) & (t <= t_detonation + 5e-6)
slope_before = np.polyfit(t[before], p[before], 1)[0]
slope_after = np.polyfit(t[after], p[after], 1)[0]
case.check_true("the pressure falls faster once detonation ends (Fig. 22's drop)", slope_after < slope_before,
                f"dP/dt {slope_before:.3e} Pa/s before, {slope_after:.3e} Pa/s after 69.4 us",
                why="no more cells feed the gas while the borehole and cracks keep growing")

# --- Figs. 22-25: the borehole gas over the whole run -------------------------------------------
for number, name, label, scale in ((22, "pressure", "pressure (MPa)", 1e-6),
                                   (23, "internal_energy", "internal energy (MJ)", 1e-6),
                                   (24, "mass", "mass (kg)", 1.0), (25, "density", "density (kg/m^3)", 1.0)):
    fig = blastval.time_plot(f"Fig. {number}: borehole gas {name.replace('_', ' ')}", label,
                             [("proposed coupling", proposed.time, borehole(proposed, name) * scale, "-")])
    case.figure(fig, f"fig{number}-borehole-{name.replace('_', '-')}.png",
                f"Fig. {number}: {name.replace('_', ' ')} of the borehole gas")


def half_time(h, chamber):
    """Time from the pressure peak to half of it (s)."""
    pressure = h.series("pressure", chamber)
    peak = int(np.argmax(pressure))
    below = np.nonzero(pressure[peak:] <= 0.5 * pressure[peak])[0]
    return (h.time[peak + below[0]] - h.time[peak]) if below.size else float("inf")


half3, half2 = half_time(proposed, "borehole"), half_time(ex2, "gun")
case.check_true("the borehole pressure falls faster than Example 2's gun pressure (paper, Fig. 21 text)",
                half3 < half2, f"peak to half peak: {half3 * 1e3:.3f} ms here, {half2 * 1e3:.3f} ms in Example 2",
                why="the gas escapes into cracks instead of pushing an 18 kg bullet")

# --- Figs. 27-28: ref. [15]'s algorithm against the proposed one ----------------------------------
fig, axes = plt.subplots(1, 2, figsize=(11, 4.0))
for ax, h, title in ((axes[0], held, "Fig. 27: algorithm of ref. [15] (held until detonation ends)"),
                     (axes[1], early, "Fig. 28: proposed algorithm")):
    ax.plot(h.time * 1e6, h.series("wall_pressure", "borehole") / 1e6, "-", label="pressure on the wall")
    ax.plot(h.time * 1e6, borehole(h, "pressure") / 1e6, "--", label="gas pressure")
    ax.set_xlim(0, 400)
    ax.set_xlabel("time (us)")
    ax.set_ylabel("pressure (MPa)")
    ax.set_title(title, fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend()
case.figure(fig, "fig27-28-borehole-pressure-algorithms.png",
            "Figs. 27-28: borehole pressure by the algorithm of ref. [15] and by the proposed coupling")


# --- crack patterns from the mesh snapshots (Figs. 26, 29) ---------------------------------------
def draw(ax, solid_vtu, crack_vtu, field="damage", title=""):
    solid = blastval.read_vtu(solid_vtu)
    points = solid["points"][:, :2]
    triangles = solid["connectivity"].reshape(-1, 3)
    if field == "damage":
        values, cmap, label = solid["damage"], "Greys", "damage"
    else:
        s = solid["stress"]  # 3x3 tensors, row-major
        sxx, syy, szz, sxy = s[:, 0], s[:, 4], s[:, 8], s[:, 1]
        values = np.sqrt(0.5 * ((sxx - syy) ** 2 + (syy - szz) ** 2 + (szz - sxx) ** 2) + 3 * sxy ** 2) / 1e6
        cmap, label = "jet", "effective stress (MPa)"
    art = ax.tripcolor(points[:, 0], points[:, 1], triangles, facecolors=values, cmap=cmap, shading="flat")
    if crack_vtu and field == "damage":
        cracks = blastval.read_vtu(crack_vtu)
        if cracks["points"].size:
            segments = cracks["points"][:, :2].reshape(-1, 2, 2)
            ax.add_collection(LineCollection(segments, colors="red", linewidths=0.6))
    ax.set_aspect("equal")
    ax.set_xlim(0, 2.2)
    ax.set_ylim(0, 2.2)
    ax.set_title(title, fontsize=9)
    ax.set_xticks([])
    ax.set_yticks([])
    return art


def at(run, time):
    shots = blastval.snapshots(os.path.join(case.out_dir, "runs", run))
    return min(shots, key=lambda s: abs(s[0] - time))


panels = [("early", 3e-4), ("early", 5e-4), ("early", 5.5e-4), ("proposed", 5e-3), ("proposed", 1e-2),
          ("proposed", 1.5e-2)]
fig, axes = plt.subplots(2, 3, figsize=(11, 7.5))
for ax, (run, time), letter in zip(axes.flat, panels, "abcdef"):
    shot = at(run, time)
    draw(ax, shot[1], shot[2], title=f"({letter}) t = {shot[0] * 1e3:.2f} ms")
case.figure(fig, "fig26-crack-patterns.png", "Fig. 26: crack patterns (red: crack faces; grey: damage)")

fig, axes = plt.subplots(1, 2, figsize=(9, 4.6))
for ax, run, title in ((axes[0], "held", "(a) algorithm of ref. [15]"), (axes[1], "proposed", "(b) proposed")):
    shot = at(run, 2e-3)
    draw(ax, shot[1], shot[2], title=f"{title}, t = {shot[0] * 1e3:.2f} ms")
case.figure(fig, "fig29-crack-patterns-algorithms.png", "Fig. 29: crack patterns of the two algorithms at 2 ms")

fig, axes = plt.subplots(2, 3, figsize=(11, 7.5))
for ax, time in zip(axes.flat, (5e-5, 1e-4, 2e-4, 3e-4, 4e-4, 5e-4)):
    shot = at("early", time)
    art = draw(ax, shot[1], None, field="stress", title=f"t = {shot[0] * 1e3:.2f} ms")
    fig.colorbar(art, ax=ax, shrink=0.7)
case.figure(fig, "fig30-32-effective-stress.png", "Figs. 30-32: effective (von Mises) stress at 0.05-0.5 ms")


def crack_midpoints(crack_vtu):
    cracks = blastval.read_vtu(crack_vtu)
    if not cracks["points"].size:
        return np.zeros((0, 2))
    return cracks["points"][:, :2].reshape(-1, 2, 2).mean(axis=1)


def near_borehole(m):
    return (np.abs(m[:, 0] - 1.0) < 0.2) & (m[:, 1] > 0.3) & (m[:, 1] < 1.7)


held_faces = int(near_borehole(crack_midpoints(at("held", 2e-3)[2])).sum())
proposed_faces = int(near_borehole(crack_midpoints(at("proposed", 2e-3)[2])).sum())
case.check_true("ref. [15]'s algorithm cracks more around the borehole (Fig. 29)", held_faces > proposed_faces,
                f"crack face sides within 0.2 m of the borehole at 2 ms: {held_faces} held, {proposed_faces} proposed",
                why="10 GPa held on the wall for 69 us does more work than the coupled gas")
final = crack_midpoints(at("proposed", 1.5e-2)[2])
at_slot = int(near_borehole(final).sum())
at_edges = int(((final[:, 0] < 0.1) | (final[:, 0] > 1.9) | (final[:, 1] > 1.9)).sum())
case.check_true("cracks start at the borehole", at_slot > 0, f"{at_slot} crack face sides within 0.2 m of it")
case.check_true("cracks at the free edges (reflected tension, Fig. 30 discussion)", at_edges > 0,
                f"{at_edges} crack face sides within 0.1 m of the left, right and top edges")

peak = float(np.max(borehole(early, "pressure")))
case.text(f"""
**Values the paper leaves open** (stated in `models/example3-coupled.yaml`): the effective zone is a
rectangle 0.245 m on each side of the borehole and 0.25 m beyond its ends; the explosion state is
Table 4's T_exp = 3300 K with R = 264 J/(kg K) (Table 4 is inconsistent with Eq. 13: 10 GPa at
1600 kg/m^3 and 3300 K needs R = 344 J/(kg K)); the crack vent's Darcy friction is 0.02.

**Measured here:** peak borehole pressure {peak / 1e6:.1f} MPa; pressure from its peak to half of it in
{half3 * 1e3:.3f} ms (Example 2: {half2 * 1e3:.3f} ms); crack face sides near the borehole at 2 ms:
{held_faces} with ref. [15]'s loading, {proposed_faces} with the proposed coupling.

**Known limits of this model:** the borehole is one well-mixed chamber, so each cell's products mix at
once into the whole gas volume (the air above the column included) instead of starting at the
explosion pressure in their own cell; the paper's per-cell 10 GPa peaks need the column and the
gap as separate chambers. The gas in the cracks it reaches is at the borehole's pressure (lumped),
and cracks that leave the effective zone vent through one slit conduit.
""")
case.finish()
