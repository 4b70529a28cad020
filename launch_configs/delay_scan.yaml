# Delay scan at 1 mJ: camera delays from 10 ns to 10 us, 5 repetitions
# each (the cameras and their images arrive with the shadowgraph issue; the
# statistics are per energy x delay setting).
launch:
  fidelity: preview
  end_t_star: 3.0
/rig/sequencer:
  ros__parameters:
    energies_j: [1.0e-3]
    delays_s: [1.0e-8, 1.0e-7, 1.0e-6, 1.0e-5]
    repetitions: 5
