//! Exact Riemann solver for the 1D Euler equations with an ideal gas,
//! P = (γ − 1) ρ e, following Toro, *Riemann Solvers and Numerical Methods for
//! Fluid Dynamics* (3rd ed.), ch. 4 (§4.2–4.5). Oracle for the Sod shock tube,
//! docs/physics.md §4.1.
//!
//! The star pressure p* is the root of Toro's pressure function (Eq. 4.5)
//!
//! ```text
//! f(p) = f_L(p; W_L) + f_R(p; W_R) + (u_R − u_L) = 0
//! f_K = (p − p_K) sqrt(A_K / (p + B_K))                     p > p_K (shock)
//! f_K = 2 a_K/(γ − 1) [(p/p_K)^((γ−1)/(2γ)) − 1]            p ≤ p_K (rarefaction)
//! A_K = 2/((γ + 1) ρ_K),  B_K = (γ − 1)/(γ + 1) p_K
//! ```
//!
//! solved by Newton–Raphson (Toro §4.3.2), and u* = (u_L + u_R)/2 +
//! (f_R(p*) − f_L(p*))/2 (Eq. 4.9). Any data without vacuum generation is
//! accepted: the pressure positivity condition (Toro Eq. 4.40)
//! `(Δu)_crit = 2(a_L + a_R)/(γ − 1) > u_R − u_L` must hold.

/// Primitive state (ρ, u, p) of an ideal gas. In the Noh problem
/// (`super::noh`) `u` is the radial velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Primitive {
    /// Density ρ.
    pub rho: f64,
    /// Velocity u.
    pub u: f64,
    /// Pressure p.
    pub p: f64,
}

/// Speeds dx/dt of the wave edges, ordered from left to right (Toro §4.4–4.5).
///
/// For a shock, head = tail = shock speed S_K (Toro Eqs. 4.52, 4.59). For a
/// rarefaction the head is the outer edge, u_L − a_L or u_R + a_R, and the
/// tail the inner edge, u* − a*_L or u* + a*_R (Toro Eqs. 4.55, 4.62).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveSpeeds {
    /// Outer (leftmost) edge of the left wave.
    pub left_head: f64,
    /// Inner edge of the left wave (next to the contact).
    pub left_tail: f64,
    /// Contact discontinuity, u*.
    pub contact: f64,
    /// Inner edge of the right wave (next to the contact).
    pub right_tail: f64,
    /// Outer (rightmost) edge of the right wave.
    pub right_head: f64,
}

/// The solved Riemann problem: data, star-region values and γ. Sample it with
/// [`IdealGasRiemann::sample`]. Toro, ch. 4.
#[derive(Clone, Copy, Debug)]
pub struct IdealGasRiemann {
    /// Adiabatic index γ (> 1).
    pub gamma: f64,
    /// Left initial state W_L.
    pub left: Primitive,
    /// Right initial state W_R.
    pub right: Primitive,
    /// Star-region pressure p* (root of Toro Eq. 4.5).
    pub p_star: f64,
    /// Star-region velocity u* (Toro Eq. 4.9).
    pub u_star: f64,
    /// Density left of the contact, ρ*_L (Toro Eq. 4.50 shock, 4.53 rarefaction).
    pub rho_star_left: f64,
    /// Density right of the contact, ρ*_R (Toro Eq. 4.57 shock, 4.60 rarefaction).
    pub rho_star_right: f64,
}

/// Relative change of p between Newton iterates at which we stop (Toro's
/// CHA criterion, Eq. 4.44, tightened from 1e-6).
const NEWTON_TOL: f64 = 1e-14;
/// Iteration cap; Newton on the concave, monotone f(p) needs a handful.
const NEWTON_MAX_ITER: usize = 100;

/// Sound speed a = sqrt(γ p/ρ) of an ideal gas.
fn sound_speed(gamma: f64, w: Primitive) -> f64 {
    (gamma * w.p / w.rho).sqrt()
}

