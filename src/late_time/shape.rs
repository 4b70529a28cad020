//! The shell's shape: the membrane-tension oscillator of each semi-axis
//! ([`Oscillator`]) and the rear half's quadric profile from ellipsoid to
//! cone (κ), with its area.

/// One semi-axis on the oscillator: R(t) = R0 cos ωt + (v0/ω) sin ωt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Oscillator {
    /// R0 (m).
    pub r0_m: f64,
    /// v0 (m/s).
    pub v0_m_s: f64,
    /// ω (1/s).
    pub omega: f64,
}

impl Oscillator {
    /// R(t) (m).
    pub fn radius(&self, t: f64) -> f64 {
        self.r0_m * (self.omega * t).cos() + self.v0_m_s / self.omega * (self.omega * t).sin()
    }
    /// Ṙ(t) (m/s).
    pub fn velocity(&self, t: f64) -> f64 {
        -self.r0_m * self.omega * (self.omega * t).sin() + self.v0_m_s * (self.omega * t).cos()
    }
    /// R_max = √(R0² + (v0/ω)²).
    pub fn max_radius(&self) -> f64 {
        (self.r0_m.powi(2) + (self.v0_m_s / self.omega).powi(2)).sqrt()
    }
    /// t_max = atan(v0/(ωR0))/ω.
    pub fn time_of_max(&self) -> f64 {
        (self.v0_m_s / (self.omega * self.r0_m)).atan() / self.omega
    }
    /// The time R returns to R0 after its maximum, 2 t_max: the shell is
    /// as thick as a third of R0 again, no longer thin, and the model
    /// ends it there as a drop.
    pub fn return_time(&self) -> f64 {
        2.0 * self.time_of_max()
    }
    /// t_collapse = (π − atan(ωR0/v0))/ω, the time R returns to 0.
    pub fn collapse_time(&self) -> f64 {
        (std::f64::consts::PI - (self.omega * self.r0_m / self.v0_m_s.max(1e-12)).atan())
            / self.omega
    }
}

/// The rear half's radius over b at u = x/a_r: √((1 − u)(1 + κu)).
pub fn rear_profile(u: f64, kappa: f64) -> f64 {
    ((1.0 - u) * (1.0 + kappa * u)).max(0.0).sqrt()
}

/// Area (m²) of half a spheroid with axial semi-axis a and equatorial b:
/// prolate (e² = 1 − b²/a²) πb² + πab·asin(e)/e, oblate (e² = 1 − a²/b²)
/// πb² + (πa²/2e)·ln((1 + e)/(1 − e)), 2πb² for the sphere.
pub fn half_spheroid_area(a: f64, b: f64) -> f64 {
    let pi = std::f64::consts::PI;
    if a <= 0.0 || b <= 0.0 {
        return pi * b.max(0.0).powi(2);
    }
    if a > b {
        let e = (1.0 - (b / a).powi(2)).sqrt();
        if e < 1e-6 {
            return 2.0 * pi * b * b;
        }
        pi * b * b + pi * a * b * e.asin() / e
    } else {
        let e = (1.0 - (a / b).powi(2)).sqrt();
        if e < 1e-6 {
            return 2.0 * pi * b * b;
        }
        pi * b * b + pi * a * a / (2.0 * e) * ((1.0 + e) / (1.0 - e)).ln()
    }
}

/// Area (m²) of the rear half of tip a and rim b with shape κ: the
/// half-spheroid for κ = 1, otherwise the surface of revolution of ρ =
/// b·[`rear_profile`] summed over 256 frusta with nodes clustered at the
/// tip (u = 1 − (1 − k/N)²), where ρ' diverges.
pub fn rear_half_area(a: f64, b: f64, kappa: f64) -> f64 {
    if kappa == 1.0 {
        return half_spheroid_area(a, b);
    }
    const N: usize = 256;
    let point = |k: usize| {
        let u = 1.0 - (1.0 - k as f64 / N as f64).powi(2);
        (u * a, b * rear_profile(u, kappa))
    };
    (0..N)
        .map(|k| {
            let ((x0, r0), (x1, r1)) = (point(k), point(k + 1));
            std::f64::consts::PI * (r0 + r1) * (x1 - x0).hypot(r1 - r0)
        })
        .sum()
}

/// κ of the rear half at t (docs/late_time.md, "Rear shape"): the rear surface of
/// a droplet of radius `r0_m` moves radially at v(θ) = v_b + (v_r −
/// v_b)·2^(−(θ/θ_s)²) (θ from the rear pole, θ_s = `cap_half_angle_rad`);
/// its points at t, scaled by the tip (θ = 0) and rim (θ = 90°) radii,
/// give ρ̂ at x̂ = ½, and κ = 4ρ̂² − 2, clamped to [−1, 1].
pub fn rear_shape_kappa(r0_m: f64, v_b: f64, v_r: f64, cap_half_angle_rad: f64, t: f64) -> f64 {
    const N: usize = 128;
    let cap = cap_half_angle_rad.max(1e-3);
    let point = |k: usize| {
        let th = k as f64 / N as f64 * std::f64::consts::FRAC_PI_2;
        let r = r0_m + (v_b + (v_r - v_b) * 2f64.powf(-(th / cap).powi(2))) * t.max(0.0);
        (r * th.cos(), r * th.sin())
    };
    let (a, b) = (point(0).0, point(N).1);
    let mut rho = (0.75f64).sqrt();
    for k in 0..N {
        let ((x0, y0), (x1, y1)) = (point(k), point(k + 1));
        let (u0, u1) = (x0 / a, x1 / a);
        if u0 >= 0.5 && u1 <= 0.5 && u0 > u1 {
            let f = (u0 - 0.5) / (u0 - u1);
            rho = (y0 + f * (y1 - y0)) / b;
            break;
        }
    }
    (4.0 * rho * rho - 2.0).clamp(-1.0, 1.0)
}
