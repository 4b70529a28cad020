# Sod shock tube (Sod 1978), gamma = 1.4, as in PySPH's
# examples/gas_dynamics/sod_shocktube.py: x in [-0.5, 0.5], x0 = 0,
# equal-mass particles (200 on the left at this base spacing), mirror ends.
name: sod
description: Sod shock tube, ideal gas gamma = 1.4, t = 0.15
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
    pressure_pa: 1.0
  - name: right
    material: gas
    shape: {box: {min_m: [0.0, 0, 0], max_m: [0.5, 0, 0]}}
    spacing_m: 0.02
    density_kg_m3: 0.125
    pressure_pa: 0.1
end_time_s: 0.15
