//! Jets grown from the polarisation lobes of a slow shell (seed §3: at low
//! intensity "convexities appear on a droplet surface which then evolve
//! into jets", from about 4 µs; Grigoryev et al. 2022, arXiv:2204.05144:
//! the jets of a linearly polarised pulse lie in planes fixed by its E
//! field). The lobes are the ℓ = 2 mode of [`super::shell_lobes`]; this
//! module takes over where that linear model ends.
//!
//! - **Onset.** The lobes' crest holds half again the mean mass per solid
//!   angle (|D| = 1/2, [`crate::late_time::LateTimeModel::lobe_nonlinear_s`]).
//! - **Mass.** The mass per solid angle is μ(1 − D·Y), Y = sin²θ cos 2φ;
//!   the excess over the two crests (Y > 0 for δ > 0) is μ|D|∫Y dΩ =
//!   μ|D|·8/3 of the droplet's 4πμ, so each jet takes the volume
//!   V_j = V |D|/(3π) (5.3 % of the droplet at |D| = 1/2).
//! - **Launch.** The crest's liquid keeps the velocity it has at the onset,
//!   u = ḃ̄ + |δ̇| along the crest direction (docs/physics.md §7: "move … jets
//!   ballistically"), from r = b̄ + |δ|, while the body it leaves (the
//!   base) goes on decelerating.
//! - **Ligament.** A cylinder of volume V_j from the base (the body's
//!   radius along the crest: the shell's b̄, R0 once it has collapsed, and
//!   ballistic after a break-up) to the tip, of radius a = √(V_j/(πL)).
//! - **Tip.** A free liquid cylinder's end retracts at the Taylor–Culick
//!   speed of a cylinder, √(σ/(ρa)) (Keller 1983, Phys. Fluids 26, 3451):
//!   ṙ_tip = u − √(σ/(ρa)). A ligament no longer than it is wide (L ≤ a)
//!   whose tip falls back faster than the base moves is a bump of the body
//!   again: absorbed (no jet after).
//! - **Break-up.** Rayleigh–Plateau (docs/physics.md §7): while the ligament is
//!   longer than its fastest wavelength 9.02a, growth at 0.343√(σ/(ρa³))
//!   accumulates; at [`RP_EFOLDS`] it breaks into n = round(L/9.02a) ≥ 1
//!   drops (each of volume V_j/n, ≈ 1.89·2a across) spread evenly from base
//!   to tip, each moving on ballistically at the velocity interpolated
//!   linearly between the base's and the tip's.
//!
//! Integrated by the midpoint rule on a 1 ns grid (the time scales are
//! 0.1–10 µs).

use glam::DVec3;

use super::body::Fragment;
use super::capillary::{RP_EFOLDS, RP_WAVELENGTH_OVER_RADIUS, TIME_STEP_S, rp_growth_rate};

/// Volume of one jet from a lobe of mass excess |D| on a droplet of
/// volume `droplet_volume_m3`: V |D|/(3π) (module doc, "Mass").
pub fn jet_volume(droplet_volume_m3: f64, mass_excess: f64) -> f64 {
    droplet_volume_m3 * mass_excess.abs() / (3.0 * std::f64::consts::PI)
}

/// Volume of one of the four jets of the ℓ = 3, m = 2 lobes
/// ([`super::lobe_modes`], Y₃ = (3√3/2) sin²θ cos θ cos 2φ, 1 at its
/// crests): the excess μ|D|∫_{Y₃>0} Y₃ dΩ = μ|D|·3√3/2 over four crests,
/// V |D|·3√3/(32π) each (2.6 % of the droplet at |D| = 1/2).
pub fn jet_volume_l3(droplet_volume_m3: f64, mass_excess: f64) -> f64 {
    droplet_volume_m3 * mass_excess.abs() * 3.0 * 3f64.sqrt() / (32.0 * std::f64::consts::PI)
}

