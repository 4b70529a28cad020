//! The laser's side of a shot: the pulse's intensity and the energy it
//! leaves per mass ([`pulse`]), the Fresnel absorptance of liquid tin
//! ([`fresnel`]), the skin-layer heating field on the particles
//! ([`heating`]) and the two-temperature model of the skin layer that
//! gives its depth ([`two_temp`]). No I/O, no ROS.

pub mod fresnel;
pub mod heating;
pub mod polarization;
pub mod pulse;
pub mod two_temp;
