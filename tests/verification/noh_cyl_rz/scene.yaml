# Noh (1987) cylindrical implosion run in r-z (dimension: axisymmetric):
# gamma = 5/3, rho0 = 1, inflow v_r = -1, p0 = 1e-12. A column 0 <= r <= 1
# (y is r), periodic along the axis (x is z) over 0.2, so every ring of a
# row is the same: the flow is the cylinder of noh_2d, and all of it
# converges onto the axis r = 0, the geometry's own mirror. Post-shock
# rho = 16, shock radius t/3.
name: noh_cyl_rz
description: cylindrical Noh in r-z (a column periodic in z), t = 0.6
dimension: axisymmetric
numerics:
  kernel: cubic_spline
  smoothing_length_factor: 1.2
  reconstruction: muscl
  impedance: shock
  cfl: 0.3
boundaries:
  - periodic: {axis: x, min_m: 0.0, max_m: 0.2}
materials:
  gas: {ideal_gas: {gamma: 1.6666666666666667}}
regions:
  - material: gas
    shape: {box: {min_m: [0, 0, 0], max_m: [0.2, 1, 0]}}
    spacing_m: 0.01
    density_kg_m3: 1.0
    pressure_pa: 1.0e-12
    velocity: {uniform: [0, -1.0, 0]}
end_time_s: 0.6
