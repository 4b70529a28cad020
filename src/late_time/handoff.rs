//! The handoff from a shot to the late-time model: what the late-time
//! model reads of the SPH window's result ([`ShellState`]), how it is
//! read off a [`ShotResult`], checked, and turned into
//! [`LateTimeParams`]. The `ShellVelocities` message carries the same
//! fields one to one, so a standalone cameras node builds the same model
//! from the wire as the shot does in memory.

use super::equatorial_ring::ring_mass_fraction;
use super::shell_wall::{HalfWalls, thinnest_walls};
use super::{LateTimeModel, LateTimeParams};
use crate::droplet::diagnostics::{Cavitation, Spall};
use crate::droplet::shot::{Polarization, ShotResult};
use crate::field_error::FieldError;

/// What the late-time model needs of a shot: the shell velocities and the
/// shape of what the SPH window leaves (all SI; angles in rad).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ShellState {
    /// Front shell's transverse velocity (m/s).
    pub front_transverse_m_s: f64,
    /// Rear shell's longitudinal velocity (m/s).
    pub rear_longitudinal_m_s: f64,
    /// Whether the velocities had settled by the end of the SPH window.
    pub converged: bool,
    /// Whether the interior cavitated.
    pub cavitation: bool,
    /// Whether the rear spalled.
    pub spall: bool,
    /// Half-angle of the rear cap that shapes the rear shell ([`rear_cap_of`]; 0 without spall).
    pub rear_cap_half_angle_rad: f64,
    /// Mass fraction of the equatorial ring ([`ring_fraction_of`]; 0 without cavitation).
    pub ring_mass_fraction: f64,
    /// Rear half's thinnest wall over the mean ([`thinnest_walls_of`]; 0: not measured).
    pub rear_thinnest_wall_ratio: f64,
    /// Front half's thinnest wall over the mean (0: not measured).
    pub front_thinnest_wall_ratio: f64,
    /// Front rim's speed contrast along/across E (linear polarisation; else 0).
    pub front_azimuthal_contrast: f64,
    /// Rear rim's speed contrast along/across E (linear polarisation; else 0).
    pub rear_azimuthal_contrast: f64,
    /// Angle of the E field from the y axis (rad; linear polarisation; else 0).
    pub e_field_angle_rad: f64,
}

impl ShellState {
    /// The state a finished shot leaves.
    pub fn of_shot(r: &ShotResult) -> Self {
        let walls = thinnest_walls_of(&r.cavitation, &r.spall);
        let linear = matches!(r.spec.polarization, Polarization::Linear { .. });
        ShellState {
            front_transverse_m_s: r.front_transverse_m_s,
            rear_longitudinal_m_s: r.rear_longitudinal_m_s,
            converged: r.velocities_converged,
            cavitation: r.cavitation.present,
            spall: r.spall.detected,
            rear_cap_half_angle_rad: rear_cap_of(&r.spall),
            ring_mass_fraction: ring_fraction_of(&r.cavitation),
            rear_thinnest_wall_ratio: walls.rear,
            front_thinnest_wall_ratio: walls.front,
            front_azimuthal_contrast: if linear {
                r.front_azimuthal.contrast
            } else {
                0.0
            },
            rear_azimuthal_contrast: if linear {
                r.rear_azimuthal.contrast
            } else {
                0.0
            },
            e_field_angle_rad: match r.spec.polarization {
                Polarization::Linear { e_field_angle_deg } => e_field_angle_deg.to_radians(),
                _ => 0.0,
            },
        }
    }

    /// Whether the state can drive the late-time model: finite velocities
    /// (|v| ≤ 1e4 m/s), a rear cap in [0, π/2] rad, a ring fraction in
    /// [0, 1], wall ratios in [0, 2], contrasts in [−1, 1] and an E-field
    /// angle in [0, π] rad; the error names the field and its range. The
    /// message check (`interface::convert::check_shells`) is this check.
    pub fn check(&self) -> Result<(), FieldError> {
        let fields = [
            (
                "front_transverse_m_s",
                self.front_transverse_m_s,
                -1e4,
                1e4,
                "m/s",
            ),
            (
                "rear_longitudinal_m_s",
                self.rear_longitudinal_m_s,
                -1e4,
                1e4,
                "m/s",
            ),
            (
                "rear_cap_half_angle_rad",
                self.rear_cap_half_angle_rad,
                0.0,
                std::f64::consts::FRAC_PI_2,
                "rad",
            ),
            ("ring_mass_fraction", self.ring_mass_fraction, 0.0, 1.0, ""),
            (
                "rear_thinnest_wall_ratio",
                self.rear_thinnest_wall_ratio,
                0.0,
                2.0,
                "",
            ),
            (
                "front_thinnest_wall_ratio",
                self.front_thinnest_wall_ratio,
                0.0,
                2.0,
                "",
            ),
            (
                "front_azimuthal_contrast",
                self.front_azimuthal_contrast,
                -1.0,
                1.0,
                "",
            ),
            (
                "rear_azimuthal_contrast",
                self.rear_azimuthal_contrast,
                -1.0,
                1.0,
                "",
            ),
            (
                "e_field_angle_rad",
                self.e_field_angle_rad,
                0.0,
                std::f64::consts::PI,
                "rad",
            ),
        ];
        for (name, v, lo, hi, unit) in fields {
            if !(v >= lo && v <= hi) {
                return Err(FieldError::new(
                    name,
                    format!("must be in [{lo}, {hi}] {unit} (got {v})"),
                ));
            }
        }
        Ok(())
    }

