# Noh (1987) implosion, gamma = 5/3, rho0 = 1, u0 = -1, p0 ~ 0.
source: "Noh, J. Comput. Phys. 72 (1987) 78; docs/physics.md §4.3"
shock_radius: "t/3"
post_shock_density: 64.0        # ((g+1)/(g-1))^3
post_shock_pressure: 21.333333  # 64/3
post_shock_specific_energy: 0.5
pre_shock_density: "(1 + t/r)^2"
tolerance:
  post_shock_density_relative: 0.10   # mean over 0.25 r_s < r < 0.75 r_s
