"""Example 2 of the paper: the projectile test. Figures 12-18, Table 2, both flow modes."""
import csv
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import blastval  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

case = blastval.Case("projectile test, Tables 1-2 and Figs. 12-18")
# Model constants (models/example2-projectile.yaml).
gamma, R, a, b = 1.15, 264.0, 10.99e-10, 4.0
V0, V1, bore, p_back = 295.0e-6, 1913.0e-6, 7.854e-3, 101325.0
travel = 0.2060
cv = R / (gamma - 1.0)
# The explosion state: u_exp = Table 1's Q_exp; Table 2's P_exp follow T_exp = 4920 K instead.
q_exp, t_exp = 6.28e6, 4920.0
datum_ratio = q_exp / (cv * t_exp)  # 0.725: P_exp = rho R u_exp / Cv scales with u_exp

with open(os.path.join(case.case_dir, "table2.csv")) as f:
    rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))][1:]
paper = [dict(zip(("me", "rho", "p", "v", "ke"), map(float, r))) for r in rows]


def isentropic_kinetic_energy(h):
    """Lossless bound: the gas follows its isentrope (paper Eq. 17) from V0 to V_exit; the bullet
    gets the gas work less the back-pressure work p_b (V_exit - V0)."""
    m = h.series("mass", "gun")[0]
    rho0, T0 = h.series("density", "gun")[0], h.series("temperature", "gun")[0]
    v_exit = V0 + bore * travel
    rho1 = m / v_exit
    ratio = rho1 / rho0
    T1 = T0 * ratio ** (gamma - 1.0) * math.exp(-(gamma - 1.0) * a * rho0 ** (b - 1.0) / (b - 1.0)
                                                * (1.0 - ratio ** (b - 1.0)))
    return m * cv * (T0 - T1) - p_back * (v_exit - V0)


table = ["| M_e (g) | rho_exp (kg/m^3) ours / paper | P_exp (Pa) ours / paper | V_max (m/s) ours / paper (diff) "
         "| E_max (kJ) ours / paper (diff) | E_max paper mode (kJ) | lossless bound (kJ) | venting time to 1 % gauge pressure (ms) consistent / paper |",
         "|---|---|---|---|---|---|---|---|"]
histories = {}
for ref in paper:
    tag = f"me{int(ref['me']):02d}"
    hc, hp = case.history(tag + "-consistent"), case.history(tag + "-paper")
    histories[tag] = (hc, hp)
    rho_exp = hc.series("density", "gun")[0]
    p_exp = hc.series("pressure", "gun")[0]
    v_max = hc.series("velocity", "bullet").max()
    ke_max = hc.series("kinetic_energy", "bullet").max()
    ke_paper_mode = hp.series("kinetic_energy", "bullet").max()
    bound = isentropic_kinetic_energy(hc)
    # 0.5 %: the paper's 3-digit rounding (0.3 %) plus the 1 kPa initial fill (<= 0.08 %).
    case.check(f"rho_exp, {ref['me']:.0f} g", rho_exp, ref["rho"], 5e-3, "kg/m^3", why="3-digit table + 1 kPa fill")
    # 1 %: R = 264 vs the table's 264.4-264.9 (0.3 %), the a-term of Eq. 13 (< 0.02 %), rounding.
    case.check(f"P_exp vs Table 2 x Q_exp / (Cv T_exp), {ref['me']:.0f} g", p_exp, ref["p"] * datum_ratio, 1e-2,
               "Pa", why="R rounded to 264; 3-digit table")
    case.check(f"E_max equals the lossless isentropic work, {ref['me']:.0f} g", ke_max, bound, 1e-5, "J",
               why="no friction, no leak before exit: only integrator error (rtol 1e-8)")
    mass = hc.series("mass", "gun")
    t = hc.time
    exit_index = np.argmax(hc.series("position", "bullet") >= travel - 1e-12)
    exit_time = t[exit_index]
    before = mass[: max(exit_index - 1, 1)]
    case.check(f"gas mass constant until the bullet leaves, {ref['me']:.0f} g",
               float(np.max(np.abs(before - before[0]) / before[0])), 0.0, 1e-12, relative=False,
               why="closed gun before exit (paper Fig. 14): round-off")
    vent = []  # time after the exit for the gauge pressure to fall to 1 % of its value at the exit
    for h in (hc, hp):
        gauge = h.series("pressure", "gun") - p_back
        after = h.time >= exit_time
        gone = np.nonzero(after & (gauge < 0.01 * gauge[exit_index]))[0]
        vent.append((h.time[gone[0]] - exit_time) * 1e3 if len(gone) else float("nan"))
    table.append(f"| {ref['me']:.0f} | {rho_exp:.1f} / {ref['rho']:.1f} | {p_exp:.3g} / {ref['p']:.3g} | "
                 f"{v_max:.1f} / {ref['v']:.1f} ({(v_max - ref['v']) / ref['v']:+.1%}) | "
                 f"{ke_max / 1e3:.2f} / {ref['ke']:.2f} ({(ke_max / 1e3 - ref['ke']) / ref['ke']:+.1%}) | "
                 f"{ke_paper_mode / 1e3:.2f} | {bound / 1e3:.2f} | {vent[0]:.2f} / {vent[1]:.2f} |")
    case.check(f"mass balance, {ref['me']:.0f} g", hc.series("mass_balance_error").max(), 0.0, 1e-12,
               relative=False, why="round-off: accumulators integrated with the chambers")
    case.check(f"energy balance, {ref['me']:.0f} g", hc.series("energy_balance_error").max(), 0.0, 1e-12,
               relative=False, why="round-off: accumulators integrated with the chambers")

