//! The m = 2 lobes of a linearly polarised shot as two membrane modes,
//! ℓ = 2 and ℓ = 3, from the SPH's two rim contrasts.
//!
//! Under linear polarisation the SPH's front rim (initial polar angle
//! 60–90° from the front pole, under the heated skin) expands faster across
//! the E field, and its rear rim (90–120°) faster along it (docs/shot.md,
//! "Polarisation": ε_f = −0.31 and ε_r = +0.22 at R/dx = 20): the m = 2
//! pattern changes sign across the equator, the cruciform that Grigoryev
//! et al. 2022 (arXiv:2204.05144) photograph as fast frontal jets across E
//! and slower rear-side jets along E. One ℓ = 2 mode, even about the
//! equator, cannot hold that; with the odd ℓ = 3 mode beside it,
//!
//! ```text
//! Y₂ = sin²θ cos 2φ,   Y₃ = (3√3/2) sin²θ cos θ cos 2φ
//! ```
//!
//! (θ from +x, the rear pole; φ from E; both 1 at their crests, Y₃ at cos θ
//! = ±1/√3, 54.7° from the axis), the rim bands' mean of Y₃ relative to
//! Y₂ is ∓[`Y3_RIM`] (front −, rear +): with c = cos θ over [0, ½],
//! (3√3/2)⟨c(1 − c²)⟩/⟨1 − c²⟩ = (3√3/2)(1/8 − 1/64)/(1/2 − 1/24) = 0.620.
//! Each rim's m = 2 velocity is read as ε v̄, as the ℓ = 2-only model reads
//! the front rim at the equator, so
//!
//! ```text
//! ε_f v̄ = δ̇₂ − Y3_RIM δ̇₃,   ε_r v̄ = δ̇₂ + Y3_RIM δ̇₃
//! δ̇₂ = (ε_f + ε_r) v̄ / 2,     δ̇₃ = (ε_r − ε_f) v̄ / (2 Y3_RIM)
//! ```
//!
//! ([`initial_rates`]); equal contrasts give back the ℓ = 2 model exactly.
//! Both modes then follow [`super::shell_lobes`] independently (the linear
//! membrane equations do not couple degrees on the spherical base). The
//! late-time model draws each half of the shell as its quadric stretched by
//! its rim's η = (δ₂ ∓ Y3_RIM δ₃)/b̄ ([`half_lobe`]): the true ℓ = 3 shape
//! vanishes at the equator and peaks 54.7° from the axis, so the drawing
//! moves that change of section to the equator.

use super::body::Half;

/// (3√3/2)(1/8 − 1/64)/(1/2 − 1/24): the mean of Y₃ over a rim band
/// relative to that of Y₂ (module doc).
pub const Y3_RIM: f64 = 1.5 * 1.732_050_807_568_877_2 * (0.125 - 0.015_625) / (0.5 - 1.0 / 24.0);

/// cos θ of the ℓ = 3 crests (from ±x): 1/√3.
pub const L3_CREST_COS: f64 = 0.577_350_269_189_625_8;

/// The modes' initial rates (δ̇₂, δ̇₃) (m/s) from the rims' contrasts and
/// the mean transverse speed v̄ (module doc).
pub fn initial_rates(front_contrast: f64, rear_contrast: f64, mean_speed_m_s: f64) -> (f64, f64) {
    (
        0.5 * (front_contrast + rear_contrast) * mean_speed_m_s,
        (rear_contrast - front_contrast) * mean_speed_m_s / (2.0 * Y3_RIM),
    )
}

/// One half's lobe amplitude from the two modes' (δ₂, δ₃) (or their rates):
/// δ₂ − Y3_RIM δ₃ for the front half, δ₂ + Y3_RIM δ₃ for the rear.
pub fn half_lobe(l2: f64, l3: f64, half: Half) -> f64 {
    match half {
        Half::Rear => l2 + Y3_RIM * l3,
        Half::Front => l2 - Y3_RIM * l3,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The band means by quadrature: Y₃/Y₂ over c ∈ [0, ½] (the rear band;
    /// the front is its mirror), and the crest of Y₃ at 1/√3 where it is 1.
    #[test]
    fn the_rim_factor_is_the_band_mean_of_y3_over_y2() {
        let n = 100_000;
        let (mut y2, mut y3) = (0.0, 0.0);
        for i in 0..n {
            let c = 0.5 * (i as f64 + 0.5) / n as f64;
            y2 += 1.0 - c * c;
            y3 += 1.5 * 3f64.sqrt() * (1.0 - c * c) * c;
        }
        assert!((y3 / y2 - Y3_RIM).abs() < 1e-9, "{} {}", y3 / y2, Y3_RIM);
        assert!((Y3_RIM - 0.62).abs() < 1e-3);
        let c = L3_CREST_COS;
        assert!((1.5 * 3f64.sqrt() * (1.0 - c * c) * c - 1.0).abs() < 1e-12);
        assert!((c - 1.0 / 3f64.sqrt()).abs() < 1e-15);
    }

    /// The rates give back both rims' readings; equal contrasts are the
    /// ℓ = 2 mode alone, opposite ones the ℓ = 3 mode alone.
    #[test]
    fn the_rates_give_back_both_rims() {
        let v = 40.0;
        for (f, r) in [(-0.31, 0.22), (0.3, 0.3), (-0.2, 0.2), (0.5, -0.1)] {
            let (d2, d3) = initial_rates(f, r, v);
            assert!((half_lobe(d2, d3, Half::Front) - f * v).abs() < 1e-12);
            assert!((half_lobe(d2, d3, Half::Rear) - r * v).abs() < 1e-12);
        }
        assert_eq!(initial_rates(0.3, 0.3, v).1, 0.0);
        assert_eq!(initial_rates(-0.2, 0.2, v).0, 0.0);
    }
}
