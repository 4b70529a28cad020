//! Where the wall the SPH cavity leaves is thinnest (seed §4: "The
//! thickness of the central shell is minimal on the rear and front sides
//! and much wider in the region of the equator"), for the late-time
//! model's break-up ([`crate::late_time`]): each half of the shell breaks
//! where it is thinnest, not where it is of mean thickness (seed §3: "the
//! rear shell fragments faster than the front shell").
//!
//! The cavity is the SPH's cavitated zone ([`crate::droplet::diagnostics::Cavitation`],
//! initial positions in units of R0): an ellipsoid about the laser axis x
//! spanning [x_lo, x_hi] (semi-axis c_x = (x_hi − x_lo)/2, centre x_c =
//! (x_hi + x_lo)/2) with transverse semi-axis c_⊥. As in
//! [`super::equatorial_ring`], the wall in direction θ (from +x, seen from
//! the droplet's centre) holds the mass outside the cavity on that ray,
//! ∝ 1 − (s_b³ − s_a³) per solid angle, [s_a, s_b] the ray's chord
//! through the cavity clipped to the droplet (0 ≤ s ≤ 1). A shell that
//! keeps each direction's mass thins everywhere in proportion, so each
//! half's thinnest wall is the mean (V/A) times
//!
//! ```text
//! q = min_θ w(θ) / ⟨w⟩,   ⟨w⟩ = ∫ w dΩ / 4π
//! ```
//!
//! with the minimum over that half: θ < π/2 for the rear (θ from the rear
//! pole +x), θ > π/2 for the front, split at x = 0 as the late-time
//! model's halves are.
//!
//! Unlike the ring's band, which takes the cavity centred, q keeps the
//! centre's offset: the SPH's cavity lies towards the rear pole, where
//! the wall is thinnest. (The cavitated zone counts only initial r < 0.85
//! R, so x_hi stops at 0.83 at R/dx = 32; where the rear has spalled the
//! caller takes x_hi on to the crack, 1 − the spall depth: 0.86–0.89 at
//! 1.3e13–1.9e13 W/cm² against x_lo ≈ −0.5 to −0.7.)

/// Quadrature points in θ over [0, π].
const N: usize = 4000;

/// Each half's thinnest wall over the mean wall.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct HalfWalls {
    /// q of the rear half (x > 0, away from the laser).
    pub rear: f64,
    /// q of the front half (x < 0, the laser side).
    pub front: f64,
}

impl HalfWalls {
    /// A uniform wall: q = 1 on both halves.
    pub const UNIFORM: HalfWalls = HalfWalls {
        rear: 1.0,
        front: 1.0,
    };

    /// The wall's axially symmetric ℓ = 1 and ℓ = 2 mass modes through
    /// the poles, [D₁, D₂], the wall the late-time membrane starts from
    /// ([`super::membrane`]): the mass per solid angle over its mean,
    /// μ/μ̄ = 1 − D₁P₁(cos θ) − D₂P₂(cos θ) (θ from the rear pole, the
    /// convention of [`super::shell_lobes`]), is `rear` at the rear pole,
    /// `front` at the front pole and 1 on average:
    ///
    /// ```text
    /// D₁ = (front − rear)/2,   D₂ = 1 − (rear + front)/2
    /// ```
    ///
    /// taking each half's thinnest wall at its pole (seed §4: "minimal on
    /// the rear and front sides"). The equator then holds 1 + D₂/2 of the
    /// mean ("much wider in the region of the equator"). Zero for a
    /// uniform wall.
    pub fn pole_modes(&self) -> [f64; 2] {
        [
            0.5 * (self.front - self.rear),
            1.0 - 0.5 * (self.rear + self.front),
        ]
    }
}

/// Each half's thinnest wall over the mean, q ∈ [[`MIN_RATIO`],
/// [`MAX_RATIO`]] (module doc; above 1 where the cavity lies in the other
/// half), of the wall left by a cavity spanning [`x_lo`, `x_hi`]
/// along the axis with transverse semi-axis `c_perp` (units of R0);
/// [`HalfWalls::UNIFORM`] for an empty or degenerate cavity.
pub fn thinnest_walls(x_lo: f64, x_hi: f64, c_perp: f64) -> HalfWalls {
    let (cx, xc) = (0.5 * (x_hi - x_lo), 0.5 * (x_hi + x_lo));
    if !(cx > 0.0 && c_perp > 0.0 && cx.is_finite() && c_perp.is_finite() && xc.is_finite()) {
        return HalfWalls::UNIFORM;
    }
    let (mut rear, mut front) = (f64::INFINITY, f64::INFINITY);
    let (mut mean, mut weight) = (0.0, 0.0);
    for k in 0..N {
        let th = (k as f64 + 0.5) / N as f64 * std::f64::consts::PI;
        let (s, c) = th.sin_cos();
        let w = 1.0 - chord_cubed(c, s, xc, cx, c_perp);
        if c > 0.0 {
            rear = rear.min(w);
        } else {
            front = front.min(w);
        }
        mean += s * w;
        weight += s;
    }
    mean /= weight;
    let ratio = |w: f64| {
        if mean > 0.0 {
            (w.max(0.0) / mean).clamp(MIN_RATIO, MAX_RATIO)
        } else {
            MIN_RATIO
        }
    };
    HalfWalls {
        rear: ratio(rear),
        front: ratio(front),
    }
}

