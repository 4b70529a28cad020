# Fracture time of a uniformly stretched slab: the interior tension is
# P = -rho0 c0^2 rate t until release waves arrive, so the first pair breaks
# at t_f = sigma(rate) / (rho0 c0^2 rate) (docs/physics.md §4.5b, exact to first
# order in strain; exact for the linear tension branch).
source: "docs/physics.md §4.5b; sigma from the default fit 0.12 GPa + 1.631e-3 GPa s^(1/3) rate^(1/3)"
cases:
  - {rate_s: 1.0e8, sigma_gpa: 0.877, t_f_ps: 214}
  - {rate_s: 1.0e9, sigma_gpa: 1.751, t_f_ps: 42.7}
  - {rate_s: 1.0e10, sigma_gpa: 3.634, t_f_ps: 8.9}
tolerance:
  t_f_relative: 0.10
