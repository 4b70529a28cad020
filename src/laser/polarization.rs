//! The laser's polarisation and the angular factor of the heating it
//! gives (Fresnel absorptance of liquid tin for linear or circular light,
//! or the seed's cos θ when polarisation is ignored).

use super::fresnel::Metal;
use super::heating::AngularAbsorption;
use glam::DVec3;
use serde::Serialize;

/// The laser's polarisation (scene `polarization:`, `shot --polarization`,
/// the laser node's `polarization` parameter). The total absorbed energy
/// stays the seed's A·I_L·τ calibration; the polarisation only
/// redistributes it over the lit hemisphere ([`AngularAbsorption`], Fresnel
/// absorptance of liquid tin at 800 nm). Written as text: `ignored`,
/// `circular`, `linear:<deg>`.
///
/// The droplet is symmetric about the laser axis, so a shot with E at α
/// is the shot with E along y turned by α about x: [`run_shot`] simulates E
/// along y (in the quarter droplet, whose mirror planes it keeps) and turns
/// the end state by α.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Polarization {
    /// The seed's cos θ deposition ("if one ignores light polarization").
    #[default]
    Ignored,
    /// Linear, the E field at `e_field_angle_deg` from +y towards +z
    /// (laser along +x).
    Linear {
        /// Angle of E from +y (degrees, [0, 180)).
        e_field_angle_deg: f64,
    },
    /// Circular: axially symmetric, (A_p + A_s)/2.
    Circular,
}

impl Polarization {
    /// The heating's angular factor, E along y for a linear polarisation
    /// (the simulated frame; the shot turns the result by the E angle).
    pub fn simulated_absorption(self) -> AngularAbsorption {
        let metal = Metal::liquid_tin_800nm();
        match self {
            Polarization::Linear { .. } => AngularAbsorption::Linear {
                metal,
                e_field: DVec3::Y,
            },
            Polarization::Circular => AngularAbsorption::Circular { metal },
            Polarization::Ignored => AngularAbsorption::Cosine,
        }
    }

    /// The angle α (rad) that turns the simulated frame (E along y) into
    /// the real one; 0 unless linear.
    pub fn frame_rotation_rad(self) -> f64 {
        match self {
            Polarization::Linear { e_field_angle_deg } => e_field_angle_deg.to_radians(),
            _ => 0.0,
        }
    }
}

impl std::str::FromStr for Polarization {
    type Err = String;
    /// `ignored`, `circular`, `linear` (E along +y) or `linear:<deg>`.
    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || {
            format!(
                "polarization: `{s}` is not one of `ignored`, `circular`, `linear`, `linear:<deg>` (E-field angle from +y in [0, 180))"
            )
        };
        match s.trim() {
            "ignored" => Ok(Polarization::Ignored),
            "circular" => Ok(Polarization::Circular),
            "linear" => Ok(Polarization::Linear {
                e_field_angle_deg: 0.0,
            }),
            t => {
                let deg: f64 = t
                    .strip_prefix("linear:")
                    .ok_or_else(bad)?
                    .trim()
                    .parse()
                    .map_err(|_| bad())?;
                if !(0.0..180.0).contains(&deg) {
                    return Err(format!(
                        "polarization: the E-field angle must be in [0, 180) degrees (got {deg})"
                    ));
                }
                Ok(Polarization::Linear {
                    e_field_angle_deg: deg,
                })
            }
        }
    }
}

impl std::fmt::Display for Polarization {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Polarization::Ignored => write!(f, "ignored"),
            Polarization::Circular => write!(f, "circular"),
            Polarization::Linear { e_field_angle_deg } => write!(f, "linear:{e_field_angle_deg}"),
        }
    }
}

impl Serialize for Polarization {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> serde::Deserialize<'de> for Polarization {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.parse().map_err(serde::de::Error::custom)
    }
}
