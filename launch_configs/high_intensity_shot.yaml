# One shot at the seed's highest intensity (1.66 mJ, 7.3e13 W/cm^2), at the
# standard fidelity, run by the sequencer (one setting, one repetition).
launch:
  fidelity: standard
  end_t_star: 5.0
/rig/sequencer:
  ros__parameters:
    energies_j: [1.66e-3]
    delays_s: [0.0]
    repetitions: 1
