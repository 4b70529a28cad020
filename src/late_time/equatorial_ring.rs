//! The thick equatorial ring of a broken shell (seed §4: "The thickness of
//! the central shell is minimal on the rear and front sides and much wider
//! in the region of the equator … The thick equatorial ring should be more
//! stable and fragment later"; §3: in the rear view a ring forms at
//! I_L ≥ 1.8e13 W/cm² and is absent at 1.1e13, where the shell does not
//! break up).
//!
//! - **Mass.** The SPH's cavity, an ellipsoid of semi-axes c_x (along the
//!   laser) and c_⊥ (in units of R0), leaves a wall of thickness w(θ) = 1 −
//!   r_c(θ), r_c = (cos²θ/c_x² + sin²θ/c_⊥²)^(−1/2), holding mass ∝ 1 − r_c³
//!   per solid angle. The ring is the equatorial band where the wall is at
//!   least [`RING_WALL_RATIO`] times as thick as its thinnest part (the
//!   poles, where the shell breaks first) ([`ring_mass_fraction`]); a
//!   near-spherical or flattened cavity makes no ring.
//! - **Motion.** When the shell breaks up, the band's mass becomes a torus
//!   of major radius R (the shell's transverse semi-axis) and tube radius a
//!   (2π²Ra² = its volume V, so a thins as R grows), moving outwards at
//!   the shell's transverse speed.
//!   Line tension decelerates it: energy 4π²σRa at fixed volume gives
//!   R̈ = −σ/(ρRa), taken constant from break-up (it changes the speed by a
//!   few m/s over 10 µs).
//! - **Break-up.** Rayleigh–Plateau (docs/physics.md §7): growth rate
//!   s = 0.343 √(σ/(ρa³)), wavelength 9.02 a, drops of diameter 1.89·2a.
//!   The ring breaks once ∫ s dt from its formation reaches [`RP_EFOLDS`]
//!   (a(t) thinning with R(t)).

use super::capillary::{
    RP_DROP_RADIUS_OVER_RADIUS, RP_EFOLDS, RP_WAVELENGTH_OVER_RADIUS, TIME_STEP_S, rp_growth_rate,
};
use glam::DVec3;

use super::body::Fragment;

/// How much thicker than the thinnest wall the ring's wall is (a choice:
/// the seed says only "much wider in the region of the equator"; twice as
/// thick, the wall there still has 1/√2 of the thin part's Taylor–Culick
/// hole speed when that part breaks).
pub const RING_WALL_RATIO: f64 = 2.0;

/// Mass fraction of the droplet in the equatorial band where the wall left
/// by a cavity of semi-axes (`c_x`, `c_perp`) (units of R0, < 1) is at
/// least [`RING_WALL_RATIO`] times its thinnest; 0 unless the equator is
/// that thick.
pub fn ring_mass_fraction(c_x: f64, c_perp: f64) -> f64 {
    const N: usize = 2000;
    let (cx, cp) = (c_x.clamp(1e-6, 1.0), c_perp.clamp(1e-6, 1.0));
    let cavity = |th: f64| (th.cos().powi(2) / (cx * cx) + th.sin().powi(2) / (cp * cp)).powf(-0.5);
    // θ from the axis over [0, π/2] (the other half mirrors it), weight sin θ.
    let cells: Vec<(f64, f64, f64)> = (0..N)
        .map(|k| {
            let th = (k as f64 + 0.5) / N as f64 * std::f64::consts::FRAC_PI_2;
            let r = cavity(th).min(1.0);
            (th.sin(), 1.0 - r, 1.0 - r.powi(3))
        })
        .collect();
    let thinnest = cells.iter().map(|c| c.1).fold(f64::INFINITY, f64::min);
    let mass: f64 = cells.iter().map(|c| c.0 * c.2).sum();
    // The band: from the equator (the last cell) towards the poles while
    // the wall stays RING_WALL_RATIO times the thinnest.
    let band: f64 = cells
        .iter()
        .rev()
        .take_while(|c| c.1 >= RING_WALL_RATIO * thinnest && c.1 > 0.0)
        .map(|c| c.0 * c.2)
        .sum();
    if mass > 0.0 { band / mass } else { 0.0 }
}

