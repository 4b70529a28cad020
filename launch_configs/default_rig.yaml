# The default rig: all instruments with the seed's settings, sim clock,
# preview fidelity, DDS on loopback. Trigger shots over /rig/laser/trigger
# or the /rig/laser/fire service.
launch:
  namespace: /rig
  loopback_only: true
  clock: sim
  service_mapping: enhanced
  fidelity: preview
  end_t_star: 3.0
  queue_capacity: 8   # accepted shots open at once (waiting or running)
  # run_id: 7         # shot ids 7000001, 7000002, ...; default: the start time in Unix ms
  seed: 1
  record: [/rig/laser/pulse, /rig/target/shells, /rig/target/status, /clock]
/rig/laser:
  ros__parameters:
    head_energy_j: 1.66e-3
    wavelength_m: 8.0e-7
    duration_s: 8.0e-13
    focal_diameter_m: 6.0e-5
    energy_jitter_rel: 0.03
    pointing_jitter_m: 2.0e-6
/rig/droplet_generator:
  ros__parameters:
    frequency_hz: 10.0
    phase_s: 0.0
    diameter_mean_m: 4.9e-5
    diameter_std_m: 1.6e-6
    velocity_m_s: 10.0
    velocity_std_m_s: 0.1
    position_jitter_m: 2.0e-6
/rig/cameras:
  ros__parameters:
    side_delay_s: 1.0e-6
    side_exposure_s: 3.0e-8
    rear_delay_s: 1.0e-6
    rear_exposure_s: 3.0e-8
