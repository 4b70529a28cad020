# Noh (1987), J. Comput. Phys. 72, 78: cylindrical implosion, gamma = 5/3.
source: "Noh 1987; docs/physics.md §4.3"
post_shock_density: 16.0        # ((g+1)/(g-1))^2
shock_radius: "t/3"
pre_shock_density: "1 + t/r"
tolerance:
  post_shock_density_error_at_most: 0.05   # as noh_2d and noh_rz
  energy_drift_at_most: 1.0e-3