/// The liquid in a jet and where it is, from its formation on.
#[derive(Clone, Debug, PartialEq)]
pub struct LobeJet {
    /// Formation (lobe nonlinear onset) time (s).
    pub formed_s: f64,
    /// Crest direction (unit; across the laser axis x for the ℓ = 2
    /// crests, 54.7° from it for the ℓ = 3 ones).
    pub direction: DVec3,
    /// Volume V_j (m³).
    pub volume_m3: f64,
    /// Launch speed u of the crest's liquid (m/s).
    pub launch_speed_m_s: f64,
    /// Rayleigh–Plateau break-up time, if it breaks up in the span.
    pub breakup_s: Option<f64>,
    /// The time the tip fell back to the base, if it did (no jet after).
    pub absorbed_s: Option<f64>,
    /// (base radius, base speed, tip radius) every [`TIME_STEP_S`] from
    /// formation up to the break-up, absorption or end of the span (m, m/s).
    track: Vec<[f64; 3]>,
    /// Drops at the break-up: (radius from the axis (m), radial speed
    /// (m/s)); each of radius `drop_radius_m`.
    drops: Vec<(f64, f64)>,
    /// Radius of each drop (m).
    pub drop_radius_m: f64,
}

impl LobeJet {
    /// Grow a jet of `volume_m3` formed at `formed_s` along `direction`,
    /// its tip at `tip_m` moving at `launch_speed_m_s`, over the base
    /// `base(t) = (radius, speed)` (m, m/s), in a liquid of density `rho`
    /// and surface tension `sigma`, up to `end_s`.
    #[allow(clippy::too_many_arguments)]
    pub fn grow(
        formed_s: f64,
        direction: DVec3,
        volume_m3: f64,
        tip_m: f64,
        launch_speed_m_s: f64,
        base: impl Fn(f64) -> (f64, f64),
        rho: f64,
        sigma: f64,
        end_s: f64,
    ) -> Self {
        let u = launch_speed_m_s;
        let radius_of = |len: f64| (volume_m3 / (std::f64::consts::PI * len.max(1e-12))).sqrt();
        let tip_speed = |tip: f64, t: f64| u - (sigma / (rho * radius_of(tip - base(t).0))).sqrt();
        let mut jet = LobeJet {
            formed_s,
            direction: direction.normalize(),
            volume_m3,
            launch_speed_m_s: u,
            breakup_s: None,
            absorbed_s: None,
            track: Vec::new(),
            drops: Vec::new(),
            drop_radius_m: 0.0,
        };
        let (mut t, mut tip, mut efolds) = (formed_s, tip_m, 0.0);
        loop {
            let (rb, vb) = base(t);
            jet.track.push([rb, vb, tip]);
            let len = tip - rb;
            let a = radius_of(len);
            // Shorter than wide and falling back: a bump of the body.
            if len <= a && tip_speed(tip, t) <= vb {
                jet.absorbed_s = Some(t);
                break;
            }
            if len > RP_WAVELENGTH_OVER_RADIUS * a {
                efolds += rp_growth_rate(a, rho, sigma) * TIME_STEP_S;
            }
            if efolds >= RP_EFOLDS {
                jet.break_into_drops(t, rb, vb, tip, u);
                break;
            }
            if t >= end_s {
                break;
            }
            let mid = tip + 0.5 * TIME_STEP_S * tip_speed(tip, t);
            tip += TIME_STEP_S * tip_speed(mid, t + 0.5 * TIME_STEP_S);
            t += TIME_STEP_S;
        }
        jet
    }

    /// The same jet turned by 180° about the laser axis: the other crest
    /// of an m = 2 lobe pair (for the equatorial ℓ = 2 crests, the mirror
    /// image through the axis).
    pub fn mirrored(&self) -> Self {
        let d = self.direction;
        LobeJet {
            direction: DVec3::new(d.x, -d.y, -d.z),
            ..self.clone()
        }
    }

