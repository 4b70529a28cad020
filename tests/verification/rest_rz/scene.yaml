# A uniform gas at rest in r-z (x is the axis z, y is r): the hoop force
# P/(rho r) must balance the pair sums on every ring, the rows at the axis
# included. Periodic along the axis, a mirror wall at r = 1.
name: rest_rz
description: uniform gas at rest in r-z (periodic in z, wall at r = 1), t = 0.5
dimension: axisymmetric
domain: {min: [-0.1, -0.1, 0], max: [1.1, 1.1, 0]}
boundaries:
  - mirror: {axis: y, position_m: 1.0}
  - periodic: {axis: x, min_m: 0.0, max_m: 1.0}
materials:
  gas: {ideal_gas: {gamma: 1.4}}
regions:
  - material: gas
    shape: {box: {min_m: [0, 0, 0], max_m: [1, 1, 0]}}
    spacing_m: 0.025
    density_kg_m3: 1.0
    pressure_pa: 1.0
end_time_s: 0.5
