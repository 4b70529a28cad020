# Topic trigger of the laser: fire on the next droplet at this energy.
# Pulse energy on target (J), 8e-05 .. 1.66e-03.
float64 energy_j
