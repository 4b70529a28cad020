# The Sod shock tube along the axis in r-z (x is the axis z, y is r): a
# planar problem in the axisymmetric geometry, which must match the planar
# solver. A column 0 <= r <= 0.05 (a mirror wall at r = 0.05), mirror
# planes at z = +-0.5; the left and right spacings as the 1D Sod case at
# the suite's quick size.
name: sod_rz
description: Sod shock tube along the axis in r-z, t = 0.15
dimension: axisymmetric
numerics:
  kernel: cubic_spline
  smoothing_length_factor: 1.2
  reconstruction: muscl
  impedance: acoustic
  cfl: 0.3
domain: {min: [-0.6, -0.1, 0], max: [0.6, 0.2, 0]}
boundaries:
  - mirror: {axis: y, position_m: 0.05}
  - mirror: {axis: x, position_m: -0.5}
  - mirror: {axis: x, position_m: 0.5}
materials:
  gas: {ideal_gas: {gamma: 1.4}}
regions:
  - name: left
    material: gas
    shape: {box: {min_m: [-0.5, 0, 0], max_m: [0.0, 0.05, 0]}}
    spacing_m: 0.005
    density_kg_m3: 1.0
    pressure_pa: 1.0
  - name: right
    material: gas
    shape: {box: {min_m: [0.0, 0, 0], max_m: [0.5, 0.05, 0]}}
    spacing_m: 0.01
    density_kg_m3: 0.125
    pressure_pa: 0.1
end_time_s: 0.15
