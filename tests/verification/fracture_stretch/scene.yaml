# A liquid-tin slab at rho0, P = 0, stretched uniformly at 1e9 1/s
# (v = rate * x), free faces, rate-dependent fracture on (docs/physics.md §4.5b).
# Linear tension branch, so that P = -rho0 c0^2 rate t exactly in uniform
# stretch. `verify` rescales rate, slab and spacing for 1e8 and 1e10 1/s.
name: fracture_stretch
description: Uniformly stretched tin slab breaking at sigma(rate)
dimension: 1
domain: {min: [-1.0e-4, 0, 0], max: [1.0e-4, 0, 0]}
materials:
  tin: {mie_gruneisen: {tension_branch: linear}}
fracture: {}
regions:
  - material: tin
    shape: {box: {min_m: [-1.047e-6, 0, 0], max_m: [1.047e-6, 0, 0]}}
    spacing_m: 5.235e-9
    density_kg_m3: 6824.0
    pressure_pa: 0.0
    velocity: {stretch: {axis: x, rate_s: 1.0e9}}
end_time_s: 8.5e-11
