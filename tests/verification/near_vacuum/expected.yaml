# Exact solution of Toro's test 2, the "123" problem (gamma = 1.4), from
# Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics", Table 4.3.
source: "Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics, Table 4.3, test 2"
p_star: 0.00189
u_star: 0.0
rho_star: 0.02185
tolerance:
  l1_density_order_at_least: 0.6      # over |x| < 0.5, as for Sod
  energy_drift_at_most: 1.0e-3
  internal_energy: positive           # the solver stops on e < 0
