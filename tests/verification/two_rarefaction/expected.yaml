# Two rarefactions meeting in a tin slab at P0 = 1 GPa (isochoric heating),
# exact isentropic answer via Riemann invariants u +- int dP/(rho c) with the
# Mie-Grueneisen EOS (option A, Gamma rho = const); docs/physics.md §4.5a [E].
source: "Riemann invariants on the isentrope; docs/physics.md §4.5a"
initial_pressure_pa: 1.0e9
centre_pressure_pa: -0.929e9
free_surface_velocity_m_s: 60.85
acoustic_centre_pressure_pa: -1.0e9
tolerance:
  centre_pressure_relative: 0.05