    /// The Rayleigh–Plateau drops at `t` of the ligament from `rb` (moving
    /// at `vb`) to `tip` (its liquid at `u`).
    fn break_into_drops(&mut self, t: f64, rb: f64, vb: f64, tip: f64, u: f64) {
        let len = tip - rb;
        let a = (self.volume_m3 / (std::f64::consts::PI * len)).sqrt();
        let n = ((len / (RP_WAVELENGTH_OVER_RADIUS * a)).round() as usize).max(1);
        self.breakup_s = Some(t);
        self.drop_radius_m =
            (3.0 * self.volume_m3 / (4.0 * std::f64::consts::PI * n as f64)).cbrt();
        self.drops = (0..n)
            .map(|k| {
                let f = (k as f64 + 0.5) / n as f64;
                (rb + f * len, vb + f * (u - vb))
            })
            .collect();
    }

    /// (base radius, base speed, tip radius) at t within the tracked span
    /// (the last sample beyond it); None before formation.
    pub fn state(&self, t: f64) -> Option<[f64; 3]> {
        if t < self.formed_s {
            return None;
        }
        let x = (t - self.formed_s) / TIME_STEP_S;
        let k = x.floor() as usize;
        if k + 1 >= self.track.len() {
            return self.track.last().copied();
        }
        let (a, b, f) = (self.track[k], self.track[k + 1], x - k as f64);
        Some([0, 1, 2].map(|i| a[i] + f * (b[i] - a[i])))
    }

    /// The ligament's length from base to tip at t (0 before formation,
    /// after absorption and after break-up).
    pub fn length_m(&self, t: f64) -> f64 {
        let over = self.absorbed_s.or(self.breakup_s).is_some_and(|e| t >= e);
        match self.state(t) {
            Some([rb, _, tip]) if !over => (tip - rb).max(0.0),
            _ => 0.0,
        }
    }

