//! Attenuator: a half-wave plate in front of a polariser. Rotating the
//! plate by θ turns the polarisation by 2θ, so the transmitted fraction is
//! T = cos²(2θ) (Malus's law).

use super::{FieldError, in_range};

/// Half-wave plate + polariser.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attenuator {
    /// Plate angle θ (rad), in [0, π/4].
    pub plate_angle_rad: f64,
}

impl Attenuator {
    /// Transmission T = cos²(2θ).
    pub fn transmission(&self) -> f64 {
        (2.0 * self.plate_angle_rad).cos().powi(2)
    }

    /// The plate angle that transmits `t` ∈ [0, 1]: θ = ½ arccos(√t).
    pub fn for_transmission(t: f64) -> Result<Self, FieldError> {
        let t = in_range("transmission", t, 0.0, 1.0, "")?;
        Ok(Attenuator {
            plate_angle_rad: 0.5 * t.sqrt().acos(),
        })
    }

    /// Set the plate angle, θ ∈ [0, π/4] rad.
    pub fn with_angle(angle_rad: f64) -> Result<Self, FieldError> {
        Ok(Attenuator {
            plate_angle_rad: in_range(
                "plate_angle_rad",
                angle_rad,
                0.0,
                std::f64::consts::FRAC_PI_4,
                "rad",
            )?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn malus_law_and_its_inverse() {
        assert_eq!(Attenuator::with_angle(0.0).unwrap().transmission(), 1.0);
        assert!(
            Attenuator::with_angle(std::f64::consts::FRAC_PI_4)
                .unwrap()
                .transmission()
                < 1e-30
        );
        // 22.5° turns the polarisation by 45°: half is transmitted.
        assert!(
            (Attenuator::with_angle(std::f64::consts::PI / 8.0)
                .unwrap()
                .transmission()
                - 0.5)
                .abs()
                < 1e-15
        );
        for t in [0.048, 0.3, 0.77, 1.0] {
            assert!((Attenuator::for_transmission(t).unwrap().transmission() - t).abs() < 1e-12);
        }
        let e = Attenuator::with_angle(1.0).unwrap_err();
        assert!(e.to_string().contains("plate_angle_rad") && e.to_string().contains("7.85"));
    }
}