    /// The late-time parameters of a droplet of `diameter_m` in this state
    /// (negative velocities count as 0; a cap angle of 0, no spall, leaves
    /// the rear half an ellipsoid; a thinnest-wall ratio of 0, not
    /// measured, is the mean wall).
    pub fn params(&self, diameter_m: f64) -> LateTimeParams {
        let cap = (self.spall && self.rear_cap_half_angle_rad > 0.0)
            .then_some(self.rear_cap_half_angle_rad);
        LateTimeParams::tin(
            0.5 * diameter_m,
            self.front_transverse_m_s.max(0.0),
            self.rear_longitudinal_m_s.max(0.0),
        )
        .with_rear_cap(cap)
        .with_ring(self.ring_mass_fraction)
        .with_thinnest_walls(HalfWalls {
            rear: measured_or_mean(self.rear_thinnest_wall_ratio),
            front: measured_or_mean(self.front_thinnest_wall_ratio),
        })
        .with_transverse_contrast(self.front_azimuthal_contrast, self.e_field_angle_rad)
        .with_rear_transverse_contrast(Some(self.rear_azimuthal_contrast))
    }
}

/// The late-time model of a shot: its droplet, shell velocities and
/// spalled rear cap ([`ShellState::of_shot`], [`ShellState::params`]).
pub fn late_time_model(r: &ShotResult) -> LateTimeModel {
    LateTimeModel::new(ShellState::of_shot(r).params(r.spec.droplet_diameter_m))
}

/// A thinnest-wall ratio: 0 (not measured) is the mean, 1.
fn measured_or_mean(ratio: f64) -> f64 {
    if ratio > 0.0 { ratio } else { 1.0 }
}

/// The rear cap that shapes the late-time rear shell (rad; 0 without
/// spall): the cap that drives it (the half-width of the rear layer's
/// speed excess, [`Spall::drive_half_angle_rad`]), else, with a rear no
/// faster than the front (where the cap does not change the shape), the
/// cracked cap.
///
/// [`Spall::drive_half_angle_rad`]: crate::droplet::diagnostics::Spall::drive_half_angle_rad
pub fn rear_cap_of(s: &Spall) -> f64 {
    s.drive_half_angle_rad
        .or(s.cap_half_angle_rad)
        .filter(|_| s.detected)
        .unwrap_or(0.0)
}

/// The ring's mass fraction from the cavity's shape: semi-axes half its
/// axial extent and its transverse extent ([`ring_mass_fraction`]); 0
/// without cavitation.
///
/// [`ring_mass_fraction`]: ring_mass_fraction
pub fn ring_fraction_of(c: &Cavitation) -> f64 {
    match (c.zone_x_over_r, c.zone_transverse_over_r) {
        (Some((lo, hi)), Some(perp)) if c.present => ring_mass_fraction(0.5 * (hi - lo), perp),
        _ => 0.0,
    }
}

