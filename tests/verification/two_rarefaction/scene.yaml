# Two rarefactions meeting in an isochorically heated liquid-tin slab
# (docs/physics.md §4.5a): slab of thickness L = 20 um at rest at P0 = 1 GPa,
# free surfaces both sides, fracture off.
name: two_rarefaction
description: Tin slab at P0 = 1 GPa released from both faces; centre tension
dimension: 1
numerics:
  kernel: cubic_spline
  smoothing_length_factor: 1.2
  reconstruction: muscl
  impedance: acoustic
  cfl: 0.3
domain: {min: [-1.0e-4, 0, 0], max: [1.0e-4, 0, 0]}
materials:
  tin: {mie_gruneisen: {tension_branch: same_formula}}
regions:
  - material: tin
    shape: {box: {min_m: [-1.0e-5, 0, 0], max_m: [1.0e-5, 0, 0]}}
    spacing_m: 5.0e-8
    density_kg_m3: 6824.0
    pressure_pa: 1.0e9
end_time_s: 6.122e-9
