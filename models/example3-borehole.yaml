title: Example 3's borehole, gas only, rigid walls (paper Section 4.3, Table 4)
# The borehole of the concrete block, 1 m high, 1 cm wide, 1 m thick (plane strain): 0.01 m^3,
# rigid here (the coupled model gives it the solid's volume). Nitroglycerin fills it from the
# bottom to 0.526 m: 1600 kg/m^3 x 0.526 m x 0.01 m^2 = 8.416 kg, Table 4's M_exp. The column
# detonates as 400 cells at the VOD of 7580 m/s, consumed at 0.526 / 7580 = 69.4 us.
#
# Two chambers: `column` holds the explosive, `gap` is the 0.474 m of air above it. The front
# runs up the column from the bottom, so the explosive not yet detonated separates the
# products from the gap until the last cell: each cell's products occupy the volume its
# explosive held, at the explosion state, and reach the gap only when the column is consumed
# (the conduit `column_top` opens on the charge's event `nitroglycerin_detonated`). Their
# expansion into the gap is the pressure drop at the end of detonation (paper Fig. 22). The
# column chamber has a clearance of 1e-6 of its volume (5.3 mm^3 of air at 1 atm) because a
# chamber needs some gas before its first cell; it lowers the first cell's density by 4e-4.
#
# Explosion state: stated by density and pressure, rho_exp = 1600 kg/m^3 and P_exp = 10 GPa,
# because the pressure is what loads the borehole's walls ("a pressure equivalent to 10.0 GPa
# is applied to the borehole sides by detonation of each cell") and the density is what the
# explosive occupies. Table 4 also gives T_exp = 3300 K, but its three values do not satisfy
# Eq. (13), P = (rho + a rho^b) R T, with a = 10.99e-10, b = 4 and the products' R = 264
# J/(kg K) (from Table 2, models/eos/nitroglycerin.yaml): at 1600 kg/m^3, rho + a rho^4 =
# 1600 + 7202 = 8802 kg/m^3, so
#   - 10 GPa at 3300 K needs R = 1e10 / (8802 x 3300) = 344 J/(kg K);
#   - with R = 264, 3300 K gives P = 8802 x 264 x 3300 = 7.67 GPa at 1600 kg/m^3,
#     and 10 GPa at 3300 K needs rho = 1726 kg/m^3 (rho + a rho^4 = 11479);
#   - with R = 264, 10 GPa at 1600 kg/m^3 is T = 1e10 / (8802 x 264) = 4303 K, the state
#     taken here: u_exp = Cv T = 264 / 0.15 x 4303 = 7.57 MJ/kg.
# To take T_exp instead, replace `pressure` by `temperature: 3300.0` (P_exp is then 7.67 GPa).
eos: {set: nitroglycerin}  # Table 4 = Table 1: gamma 1.15, a 10.99e-10, b 4.0; R 264
flow_mode: consistent
chambers:
  - name: column
    volume: 5.26000526e-3   # m^3 = 0.526 m x 0.01 m^2, plus the clearance of 1e-6
    pressure: 101325.0      # Pa, the clearance's air
    temperature: 300.0      # K
  - name: gap
    volume: 4.73999474e-3   # m^3: the rest of the 0.01 m^3 borehole
    pressure: 101325.0
    temperature: 300.0
conduits:
  - name: column_top
    from: column
    to: gap
    inlet_area: 0.01        # m^2, the borehole's section (1 cm x 1 m)
    length: 0.5             # m, from the column's middle to the gap's
    hydraulic_diameter: 0.02  # m, a slit 1 cm wide: 2 w
    friction: 0.0           # the paper has no wall friction
    opens_on: nitroglycerin_detonated
charges:
  - name: nitroglycerin
    chamber: column
    mass: 8.416             # kg, Table 4
    density: 1600.0         # kg/m^3, Table 4's rho_exp
    pressure: 1.0e10        # Pa, Table 4's P_exp: the explosion state is (density, pressure)
    time: 0.0
    column:
      length: 0.526         # m
      velocity: 7580.0      # m/s, Table 4's VOD
      cells: 400
solver:
  end_time: 1.0e-3          # s
  relative_tolerance: 1.0e-8
  absolute_tolerance: 1.0e-10
output:
  interval: 1.0e-6          # s