/// The smallest ratio reported: a cavity that reaches the surface leaves
/// no wall there, and the shell breaks at once.
pub const MIN_RATIO: f64 = 0.01;

/// The largest ratio reported (a half whose thinnest wall is twice the
/// mean is as good as unbreakable here).
pub const MAX_RATIO: f64 = 2.0;

/// s_b³ − s_a³ of the ray (cos θ, sin θ) from the centre through the
/// ellipsoid ((x − x_c)/c_x)² + (r/c_⊥)² = 1, clipped to 0 ≤ s ≤ 1
/// (0 if it misses).
fn chord_cubed(cos: f64, sin: f64, xc: f64, cx: f64, cp: f64) -> f64 {
    let a = cos * cos / (cx * cx) + sin * sin / (cp * cp);
    let b = -2.0 * xc * cos / (cx * cx);
    let c = xc * xc / (cx * cx) - 1.0;
    let disc = b * b - 4.0 * a * c;
    if disc <= 0.0 {
        return 0.0;
    }
    let root = disc.sqrt();
    let (s1, s2) = ((-b - root) / (2.0 * a), (-b + root) / (2.0 * a));
    let (lo, hi) = (s1.max(0.0), s2.min(1.0));
    if hi > lo {
        hi.powi(3) - lo.powi(3)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The two pole modes give back both poles' walls and keep the mean
    /// mass: ∫ (1 − D₁P₁ − D₂P₂) d(cos θ)/2 = 1 (midpoint rule, 1e-9).
    #[test]
    fn the_pole_modes_hold_both_poles_and_the_mean() {
        let q = HalfWalls {
            rear: 0.35,
            front: 0.88,
        };
        let [d1, d2] = q.pole_modes();
        let mu = |c: f64| 1.0 - d1 * c - d2 * 0.5 * (3.0 * c * c - 1.0);
        assert!((mu(1.0) - 0.35).abs() < 1e-12 && (mu(-1.0) - 0.88).abs() < 1e-12);
        let n = 100_000;
        let mean: f64 = (0..n)
            .map(|k| mu(-1.0 + (k as f64 + 0.5) * 2.0 / n as f64))
            .sum::<f64>()
            / n as f64;
        assert!((mean - 1.0).abs() < 1e-9, "mean {mean}");
        assert!((mu(0.0) - 1.1925).abs() < 1e-12, "equator {}", mu(0.0));
        assert_eq!(HalfWalls::UNIFORM.pole_modes(), [0.0, 0.0]);
    }

    /// A centred spherical cavity leaves a uniform wall.
    #[test]
    fn a_centred_spherical_cavity_leaves_a_uniform_wall() {
        let q = thinnest_walls(-0.6, 0.6, 0.6);
        assert!((q.rear - 1.0).abs() < 1e-9 && (q.front - 1.0).abs() < 1e-9);
        assert_eq!(thinnest_walls(0.3, 0.3, 0.5), HalfWalls::UNIFORM);
        assert_eq!(thinnest_walls(-0.5, 0.5, 0.0), HalfWalls::UNIFORM);
    }

    /// Centred ellipsoids: the mean cavity share of a star-shaped cavity
    /// is its volume fraction c_x c_⊥², and the thinnest wall is at the
    /// poles, 1 − c_x³, for an elongated one and at the equator, 1 − c_⊥³,
    /// for a flattened one.
    #[test]
    fn centred_ellipsoids_thin_the_wall_at_their_longest_axis() {
        for (cx, cp, thin) in [
            (0.7, 0.4, 1.0 - 0.7f64.powi(3)),
            (0.3, 0.6, 1.0 - 0.6f64.powi(3)),
        ] {
            let q = thinnest_walls(-cx, cx, cp);
            let exact = thin / (1.0 - cx * cp * cp);
            assert!((q.rear - exact).abs() < 1e-5, "{cx} {cp}: {q:?} vs {exact}");
            assert!(
                (q.front - exact).abs() < 1e-5,
                "{cx} {cp}: {q:?} vs {exact}"
            );
        }
    }

    /// A spherical cavity of radius c moved a distance d towards the rear:
    /// the rear half's thinnest wall is at its pole, 1 − (d + c)³, the
    /// front half's at the equator, 1 − (c² − d²)^(3/2) (the cavity's
    /// reach d cos θ + √(c² − d² sin²θ) falls from the rear pole to the
    /// front one); the mean is 1 − c³.
    #[test]
    fn an_offset_cavity_thins_the_wall_at_its_near_pole() {
        let (c, d) = (0.5, 0.3);
        let q = thinnest_walls(d - c, d + c, c);
        let mean = 1.0 - c * c * c;
        let rear = (1.0 - (d + c).powi(3)) / mean;
        let front = (1.0 - (c * c - d * d).powf(1.5)) / mean;
        assert!((q.rear - rear).abs() < 1e-5, "{q:?} vs {rear}");
        assert!((q.front - front).abs() < 1e-4, "{q:?} vs {front}");
        // The same cavity centred is uniform: the offset alone thins the
        // rear and leaves the front thicker than the mean.
        assert!(q.rear < 0.7 && q.front > 1.0);
    }

    /// A cavity that reaches the surface leaves no wall: the floor.
    #[test]
    fn a_cavity_through_the_surface_leaves_the_floor() {
        assert_eq!(thinnest_walls(-0.5, 1.2, 0.5).rear, MIN_RATIO);
    }
}
