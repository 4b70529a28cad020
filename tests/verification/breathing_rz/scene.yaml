# The breathing (n = 1 radial) mode of a free liquid-tin sphere in r-z:
# R = 1 um, R/dx = 20, the quarter meridian (x is the axis z, y is r; a
# mirror plane at z = 0; the axis is the geometry's own mirror). `verify` sets the initial pressure
# P = A j0(pi r/R) (A = 10 MPa, linear) at rest; the mode's period is 2R/c.
name: breathing_rz
description: breathing mode of a free tin sphere in r-z, 1.25 periods
dimension: axisymmetric
boundaries:
  - mirror: {axis: x, position_m: 0.0}
materials:
  tin: {mie_gruneisen: {}}
regions:
  - material: tin
    shape: {sphere: {centre_m: [0, 0, 0], radius_m: 1.0e-6}}
    clip: {min_m: [0.0, 0.0, null]}
    spacing_m: 5.0e-8
    density_kg_m3: 6824.0
    pressure_pa: 0.0
end_time_s: 1.0e-9
