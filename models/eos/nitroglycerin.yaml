title: Nitroglycerin detonation products, the paper's Eq. (13) with Table 1 constants
source: >
  Paper (gas flow in fractured media), Table 1: gamma = 1.15, a = 10.99e-10, b = 4.0.
  The gas constant is not printed: R = P/(rho T) from Table 2 with its P_exp column read in
  reverse order (the printed column is reversed): 2.20e7/(16.9*4920) = 264.6, 4.41e7/(33.9*4920) = 264.4,
  6.62e7/(50.8*4920) = 264.9 J/(kg K); we take 264.
eos:
  model: density-power
  gamma: 1.15            # 1
  gas_constant: 264.0    # J/(kg K)
  a: 10.99e-10           # m^(3(b-1)) / kg^(b-1)
  b: 4.0                 # 1
