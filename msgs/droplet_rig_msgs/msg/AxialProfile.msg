# Pressure, velocity and density along the laser axis at reduced time t*.
std_msgs/Header header
uint64 shot_id
# t* = c0 t / R.
float64 t_star
float64[] x_over_r
float64[] pressure_pa
float64[] velocity_m_s
float64[] density_kg_m3
