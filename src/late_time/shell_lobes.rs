//! Linear shape modes of the thin liquid shell of the late-time model
//! ([`crate::late_time`]): a membrane with two free surfaces in vacuum,
//! decelerated and shaped by its own surface tension.
//!
//! Each material element of mass per area ρh feels only the normal force
//! −2σκ n̂ (κ the sum of the principal curvatures; uniform tension has no
//! tangential part in the local frame). The base state is the sphere R(t)
//! with mass per solid angle μ = ρR0³/3, R̈ = −ω²R, ω² = 4σ/μ =
//! 12σ/(ρR0³) (docs/physics.md §7). Perturb it by one spherical harmonic Y
//! of degree ℓ: radius r = R + δ(t)·Y, and an angular (tangential)
//! displacement ψ whose surface divergence is D(t)·Y, so the mass per
//! solid angle is μ(1 − D·Y). To first order
//!
//! ```text
//! κ = 2/R + (ℓ(ℓ+1) − 2) δY/R² = 2/r + ℓ(ℓ+1) δY/R²
//! 1/(ρh) = r²(1 + DY)/μ
//! n̂ = r̂ − ∇_Ω(δY)/R
//! ```
//!
//! and the radial and the (divergence of the) tangential equations are
//!
//! ```text
//! δ̈        = −(ω²/2) [ (ℓ² + ℓ + 2) δ + 2 R D ]
//! R D̈ + 2 Ṙ Ḋ = −ω² ℓ(ℓ+1) δ
//! ```
//!
//! The tangential force pushes mass up the slope of δ: into the lobes. For
//! ℓ = 1 the pair has the free translation of the whole shell as an exact
//! solution (δ = ut, D = −2ut/R), which the tests check. The late-time
//! model uses ℓ = 2 with Y = sin²θ cos 2φ (1 at the equator along E) and
//! ℓ = 3 with Y = (3√3/2) sin²θ cos θ cos 2φ for the lobes of a linearly
//! polarised shot ([`super::lobe_modes`]); dropping D and the curvature
//! term gives back the "each azimuth its own oscillator" limit δ̈ = −ω²δ,
//! exact for ωt ≪ 1. Once |D| approaches 1 the lobes hold a large share of
//! the mass and the linear model no longer applies.

/// One shape mode integrated over a base shell R(t), sampled on a grid.
#[derive(Clone, Debug, PartialEq)]
pub struct ShellMode {
    /// Degree ℓ.
    pub degree: u32,
    /// Sample spacing (s).
    pub dt_s: f64,
    /// (δ (m), δ̇ (m/s), D) at t = k·dt.
    samples: Vec<[f64; 3]>,
}

/// The state (δ, δ̇, D, Ḋ).
type State = [f64; 4];

