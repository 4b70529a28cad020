# Noh (1987) cylindrical implosion, gamma = 5/3, rho0 = 1, inflow speed 1,
# p0 = 1e-12 (as PySPH examples/gas_dynamics/noh.py). Quarter disc of
# radius 1 with mirror planes x = 0 and y = 0.
name: noh_2d
description: Noh implosion in 2D (quarter domain), t = 0.6
dimension: 2
numerics:
  kernel: cubic_spline
  smoothing_length_factor: 1.2
  reconstruction: muscl
  impedance: shock
  density: summation
  cfl: 0.3
boundaries:
  - mirror: {axis: x, position_m: 0.0}
  - mirror: {axis: y, position_m: 0.0}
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
