//! The numerical method of a run (`SolverConfig::numerics`, a scene's
//! `numerics:` block): every setting of the scheme and its defaults.

use super::kernel::KernelKind;
use super::rates::{GradientCorrection, Reconstruction};
use super::riemann::Impedance;
use crate::sph::density::DensityModel;
use serde::{Deserialize, Serialize};

/// The numerical method of a run: every setting of the scheme, with the
/// defaults every droplet shot uses (a scene's `numerics:` block, all
/// fields optional; `SolverConfig::numerics`).
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct Numerics {
    /// Kernel family.
    pub kernel: KernelKind,
    /// η_h in h = η_h (m/ρ)^(1/d) (0.8–3.0 in a scene).
    pub smoothing_length_factor: f64,
    /// Reconstruction order: `first_order` or `muscl`.
    pub reconstruction: Reconstruction,
    /// Pair impedance: `acoustic` or `shock`.
    pub impedance: Impedance,
    /// Kernel-gradient correction: `none` or `pair_line`.
    pub gradient_correction: GradientCorrection,
    /// How density is obtained: `interior_summation`, `continuity` or `summation`.
    pub density: DensityModel,
    /// Verlet skin of the neighbour list, in units of h_max ([0, 1]): the
    /// list is rebuilt only when particles have moved (or h grown) by more
    /// than it allows. 0 rebuilds every step.
    pub neighbour_skin: f64,
    /// MUSCL falls back to first order in strong compression (PySPH I02).
    pub strong_compression_fallback: bool,
    /// Courant number C in dt = C h / v_sig (0 < C ≤ 1).
    pub cfl: f64,
    /// The run stops if dt falls below this (s).
    pub dt_floor_s: f64,
    /// h is capped at this multiple of its initial value (≥ 1) in materials
    /// that hold tension (cavitated liquid); a gas's h is not capped.
    pub smoothing_length_cap: f64,
}

impl Default for Numerics {
    /// Cubic spline, h = 1.2 dx, MUSCL, acoustic impedance, pair-line
    /// correction, interior-summation density, skin 0.3, C = 0.3, h cap 2 h0.
    fn default() -> Self {
        Numerics {
            kernel: KernelKind::CubicSpline,
            smoothing_length_factor: 1.2,
            reconstruction: Reconstruction::Muscl,
            impedance: Impedance::Acoustic,
            gradient_correction: GradientCorrection::PairLine,
            density: DensityModel::InteriorSummation,
            neighbour_skin: 0.3,
            strong_compression_fallback: false,
            cfl: 0.3,
            dt_floor_s: 1e-30,
            smoothing_length_cap: 2.0,
        }
    }
}
