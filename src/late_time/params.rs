//! The late-time model's parameters ([`LateTimeParams`]): the droplet,
//! the shell velocities the SPH window leaves, the shape inputs, and the
//! capillary thresholds, with builders that clamp each to its range.

use super::shell_wall::HalfWalls;
use crate::materials::tin;
use glam::DVec3;

/// The default rupture thickness ([`LateTimeParams::rupture_thickness_m`],
/// m; docs/physics.md §7: 50–100 nm).
pub const DEFAULT_RUPTURE_THICKNESS_M: f64 = 75e-9;

/// The default hole gate ([`LateTimeParams::hole_gate_m`], m).
pub const DEFAULT_HOLE_GATE_M: f64 = 1e-6;

/// The thickest hole gate taken (m): the mean wall of a 49 µm droplet
/// that has not expanded is R0/3 = 8.2 µm.
pub const MAX_HOLE_GATE_M: f64 = 1e-5;

/// Parameters of the late-time model (SI).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LateTimeParams {
    /// Initial droplet radius R0 (m).
    pub radius_m: f64,
    /// Liquid density (kg/m³).
    pub density_kg_m3: f64,
    /// Surface tension σ (N/m).
    pub surface_tension_n_m: f64,
    /// Transverse (and front longitudinal) expansion velocity (m/s).
    pub front_velocity_m_s: f64,
    /// Rear longitudinal expansion velocity (m/s).
    pub rear_velocity_m_s: f64,
    /// Below this rear velocity no rear shell forms (m/s).
    pub rear_shell_min_m_s: f64,
    /// Sheets thinner than this rupture (m), §7: 50–100 nm.
    pub rupture_thickness_m: f64,
    /// The hole gate (m): holes open in a wall thinner than this once their
    /// Taylor–Culick speed exceeds the expansion speed (docs/late_time.md,
    /// "Break-up"). A choice, 1 µm by default: docs/physics.md §7 gives only
    /// "v_TC comparable to the expansion speed", which every shell meets
    /// at its maximum; the gate keeps a thick slow shell whole. It sets
    /// the break-up threshold (docs/late_time.md, "The hole gate").
    pub hole_gate_m: f64,
    /// Centre-of-mass velocity along x (recoil of the ablation, m/s).
    pub centre_velocity_m_s: f64,
    /// Half-angle θ_s of the spalled rear cap (rad, from the rear pole);
    /// `None`: the rear half is one half-ellipsoid (κ = 1).
    pub rear_cap_half_angle_rad: Option<f64>,
    /// Mass fraction in the thick equatorial band that becomes a ring when
    /// the shell breaks up ([`super::equatorial_ring`]); 0: no ring.
    pub ring_mass_fraction: f64,
    /// Each half's thinnest wall over the mean wall, q ∈ [0.01, 2]
    /// ([`super::shell_wall`]); 1 and 1: a uniform wall.
    pub thinnest_walls: HalfWalls,
    /// Whether the uneven wall's mass modes evolve under the tension
    /// (docs/late_time.md, "Uneven walls evolve"; the default) or each half's q
    /// stays as given (the limit ωt ≪ 1), to measure what the evolution
    /// changes.
    pub walls_evolve: bool,
    /// Contrast ε = (v_E − v_⊥)/(v_E + v_⊥) of the transverse expansion
    /// along and across the E field (0: axially symmetric): the front
    /// rim's.
    pub transverse_contrast: f64,
    /// The rear rim's contrast (`None`: the front's, the ℓ = 2 lobes
    /// alone); with the front's it fixes the ℓ = 2 and ℓ = 3 lobes
    /// ([`super::lobe_modes`]).
    pub rear_transverse_contrast: Option<f64>,
    /// Angle of the E field from +y towards +z (rad).
    pub e_field_angle_rad: f64,
}

impl LateTimeParams {
    /// A tin droplet of radius `radius_m` (ρ0 = 6824 kg/m³ and σ = 0.55
    /// N/m from the seed's Table I), expanding at the given front and rear
    /// velocities.
    pub fn tin(radius_m: f64, front_velocity_m_s: f64, rear_velocity_m_s: f64) -> Self {
        LateTimeParams {
            radius_m,
            density_kg_m3: tin::DENSITY_KG_M3,
            surface_tension_n_m: tin::SURFACE_TENSION_N_M,
            front_velocity_m_s,
            rear_velocity_m_s,
            rear_shell_min_m_s: 5.0,
            rupture_thickness_m: DEFAULT_RUPTURE_THICKNESS_M,
            hole_gate_m: DEFAULT_HOLE_GATE_M,
            centre_velocity_m_s: 0.0,
            rear_cap_half_angle_rad: None,
            ring_mass_fraction: 0.0,
            thinnest_walls: HalfWalls::UNIFORM,
            walls_evolve: true,
            transverse_contrast: 0.0,
            rear_transverse_contrast: None,
            e_field_angle_rad: 0.0,
        }
    }