/// Toro's f_K(p) and f_K'(p), Eqs. 4.6–4.7 and 4.37.
fn pressure_function(gamma: f64, p: f64, w: Primitive) -> (f64, f64) {
    let a = sound_speed(gamma, w);
    if p > w.p {
        let ak = 2.0 / ((gamma + 1.0) * w.rho);
        let bk = (gamma - 1.0) / (gamma + 1.0) * w.p;
        let q = (ak / (bk + p)).sqrt();
        ((p - w.p) * q, q * (1.0 - 0.5 * (p - w.p) / (bk + p)))
    } else {
        let z = (gamma - 1.0) / (2.0 * gamma);
        let ratio = p / w.p;
        let f = 2.0 * a / (gamma - 1.0) * (ratio.powf(z) - 1.0);
        (f, ratio.powf(-(gamma + 1.0) / (2.0 * gamma)) / (w.rho * a))
    }
}

/// Initial guess for p*, Toro §9.5.1 (adaptive PVRS / TRRS / TSRS), which
/// Toro's ch. 4 code `GUESSP` uses.
fn initial_guess(gamma: f64, l: Primitive, r: Primitive) -> f64 {
    let (al, ar) = (sound_speed(gamma, l), sound_speed(gamma, r));
    let du = r.u - l.u;
    let (p_min, p_max) = (l.p.min(r.p), l.p.max(r.p));
    let p_pv = (0.5 * (l.p + r.p) - 0.125 * du * (l.rho + r.rho) * (al + ar)).max(0.0);
    let guess = if p_max / p_min < 2.0 && (p_min..=p_max).contains(&p_pv) {
        p_pv
    } else if p_pv < p_min {
        let z = (gamma - 1.0) / (2.0 * gamma);
        let num = al + ar - 0.5 * (gamma - 1.0) * du;
        (num / (al / l.p.powf(z) + ar / r.p.powf(z))).powf(1.0 / z)
    } else {
        let g = |w: Primitive| {
            let ak = 2.0 / ((gamma + 1.0) * w.rho);
            let bk = (gamma - 1.0) / (gamma + 1.0) * w.p;
            (ak / (p_pv + bk)).sqrt()
        };
        let (gl, gr) = (g(l), g(r));
        (gl * l.p + gr * r.p - du) / (gl + gr)
    };
    guess.max(NEWTON_TOL * p_min)
}

/// Checks γ > 1, finite positive ρ and p, and Toro's pressure positivity
/// condition (Eq. 4.40), which excludes vacuum generation.
fn validate(gamma: f64, l: Primitive, r: Primitive) -> Result<(), String> {
    if !(gamma > 1.0 && gamma.is_finite()) {
        return Err(format!("ideal-gas Riemann: gamma must be > 1, got {gamma}"));
    }
    for (side, w) in [("left", l), ("right", r)] {
        let ok =
            w.rho > 0.0 && w.p > 0.0 && w.rho.is_finite() && w.p.is_finite() && w.u.is_finite();
        if !ok {
            return Err(format!(
                "ideal-gas Riemann: {side} state needs finite rho > 0, p > 0: {w:?}"
            ));
        }
    }
    let du_crit = 2.0 * (sound_speed(gamma, l) + sound_speed(gamma, r)) / (gamma - 1.0);
    let du = r.u - l.u;
    if du_crit <= du {
        return Err(format!(
            "ideal-gas Riemann: pressure positivity condition fails (vacuum is generated): \
             u_R - u_L = {du} >= 2(a_L + a_R)/(gamma - 1) = {du_crit} (Toro Eq. 4.40)"
        ));
    }
    Ok(())
}

