# Strong shock tube (Toro, "Riemann Solvers and Numerical Methods for Fluid
# Dynamics", test 3 of ch. 4): gamma = 1.4, left (1, 0, 1000), right
# (1, 0, 0.01), x0 = 0, t = 0.012, equal spacing, mirror ends. The shock
# compresses the right gas 6x, the strong-shock limit (g+1)/(g-1).
name: strong_shock
description: Toro test 3, pressure ratio 1e5, shock density jump 6, t = 0.012
dimension: 1
numerics:
  kernel: cubic_spline
  smoothing_length_factor: 1.2
  reconstruction: muscl
  impedance: acoustic
  cfl: 0.3
domain: {min: [-0.5, 0, 0], max: [0.5, 0, 0]}
boundaries:
  - mirror: {axis: x, position_m: -0.5}
  - mirror: {axis: x, position_m: 0.5}
materials:
  gas: {ideal_gas: {gamma: 1.4}}
regions:
  - name: left
    material: gas
    shape: {box: {min_m: [-0.5, 0, 0], max_m: [0.0, 0, 0]}}
    spacing_m: 0.0025
    density_kg_m3: 1.0
    pressure_pa: 1000.0
  - name: right
    material: gas
    shape: {box: {min_m: [0.0, 0, 0], max_m: [0.5, 0, 0]}}
    spacing_m: 0.0025
    density_kg_m3: 1.0
    pressure_pa: 0.01
end_time_s: 0.012
