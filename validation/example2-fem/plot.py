"""Example 2 as an axisymmetric FEM: the gun and the bullet coupled to the gas, against the lumped
model with the same losses and Table 2 (Figs. 11-18)."""
import csv
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import blastval  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

case = blastval.Case("Example 2 as an axisymmetric FEM (gun, bullet, bore contact), Figs. 11-18")
travel = 0.2060               # m, the bullet's base from its start to the muzzle (models/solid/example2-gun.geo)
v_exit = 1913.0e-6            # m^3, the gun's total volume (paper)
friction = 0.05               # Coulomb coefficient of the friction runs (case.yaml)
lumped_model = os.path.join(case.case_dir, "..", "..", "models", "example2-projectile.yaml")

with open(os.path.join(case.case_dir, "table2.csv")) as f:
    rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))][1:]
paper = [dict(zip(("me", "rho", "p", "v", "ke"), map(float, r))) for r in rows]


def exit_index(h):
    """First record at which the bullet's base has passed the muzzle."""
    return int(np.argmax(h.series("solid_bullet_displacement_y") >= travel))


def lumped_with_friction(tag, force):
    """The lumped model with a constant bore friction force (N): the FEM run's friction work over
    the travel, so that both carry the same loss."""
    out = os.path.join(case.out_dir, "runs", f"lumped-{tag}-friction")
    me = int(tag[2:]) / 1000.0
    subprocess.run([case.blastfdem, "run", lumped_model, "-o", out, "-q", "--set", f"charges.0.mass={me}",
                    "--set", "solver.end_time=0.012", "--set", f"bodies.0.friction_force={force!r}"], check=True)
    return blastval.History(os.path.join(out, "history.nc"))


table = ["| M_e (g) | E_max FEM / lumped (kJ), no friction | diff | FEM: strain + gun kinetic at exit (J) "
         "| E_max FEM / lumped (kJ), friction 0.05 | diff | friction work (J) | E_max loss / friction work "
         "| V_max FEM / paper (m/s) | E_max FEM / paper (kJ) |",
         "|---|---|---|---|---|---|---|---|---|---|"]