    /// The jet at t as spheres about the droplet centre `centre_m` moving
    /// at `centre_velocity_m_s`: the ligament as spheres of its radius a
    /// one a apart from the base to one a short of the tip; after the
    /// break-up its drops, moved on ballistically. Empty before formation
    /// and after absorption.
    pub fn pieces(&self, t: f64, centre_m: DVec3, centre_velocity_m_s: DVec3) -> Vec<Fragment> {
        if t < self.formed_s || self.absorbed_s.is_some_and(|e| t >= e) {
            return Vec::new();
        }
        let piece = |r: f64, v: f64, radius: f64| Fragment {
            position_m: centre_m + self.direction * r,
            velocity_m_s: centre_velocity_m_s + self.direction * v,
            radius_m: radius,
        };
        if let Some(tb) = self.breakup_s.filter(|tb| t >= *tb) {
            return self
                .drops
                .iter()
                .map(|&(r, v)| piece(r + v * (t - tb), v, self.drop_radius_m))
                .collect();
        }
        let [rb, vb, tip] = self.state(t).expect("after formation");
        let len = (tip - rb).max(1e-12);
        let a = (self.volume_m3 / (std::f64::consts::PI * len))
            .sqrt()
            .min(len);
        let span = (len - a).max(0.0);
        let n = ((span / a).ceil() as usize + 1).min(10_000);
        (0..n)
            .map(|k| {
                let f = if n > 1 {
                    k as f64 / (n - 1) as f64
                } else {
                    0.5
                };
                let r = rb + f * span;
                piece(r, vb + (r - rb) / len * (self.launch_speed_m_s - vb), a)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const RHO: f64 = 6824.0;
    const SIGMA: f64 = 0.55;

    /// Without surface tension nothing retracts or breaks: the tip moves
    /// on at u exactly, and the ligament thins as 1/√L.
    #[test]
    fn without_tension_the_tip_is_ballistic() {
        let base = |_t: f64| (30e-6, 0.0);
        let jet = LobeJet::grow(1e-6, DVec3::Y, 1e-15, 40e-6, 5.0, base, RHO, 0.0, 5e-6);
        assert!(jet.breakup_s.is_none() && jet.absorbed_s.is_none());
        for t in [1e-6, 2e-6, 4e-6] {
            let want = 10e-6 + 5.0 * (t - 1e-6);
            assert!((jet.length_m(t) / want - 1.0).abs() < 1e-6, "{t}");
        }
    }

    /// A jet launched slower than its own retraction √(σ/(ρa)) falls back
    /// into the body; a fast one stretches, thins and breaks into drops
    /// that hold its volume.
    #[test]
    fn slow_jets_are_absorbed_and_fast_ones_break_into_drops() {
        let base = |_t: f64| (30e-6, 0.0);
        let v = 1e-15; // a = 5.6 µm at L = 10 µm: retraction 3.8 m/s
        let slow = LobeJet::grow(0.0, DVec3::Z, v, 40e-6, 1.0, base, RHO, SIGMA, 20e-6);
        assert!(slow.absorbed_s.is_some() && slow.breakup_s.is_none());
        assert!(slow.pieces(19e-6, DVec3::ZERO, DVec3::ZERO).is_empty());
        let fast = LobeJet::grow(0.0, DVec3::Z, v, 40e-6, 20.0, base, RHO, SIGMA, 20e-6);
        let tb = fast.breakup_s.expect("a fast jet breaks up");
        assert!(fast.absorbed_s.is_none());
        let drops = fast.pieces(tb + 1e-6, DVec3::ZERO, DVec3::ZERO);
        assert!(drops.len() > 1, "{}", drops.len());
        let sum: f64 = drops
            .iter()
            .map(|d| 4.0 / 3.0 * std::f64::consts::PI * d.radius_m.powi(3))
            .sum();
        assert!((sum / v - 1.0).abs() < 1e-12);
        // The outermost drop moves nearly at the launch speed, along +z.
        let out = drops
            .iter()
            .max_by(|a, b| a.position_m.z.total_cmp(&b.position_m.z));
        let out = out.expect("drops");
        assert!(out.velocity_m_s.z > 15.0 && out.velocity_m_s.z < 20.0);
        assert!(out.position_m.x == 0.0 && out.position_m.y == 0.0);
    }

    /// ∫_{Y>0} Y dΩ by the midpoint rule on a 400 × 400 (θ, φ) grid.
    fn positive_part_integral(y: impl Fn(f64, f64) -> f64) -> f64 {
        let n = 400;
        let mut integral = 0.0;
        for i in 0..n {
            let th = (i as f64 + 0.5) / n as f64 * std::f64::consts::PI;
            for j in 0..n {
                let ph = (j as f64 + 0.5) / n as f64 * 2.0 * std::f64::consts::PI;
                integral += y(th, ph).max(0.0) * th.sin();
            }
        }
        integral * (std::f64::consts::PI / n as f64) * (2.0 * std::f64::consts::PI / n as f64)
    }

    /// Each jet takes V|D|/(3π): the crest-side excess μ|D|∫Y dΩ over the
    /// two crests, checked against a quadrature of sin²θ cos 2φ over Y > 0.
    #[test]
    fn a_jet_takes_half_the_lobes_mass_excess() {
        let integral = positive_part_integral(|th, ph| th.sin().powi(2) * (2.0 * ph).cos());
        // μ = V/(4π) per unit solid angle; half the excess per jet.
        let per_jet = 1.0 / (4.0 * std::f64::consts::PI) * 0.5 * integral * 0.5;
        assert!(
            (per_jet / jet_volume(1.0, 0.5) - 1.0).abs() < 1e-4,
            "{per_jet}"
        );
    }

    /// Each ℓ = 3 jet takes a quarter of μ|D|∫_{Y₃>0} Y₃ dΩ, against a
    /// quadrature of (3√3/2) sin²θ cos θ cos 2φ (whose maximum is 1).
    #[test]
    fn an_l3_jet_takes_a_quarter_of_the_lobes_mass_excess() {
        let y3 =
            |th: f64, ph: f64| 1.5 * 3f64.sqrt() * th.sin().powi(2) * th.cos() * (2.0 * ph).cos();
        let peak = y3((1.0 / 3f64.sqrt()).acos(), 0.0);
        assert!((peak - 1.0).abs() < 1e-12, "{peak}");
        let integral = positive_part_integral(y3);
        let per_jet = 1.0 / (4.0 * std::f64::consts::PI) * 0.5 * integral * 0.25;
        assert!(
            (per_jet / jet_volume_l3(1.0, 0.5) - 1.0).abs() < 1e-4,
            "{per_jet}"
        );
    }
}
