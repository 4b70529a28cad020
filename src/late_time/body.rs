//! What the late-time droplet is at some time ([`LateTimeBody`]): an
//! intact shell, ballistic fragments, or the collapsed drop; and the two
//! halves of the shell ([`Half`]).

use glam::DVec3;

/// A ballistic fragment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragment {
    /// Position at break-up (m, droplet centre at the origin).
    pub position_m: DVec3,
    /// Velocity (m/s).
    pub velocity_m_s: DVec3,
    /// Radius (m).
    pub radius_m: f64,
}

/// What the droplet is at some time.
#[derive(Clone, Debug, PartialEq)]
pub enum LateTimeBody {
    /// An intact shell: half-ellipsoids about x sharing `transverse_m`.
    Shell {
        /// Centre (m).
        centre_m: DVec3,
        /// Front (x < 0) longitudinal semi-axis (m).
        front_m: f64,
        /// Rear (x > 0) longitudinal semi-axis (m).
        rear_m: f64,
        /// Transverse semi-axis (m).
        transverse_m: f64,
        /// Shape κ of the rear half (1 half-ellipsoid, −1 cone;
        /// docs/late_time.md, "Rear shape").
        rear_shape: f64,
        /// Wall thickness (m).
        thickness_m: f64,
        /// Ellipticity η of the front half's cross-section: semi-axes
        /// `transverse_m`·(1 ± η) along and across `e_field`.
        front_ellipticity: f64,
        /// The same for the rear half (η of opposite sign when the ℓ = 3
        /// lobes dominate, [`super::lobe_modes`]).
        rear_ellipticity: f64,
        /// The E-field direction (unit, across x).
        e_field: DVec3,
    },
    /// Fragments after break-up (positions at the time asked for).
    Fragments(Vec<Fragment>),
    /// The collapsed shell: a drop of radius R0.
    Collapsed {
        /// Centre (m).
        centre_m: DVec3,
        /// Radius (m).
        radius_m: f64,
    },
}

/// One half of the shell, split at x = 0 (the centre's plane across the
/// laser axis).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Half {
    /// x < 0, the laser side.
    Front,
    /// x > 0.
    Rear,
}

impl Half {
    /// The other half.
    pub fn other(self) -> Half {
        match self {
            Half::Front => Half::Rear,
            Half::Rear => Half::Front,
        }
    }
}
