# Exact solution of the Sod problem (gamma = 1.4), from Toro's exact
# Riemann solver (Toro, "Riemann Solvers and Numerical Methods for Fluid
# Dynamics", ch. 4); numbers as tabulated in docs/physics.md §4.1 [E].
source: "Toro ch. 4 exact solver; docs/physics.md §4.1"
p_star: 0.30313
u_star: 0.92745
rho_star_left: 0.42632
rho_star_right: 0.26557
shock_speed: 1.75216
rarefaction_head_speed: -1.18322
rarefaction_tail_speed: -0.07027
tolerance:
  l1_density_order_at_least: 0.6   # docs/physics.md §4: shocks 0.6-1.0 in SPH
  energy_drift_at_most: 1.0e-3
