# Symmetric planar impact of two liquid-tin slabs at +-500 m/s
# (docs/physics.md §4.2). Each slab is 50 um thick; free outer surfaces.
name: tin_impact
description: Tin slabs colliding at +-500 m/s (Mie-Grueneisen, Table I)
dimension: 1
numerics:
  kernel: cubic_spline
  smoothing_length_factor: 1.2
  reconstruction: muscl
  impedance: acoustic
  cfl: 0.3
domain: {min: [-1.0e-4, 0, 0], max: [1.0e-4, 0, 0]}
materials:
  tin: {mie_gruneisen: {}}
regions:
  - name: left slab
    material: tin
    shape: {box: {min_m: [-5.0e-5, 0, 0], max_m: [0.0, 0, 0]}}
    spacing_m: 2.5e-7
    density_kg_m3: 6824.0
    pressure_pa: 0.0
    velocity: {uniform: [500.0, 0, 0]}
  - name: right slab
    material: tin
    shape: {box: {min_m: [0.0, 0, 0], max_m: [5.0e-5, 0, 0]}}
    spacing_m: 2.5e-7
    density_kg_m3: 6824.0
    pressure_pa: 0.0
    velocity: {uniform: [-500.0, 0, 0]}
end_time_s: 1.2e-8
output_times_s: [4.0e-9, 6.0e-9, 8.0e-9, 1.0e-8]
