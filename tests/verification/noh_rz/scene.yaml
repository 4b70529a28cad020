# Noh (1987) spherical implosion run in r-z (dimension: axisymmetric):
# gamma = 5/3, rho0 = 1, inflow speed 1, p0 = 1e-12. The quarter meridian
# z >= 0, r >= 0 of the unit sphere (x is the axis z, y is r; the axis
# r = 0 is the geometry's own mirror; a mirror plane at z = 0). Post-shock rho = 64, shock radius t/3.
name: noh_rz
description: spherical Noh in r-z (quarter meridian), t = 0.6
dimension: axisymmetric
numerics:
  kernel: cubic_spline
  smoothing_length_factor: 1.2
  reconstruction: muscl
  impedance: shock
  cfl: 0.3
boundaries:
  - mirror: {axis: x, position_m: 0.0}
materials:
  gas: {ideal_gas: {gamma: 1.6666666666666667}}
regions:
  - material: gas
    shape: {sphere: {centre_m: [0, 0, 0], radius_m: 1.0}}
    clip: {min_m: [0.0, 0.0, null]}
    spacing_m: 0.01
    density_kg_m3: 1.0
    pressure_pa: 1.0e-12
    velocity: {radial: {speed_m_s: -1.0}}
end_time_s: 0.6
