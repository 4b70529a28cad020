# A droplet of the droplet generator reaching the laser focus.
std_msgs/Header header
# Sequence number of the droplet in the stream.
uint64 droplet_id
# Droplet diameter (m).
float64 diameter_m
# Fall velocity (m/s, along the generator axis).
float64 velocity_m_s
# Offset of the droplet centre from the laser focus, in the plane
# perpendicular to the beam (m).
float64 offset_x_m
float64 offset_y_m
