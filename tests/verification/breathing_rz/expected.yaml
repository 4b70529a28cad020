# The n = 1 radial mode of a free elastic-fluid sphere with P(R) = 0:
# P = A j0(k r) cos(w t), kR = pi, w = k c, period 2R/c (Lamb, Hydrodynamics,
# §293; docs/physics.md §5).
source: "linear acoustics of a sphere with a free surface"
period: "2 R / c"
tolerance:
  period_error_at_most: 0.02
  energy_drift_at_most: 1.0e-3
