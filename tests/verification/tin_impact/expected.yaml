# Linear Us-up Hugoniot of liquid tin (seed Table I: rho0 = 6824, c0 = 2450,
# s = 1.45) at up = 500 m/s; docs/physics.md §4.2 [E], closed form.
source: "Rankine-Hugoniot with Us = c0 + s up; docs/physics.md §4.2"
particle_velocity_m_s: 500.0
shock_velocity_m_s: 3175.0      # material frame
pressure_pa: 10.833e9
density_kg_m3: 8099.5
acoustic_pressure_pa: 8.36e9    # rho0 c0 up: must NOT be the plateau
tolerance:
  relative: 0.01
  momentum_drift_at_most: 1.0e-12
  energy_drift_at_most: 1.0e-3