/// Newton–Raphson on f(p) = f_L + f_R + Δu (Toro §4.3.2). Returns p*.
fn newton_star_pressure(gamma: f64, l: Primitive, r: Primitive) -> Result<f64, String> {
    let mut p = initial_guess(gamma, l, r);
    let floor = NEWTON_TOL * l.p.min(r.p);
    for _ in 0..NEWTON_MAX_ITER {
        let (fl, dfl) = pressure_function(gamma, p, l);
        let (fr, dfr) = pressure_function(gamma, p, r);
        let p_new = (p - (fl + fr + r.u - l.u) / (dfl + dfr)).max(floor);
        let change = 2.0 * (p_new - p).abs() / (p_new + p);
        p = p_new;
        if change < NEWTON_TOL {
            return Ok(p);
        }
    }
    Err(format!(
        "ideal-gas Riemann: Newton did not converge in {NEWTON_MAX_ITER} iterations (p = {p})"
    ))
}

/// Density behind the wave on side K: shock (Toro Eqs. 4.50, 4.57) or
/// rarefaction (isentrope, Eqs. 4.53, 4.60).
fn star_density(gamma: f64, p_star: f64, w: Primitive) -> f64 {
    let ratio = p_star / w.p;
    if p_star > w.p {
        let g = (gamma - 1.0) / (gamma + 1.0);
        w.rho * (ratio + g) / (g * ratio + 1.0)
    } else {
        w.rho * ratio.powf(1.0 / gamma)
    }
}

/// Shock speed on side K (sign = −1 left, +1 right), Toro Eqs. 4.52, 4.59:
/// S_K = u_K ∓ a_K sqrt((γ + 1)/(2γ) p*/p_K + (γ − 1)/(2γ)).
fn shock_speed(gamma: f64, p_star: f64, w: Primitive, sign: f64) -> f64 {
    let a = sound_speed(gamma, w);
    let q = ((gamma + 1.0) / (2.0 * gamma) * p_star / w.p + (gamma - 1.0) / (2.0 * gamma)).sqrt();
    w.u + sign * a * q
}

impl IdealGasRiemann {
    /// Toro's exact solver (ch. 4): Newton–Raphson on the pressure function
    /// f(p*) = f_L + f_R + u_R − u_L = 0 (Eq. 4.5), u* from Eq. 4.9, star
    /// densities from the shock (Eqs. 4.50, 4.57) or isentrope (Eqs. 4.53,
    /// 4.60) relations. Handles shocks and rarefactions on either side.
    ///
    /// # Errors
    /// When γ ≤ 1, a state has ρ ≤ 0 or p ≤ 0 or is not finite, the pressure
    /// positivity condition 2(a_L + a_R)/(γ − 1) > u_R − u_L (Toro Eq. 4.40)
    /// fails (vacuum would be generated), or Newton does not converge.
    pub fn solve(gamma: f64, left: Primitive, right: Primitive) -> Result<Self, String> {
        validate(gamma, left, right)?;
        let p_star = newton_star_pressure(gamma, left, right)?;
        let (fl, _) = pressure_function(gamma, p_star, left);
        let (fr, _) = pressure_function(gamma, p_star, right);
        Ok(IdealGasRiemann {
            gamma,
            left,
            right,
            p_star,
            u_star: 0.5 * (left.u + right.u) + 0.5 * (fr - fl),
            rho_star_left: star_density(gamma, p_star, left),
            rho_star_right: star_density(gamma, p_star, right),
        })
    }

    /// Speeds of the wave edges (Toro §4.4): shocks S_L, S_R (Eqs. 4.52,
    /// 4.59); rarefaction heads u_L − a_L, u_R + a_R and tails u* − a*_L,
    /// u* + a*_R with a*_K = a_K (p*/p_K)^((γ−1)/(2γ)) (Eqs. 4.55, 4.62).
    pub fn wave_speeds(&self) -> WaveSpeeds {
        let g = self.gamma;
        let z = (g - 1.0) / (2.0 * g);
        let (l, r) = (self.left, self.right);
        let (left_head, left_tail) = if self.p_star > l.p {
            let s = shock_speed(g, self.p_star, l, -1.0);
            (s, s)
        } else {
            let a = sound_speed(g, l);
            (l.u - a, self.u_star - a * (self.p_star / l.p).powf(z))
        };
        let (right_tail, right_head) = if self.p_star > r.p {
            let s = shock_speed(g, self.p_star, r, 1.0);
            (s, s)
        } else {
            let a = sound_speed(g, r);
            (self.u_star + a * (self.p_star / r.p).powf(z), r.u + a)
        };
        WaveSpeeds {
            left_head,
            left_tail,
            contact: self.u_star,
            right_tail,
            right_head,
        }
    }

