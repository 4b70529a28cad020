# Delay scan at 1 mJ: camera delays from 10 ns to 10 us, 5 repetitions
# each. In `launch`, the sequencer sets both cameras' delay for each of its
# shots; images beyond the simulated window show its last state (stamped at
# its end) until the late-time model lands. Statistics are per
# energy x delay setting.
launch:
  fidelity: preview
  end_t_star: 3.0
/rig/cameras:
  ros__parameters:
    side_exposure_s: 3.0e-8
    rear_exposure_s: 3.0e-8
/rig/sequencer:
  ros__parameters:
    energies_j: [1.0e-3]
    delays_s: [1.0e-8, 1.0e-7, 1.0e-6, 1.0e-5]
    repetitions: 5