/// Each half's thinnest wall over the mean from the cavity's axial extent
/// and transverse extent ([`thinnest_walls`]); a uniform wall without
/// cavitation. The cavitated zone counts only the interior
/// (initial r < 0.85 R), so its rear end stops at the last lattice point
/// inside that; where the rear has spalled, the crack reaches on to the
/// spall depth (`Spall::depth_over_r`, read out to the surface), and the
/// rear wall is the spall layer: the zone's rear end is then 1 − depth
/// where that is further out.
///
/// [`thinnest_walls`]: thinnest_walls
pub fn thinnest_walls_of(c: &Cavitation, s: &Spall) -> HalfWalls {
    let crack_end = s.depth_over_r.filter(|_| s.detected).map(|d| 1.0 - d);
    match (c.zone_x_over_r, c.zone_transverse_over_r) {
        (Some((lo, hi)), Some(perp)) if c.present => {
            let hi = crack_end.map_or(hi, |x| hi.max(x));
            thinnest_walls(lo, hi, perp)
        }
        _ => HalfWalls::UNIFORM,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cavity's extents reach the ring fraction (semi-axes: half the
    /// axial extent, the transverse extent), and the shell state carries the
    /// ring and the rear cap into the model the cameras render.
    #[test]
    fn the_cavity_and_the_spalled_cap_reach_the_late_time_model() {
        let cav = Cavitation {
            present: true,
            broken_pair_fraction: 0.03,
            zone_particles: 23,
            zone_x_over_r: Some((-0.7, 0.72)),
            zone_transverse_over_r: Some(0.36),
        };
        let f = ring_fraction_of(&cav);
        assert!(f > 0.0);
        assert_eq!(f, ring_mass_fraction(0.71, 0.36));
        assert_eq!(
            ring_fraction_of(&Cavitation {
                present: false,
                ..cav.clone()
            }),
            0.0
        );
        let sv = ShellState {
            front_transverse_m_s: 100.0,
            rear_longitudinal_m_s: 200.0,
            spall: true,
            rear_cap_half_angle_rad: 0.5,
            ring_mass_fraction: f,
            ..ShellState::default()
        };
        let m = LateTimeModel::new(sv.params(49e-6));
        assert_eq!(m.params().rear_cap_half_angle_rad, Some(0.5));
        assert_eq!(m.params().ring_mass_fraction, f);
        assert!(m.ring().is_some());
        assert_eq!(sv.check(), Ok(()));
        // The wall's thin pole: from the cavity (its rear end carried on to
        // a deeper-reaching spall crack), through the message, into the
        // model; 0 in the message (not measured) is a uniform wall.
        let spalled = |depth: f64| Spall {
            detected: true,
            depth_over_r: Some(depth),
            cap_half_angle_rad: Some(0.5),
            drive_half_angle_rad: None,
        };
        let no_spall = Spall {
            detected: false,
            ..spalled(0.1)
        };
        let q = thinnest_walls_of(&cav, &no_spall);
        assert_eq!(q, thinnest_walls(-0.7, 0.72, 0.36));
        assert!(q.rear > 0.01 && q.rear < 1.0, "{q:?}");
        let deeper = thinnest_walls_of(&cav, &spalled(0.1));
        assert_eq!(deeper, thinnest_walls(-0.7, 0.9, 0.36));
        assert!(deeper.rear < q.rear);
        // A crack short of the zone's end changes nothing.
        assert_eq!(thinnest_walls_of(&cav, &spalled(0.4)), q);
        assert_eq!(
            thinnest_walls_of(
                &Cavitation {
                    present: false,
                    ..cav.clone()
                },
                &spalled(0.1)
            ),
            HalfWalls::UNIFORM
        );
        let thin = ShellState {
            rear_thinnest_wall_ratio: deeper.rear,
            front_thinnest_wall_ratio: deeper.front,
            ..sv.clone()
        };
        assert_eq!(thin.params(49e-6).thinnest_walls, deeper);
        assert_eq!(m.params().thinnest_walls, HalfWalls::UNIFORM);
        let no_spall = ShellState {
            spall: false,
            ..sv.clone()
        }
        .params(49e-6);
        assert_eq!(no_spall.rear_cap_half_angle_rad, None);
        // The polarisation contrast and angle reach the model.
        let polarised = ShellState {
            front_azimuthal_contrast: 0.3,
            rear_azimuthal_contrast: -0.2,
            e_field_angle_rad: 1.0,
            ..sv.clone()
        };
        assert_eq!(polarised.check(), Ok(()));
        let m = LateTimeModel::new(polarised.params(49e-6));
        assert_eq!(
            (
                m.params().transverse_contrast,
                m.params().rear_transverse_contrast,
                m.params().e_field_angle_rad
            ),
            (0.3, Some(-0.2), 1.0)
        );
        // Out-of-range fields are refused by name, NaN included.
        for (bad, field) in [
            (
                ShellState {
                    front_azimuthal_contrast: 1.5,
                    ..sv.clone()
                },
                "front_azimuthal_contrast",
            ),
            (
                ShellState {
                    front_azimuthal_contrast: f64::NAN,
                    ..sv.clone()
                },
                "front_azimuthal_contrast",
            ),
            (
                ShellState {
                    rear_azimuthal_contrast: -1.2,
                    ..sv.clone()
                },
                "rear_azimuthal_contrast",
            ),
            (
                ShellState {
                    e_field_angle_rad: -0.5,
                    ..sv.clone()
                },
                "e_field_angle_rad",
            ),
            (
                ShellState {
                    ring_mass_fraction: f64::NAN,
                    ..sv.clone()
                },
                "ring_mass_fraction",
            ),
            (
                ShellState {
                    ring_mass_fraction: 1.5,
                    ..sv.clone()
                },
                "ring_mass_fraction",
            ),
            (
                ShellState {
                    rear_cap_half_angle_rad: -0.1,
                    ..sv.clone()
                },
                "rear_cap_half_angle_rad",
            ),
            (
                ShellState {
                    rear_thinnest_wall_ratio: 2.5,
                    ..sv.clone()
                },
                "rear_thinnest_wall_ratio",
            ),
            (
                ShellState {
                    front_thinnest_wall_ratio: -0.1,
                    ..sv.clone()
                },
                "front_thinnest_wall_ratio",
            ),
            (
                ShellState {
                    front_transverse_m_s: f64::INFINITY,
                    ..sv.clone()
                },
                "front_transverse_m_s",
            ),
        ] {
            let e = bad.check().unwrap_err();
            assert_eq!(e.field, field, "{e}");
            assert!(e.message.starts_with("must be in ["), "{e}");
        }
    }
}