    /// State at the similarity coordinate ξ = (x − x0)/t (Toro §4.5, the
    /// sampling procedure of Fig. 4.14). Inside a fan (Toro Eqs. 4.56, 4.63)
    ///
    /// ```text
    /// left:  B = 2/(γ+1) + (γ−1)/((γ+1) a_L) (u_L − ξ),  u = 2/(γ+1) (a_L + (γ−1)/2 u_L + ξ)
    /// right: B = 2/(γ+1) − (γ−1)/((γ+1) a_R) (u_R − ξ),  u = 2/(γ+1) (−a_R + (γ−1)/2 u_R + ξ)
    /// ρ = ρ_K B^(2/(γ−1)),  p = p_K B^(2γ/(γ−1))
    /// ```
    ///
    /// A point exactly on a shock gets the star state; one exactly on the
    /// contact gets the left star state.
    pub fn sample(&self, xi: f64) -> Primitive {
        let ws = self.wave_speeds();
        if xi <= ws.contact {
            let star = Primitive {
                rho: self.rho_star_left,
                u: self.u_star,
                p: self.p_star,
            };
            self.sample_side(xi, self.left, star, ws.left_head, ws.left_tail, -1.0)
        } else {
            let star = Primitive {
                rho: self.rho_star_right,
                u: self.u_star,
                p: self.p_star,
            };
            self.sample_side(-xi, self.right, star, -ws.right_head, -ws.right_tail, 1.0)
        }
    }

    /// Samples one side in a frame mirrored so that the outer state lies at
    /// ξ' < head' (for the right side ξ' = −ξ). `sign` is −1 left, +1 right.
    fn sample_side(
        &self,
        xi_m: f64,
        outer: Primitive,
        star: Primitive,
        head: f64,
        tail: f64,
        sign: f64,
    ) -> Primitive {
        if xi_m < head {
            outer
        } else if xi_m >= tail {
            star
        } else {
            self.fan_state(-sign * xi_m, outer, sign)
        }
    }