/// The ring from its formation at the shell's break-up.
#[derive(Clone, Debug, PartialEq)]
pub struct EquatorialRing {
    /// Formation (the shell's break-up) time (s).
    pub formed_s: f64,
    /// Major radius at formation (m).
    pub radius_m: f64,
    /// Outward speed at formation (m/s).
    pub speed_m_s: f64,
    /// Tube radius a at formation (m).
    pub tube_radius_m: f64,
    /// Volume V (m³).
    pub volume_m3: f64,
    /// Line-tension deceleration σ/(ρRa) at formation (m/s²).
    pub deceleration_m_s2: f64,
    /// Rayleigh–Plateau break-up time (s).
    pub breakup_s: f64,
    /// Axial position of its centre at formation (m).
    pub centre_m: f64,
    /// Axial velocity of its centre (m/s).
    pub centre_velocity_m_s: f64,
}

impl EquatorialRing {
    /// The ring of `volume_m3` formed at `t_s` with major radius `radius_m`
    /// moving outwards at `speed_m_s`, in a liquid of density `rho` and
    /// surface tension `sigma`.
    pub fn form(
        t_s: f64,
        radius_m: f64,
        speed_m_s: f64,
        volume_m3: f64,
        rho: f64,
        sigma: f64,
    ) -> Self {
        let a = tube_radius(volume_m3, radius_m);
        let mut ring = EquatorialRing {
            formed_s: t_s,
            radius_m,
            speed_m_s: speed_m_s.max(0.0),
            tube_radius_m: a,
            volume_m3,
            deceleration_m_s2: sigma / (rho * radius_m * a),
            breakup_s: f64::INFINITY,
            centre_m: 0.0,
            centre_velocity_m_s: 0.0,
        };
        // ∫ s dt = RP_EFOLDS on a 1 ns grid (s grows as the tube thins).
        let (mut t, mut efolds) = (t_s, 0.0);
        while efolds < RP_EFOLDS && t < t_s + 1e-3 {
            efolds += rp_growth_rate(ring.tube_radius_at(t), rho, sigma) * TIME_STEP_S;
            t += TIME_STEP_S;
        }
        ring.breakup_s = t;
        ring
    }

    /// Tube radius a(t) = √(V/(2π²R(t))) (m).
    pub fn tube_radius_at(&self, t: f64) -> f64 {
        tube_radius(self.volume_m3, self.motion(t).0)
    }

    /// Major radius (m) and outward speed (m/s) at t ≥ formation; the
    /// deceleration stops at speed 0.
    pub fn motion(&self, t: f64) -> (f64, f64) {
        let tau = (t - self.formed_s).max(0.0);
        let stop = self.speed_m_s / self.deceleration_m_s2;
        let tau = tau.min(stop);
        (
            self.radius_m + self.speed_m_s * tau - 0.5 * self.deceleration_m_s2 * tau * tau,
            self.speed_m_s - self.deceleration_m_s2 * tau,
        )
    }

    /// The ring at t as spheres: before its break-up, tube-sized spheres
    /// one tube radius apart along the circle (an opaque torus in the
    /// camera); after, the N = 2πR/(9.02a) Rayleigh–Plateau drops of
    /// diameter 1.89·2a, each moving on ballistically at the ring's speed.
    pub fn pieces(&self, t: f64) -> Vec<Fragment> {
        let a = self.tube_radius_at(t.min(self.breakup_s));
        let on_ring = |r: f64, speed: f64, n: usize, radius: f64, dt: f64| {
            (0..n)
                .map(|k| {
                    let phi = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
                    let dir = DVec3::new(0.0, phi.cos(), phi.sin());
                    let vel = dir * speed + DVec3::X * self.centre_velocity_m_s;
                    Fragment {
                        position_m: dir * r
                            + DVec3::X
                                * (self.centre_m + self.centre_velocity_m_s * (t - self.formed_s))
                            + dir * speed * dt,
                        velocity_m_s: vel,
                        radius_m: radius,
                    }
                })
                .collect::<Vec<_>>()
        };
        if t < self.breakup_s {
            let (r, v) = self.motion(t);
            let n = ((2.0 * std::f64::consts::PI * r / a).ceil() as usize).clamp(8, 20_000);
            on_ring(r, v, n, a, 0.0)
        } else {
            let (r, v) = self.motion(self.breakup_s);
            let n = ((2.0 * std::f64::consts::PI * r / (RP_WAVELENGTH_OVER_RADIUS * a)).round()
                as usize)
                .max(1);
            on_ring(r, v, n, RP_DROP_RADIUS_OVER_RADIUS * a, t - self.breakup_s)
        }
    }
}