    /// The same with the rear rim's contrast (clamped to ±0.9; not
    /// finite: `None`, the front's).
    pub fn with_rear_transverse_contrast(self, contrast: Option<f64>) -> Self {
        LateTimeParams {
            rear_transverse_contrast: contrast
                .filter(|c| c.is_finite())
                .map(|c| c.clamp(-0.9, 0.9)),
            ..self
        }
    }

    /// The same with a transverse contrast ε along the E field at
    /// `e_field_angle_rad` (ε clamped to ±0.9; not finite: 0).
    pub fn with_transverse_contrast(self, contrast: f64, e_field_angle_rad: f64) -> Self {
        LateTimeParams {
            transverse_contrast: if contrast.is_finite() {
                contrast.clamp(-0.9, 0.9)
            } else {
                0.0
            },
            e_field_angle_rad: if e_field_angle_rad.is_finite() {
                e_field_angle_rad
            } else {
                0.0
            },
            ..self
        }
    }

    /// The E-field unit vector (across the laser axis x).
    pub fn e_field(&self) -> DVec3 {
        let (s, c) = self.e_field_angle_rad.sin_cos();
        DVec3::new(0.0, c, s)
    }

    /// The same with a ring mass fraction (clamped to 0–1; not finite: 0).
    pub fn with_ring(self, mass_fraction: f64) -> Self {
        LateTimeParams {
            ring_mass_fraction: if mass_fraction.is_finite() {
                mass_fraction.clamp(0.0, 1.0)
            } else {
                0.0
            },
            ..self
        }
    }

    /// The same with both halves' thinnest wall over the mean `ratio`
    /// ([`Self::with_thinnest_walls`]).
    pub fn with_thinnest_wall(self, ratio: f64) -> Self {
        self.with_thinnest_walls(HalfWalls {
            rear: ratio,
            front: ratio,
        })
    }

    /// The same with each half's thinnest wall over the mean (clamped to
    /// [[`MIN_RATIO`], [`MAX_RATIO`]]; not finite: 1, the mean).
    ///
    /// [`MIN_RATIO`]: super::shell_wall::MIN_RATIO
    /// [`MAX_RATIO`]: super::shell_wall::MAX_RATIO
    pub fn with_thinnest_walls(self, q: HalfWalls) -> Self {
        use super::shell_wall::{MAX_RATIO, MIN_RATIO};
        let clamp = |r: f64| {
            if r.is_finite() {
                r.clamp(MIN_RATIO, MAX_RATIO)
            } else {
                1.0
            }
        };
        LateTimeParams {
            thinnest_walls: HalfWalls {
                rear: clamp(q.rear),
                front: clamp(q.front),
            },
            ..self
        }
    }

    /// The same with the walls' q held as given ([`Self::walls_evolve`]
    /// false).
    pub fn with_frozen_walls(self) -> Self {
        LateTimeParams {
            walls_evolve: false,
            ..self
        }
    }

    /// The same with the hole gate `thickness_m` ([`Self::hole_gate_m`];
    /// clamped to [[`Self::rupture_thickness_m`], [`MAX_HOLE_GATE_M`]];
    /// not finite: [`DEFAULT_HOLE_GATE_M`]).
    pub fn with_hole_gate(self, thickness_m: f64) -> Self {
        LateTimeParams {
            hole_gate_m: if thickness_m.is_finite() {
                thickness_m
                    .max(self.rupture_thickness_m)
                    .min(MAX_HOLE_GATE_M)
            } else {
                DEFAULT_HOLE_GATE_M
            },
            ..self
        }
    }

    /// The same with the spalled rear cap's half-angle (rad).
    pub fn with_rear_cap(self, half_angle_rad: Option<f64>) -> Self {
        LateTimeParams {
            rear_cap_half_angle_rad: half_angle_rad,
            ..self
        }
    }

    /// ω = √(12σ/(ρR0³)) (1/s).
    pub fn omega(&self) -> f64 {
        (12.0 * self.surface_tension_n_m / (self.density_kg_m3 * self.radius_m.powi(3))).sqrt()
    }
}
