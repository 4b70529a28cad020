# One 1.66 mJ shot (7.3e13 W/cm^2) answered the cheapest way whose front and
# rear shell velocities the shipped trade table puts within 25 % of its
# reference (docs/study.md, "Planning"), run by the sequencer.
launch:
  request:
    tolerance: 0.25
    outputs: [front_transverse_m_s, rear_longitudinal_m_s]
  end_t_star: 5.0
/rig/sequencer:
  ros__parameters:
    energies_j: [1.66e-3]
    delays_s: [0.0]
    repetitions: 1