/// Tube radius √(V/(2π²R)) of a torus of volume V and major radius R (m).
fn tube_radius(volume_m3: f64, radius_m: f64) -> f64 {
    let pi = std::f64::consts::PI;
    (volume_m3 / (2.0 * pi * pi * radius_m.max(1e-12))).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A spherical, a nearly spherical or a flattened cavity leaves no
    /// ring; an elongated one leaves the equatorial band.
    #[test]
    fn only_an_elongated_cavity_leaves_a_thick_equator() {
        assert_eq!(ring_mass_fraction(0.5, 0.5), 0.0);
        assert_eq!(ring_mass_fraction(0.55, 0.53), 0.0);
        assert_eq!(ring_mass_fraction(0.3, 0.6), 0.0);
        let f = ring_mass_fraction(0.71, 0.36);
        assert!(f > 0.2 && f < 0.9, "{f}");
        // More elongated, more of the mass in the band's thick wall.
        assert!(ring_mass_fraction(0.8, 0.3) > ring_mass_fraction(0.6, 0.45));
    }

    /// The fraction against a Monte-Carlo-free direct quadrature in cos θ
    /// (uniform in solid angle), done independently.
    #[test]
    fn the_ring_fraction_matches_a_quadrature_in_cos_theta() {
        let (cx, cp) = (0.7, 0.35);
        let n = 200_000;
        let wall = |mu: f64| {
            let s2 = 1.0 - mu * mu;
            1.0 - (mu * mu / (cx * cx) + s2 / (cp * cp)).powf(-0.5).min(1.0)
        };
        let mus: Vec<f64> = (0..n).map(|k| (k as f64 + 0.5) / n as f64).collect();
        // The thinnest wall, at the pole (μ = 1) for this elongated cavity.
        let thinnest = 1.0 - cx;
        let mass = |m: f64| 1.0 - (1.0 - wall(m)).powi(3);
        let total: f64 = mus.iter().map(|&m| mass(m)).sum();
        let band: f64 = mus
            .iter()
            .filter(|&&m| wall(m) >= RING_WALL_RATIO * thinnest)
            .map(|&m| mass(m))
            .sum();
        let f = ring_mass_fraction(cx, cp);
        assert!((f - band / total).abs() < 2e-3, "{f} vs {}", band / total);
    }

    /// The torus holds its volume in its spheres' tube; line tension
    /// slows it as R̈ = −σ/(ρRa); Rayleigh–Plateau drops keep the volume
    /// and have diameter 1.89·2a.
    #[test]
    fn the_ring_moves_decelerates_and_breaks_into_drops_keeping_volume() {
        let (rho, sigma) = (6824.0, 0.55);
        let v = 1e-14;
        let ring = EquatorialRing::form(1e-6, 100e-6, 50.0, v, rho, sigma);
        let a = ring.tube_radius_m;
        let pi = std::f64::consts::PI;
        assert!((2.0 * pi * pi * 100e-6 * a * a / v - 1.0).abs() < 1e-12);
        assert!((ring.deceleration_m_s2 - sigma / (rho * 100e-6 * a)).abs() < 1e-6);
        let (r, s) = ring.motion(3e-6);
        let d = ring.deceleration_m_s2;
        assert!((r - (100e-6 + 50.0 * 2e-6 - 0.5 * d * 4e-12)).abs() < 1e-15);
        assert!((s - (50.0 - d * 2e-6)).abs() < 1e-9);
        // Break-up once ∫ 0.343 √(σ/(ρa³)) dt = RP_EFOLDS: between the
        // times at the formation tube radius and at the (thinner) one at
        // break-up, each held constant.
        let (rb, _) = ring.motion(ring.breakup_s);
        let ab = ring.tube_radius_at(ring.breakup_s);
        assert!((ab / (a * (100e-6 / rb).sqrt()) - 1.0).abs() < 1e-12);
        let growth = |r: f64| 0.343 * (sigma / (rho * r.powi(3))).sqrt();
        let life = ring.breakup_s - 1e-6;
        assert!(
            life < RP_EFOLDS / growth(a) && life > RP_EFOLDS / growth(ab),
            "{life}"
        );
        let drops = ring.pieces(ring.breakup_s + 1e-6);
        let vol: f64 = drops
            .iter()
            .map(|f| 4.0 / 3.0 * pi * f.radius_m.powi(3))
            .sum();
        let n = drops.len() as f64;
        assert_eq!(n, (2.0 * pi * rb / (9.02 * ab)).round());
        // Whole drops only: the volume agrees to one drop's share.
        assert!((vol / v - 1.0).abs() < 1.5 / n, "{} of {v}", vol);
        // Before break-up: spheres on the circle of the current radius.
        for p in ring.pieces(2e-6) {
            let rp = p.position_m.y.hypot(p.position_m.z);
            assert!((rp - ring.motion(2e-6).0).abs() < 1e-12 && p.position_m.x == 0.0);
        }
    }
}
