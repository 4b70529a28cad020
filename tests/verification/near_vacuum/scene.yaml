# Two strong rarefactions leaving a near-vacuum (Toro, "Riemann Solvers and
# Numerical Methods for Fluid Dynamics", test 2 of ch. 4, the "123"
# problem): gamma = 1.4, left (1, -2, 0.4), right (1, 2, 0.4), x0 = 0,
# t = 0.15. The centre density falls to 0.0219. Mirror planes at +-1 keep
# the ends away from the scored window |x| < 0.5 (their reflected shocks
# reach |x| = 0.75 by t = 0.15; the rarefaction heads reach 0.41).
name: near_vacuum
description: Toro test 2 (123 problem), u = -+2, centre density 0.0219, t = 0.15
dimension: 1
numerics:
  kernel: cubic_spline
  smoothing_length_factor: 1.2
  reconstruction: muscl
  impedance: acoustic
  cfl: 0.3
domain: {min: [-1.2, 0, 0], max: [1.2, 0, 0]}
boundaries:
  - mirror: {axis: x, position_m: -1.0}
  - mirror: {axis: x, position_m: 1.0}
materials:
  gas: {ideal_gas: {gamma: 1.4}}
regions:
  - name: left
    material: gas
    shape: {box: {min_m: [-1.0, 0, 0], max_m: [0.0, 0, 0]}}
    spacing_m: 0.0025
    density_kg_m3: 1.0
    pressure_pa: 0.4
    velocity: {uniform: [-2.0, 0, 0]}
  - name: right
    material: gas
    shape: {box: {min_m: [0.0, 0, 0], max_m: [1.0, 0, 0]}}
    spacing_m: 0.0025
    density_kg_m3: 1.0
    pressure_pa: 0.4
    velocity: {uniform: [2.0, 0, 0]}
end_time_s: 0.15
