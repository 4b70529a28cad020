# Energy scan across the rear-spall threshold, 1.1-1.5e13 W/cm^2
# (E = I tau pi D_L^2 / 4 with tau = 800 fs, D_L = 60 um: 0.249-0.339 mJ),
# 10 repetitions per setting; per-setting statistics on
# /rig/sequencer/statistics.
launch:
  fidelity: preview
  end_t_star: 3.0
/rig/sequencer:
  ros__parameters:
    energies_j: [2.488e-4, 2.714e-4, 2.940e-4, 3.167e-4, 3.393e-4]
    delays_s: [0.0]
    repetitions: 10
