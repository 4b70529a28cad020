# Exact solution of Toro's test 3 (gamma = 1.4), from Toro, "Riemann Solvers
# and Numerical Methods for Fluid Dynamics", Table 4.3 (exact solver, ch. 4).
source: "Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics, Table 4.3, test 3"
p_star: 460.894
u_star: 19.5975
rho_star_left: 0.57506
rho_star_right: 5.99924
tolerance:
  l1_density_order_at_least: 0.6      # as for Sod (docs/physics.md §4)
  shocked_density_error_at_most: 1.0e-2
  energy_drift_at_most: 1.0e-3
