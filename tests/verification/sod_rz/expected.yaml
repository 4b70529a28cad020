# Toro's exact solution of the Sod problem, as for the 1D case (sod/).
source: "Toro ch. 4 exact solver; docs/physics.md §4.1"
p_star: 0.30313
u_star: 0.92745
tolerance:
  l1_density_at_most: "1.5 x the 1D solver's L1 at the same spacings"
  energy_drift_at_most: 1.0e-3
