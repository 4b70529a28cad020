# One laser pulse fired on a droplet.
std_msgs/Header header
uint64 shot_id
uint64 droplet_id
# Pulse energy on target after the attenuator (J).
float64 energy_j
# Wavelength (m) and duration (s).
float64 wavelength_m
float64 duration_s
# Focal FWHM diameter (m).
float64 focal_diameter_m
# Peak intensity as the seed defines it, I_L = 4 E / (tau pi D_L^2) (W/m^2).
float64 intensity_w_m2
# Peak fluence at the droplet given its offset from the focus (J/m^2).
float64 fluence_on_droplet_j_m2
# Offset of the beam axis from the droplet centre (m).
float64 pointing_offset_m
# Polarisation: how the absorbed energy is spread over the lit hemisphere.
# IGNORED is the seed's cos(theta) deposition; LINEAR and CIRCULAR use the
# Fresnel absorptance of liquid tin.
uint8 POLARIZATION_IGNORED=0
uint8 POLARIZATION_LINEAR=1
uint8 POLARIZATION_CIRCULAR=2
uint8 polarization
# Angle of the E field from +y towards +z, laser along +x (rad, [0, pi)); 0 unless LINEAR.
float64 e_field_angle_rad
