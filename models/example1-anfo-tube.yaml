title: Example 1, ANFO in a rigid tube vented at its open end (paper Section 4.1)
# Tube 1220 mm x 25.4 mm (volume 6.182e-4 m^3) filled with 0.148 kg ANFO (240 kg/m^3),
# heat of explosion 3700 kJ/kg, detonated at once (the paper's assumption). The explosion state
# is stated by its energy, u_exp = Q (the README's convention for `charges[]`, as in Example 2).
# EOS: the paper gives no gamma for ANFO products. We take the ideal products of
# oxygen-balanced ANFO (94.5/5.5), 3 NH4NO3 + CH2 -> CO2 + 7 H2O + 3 N2, as a perfect gas
# (the paper's Eq. (13) with a = 0):
#  - R = 360 J/(kg K): 254 g of explosive give 11 mol of gas, M = 23.09 g/mol, R = 8.314/M;
#  - gamma = 1.21: mole-weighted Cp of the products at 2000 K from the NIST-JANAF tables
#    (Chase 1998: CO2 60.35, H2O 51.18, N2 35.97 J/(mol K)) gives Cp/R = 5.76, so
#    gamma = Cp/Cv = 5.76/4.76 = 1.21; 2000 K is the explosion temperature this EOS gives,
#    u/Cv = 3.7e6 / (360/0.21) = 2158 K (at 3000 K gamma would be 1.19, at 1500 K 1.23).
# The open end is a short duct of the tube's bore (length one diameter) with the Darcy factor
# of a smooth drawn steel tube in turbulent flow (f = 0.02, Moody chart).
eos:
  model: ideal-gas
  gamma: 1.21
  gas_constant: 360.0
flow_mode: consistent
chambers:
  - name: tube
    volume: 6.1818e-4       # m^3 = pi/4 * 0.0254^2 * 1.22
  - name: atmosphere
    reservoir: true
    pressure: 101325.0
    temperature: 300.0
conduits:
  - name: open_end
    from: tube
    to: atmosphere
    inlet_area: 5.0671e-4   # m^2 = pi/4 * 0.0254^2
    length: 0.0254          # m
    hydraulic_diameter: 0.0254
    friction: 0.02
charges:
  - chamber: tube
    mass: 0.148             # kg
    specific_energy: 3.7e6  # J/kg
    time: 0.0
solver:
  end_time: 0.04            # s
  relative_tolerance: 1.0e-8
  absolute_tolerance: 1.0e-10
output:
  interval: 4.0e-5          # s