case.text("""### Table 2 reproduced

Assumptions (not printed in the paper): bore 100 mm (area 78.54 cm^2), so the bullet leaves after
0.206 m; gas constant 264 J/(kg K) from Table 2 itself (its P_exp column read in reverse order);
the explosion state stated by its energy, u_exp = Table 1's Q_exp = 6.28 MJ/kg, the convention of
every shipped model (Example 1 takes its Q the same way). Table 1's T_exp = 4920 K is not
consistent with Q_exp: with Cv = R/(gamma-1) = 1760 J/(kg K) it holds 8.66 MJ/kg, and Table 2's
P_exp follow it, so ours are 0.725 of them. The compartment's air is neglected (1 kPa fill); no
bore friction, no gas leak before the bullet leaves.

""" + "\n".join(table) + """

With u_exp = Q_exp our lossless model lands about 10 % below the paper's kinetic energies, with
u_exp = Cv T_exp it would land 24 % above, at all three charges alike: a misfit proportional to
the charge, which is what a different u_exp does. The calibration case (`validation/calibration/`)
fits u_exp with Table 1's gamma = 1.15 (the preferred fit) and, as the alternative, gamma with u_exp
held. The paper's statement that the internal energy "remains almost unchanged" until the bullet
leaves does not hold for an isentropic expansion from 295 to 1913 cm^3: U falls by
1 - (295/1913)^0.15 = 24 % (Fig. 13). The flow mode only matters once the muzzle opens: the
maximum kinetic energy is the same in both modes; the venting differs (last column).
""")

labels = {"pressure": ("Fig. 12: gas pressure in the gun", "pressure (Pa)", "gun"),
          "internal_energy": ("Fig. 13: internal energy of the gas", "internal energy (J)", "gun"),
          "mass": ("Fig. 14: gas mass in the gun", "mass (kg)", "gun"),
          "density": ("Fig. 15: gas density in the gun", "density (kg/m^3)", "gun"),
          "velocity": ("Fig. 16: projectile velocity", "velocity (m/s)", "bullet"),
          "kinetic_energy": ("Fig. 17: projectile kinetic energy", "kinetic energy (J)", "bullet")}
for number, (variable, (title, ylabel, entry)) in enumerate(labels.items(), start=12):
    curves = []
    for colour, (tag, (hc, hp)) in enumerate(histories.items()):
        me = int(tag[2:])
        curves.append((f"{me} g consistent", hc.time, hc.series(variable, entry), f"C{colour}-"))
        curves.append((f"{me} g paper mode", hp.time, hp.series(variable, entry), f"C{colour}:"))
    fig = blastval.time_plot(title, ylabel, curves)
    case.figure(fig, f"fig{number}-{variable}.png", title + " (M_e = 5, 10, 15 g)")

fig, ax = plt.subplots(figsize=(6.4, 4.0))
me = [r["me"] for r in paper]
ax.plot(me, [r["ke"] for r in paper], "ko", label="paper, Table 2")
ax.plot(me, [histories[f"me{int(m):02d}"][0].series("kinetic_energy", "bullet").max() / 1e3 for m in me], "s-",
        label="blastfdem consistent")
ax.plot(me, [histories[f"me{int(m):02d}"][1].series("kinetic_energy", "bullet").max() / 1e3 for m in me], "x--",
        label="blastfdem paper mode")
ax.set_xlabel("explosive mass (g)")
ax.set_ylabel("maximum kinetic energy (kJ)")
ax.set_title("Fig. 18: maximum kinetic energy of the projectile")
ax.grid(True, alpha=0.3)
ax.legend()
case.figure(fig, "fig18-max-kinetic-energy.png", "Fig. 18: maximum kinetic energy vs explosive mass")
case.finish()