impl ShellMode {
    /// Integrate mode `degree` from t = 0 with `initial` = (δ, δ̇, D, Ḋ)
    /// over the base shell `base(t) = (R, Ṙ)` (m, m/s) with the membrane
    /// frequency `omega` (1/s), by fourth-order Runge–Kutta with step
    /// `dt_s`, up to `end_s` or until R ≤ 0.
    pub fn integrate(
        degree: u32,
        omega: f64,
        base: impl Fn(f64) -> (f64, f64),
        initial: State,
        end_s: f64,
        dt_s: f64,
    ) -> Self {
        let l = degree as f64;
        let w2 = omega * omega;
        let rhs = |t: f64, s: &State| -> State {
            let (r, rdot) = base(t);
            let r = r.max(1e-12);
            [
                s[1],
                -0.5 * w2 * ((l * l + l + 2.0) * s[0] + 2.0 * r * s[2]),
                s[3],
                (-w2 * l * (l + 1.0) * s[0] - 2.0 * rdot * s[3]) / r,
            ]
        };
        let mut s = initial;
        let mut samples = vec![[s[0], s[1], s[2]]];
        let steps = (end_s.max(0.0) / dt_s).ceil() as usize;
        for k in 0..steps {
            let t = k as f64 * dt_s;
            if base(t + dt_s).0 <= 0.0 {
                break;
            }
            let add = |a: &State, b: &State, h: f64| -> State {
                [
                    a[0] + h * b[0],
                    a[1] + h * b[1],
                    a[2] + h * b[2],
                    a[3] + h * b[3],
                ]
            };
            let k1 = rhs(t, &s);
            let k2 = rhs(t + 0.5 * dt_s, &add(&s, &k1, 0.5 * dt_s));
            let k3 = rhs(t + 0.5 * dt_s, &add(&s, &k2, 0.5 * dt_s));
            let k4 = rhs(t + dt_s, &add(&s, &k3, dt_s));
            for i in 0..4 {
                s[i] += dt_s / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            samples.push([s[0], s[1], s[2]]);
        }
        ShellMode {
            degree,
            dt_s,
            samples,
        }
    }

    /// (δ, δ̇, D) at t, linearly interpolated; the last sample beyond the
    /// integrated span, the first before 0.
    pub fn at(&self, t: f64) -> [f64; 3] {
        let x = (t / self.dt_s).max(0.0);
        let k = x.floor() as usize;
        if k + 1 >= self.samples.len() {
            return *self.samples.last().expect("at least the initial sample");
        }
        let f = x - k as f64;
        let (a, b) = (self.samples[k], self.samples[k + 1]);
        [
            a[0] + f * (b[0] - a[0]),
            a[1] + f * (b[1] - a[1]),
            a[2] + f * (b[2] - a[2]),
        ]
    }

    /// The end of the integrated span (s).
    pub fn end_s(&self) -> f64 {
        (self.samples.len() - 1) as f64 * self.dt_s
    }

    /// The first sample time at which |D| reaches `level`, if any.
    pub fn first_divergence_above(&self, level: f64) -> Option<f64> {
        self.samples
            .iter()
            .position(|s| s[2].abs() >= level)
            .map(|k| k as f64 * self.dt_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const R0: f64 = 24.5e-6;
    const W: f64 = 2.565e5;

    fn base(v: f64) -> impl Fn(f64) -> (f64, f64) {
        move |t: f64| {
            (
                R0 * (W * t).cos() + v / W * (W * t).sin(),
                -R0 * W * (W * t).sin() + v * (W * t).cos(),
            )
        }
    }

    /// ℓ = 1 is the free translation of the whole shell at speed u: δ = ut
    /// and D = −2ut/R exactly, on an expanding and decelerating base.
    #[test]
    fn degree_one_is_a_free_translation() {
        let (u, v) = (3.0, 40.0);
        let b = base(v);
        let m = ShellMode::integrate(1, W, &b, [0.0, u, 0.0, -2.0 * u / R0], 6e-6, 1e-9);
        for t in [0.5e-6, 2e-6, 6e-6] {
            let [d, dd, div] = m.at(t);
            let r = b(t).0;
            assert!((d / (u * t) - 1.0).abs() < 1e-9, "{t}: δ {d}");
            assert!((dd / u - 1.0).abs() < 1e-9, "{t}: δ̇ {dd}");
            assert!(
                (div / (-2.0 * u * t / r) - 1.0).abs() < 1e-8,
                "{t}: D {div}"
            );
        }
    }

    /// ℓ = 2 starts as the independent-azimuth oscillator δ = δ̇0 sin(ωt)/ω
    /// (to within (ωt)²), then falls behind it (curvature restores the
    /// lobe) while mass flows into the lobe (D < 0 where δ > 0).
    #[test]
    fn degree_two_lobes_restore_and_gather_mass() {
        let (v, eps) = (50.0, 0.3);
        let m = ShellMode::integrate(2, W, base(v), [0.0, eps * v, 0.0, 0.0], 4e-6, 1e-9);
        let sector = |t: f64| eps * v * (W * t).sin() / W;
        // The extra restoring 3ω²δ of ℓ = 2 (and the mass flow) change δ
        // by about (ωt)²/2 relative at first: bounded by (ωt)².
        for t in [0.1e-6, 0.25e-6] {
            let [d, _, _] = m.at(t);
            assert!((d / sector(t) - 1.0).abs() < (W * t).powi(2), "{t}: {d}");
        }
        for t in [1e-6, 2e-6, 4e-6] {
            let [d, _, div] = m.at(t);
            assert!(d > 0.0 && d < sector(t), "{t}: δ {d} vs {}", sector(t));
            assert!(div < 0.0, "{t}: D {div}");
        }
        assert!(m.at(4e-6)[0] < 0.7 * sector(4e-6));
        // The first time |D| reaches 0.2: on the grid, just after the
        // crossing.
        let t = m
            .first_divergence_above(0.2)
            .expect("|D| reaches 0.2 by 4 us");
        assert!(
            m.at(t)[2].abs() >= 0.2 && m.at(t - 1e-9)[2].abs() < 0.2,
            "{t}"
        );
        assert!(m.first_divergence_above(10.0).is_none());
    }
}
