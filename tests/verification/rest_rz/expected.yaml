# Exact: the state does not change.
source: "equilibrium (no exact solution needed)"
max_speed_over_sound_speed: 0.0
density_change: 0.0
tolerance:
  max_speed_over_sound_speed_at_most: 1.0e-10
  density_change_at_most: 1.0e-10