    /// State inside a centred rarefaction fan (Toro Eqs. 4.56, 4.63);
    /// `sign` is −1 for the left fan, +1 for the right fan.
    fn fan_state(&self, xi: f64, w: Primitive, sign: f64) -> Primitive {
        let g = self.gamma;
        let a = sound_speed(g, w);
        let b = 2.0 / (g + 1.0) - sign * (g - 1.0) / ((g + 1.0) * a) * (w.u - xi);
        Primitive {
            rho: w.rho * b.powf(2.0 / (g - 1.0)),
            u: 2.0 / (g + 1.0) * (-sign * a + 0.5 * (g - 1.0) * w.u + xi),
            p: w.p * b.powf(2.0 * g / (g - 1.0)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(rho: f64, u: f64, p: f64) -> Primitive {
        Primitive { rho, u, p }
    }

    fn close(got: f64, want: f64, rel: f64) -> bool {
        (got - want).abs() <= rel * want.abs().max(1e-300)
    }

    fn sod() -> IdealGasRiemann {
        IdealGasRiemann::solve(1.4, w(1.0, 0.0, 1.0), w(0.125, 0.0, 0.1)).unwrap()
    }

    /// docs/physics.md §4.1 table (Toro's exact solver, Toro Table 4.3 Test 1).
    #[test]
    fn sod_star_state_matches_physics_md() {
        let s = sod();
        for (got, want) in [
            (s.p_star, 0.30313),
            (s.u_star, 0.92745),
            (s.rho_star_left, 0.42632),
            (s.rho_star_right, 0.26557),
        ] {
            assert!(close(got, want, 2e-5), "{got} vs {want}");
        }
    }

    #[test]
    fn sod_wave_speeds_match_physics_md() {
        let ws = sod().wave_speeds();
        assert!(close(ws.left_head, -1.18322, 1e-5), "{ws:?}");
        assert!(close(ws.left_tail, -0.07027, 1e-4), "{ws:?}");
        assert!(close(ws.contact, 0.92745, 1e-5), "{ws:?}");
        assert_eq!(ws.right_tail, ws.right_head);
        assert!(close(ws.right_head, 1.75216, 1e-5), "{ws:?}");
        // docs/physics.md §4.1 positions at t = 0.2: head, tail, contact, shock.
        let t = 0.2;
        for (got, want) in [
            (ws.left_head, -0.2366),
            (ws.left_tail, -0.0141),
            (ws.contact, 0.1855),
            (ws.right_head, 0.3504),
        ] {
            assert!((got * t - want).abs() < 1e-4, "{} vs {want}", got * t);
        }
    }

    #[test]
    fn sod_sampling_regions_and_fan_continuity() {
        let s = sod();
        let ws = s.wave_speeds();
        assert_eq!(s.sample(ws.left_head - 1e-9), s.left);
        assert_eq!(s.sample(-10.0), s.left);
        assert_eq!(s.sample(ws.right_head + 1e-9), s.right);
        assert_eq!(s.sample(10.0), s.right);
        let star_l = s.sample(0.5 * (ws.left_tail + ws.contact));
        assert_eq!(star_l, w(s.rho_star_left, s.u_star, s.p_star));
        let star_r = s.sample(0.5 * (ws.contact + ws.right_head));
        assert_eq!(star_r, w(s.rho_star_right, s.u_star, s.p_star));
        // Fan edges join continuously to the left and star states.
        let eps = 1e-9;
        let head_in = s.sample(ws.left_head + eps);
        let tail_in = s.sample(ws.left_tail - eps);
        for (a, b) in [(head_in, s.left), (tail_in, star_l)] {
            assert!(
                (a.rho - b.rho).abs() < 1e-7
                    && (a.u - b.u).abs() < 1e-7
                    && (a.p - b.p).abs() < 1e-7,
                "{a:?} {b:?}"
            );
        }
        // Inside the fan: monotone, with u = ξ + c (C− characteristics are the rays).
        let mut prev = s.left;
        for i in 1..100 {
            let xi = ws.left_head + (ws.left_tail - ws.left_head) * f64::from(i) / 100.0;
            let q = s.sample(xi);
            assert!(q.rho < prev.rho && q.p < prev.p && q.u > prev.u);
            let c = (1.4 * q.p / q.rho).sqrt();
            assert!((q.u - c - xi).abs() < 1e-12);
            prev = q;
        }
    }

    /// Rankine–Hugoniot mass and momentum flux across a shock of speed `s`.
    fn assert_rankine_hugoniot(a: Primitive, b: Primitive, s: f64) {
        let (ma, mb) = (a.rho * (a.u - s), b.rho * (b.u - s));
        assert!((ma - mb).abs() < 1e-10 * ma.abs(), "mass {ma} vs {mb}");
        let (pa, pb) = (a.p + ma * (a.u - s), b.p + mb * (b.u - s));
        assert!((pa - pb).abs() < 1e-10 * pa.abs(), "momentum {pa} vs {pb}");
    }

    /// Colliding equal streams: two shocks, symmetric, u* = 0.
    #[test]
    fn colliding_streams_give_two_symmetric_shocks() {
        let s = IdealGasRiemann::solve(1.4, w(1.0, 1.0, 1.0), w(1.0, -1.0, 1.0)).unwrap();
        assert!(s.u_star.abs() < 1e-13, "{}", s.u_star);
        assert!(s.p_star > 1.0);
        assert!((s.rho_star_left - s.rho_star_right).abs() < 1e-13);
        let ws = s.wave_speeds();
        assert_eq!(ws.left_head, ws.left_tail);
        assert!((ws.left_head + ws.right_head).abs() < 1e-13);
        let star_l = w(s.rho_star_left, s.u_star, s.p_star);
        let star_r = w(s.rho_star_right, s.u_star, s.p_star);
        assert_rankine_hugoniot(s.left, star_l, ws.left_head);
        assert_rankine_hugoniot(star_r, s.right, ws.right_head);
    }

    /// Toro Table 4.3, Test 2 ("123 problem"): two strong rarefactions.
    #[test]
    fn toro_test_2_two_rarefactions() {
        let s = IdealGasRiemann::solve(1.4, w(1.0, -2.0, 0.4), w(1.0, 2.0, 0.4)).unwrap();
        assert!((s.p_star - 0.00189).abs() < 5e-6, "{}", s.p_star);
        assert!(s.u_star.abs() < 1e-12);
        assert!(
            (s.rho_star_left - 0.02185).abs() < 5e-6,
            "{}",
            s.rho_star_left
        );
        let ws = s.wave_speeds();
        assert!(ws.left_head < ws.left_tail && ws.left_tail < 0.0);
        assert!(ws.right_head > ws.right_tail && ws.right_tail > 0.0);
        let mid = s.sample(0.0);
        assert!((mid.p - s.p_star).abs() < 1e-15 && mid.u.abs() < 1e-12);
    }

    /// Toro Table 4.3, Tests 3 and 4 (strong shock; two shocks).
    #[test]
    fn toro_tests_3_and_4() {
        let s3 = IdealGasRiemann::solve(1.4, w(1.0, 0.0, 1000.0), w(1.0, 0.0, 0.01)).unwrap();
        for (got, want) in [
            (s3.p_star, 460.894),
            (s3.u_star, 19.5975),
            (s3.rho_star_left, 0.57506),
            (s3.rho_star_right, 5.99924),
        ] {
            assert!(close(got, want, 2e-5), "{got} vs {want}");
        }
        let s4 = IdealGasRiemann::solve(
            1.4,
            w(5.99924, 19.5975, 460.894),
            w(5.99242, -6.19633, 46.0950),
        )
        .unwrap();
        for (got, want) in [
            (s4.p_star, 1691.64),
            (s4.u_star, 8.68975),
            (s4.rho_star_left, 14.2823),
            (s4.rho_star_right, 31.0426),
        ] {
            assert!(close(got, want, 2e-5), "{got} vs {want}");
        }
    }

    #[test]
    fn vacuum_generation_and_bad_input_are_errors() {
        let e = IdealGasRiemann::solve(1.4, w(1.0, -10.0, 0.4), w(1.0, 10.0, 0.4)).unwrap_err();
        assert!(e.contains("positivity"), "{e}");
        assert!(IdealGasRiemann::solve(1.0, w(1.0, 0.0, 1.0), w(1.0, 0.0, 1.0)).is_err());
        assert!(IdealGasRiemann::solve(1.4, w(0.0, 0.0, 1.0), w(1.0, 0.0, 1.0)).is_err());
        assert!(IdealGasRiemann::solve(1.4, w(1.0, 0.0, 1.0), w(1.0, 0.0, -1.0)).is_err());
    }

    #[test]
    fn uniform_state_is_preserved() {
        let s = IdealGasRiemann::solve(5.0 / 3.0, w(2.0, 0.3, 1.5), w(2.0, 0.3, 1.5)).unwrap();
        assert!(close(s.p_star, 1.5, 1e-13) && close(s.u_star, 0.3, 1e-13));
        assert_eq!(s.sample(0.3).rho, 2.0);
    }
}