runs = {}
for ref in paper:
    tag = f"me{int(ref['me']):02d}"
    label = f"{ref['me']:.0f} g"
    fem, fem_f, lumped = case.history(f"fem-{tag}"), case.history(f"fem-{tag}-friction"), case.history(f"lumped-{tag}")
    k, k_f = exit_index(fem), exit_index(fem_f)
    work_f = float(fem_f.series("solid_friction_dissipated")[k_f])
    lumped_f = lumped_with_friction(tag, work_f / travel)
    runs[tag] = (fem, fem_f, lumped, lumped_f)
    e_fem = fem.series("solid_bullet_kinetic_energy").max()
    e_lumped = lumped.series("kinetic_energy", "bullet").max()
    e_fem_f = fem_f.series("solid_bullet_kinetic_energy").max()
    e_lumped_f = lumped_f.series("kinetic_energy", "bullet").max()
    elastic = float(fem.series("solid_strain_energy")[k] + fem.series("solid_gun_kinetic_energy")[k])
    # The criterion: the FEM and the lumped model with the same losses within 5 %.
    case.check(f"E_max FEM vs lumped, no friction, {label}", e_fem, e_lumped, 5e-2, "J",
               why="the same gas; the FEM adds the gun's and the bullet's elasticity (measured below)")
    case.check(f"E_max FEM vs lumped with the FEM's friction work, friction {friction}, {label}", e_fem_f,
               e_lumped_f, 5e-2, "J", why="the same losses: the lumped bullet carries the FEM's mean friction force")
    # The gas's work up to the exit follows its isentrope (no leak, one uniform chamber), whatever
    # the bullet's speed: what friction takes comes out of the bullet's energy, joule for joule.
    case.check(f"friction: E_max lost = friction work, {label}", e_fem - e_fem_f, work_f, 2e-2, "J",
               why="isentropic gas work to the exit is path-independent; left: exit within one record, elastic energy")
    volume = fem.series("volume", "gun")
    case.check(f"gas volume at the exit vs the gun's 1913 cm^3, {label}", float(volume[k]), v_exit, 2e-3, "m^3",
               why="one record (50 us) past the exit at ~40 m/s adds <= 2e-3 x 1913 cm^3 of travel")
    hole = fem.series("hole_volume", "gun")
    case.check(f"gas volume (walls' sweep) vs the mesh's enclosure, {label}",
               float(np.max(np.abs(volume[: k + 1] - hole[: k + 1]) / hole[: k + 1])), 0.0, 1e-4, relative=False,
               why="bore faces load by their midpoint: the sweep misses or adds the bore's radial expansion "
                   "(2 P R / E ~ 5e-4 at 15 g) over half a face (6 mm) of the 38 mm chamber, <= 1e-4")
    mass = fem.series("mass", "gun")
    before = mass[: max(k - 1, 1)]
    case.check(f"gas mass constant until the bullet leaves, {label}",
               float(np.max(np.abs(before - before[0]) / before[0])), 0.0, 1e-12, relative=False,
               why="closed gun before the exit (paper Fig. 14): round-off")
    case.check_true(f"the muzzle vents once the bullet has left, {label}",
                    fem.series("mass_vented")[-1] > 0.9 * mass[k] and fem.series("mass_vented")[max(k - 1, 0)] == 0.0,
                    f"vented {fem.series('mass_vented')[-1] * 1e3:.2f} g of {mass[k] * 1e3:.2f} g by 12 ms, none before",
                    why="bullet_exit opens the muzzle conduit")
    for name, h in (("", fem), (", friction", fem_f)):
        case.check(f"gas mass balance{name}, {label}", h.series("mass_balance_error").max(), 0.0, 1e-12,
                   relative=False, why="round-off: accumulators integrated with the chambers")
        case.check(f"gas energy balance{name}, {label}", h.series("energy_balance_error").max(), 0.0, 1e-12,
                   relative=False, why="round-off: accumulators integrated with the chambers")
        case.check(f"solid energy balance{name}, {label}", h.series("solid_energy_error_of_explosion").max(), 0.0,
                   1e-3, relative=False, why="explicit central differences, trapezoidal load work")
        case.check(f"interface work mismatch{name}, {label}", h.series("interface_error").max(), 0.0, 1e-3,
                   relative=False, why="the coupling's bound: P dV of the gas vs the load work on the solid")
    v_fem = fem.series("solid_bullet_velocity_y").max()
    table.append(f"| {ref['me']:.0f} | {e_fem / 1e3:.3f} / {e_lumped / 1e3:.3f} | {(e_fem - e_lumped) / e_lumped:+.2%} "
                 f"| {elastic:.1f} | {e_fem_f / 1e3:.3f} / {e_lumped_f / 1e3:.3f} | {(e_fem_f - e_lumped_f) / e_lumped_f:+.2%} "
                 f"| {work_f:.0f} | {(e_fem - e_fem_f) / work_f:.3f} | {v_fem:.1f} / {ref['v']:.1f} "
                 f"| {e_fem / 1e3:.2f} / {ref['ke']:.2f} |")

case.text("""### The FEM gun against the lumped gun

The gun and its 18 kg bullet are elastic steel (E = 200 GPa, nu = 0.3) meshed with ~480 linear
triangles (models/solid/example2-gun.geo; the paper used 41 + 8 elements). The gas chamber is the
space between the breech, the bore and the bullet's base: its volume is the revolved enclosure of
the deformed mesh cut at the base's corner, and the gas loads the base and the bore behind it.
When the base passes the muzzle, the coupling fires `bullet_exit` and the muzzle conduit opens,
as the lumped model's bullet does. Gas, charge and explosion state are the lumped model's (Table 1,
u_exp = Q_exp), so that the two differ only by what the solid adds.

""" + "\n".join(table) + """

Without friction, the FEM's maximum kinetic energy is the lumped model's to within a few 1e-4:
what the gas does on the gun's wall and what stays in the bodies as strain energy and the gun's
ringing (fourth column) is all the solid adds. With Coulomb friction 0.05 on the bore, the bullet
is pressed on the bore by its own Poisson expansion under the base pressure; the friction work is
taken from its kinetic energy joule for joule (the gas's work up to the exit follows its isentrope
whatever the bullet's speed), and the lumped bullet given the same mean force lands on the same
energy. Table 2's energies are ~10 % above both, as in the lumped case (validation/example2-projectile:
the explosion-state energy u_exp = Q_exp; the calibration case fits it). After the exit the
bullet keeps the atmosphere's 101 kPa on its front while the muzzle jet on its base is not modelled,
so its energy falls by ~0.1 % per ms; the maximum is at the exit.
""")

labels = {"pressure": ("Fig. 12: gas pressure in the gun", "pressure (Pa)"),
          "internal_energy": ("Fig. 13: internal energy of the gas", "internal energy (J)"),
          "mass": ("Fig. 14: gas mass in the gun", "mass (kg)"),
          "density": ("Fig. 15: gas density in the gun", "density (kg/m^3)")}
