# Statistics of one sequencer setting (energy x delay), as in the seed's
# 100-sample measurements.
std_msgs/Header header
float64 energy_j
float64 delay_s
uint32 samples
float64 front_transverse_mean_m_s
float64 front_transverse_std_m_s
float64 rear_longitudinal_mean_m_s
float64 rear_longitudinal_std_m_s
