"""Example 3's borehole, gas only: each stage of the column against its closed form, the
explosion state held during detonation, the drop when the products reach the gap (Fig. 22)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import blastval  # noqa: E402

case = blastval.Case("borehole of Example 3, gas only: Table 4, Figs. 21-22")
# Model constants (models/example3-borehole.yaml, models/eos/nitroglycerin.yaml).
gamma, R, a, b = 1.15, 264.0, 10.99e-10, 4.0
cv = R / (gamma - 1.0)
mass, rho_exp, p_exp, length, vod, cells = 8.416, 1600.0, 1.0e10, 0.526, 7580.0, 400
column_volume = 5.26000526e-3
m_cell = mass / cells
dt_cell = length / (cells * vod)
t_exp = p_exp / ((rho_exp + a * rho_exp ** b) * R)  # the explosion state stated by (rho, P)
u_exp = cv * t_exp

h = case.history("borehole")
t = h.time
p_col, p_gap = h.series("pressure", "column"), h.series("pressure", "gap")
m_col, u_col = h.series("mass", "column"), h.series("internal_energy", "column")
v_col, m_gap = h.series("volume", "column"), h.series("mass", "gap")
end = length / vod

# Closed form of each stage: k cells give k m_c of products at u_exp, in the column less the
# explosive still there, with the clearance's air (rigid walls, gap closed: no flow, no work).
during = (t > dt_cell) & (t < end - 0.5 * dt_cell)
k = np.floor(t[during] / dt_cell + 1e-9)
m_air, u_air = m_col[0], u_col[0]
m_k = m_air + k * m_cell
v_k = column_volume - (cells - k) * m_cell / rho_exp
u_k = u_air + k * m_cell * u_exp
rho_k = m_k / v_k
p_k = (rho_k + a * rho_k ** b) * R * (u_k / m_k) / cv
worst = float(np.max(np.abs(p_col[during] - p_k) / p_k))
case.check("column pressure vs the closed form of each stage (worst record)", worst, 0.0, 1e-12,
           relative=False, why="no flow or work before the last cell: sums of the cells' sources, round-off")
first = np.argmax(t > dt_cell)
case.check(f"pressure after the first cells (t = {t[first] * 1e6:.0f} us)", p_col[first], p_exp, 2e-3, "Pa",
           why="the clearance's air (1e-6 of the column) lowers the density by <= 4e-4, P by ~4x that")
case.check("pressure when the column is consumed", p_col[during][-1], p_exp, 1e-4, "Pa",
           why="the clearance's air over 399 cells: 1e-6 / 0.9975 of the density, x4 in P")
case.check("gap air untouched until the last cell", float(np.max(np.abs(m_gap[t < end] - m_gap[0]))), 0.0, 0.0,
           "kg", relative=False, why="the undetonated explosive separates the products from the gap: exact")
late = np.argmin(np.abs(t - 0.5e-3))
case.check_true("pressure drop once the products reach the gap (Fig. 22)", p_col[late] < 0.2 * p_exp,
                f"{p_col[late]:.3g} Pa at 0.5 ms", why="the gap nearly doubles the products' volume")
case.check("column and gap pressures equalised at the end", p_col[-1], p_gap[-1], 1e-3, "Pa",
           why="0.9 ms after the column's end; the outflow settles within ~0.5 ms")
for name in ("mass_balance_error", "energy_balance_error"):
    case.check(name.replace("_", " "), float(h.series(name).max()), 0.0, 1e-12, relative=False,
               why="round-off: accumulators integrated with the chambers")
case.text(f"The explosion state is stated by density and pressure (1600 kg/m^3, 10 GPa): with R = 264 "
          f"J/(kg K) Eq. (13) gives T_exp = {t_exp:.0f} K (Table 4: 3300 K, which would need R = 344) and "
          f"u_exp = {u_exp / 1e6:.2f} MJ/kg. The column is consumed at {end * 1e6:.1f} us; the pressure then "
          f"falls from {p_col[during][-1] / 1e9:.2f} GPa to {p_col[-1] / 1e9:.2f} GPa as the products fill the "
          f"gap (rigid walls, perfect-gas conduit relations).\n")
fig = blastval.time_plot("Borehole pressure (rigid walls)", "pressure (Pa)",
                         [("column", t, p_col, "-"), ("gap above the column", t, p_gap, "--")],
                         xscale=1e6, xlabel="time (us)")
fig.axes[0].set_yscale("log")
fig.axes[0].axvline(end * 1e6, color="0.5", lw=0.8)
case.figure(fig, "pressure.png", "Pressure in the column and in the gap; the line marks the column's end")
case.finish()