for number, (variable, (title, ylabel)) in enumerate(labels.items(), start=12):
    curves = []
    for colour, (tag, (fem, fem_f, lumped, _)) in enumerate(runs.items()):
        me = int(tag[2:])
        curves.append((f"{me} g FEM", fem.time, fem.series(variable, "gun"), f"C{colour}-"))
        curves.append((f"{me} g lumped", lumped.time, lumped.series(variable, "gun"), f"C{colour}:"))
    fig = blastval.time_plot(title, ylabel, curves)
    case.figure(fig, f"fig{number}-{variable}.png", title + ": FEM gun (solid) and lumped model (dotted)")

for number, (fem_name, lumped_name, title, ylabel) in enumerate(
        [("solid_bullet_velocity_y", "velocity", "Fig. 16: projectile velocity", "velocity (m/s)"),
         ("solid_bullet_kinetic_energy", "kinetic_energy", "Fig. 17: projectile kinetic energy", "kinetic energy (J)")],
        start=16):
    curves = []
    for colour, (tag, (fem, fem_f, lumped, lumped_f)) in enumerate(runs.items()):
        me = int(tag[2:])
        curves.append((f"{me} g FEM", fem.time, fem.series(fem_name), f"C{colour}-"))
        curves.append((f"{me} g lumped", lumped.time, lumped.series(lumped_name, "bullet"), f"C{colour}:"))
        curves.append((f"{me} g FEM, friction {friction}", fem_f.time, fem_f.series(fem_name), f"C{colour}--"))
    fig = blastval.time_plot(title, ylabel, curves)
    case.figure(fig, f"fig{number}-{lumped_name}.png",
                title + ": FEM (solid), lumped (dotted), FEM with bore friction (dashed)")

fig, ax = plt.subplots(figsize=(6.4, 4.0))
me = [r["me"] for r in paper]
ax.plot(me, [r["ke"] for r in paper], "ko", label="paper, Table 2")
ax.plot(me, [runs[f"me{int(m):02d}"][2].series("kinetic_energy", "bullet").max() / 1e3 for m in me], "s:",
        label="lumped model")
ax.plot(me, [runs[f"me{int(m):02d}"][0].series("solid_bullet_kinetic_energy").max() / 1e3 for m in me], "x-",
        label="FEM gun")
ax.plot(me, [runs[f"me{int(m):02d}"][1].series("solid_bullet_kinetic_energy").max() / 1e3 for m in me], "^--",
        label=f"FEM gun, bore friction {friction}")
ax.plot(me, [runs[f"me{int(m):02d}"][3].series("kinetic_energy", "bullet").max() / 1e3 for m in me], "v:",
        label="lumped, the FEM's friction work")
ax.set_xlabel("explosive mass (g)")
ax.set_ylabel("maximum kinetic energy (kJ)")
ax.set_title("Fig. 18: maximum kinetic energy of the projectile")
ax.grid(True, alpha=0.3)
ax.legend(fontsize=8)
case.figure(fig, "fig18-max-kinetic-energy.png", "Fig. 18: maximum kinetic energy vs explosive mass, FEM and lumped")

# Fig. 11: the bullet's positions (M_e = 15 g), from the mesh snapshots.
shots = blastval.snapshots(os.path.join(case.out_dir, "runs", "fem-me15"))
times = [0.0, 2.0e-3, 4.0e-3, 6.0e-3]
fig, axes = plt.subplots(1, len(times), figsize=(9.0, 4.4), sharey=True)
for ax, time in zip(axes, times):
    t, solid_vtu, _ = min(shots, key=lambda s: abs(s[0] - time))
    solid = blastval.read_vtu(solid_vtu)
    points = solid["points"][:, :2]
    triangles = solid["connectivity"].reshape(-1, 3)
    bullet = solid["fragment"] != solid["fragment"][0]
    ax.tripcolor(points[:, 0], points[:, 1], triangles, facecolors=np.where(bullet, 0.7, 0.15), cmap="Greys",
                 vmin=0.0, vmax=1.0, edgecolors="k", linewidth=0.2)
    ax.set_aspect("equal")
    ax.set_xlim(0.0, 0.1)
    ax.set_ylim(-0.05, 0.6)
    ax.set_title(f"t = {t * 1e3:.1f} ms", fontsize=9)
    ax.set_xlabel("r (m)")
axes[0].set_ylabel("z (m)")
case.figure(fig, "fig11-projectile-positions.png",
            "Fig. 11: the bullet (shaded) in the gun at 0, 2, 4 and 6 ms, M_e = 15 g (the muzzle at z = 0.244 m)")
case.finish()
