# Shell expansion velocities of one shot (seed Fig. 9).
std_msgs/Header header
uint64 shot_id
# Front-shell transverse expansion velocity (m/s).
float64 front_transverse_m_s
# Rear-shell longitudinal expansion velocity (m/s).
float64 rear_longitudinal_m_s
# Both changed by less than 5 % over the last output interval.
bool converged
bool cavitation
bool spall
# Half-angle of the rear cap that drives the rear shell, from the rear pole (rad):
# where the rear layer's speed is half-way between rear and front (else the cracked cap);
# 0 without spall.
float64 rear_cap_half_angle_rad
# Mass fraction in the shell's thick equatorial band, the ring-to-be (0-1).
float64 ring_mass_fraction
# Each half's thinnest wall over the shell's mean wall, from the cavity's shape and offset
# (and the spall depth): where the late-time half breaks ((0, 2]; 0: not measured, the mean).
float64 rear_thinnest_wall_ratio
float64 front_thinnest_wall_ratio
# Front rim's transverse expansion along and across the laser's E field,
# (v_along - v_across)/(v_along + v_across), in [-1, 1]; 0 unless linearly polarised.
float64 front_azimuthal_contrast
# The same for the rear rim, just behind the equator (opposite in sign under linear light).
float64 rear_azimuthal_contrast
# Angle of the E field from +y towards +z (laser along +x) (rad, [0, pi)); 0 unless linearly polarised.
float64 e_field_angle_rad
# The geometry the shot ran in: "axisymmetric" (r-z rings about the laser axis), "quarter"
# (3D, mirror planes y = 0 and z = 0) or "full" (the whole 3D sphere).
string geometry
