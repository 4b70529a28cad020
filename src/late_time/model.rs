//! The late-time (µs) evolution of a cavitated droplet, a reduced model
//! taken from the SPH state once its pressures have relaxed (seed,
//! "Shell model"; docs/physics.md §7.4). The specification, with the
//! equations, their sources and the choices made, is docs/late_time.md;
//! in short:
//!
//! - **Shell.** The mass lies in a thin shell with two free surfaces;
//!   membrane tension 4σ/R on the area 4πR² makes each semi-axis a
//!   harmonic oscillator, ω² = 12σ/(ρR0³) ([`Oscillator`]).
//! - **Shape.** Two half-ellipsoids about the laser axis share the
//!   transverse semi-axis; the rear half turns towards a cone with the
//!   driven rear cap ([`super::shape`]); the polarisation lobes are the
//!   ℓ = 2 and ℓ = 3 membrane modes ([`super::shell_lobes`],
//!   [`super::lobe_modes`]), whose crests become jets
//!   ([`super::lobe_jets`]).
//! - **Walls.** h = V/A; each half's thinnest wall q·h, q from the SPH
//!   cavity ([`super::shell_wall`]), evolving on the nonlinear membrane of
//!   uneven wall ([`super::membrane`]).
//! - **Break-up.** A half breaks once the Taylor–Culick speed of a hole in
//!   its thinnest wall outruns the expansion under the hole gate, or the
//!   wall is thinner than the rupture thickness ([`super::capillary`]);
//!   the broken shell becomes ballistic fragments and, with a cavity, the
//!   equatorial ring ([`super::equatorial_ring`]).
//! - **Collapse.** A shell that returns to R0 unbroken is drawn as a drop.
//!
//! [`LateTimeModel::new`] builds everything once (oscillators, lobes,
//! membrane, jets, break-ups, ring, fragments); the queries
//! ([`LateTimeModel::body_at`], [`LateTimeModel::detached_at`]) only read.

use super::body::{Fragment, Half, LateTimeBody};
use super::capillary::{TIME_STEP_S, taylor_culick_speed};
use super::equatorial_ring::EquatorialRing;
use super::lobe_jets::{LobeJet, jet_volume, jet_volume_l3};
use super::lobe_modes::{L3_CREST_COS, half_lobe, initial_rates};
use super::membrane::{Membrane, MembraneSetup};
use super::params::LateTimeParams;
use super::shape::{
    Oscillator, half_spheroid_area, rear_half_area, rear_profile, rear_shape_kappa,
};
use super::shell_lobes::ShellMode;
use glam::DVec3;

/// What the SPH window's shell does without its events: the three
/// semi-axis oscillators, the collapse, the lobes' modes and the uneven
/// wall's membrane, all fixed by the parameters. Built first, whole
/// ([`Shell::new`]); the events (break-ups, ring, jets, fragments) are
/// found on it and kept beside it in [`LateTimeModel`].
#[derive(Clone, Debug)]
struct Shell {
    params: LateTimeParams,
    transverse: Oscillator,
    front: Oscillator,
    rear: Oscillator,
    /// When the shell ends as a drop (R back at R0), if it does not break
    /// up first (s).
    collapse_s: f64,
    /// The ℓ = 2 and ℓ = 3 lobe modes (None without their rates).
    lobes: Option<ShellMode>,
    lobes_l3: Option<ShellMode>,
    /// The uneven wall's membrane (None for a uniform or frozen wall).
    membrane: Option<Membrane>,
}

/// The jets grown from the lobes, and when each mode left as jets (then
/// that mode is gone from the shell).
#[derive(Clone, Debug, Default)]
struct Jets {
    /// The ℓ = 2 and the ℓ = 3 modes' onsets (s).
    onsets: [Option<f64>; 2],
    list: Vec<LobeJet>,
}

/// The late-time model: the shell and its events (the break-ups, with
/// the fragments of what was still shell then, the ring, the jets).
#[derive(Clone, Debug)]
pub struct LateTimeModel {
    shell: Shell,
    /// The (last) break-up: its time and the fragments of what was still
    /// shell then.
    breakup: Option<(f64, Vec<Fragment>)>,
    /// A half that broke before the other: when, which, its fragments.
    half_breakup: Option<(f64, Half, Vec<Fragment>)>,
    ring: Option<EquatorialRing>,
    jets: Jets,
}

/// Steps of θ of the uneven wall's membrane (its caps converge: a test in
/// [`super::membrane`]).
const MEMBRANE_SEGMENTS: usize = 400;

/// Time step of that membrane (s): well inside its capillary-wave limit,
/// node spacing over √(2σ/(ρh)), which is 12 ns for a 0.65 µm wall at
/// R0 (the thinnest pole the SPH gives).
const MEMBRANE_STEP_S: f64 = 5e-9;

/// Fragments sampled at most (their radii keep the shell's volume).
const MAX_FRAGMENTS: usize = 20_000;

/// How long after their onset the jets are followed (s): past the
/// cameras' 10 µs.
const JET_SPAN_S: f64 = 20e-6;

impl Shell {
    /// The shell of `params`: its oscillators (no rear shell below
    /// `rear_shell_min_m_s`), its collapse (at once without an expanding
    /// shell), its lobe modes and its membrane.
    fn new(params: LateTimeParams) -> Self {
        let w = params.omega();
        let r0 = params.radius_m;
        let osc = |v0: f64| Oscillator {
            r0_m: r0,
            v0_m_s: v0,
            omega: w,
        };
        let rear_v = if params.rear_velocity_m_s >= params.rear_shell_min_m_s {
            params.rear_velocity_m_s
        } else {
            0.0
        };
        let transverse = osc(params.front_velocity_m_s);
        // Without an expanding shell (v0 ≤ 0) the droplet stays a drop.
        let collapse_s = if transverse.v0_m_s > 0.0 {
            transverse.return_time()
        } else {
            0.0
        };
        let (lobes, lobes_l3) = integrate_lobes(&params, &transverse, collapse_s);
        let membrane = integrate_membrane(&params, &transverse, collapse_s);
        Shell {
            front: osc(params.front_velocity_m_s),
            rear: osc(rear_v),
            transverse,
            collapse_s,
            lobes,
            lobes_l3,
            membrane,
            params,
        }
    }

    /// The jets of both lobe modes, grown once from their onsets before
    /// the break-up at `breakup_s`.
    fn form_all_jets(&self, breakup_s: Option<f64>) -> Jets {
        let (l2, l3) = (self.form_jets(breakup_s), self.form_l3_jets(breakup_s));
        Jets {
            onsets: [
                l2.first().map(|j| j.formed_s),
                l3.first().map(|j| j.formed_s),
            ],
            list: l2.into_iter().chain(l3).collect(),
        }
    }

    /// The equatorial ring, formed at the break-up from the shell's
    /// thick band at the shell's equator, moved by the uneven wall's membrane (none
    /// without break-up or without a band).
    fn form_ring(&self, breakup_s: Option<f64>) -> Option<EquatorialRing> {
        let p = &self.params;
        let tb = breakup_s?;
        let ([_, _, db], [_, _, ub]) = self.membrane_offsets(tb);
        (p.ring_mass_fraction > 0.0).then(|| EquatorialRing {
            centre_m: p.centre_velocity_m_s * tb,
            centre_velocity_m_s: p.centre_velocity_m_s,
            ..EquatorialRing::form(
                tb,
                self.transverse.radius(tb) + db,
                self.transverse.velocity(tb) + ub,
                p.ring_mass_fraction * self.volume(),
                p.density_kg_m3,
                p.surface_tension_n_m,
            )
        })
    }

    /// The two jets from the ℓ = 2 lobes' crests at their nonlinear onset
    /// ([`super::lobe_jets`]); none without it.
    fn form_jets(&self, breakup_s: Option<f64>) -> Vec<LobeJet> {
        let (Some(tn), Some(mode)) = (self.lobe_nonlinear_s(breakup_s), self.lobes.as_ref()) else {
            return Vec::new();
        };
        let p = &self.params;
        let [d, dd, big_d] = mode.at(tn);
        // δ > 0: crests along E; δ < 0: across it.
        let crest = if d >= 0.0 {
            p.e_field()
        } else {
            DVec3::X.cross(p.e_field())
        };
        let volume = jet_volume(self.volume(), big_d);
        let (b, vb) = (self.transverse.radius(tn), self.transverse.velocity(tn));
        let (tip, u) = (b + d.abs(), vb + d.signum() * dd);
        let jet = LobeJet::grow(
            tn,
            crest,
            volume,
            tip,
            u,
            |t| self.body_radius_across(t, breakup_s),
            p.density_kg_m3,
            p.surface_tension_n_m,
            tn + JET_SPAN_S,
        );
        // A crest that falls back at once is no jet: the lobes stay lobes.
        if jet.absorbed_s == Some(tn) {
            return Vec::new();
        }
        // The opposite crest is its mirror image through the axis.
        let opposite = jet.mirrored();
        vec![jet, opposite]
    }

    /// The four jets from the ℓ = 3 lobes' crests at their nonlinear onset
    /// (|D₃| = 1/2): at 54.7° from the axis, the rear pair along ±E and the
    /// front pair across it for δ₃ > 0 (the other way round for δ₃ < 0),
    /// each of [`jet_volume_l3`], launched at the body's speed along the
    /// crest plus |δ̇₃|. A pair whose crest falls back at once makes no jet;
    /// none at all without the onset.
    fn form_l3_jets(&self, breakup_s: Option<f64>) -> Vec<LobeJet> {
        let (Some(tn), Some(mode)) = (self.l3_lobe_nonlinear_s(breakup_s), self.lobes_l3.as_ref())
        else {
            return Vec::new();
        };
        let p = &self.params;
        let [d, dd, big_d] = mode.at(tn);
        let (e, e_perp) = (p.e_field(), DVec3::X.cross(p.e_field()));
        let (rear_crest, front_crest) = if d >= 0.0 { (e, e_perp) } else { (e_perp, e) };
        let s = (1.0 - L3_CREST_COS * L3_CREST_COS).sqrt();
        let volume = jet_volume_l3(self.volume(), big_d);
        let mut jets = Vec::new();
        for dir in [
            DVec3::X * L3_CREST_COS + rear_crest * s,
            -DVec3::X * L3_CREST_COS + front_crest * s,
        ] {
            let base = |t: f64| self.body_radius_along(dir, t, breakup_s);
            let (rb, vb) = base(tn);
            let jet = LobeJet::grow(
                tn,
                dir,
                volume,
                rb + d.abs(),
                vb + d.signum() * dd,
                base,
                p.density_kg_m3,
                p.surface_tension_n_m,
                tn + JET_SPAN_S,
            );
            if jet.absorbed_s != Some(tn) {
                jets.push(jet.mirrored());
                jets.push(jet);
            }
        }
        jets
    }

    /// The body's radius and its rate at t, given the round shell's
    /// radius and rate `shell(t)` along some direction: the shell while it
    /// lasts, R0 once collapsed, moving on at its break-up speed after a
    /// break-up (m, m/s).
    fn body_radius(
        &self,
        shell: impl Fn(f64) -> (f64, f64),
        t: f64,
        breakup_s: Option<f64>,
    ) -> (f64, f64) {
        match breakup_s {
            Some(tb) if t >= tb => {
                let (r, v) = shell(tb);
                (r + v * (t - tb), v)
            }
            _ if t >= self.collapse_s => (self.params.radius_m, 0.0),
            _ => shell(t),
        }
    }

    /// The body's radius along the unit direction `dir` and its rate at t
    /// ([`Self::body_radius`]): the shell's quadric, its rate by a 1 ns
    /// central difference (m, m/s).
    fn body_radius_along(&self, dir: DVec3, t: f64, breakup_s: Option<f64>) -> (f64, f64) {
        let shell = |t: f64| {
            let h = 1e-9;
            let t0 = (t - h).max(0.0);
            let r = |t: f64| self.shell_radius_along(dir, t);
            (r(t), (r(t + h) - r(t0)) / (t + h - t0))
        };
        self.body_radius(shell, t, breakup_s)
    }

    /// Where the ray from the centre along the unit `dir` leaves the
    /// round shell at t (m): the front half-ellipsoid for dir.x < 0, else
    /// the rear quadric ρ⊥² = b²(1 − X/a)(1 + κX/a), X = ρ dir.x.
    fn shell_radius_along(&self, dir: DVec3, t: f64) -> f64 {
        let (f, r, b) = self.axes(t);
        let (f, r, b) = (f.max(1e-12), r.max(1e-12), b.max(1e-12));
        let (dx, dp2) = (dir.x, dir.y * dir.y + dir.z * dir.z);
        if dx < 0.0 {
            return 1.0 / (dx * dx / (f * f) + dp2 / (b * b)).sqrt();
        }
        let k = self.rear_shape(t);
        let (qa, qb, qc) = (
            dp2 + b * b * k * dx * dx / (r * r),
            -b * b * dx * (k - 1.0) / r,
            -b * b,
        );
        let tip = if dx > 0.0 { r / dx } else { f64::INFINITY };
        let disc = qb * qb - 4.0 * qa * qc;
        if qa.abs() < 1e-300 || disc < 0.0 {
            return (-qc / qb.max(1e-300)).min(tip);
        }
        let sq = disc.sqrt();
        [(-qb + sq) / (2.0 * qa), (-qb - sq) / (2.0 * qa)]
            .into_iter()
            .filter(|x| *x > 0.0 && *x <= tip * (1.0 + 1e-9))
            .fold(f64::INFINITY, f64::min)
            .min(tip)
    }

    /// The body's radius across the laser axis and its rate at t
    /// ([`Self::body_radius`]): the transverse oscillator's exact b̄ and
    /// its rate, with the equator's offset by the uneven wall's membrane (m, m/s).
    fn body_radius_across(&self, t: f64, breakup_s: Option<f64>) -> (f64, f64) {
        self.body_radius(
            |t| {
                let ([_, _, db], [_, _, ub]) = self.membrane_offsets(t);
                (
                    self.transverse.radius(t) + db,
                    self.transverse.velocity(t) + ub,
                )
            },
            t,
            breakup_s,
        )
    }

    /// The droplet's volume (4/3)πR0³ (m³).
    fn volume(&self) -> f64 {
        4.0 / 3.0 * std::f64::consts::PI * self.params.radius_m.powi(3)
    }

    /// The semi-axes (front, rear, transverse) at t (m), each moved by
    /// the uneven wall's membrane ([`Self::membrane_offsets`]); a rear half
    /// without its own shell keeps R0 (≥ the oscillator's value there).
    fn axes(&self, t: f64) -> (f64, f64, f64) {
        let ([df, dr, db], _) = self.membrane_offsets(t);
        let rear = if self.rear.v0_m_s > 0.0 {
            self.rear.radius(t) + dr
        } else {
            self.params.radius_m.min(self.transverse.radius(t).max(0.0))
        };
        (
            self.front.radius(t) + df,
            rear,
            self.transverse.radius(t) + db,
        )
    }

    /// How far the uneven wall's membrane ([`super::membrane`]) has moved
    /// the front pole, the rear pole and the equator from the uniform
    /// shell R(t) at t (m), and their rates (m/s); zero for a uniform or
    /// frozen wall.
    fn membrane_offsets(&self, t: f64) -> ([f64; 3], [f64; 3]) {
        let Some(m) = &self.membrane else {
            return ([0.0; 3], [0.0; 3]);
        };
        let p = m.at(t);
        let (r, v) = (self.transverse.radius(t), self.transverse.velocity(t));
        let [ur, uf, ub] = p.rates_m_s;
        (
            [p.front_pole_m - r, p.rear_pole_m - r, p.equator_m - r],
            [uf - v, ur - v, ub - v],
        )
    }

    /// Shell area (m²): the front half-spheroid and the rear half of shape
    /// κ ([`rear_half_area`]).
    fn area(&self, t: f64) -> f64 {
        let (f, r, b) = self.axes(t);
        half_spheroid_area(f.max(0.0), b.max(0.0))
            + rear_half_area(r.max(0.0), b.max(0.0), self.rear_shape(t))
    }

    /// Shape κ of the rear half at t (1 with no rear cap or no rear shell).
    pub fn rear_shape(&self, t: f64) -> f64 {
        match self.params.rear_cap_half_angle_rad {
            Some(cap) if self.rear.v0_m_s > 0.0 => rear_shape_kappa(
                self.params.radius_m,
                self.transverse.v0_m_s,
                self.rear.v0_m_s,
                cap,
                t,
            ),
            _ => 1.0,
        }
    }

    /// Wall thickness h = V / A, V = (4/3)πR0³ (m).
    pub fn thickness(&self, t: f64) -> f64 {
        4.0 / 3.0 * std::f64::consts::PI * self.params.radius_m.powi(3) / self.area(t).max(1e-30)
    }

    /// The thinnest wall of `half`, q(t)·h (m): where it breaks
    /// ([`super::shell_wall`], [`Self::thinnest_wall_ratio`]).
    pub fn thinnest_wall(&self, t: f64, half: Half) -> f64 {
        self.thinnest_wall_ratio(t, half) * self.thickness(t)
    }

    /// q(t) of `half`, its pole's wall over the mean wall at t: the given
    /// q for a uniform or frozen wall; else the membrane's cap wall there
    /// (docs/late_time.md, "Uneven walls evolve"), clamped to [[`MIN_RATIO`],
    /// [`MAX_RATIO`]].
    ///
    /// [`MIN_RATIO`]: super::shell_wall::MIN_RATIO
    /// [`MAX_RATIO`]: super::shell_wall::MAX_RATIO
    pub fn thinnest_wall_ratio(&self, t: f64, half: Half) -> f64 {
        use super::shell_wall::{MAX_RATIO, MIN_RATIO};
        match self.pole_wall_state(t, half) {
            Some((ratio, _)) => ratio.clamp(MIN_RATIO, MAX_RATIO),
            None => {
                let q = &self.params.thinnest_walls;
                match half {
                    Half::Rear => q.rear,
                    Half::Front => q.front,
                }
            }
        }
    }

    /// The pole of `half` at t on the uneven wall's membrane: its cap's
    /// wall over the mean wall, and its displacement from the uniform
    /// shell over R (negative: the pole lags); None for a uniform or
    /// frozen wall.
    pub fn pole_wall_state(&self, t: f64, half: Half) -> Option<(f64, f64)> {
        let m = self.membrane.as_ref()?;
        let p = m.at(t);
        let r = self.transverse.radius(t).max(1e-12);
        Some(match half {
            Half::Rear => (p.wall_ratios[0], p.rear_pole_m / r - 1.0),
            Half::Front => (p.wall_ratios[1], p.front_pole_m / r - 1.0),
        })
    }

    /// Taylor–Culick hole speed √(2σ/(ρh)) in a wall of thickness h (m/s).
    fn taylor_culick(&self, h: f64) -> f64 {
        taylor_culick_speed(
            h,
            self.params.density_kg_m3,
            self.params.surface_tension_n_m,
        )
    }

    /// When `half` breaks: the first time (before collapse) holes in its
    /// thinnest wall outrun the expansion (any hole does while the shell
    /// falls back) or it is thinner than the rupture thickness.
    fn breakup_of(&self, half: Half) -> Option<f64> {
        let end = self.collapse_s.min(100e-6);
        let mut t = TIME_STEP_S;
        while t < end {
            let v_exp = self.transverse.velocity(t).max(0.0);
            let h = self.thinnest_wall(t, half);
            if h < self.params.rupture_thickness_m
                || (self.taylor_culick(h) > v_exp && h < self.params.hole_gate_m)
            {
                return Some(t);
            }
            t += TIME_STEP_S;
        }
        None
    }

    /// The halves' break-ups: a half that breaks strictly before the other
    /// (time, half), and the time the shell is gone (both broken); a half
    /// that breaks while the other never does is the first and there is no
    /// last.
    fn find_breakups(&self) -> (Option<(f64, Half)>, Option<f64>) {
        let q = &self.params.thinnest_walls;
        let front = self.breakup_of(Half::Front);
        // Equal walls break together: one search.
        let rear = if q.rear == q.front {
            front
        } else {
            self.breakup_of(Half::Rear)
        };
        match (front, rear) {
            (Some(f), Some(r)) if f == r => (None, Some(f)),
            (Some(f), Some(r)) if r < f => (Some((r, Half::Rear)), Some(f)),
            (Some(f), Some(r)) => (Some((f, Half::Front)), Some(r)),
            (Some(f), None) => (Some((f, Half::Front)), None),
            (None, Some(r)) => (Some((r, Half::Rear)), None),
            (None, None) => (None, None),
        }
    }

    /// [`Self::fragments_at`] of `half` only (its samples: the rear's at
    /// x ≥ the centre, their radii scaled to hold half the volume), all
    /// with `None`.
    fn fragments_of(&self, t: f64, half: Option<Half>, jets: &Jets) -> Vec<Fragment> {
        let all = self.fragments_at(t, jets);
        let Some(half) = half else {
            return all;
        };
        let centre = self.params.centre_velocity_m_s * t;
        let n = all.len();
        let mine: Vec<Fragment> = all
            .into_iter()
            .filter(|f| (f.position_m.x >= centre) == (half == Half::Rear))
            .collect();
        // An odd sample count puts the middle sample on the rear side.
        let scale = (0.5 * n as f64 / mine.len().max(1) as f64).cbrt();
        mine.into_iter()
            .map(|f| Fragment {
                radius_m: f.radius_m * scale,
                ..f
            })
            .collect()
    }

    /// Fragments from the shell at t: d = 1.9 l_RT, l_RT = √(σ/(ρ|R̈|)),
    /// placed on the shell on a Fibonacci lattice with the shell's local
    /// velocity (each point moves with its semi-axes).
    fn fragments_at(&self, t: f64, jets: &Jets) -> Vec<Fragment> {
        let p = &self.params;
        let accel = (self.transverse.omega.powi(2) * self.transverse.radius(t)).max(1e-9);
        let l_rt = (p.surface_tension_n_m / (p.density_kg_m3 * accel)).sqrt();
        let radius = 0.5 * 1.9 * l_rt;
        // What the ring and the jets take does not become cap fragments.
        let jet_volume: f64 = jets.list.iter().map(|j| j.volume_m3).sum();
        let volume = self.volume() * (1.0 - p.ring_mass_fraction) - jet_volume;
        let n_real = volume / (4.0 / 3.0 * std::f64::consts::PI * radius.powi(3));
        let n = (n_real.round() as usize).clamp(1, MAX_FRAGMENTS);
        // Fewer samples than real drops: each sample keeps its share of volume.
        let radius = (volume / n as f64 / (4.0 / 3.0 * std::f64::consts::PI)).cbrt();
        let (f, r, b) = self.axes(t);
        let kappa = self.rear_shape(t);
        let (_, [uf, ur, ub]) = self.membrane_offsets(t);
        let (vf, vr, vb) = (
            self.front.velocity(t) + uf,
            if self.rear.v0_m_s > 0.0 {
                self.rear.velocity(t) + ur
            } else {
                0.0
            },
            self.transverse.velocity(t) + ub,
        );
        let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
        let halves = [
            self.lobe_half(t, Half::Front, jets),
            self.lobe_half(t, Half::Rear, jets),
        ];
        (0..n)
            .map(|k| {
                let c = 1.0 - 2.0 * (k as f64 + 0.5) / n as f64; // cos θ from +x
                let s = (1.0 - c * c).sqrt();
                let phi = golden * k as f64;
                let (a, va, s) = if c >= 0.0 {
                    (r, vr, rear_profile(c, kappa))
                } else {
                    (f, vf, s)
                };
                // The polarisation lobes: b̄ + δ cos 2(φ − α), and its rate,
                // δ the half's (front, rear).
                let (lobe, lobe_rate) = halves[usize::from(c >= 0.0)];
                let m2 = (2.0 * (phi - p.e_field_angle_rad)).cos();
                let (bk, vbk) = (b + lobe * m2, vb + lobe_rate * m2);
                let dir = DVec3::new(c * a, s * bk * phi.cos(), s * bk * phi.sin());
                let vel = DVec3::new(c * va, s * vbk * phi.cos(), s * vbk * phi.sin());
                Fragment {
                    position_m: dir + DVec3::X * p.centre_velocity_m_s * t,
                    velocity_m_s: vel + DVec3::X * p.centre_velocity_m_s,
                    radius_m: radius,
                }
            })
            .collect()
    }

    /// The time the shell ends as a drop (R back at R0), if it does not
    /// break up first.
    pub fn collapse_time(&self) -> f64 {
        self.collapse_s
    }

    /// When the transverse semi-axis is largest, t_max (s): the shell
    /// turns back after it.
    pub fn transverse_time_of_max(&self) -> f64 {
        self.transverse.time_of_max()
    }

    /// One half's lobe amplitude δ(t) (m) and its rate (m/s): the half's
    /// transverse radius is b̄(t) + δ(t) cos 2φ at the equator
    /// (docs/late_time.md, "Lobes"); from the ℓ = 2 and ℓ = 3 modes ([`half_lobe`]). After a mode's jets have
    /// formed its crests are the jets: that mode is gone from the shell.
    fn lobe_half(&self, t: f64, half: Half, jets: &Jets) -> (f64, f64) {
        let at = |mode: &Option<ShellMode>, onset: Option<f64>| match mode {
            Some(m) if !onset.is_some_and(|o| t >= o) => {
                let [d, dd, _] = m.at(t);
                (d, dd)
            }
            _ => (0.0, 0.0),
        };
        let (l2, l3) = (
            at(&self.lobes, jets.onsets[0]),
            at(&self.lobes_l3, jets.onsets[1]),
        );
        (half_lobe(l2.0, l3.0, half), half_lobe(l2.1, l3.1, half))
    }

    /// The lobes' fractional mass excess −D(t) at their crest (0 without
    /// lobes): the share of extra mass the tension has drawn along the
    /// shell into them.
    pub fn lobe_mass_excess(&self, t: f64) -> f64 {
        self.lobes.as_ref().map_or(0.0, |m| -m.at(t)[2])
    }

    /// The first time the lobes hold half again the mean mass per solid
    /// angle (|D| = 1/2), where the linear lobe model stops applying and
    /// the seed's "convexities" would begin; None if it does not happen
    /// before the shell ends.
    fn lobe_nonlinear_s(&self, breakup_s: Option<f64>) -> Option<f64> {
        Self::nonlinear_onset(&self.lobes, breakup_s.unwrap_or(self.collapse_s))
    }

    /// The same for the ℓ = 3 lobes (|D₃| = 1/2, Y₃ being 1 at its
    /// crests); None without them.
    fn l3_lobe_nonlinear_s(&self, breakup_s: Option<f64>) -> Option<f64> {
        Self::nonlinear_onset(&self.lobes_l3, breakup_s.unwrap_or(self.collapse_s))
    }

    /// The first time `mode` reaches |D| = 1/2, if before `end`.
    fn nonlinear_onset(mode: &Option<ShellMode>, end: f64) -> Option<f64> {
        mode.as_ref()
            .and_then(|m| m.first_divergence_above(0.5))
            .filter(|t| *t < end)
    }

    fn half_ellipticity(&self, t: f64, half: Half, jets: &Jets) -> f64 {
        let b = self.transverse.radius(t);
        if b <= 0.0 {
            return 0.0;
        }
        (self.lobe_half(t, half, jets).0 / b).clamp(-0.9, 0.9)
    }
}

/// The uneven wall's membrane ([`super::membrane`]): the wall w(cos
/// θ) = 1 − D₁P₁ − D₂P₂ through both poles' q
/// ([`HalfWalls::pole_modes`](super::shell_wall::HalfWalls::pole_modes)), starting on the sphere R0 at the
/// transverse speed, [`MEMBRANE_SEGMENTS`] steps of θ, steps of
/// [`MEMBRANE_STEP_S`] sampled every 50 ns, up
/// to the collapse or until the mean wall is under a tenth of the
/// rupture thickness (every wall has broken by then); None for a
/// uniform or frozen wall or without an expanding shell.
fn integrate_membrane(
    p: &LateTimeParams,
    transverse: &Oscillator,
    collapse_s: f64,
) -> Option<Membrane> {
    let [d1, d2] = p.thinnest_walls.pole_modes();
    let v0 = transverse.v0_m_s;
    if !p.walls_evolve || v0 <= 0.0 || (d1 == 0.0 && d2 == 0.0) {
        return None;
    }
    let wall = |c: f64| (1.0 - d1 * c - d2 * 0.5 * (3.0 * c * c - 1.0)).max(1e-3);
    let setup = MembraneSetup {
        radius_m: p.radius_m,
        density_kg_m3: p.density_kg_m3,
        surface_tension_n_m: p.surface_tension_n_m,
        speed_m_s: v0,
    };
    let end = collapse_s.min(time_mean_wall_below(
        transverse,
        0.1 * p.rupture_thickness_m,
    ));
    Some(Membrane::integrate(
        setup,
        wall,
        MEMBRANE_SEGMENTS,
        MEMBRANE_STEP_S,
        end.min(100e-6),
        50e-9,
    ))
}

/// When the round shell's mean wall R0³/(3R²) first falls below `h`
/// (s; infinite if it never does).
fn time_mean_wall_below(o: &Oscillator, h: f64) -> f64 {
    let r_thin = (o.r0_m.powi(3) / (3.0 * h)).sqrt();
    if o.max_radius() <= r_thin {
        return f64::INFINITY;
    }
    // R = R_max sin(ωt + φ), φ = atan2(R0, v0/ω).
    let phi = o.r0_m.atan2(o.v0_m_s / o.omega);
    ((r_thin / o.max_radius()).asin() - phi).max(0.0) / o.omega
}

/// The polarisation lobes as the ℓ = 2 and ℓ = 3 membrane modes
/// ([`ShellMode`]; [`super::lobe_modes`]) on the transverse oscillator,
/// started at t = 0 with δ = 0, the rates of [`initial_rates`] (δ̇₂ =
/// ε v̄ when the rear rim's contrast is the front's) and no flow along
/// the shell; None for a mode without a rate, both without an
/// expanding shell.
fn integrate_lobes(
    p: &LateTimeParams,
    transverse: &Oscillator,
    collapse_s: f64,
) -> (Option<ShellMode>, Option<ShellMode>) {
    let (eps_f, v) = (p.transverse_contrast, transverse.v0_m_s);
    let eps_r = p.rear_transverse_contrast.unwrap_or(eps_f);
    if v <= 0.0 {
        return (None, None);
    }
    let (rate2, rate3) = initial_rates(eps_f, eps_r, v);
    let base = |t: f64| (transverse.radius(t), transverse.velocity(t));
    let end = collapse_s.min(100e-6);
    let mode = |degree: u32, rate: f64| {
        (rate != 0.0).then(|| {
            ShellMode::integrate(
                degree,
                transverse.omega,
                base,
                [0.0, rate, 0.0, 0.0],
                end,
                1e-9,
            )
        })
    };
    (mode(2, rate2), mode(3, rate3))
}

impl LateTimeModel {
    /// Build the model of `params` in one pass: the shell, then its
    /// break-ups, the ring and the jets on it, then the fragments (sampled
    /// after the jets: the lobes' excess left with them, and a later
    /// break-up scatters a round shell).
    pub fn new(params: LateTimeParams) -> Self {
        let shell = Shell::new(params);
        let (first, last) = shell.find_breakups();
        let ring = shell.form_ring(last);
        let jets = shell.form_all_jets(last);
        let first_half = first.map(|(_, half)| half);
        let half_breakup =
            first.map(|(t, half)| (t, half, shell.fragments_of(t, Some(half), &jets)));
        let breakup = last.map(|tb| {
            (
                tb,
                shell.fragments_of(tb, first_half.map(Half::other), &jets),
            )
        });
        LateTimeModel {
            shell,
            breakup,
            half_breakup,
            ring,
            jets,
        }
    }

    /// The parameters the model was built from.
    pub fn params(&self) -> &LateTimeParams {
        &self.shell.params
    }

    /// The jets grown from the lobes (empty without them).
    pub fn jets(&self) -> &[LobeJet] {
        &self.jets.list
    }

    /// What has left the body by t, to draw with it: the jets' pieces
    /// ([`Self::jets_at`]) and the fragments of a half that broke first,
    /// moving ballistically from its break-up.
    pub fn detached_at(&self, t: f64) -> Vec<Fragment> {
        let mut pieces = self.jets_at(t);
        if let Some((th, _, frags)) = &self.half_breakup
            && t >= *th
        {
            pieces.extend(frags.iter().map(|f| Fragment {
                position_m: f.position_m + f.velocity_m_s * (t - th),
                ..*f
            }));
        }
        pieces
    }

    /// The jets at t as spheres (ligaments, then their drops), to draw
    /// with the body.
    pub fn jets_at(&self, t: f64) -> Vec<Fragment> {
        let v = DVec3::X * self.shell.params.centre_velocity_m_s;
        self.jets
            .list
            .iter()
            .flat_map(|j| j.pieces(t, v * t, v))
            .collect()
    }

    /// The ring, if the shell formed one.
    pub fn ring(&self) -> Option<&EquatorialRing> {
        self.ring.as_ref()
    }

    /// The half that broke first, and when, if one did.
    pub fn half_breakup(&self) -> Option<(f64, Half)> {
        self.half_breakup.as_ref().map(|(t, h, _)| (*t, *h))
    }

    /// The break-up time, if the shell breaks up before collapsing.
    pub fn breakup_time(&self) -> Option<f64> {
        self.breakup.as_ref().map(|(t, _)| *t)
    }

    /// The droplet at time t after the pulse (s).
    pub fn body_at(&self, t: f64) -> LateTimeBody {
        let centre = DVec3::X * self.shell.params.centre_velocity_m_s * t;
        if let Some((tb, frags)) = &self.breakup
            && t >= *tb
        {
            let mut pieces: Vec<Fragment> = frags
                .iter()
                .map(|f| Fragment {
                    position_m: f.position_m + f.velocity_m_s * (t - tb),
                    ..*f
                })
                .collect();
            if let Some(ring) = &self.ring {
                pieces.extend(ring.pieces(t));
            }
            return LateTimeBody::Fragments(pieces);
        }
        let broken = self
            .half_breakup
            .as_ref()
            .filter(|(th, _, _)| t >= *th)
            .map(|(_, h, _)| *h);
        if t >= self.shell.collapse_s {
            // What is left of a shell that lost a half: half the volume.
            let left = if broken.is_some() { 0.5 } else { 1.0 };
            return LateTimeBody::Collapsed {
                centre_m: centre,
                radius_m: self.shell.params.radius_m * f64::cbrt(left),
            };
        }
        let (f, r, b) = self.shell.axes(t);
        // A half that broke first is gone from the shell (its fragments
        // are in `detached_at`); the other stays open at x = 0.
        let (f, r) = match broken {
            Some(Half::Front) => (0.0, r),
            Some(Half::Rear) => (f, 0.0),
            None => (f, r),
        };
        LateTimeBody::Shell {
            centre_m: centre,
            front_m: f.max(0.0),
            rear_m: r.max(0.0),
            transverse_m: b.max(0.0),
            rear_shape: self.shell.rear_shape(t),
            thickness_m: self.shell.thickness(t),
            front_ellipticity: self.transverse_ellipticity(t),
            rear_ellipticity: self.rear_ellipticity(t),
            e_field: self.shell.params.e_field(),
        }
    }

    /// Ellipticity η(t) = δ(t)/b̄(t) of the front half's cross-section
    /// (clamped to ±0.9); the whole shell's when the rear rim's contrast
    /// is the front's.
    pub fn transverse_ellipticity(&self, t: f64) -> f64 {
        self.shell.half_ellipticity(t, Half::Front, &self.jets)
    }

    /// The same for the rear half.
    pub fn rear_ellipticity(&self, t: f64) -> f64 {
        self.shell.half_ellipticity(t, Half::Rear, &self.jets)
    }

    /// Rear over front extent along the laser axis at t (the seed's
    /// morphology measure: elongated rear shells at high intensity).
    pub fn rear_to_front_ratio(&self, t: f64) -> f64 {
        let (f, r, _) = self.shell.axes(t.min(self.breakup_time().unwrap_or(t)));
        r.max(0.0) / f.max(1e-12)
    }

    /// Shape κ of the rear half at t (1 with no rear cap or no rear shell).
    pub fn rear_shape(&self, t: f64) -> f64 {
        self.shell.rear_shape(t)
    }

    /// Wall thickness h = V / A, V = (4/3)πR0³ (m).
    pub fn thickness(&self, t: f64) -> f64 {
        self.shell.thickness(t)
    }

    /// The thinnest wall of `half`, q(t)·h (m): where it breaks
    /// ([`super::shell_wall`], [`Self::thinnest_wall_ratio`]).
    pub fn thinnest_wall(&self, t: f64, half: Half) -> f64 {
        self.shell.thinnest_wall(t, half)
    }

    /// q(t) of `half`, its pole's wall over the mean wall at t: the given
    /// q for a uniform or frozen wall; else the membrane's cap wall there
    /// (docs/late_time.md, "Uneven walls evolve"), clamped to [[`MIN_RATIO`],
    /// [`MAX_RATIO`]].
    ///
    /// [`MIN_RATIO`]: super::shell_wall::MIN_RATIO
    /// [`MAX_RATIO`]: super::shell_wall::MAX_RATIO
    pub fn thinnest_wall_ratio(&self, t: f64, half: Half) -> f64 {
        self.shell.thinnest_wall_ratio(t, half)
    }

    /// The pole of `half` at t on the uneven wall's membrane: its cap's
    /// wall over the mean wall, and its displacement from the uniform
    /// shell over R (negative: the pole lags); None for a uniform or
    /// frozen wall.
    pub fn pole_wall_state(&self, t: f64, half: Half) -> Option<(f64, f64)> {
        self.shell.pole_wall_state(t, half)
    }

    /// The time the shell ends as a drop (R back at R0), if it does not
    /// break up first.
    pub fn collapse_time(&self) -> f64 {
        self.shell.collapse_time()
    }

    /// When the transverse semi-axis is largest, t_max (s): the shell
    /// turns back after it.
    pub fn transverse_time_of_max(&self) -> f64 {
        self.shell.transverse_time_of_max()
    }

    /// The lobes' fractional mass excess −D(t) at their crest (0 without
    /// lobes): the share of extra mass the tension has drawn along the
    /// shell into them.
    pub fn lobe_mass_excess(&self, t: f64) -> f64 {
        self.shell.lobe_mass_excess(t)
    }

    /// The first time the lobes hold half again the mean mass per solid
    /// angle (|D| = 1/2), where the linear lobe model stops applying and
    /// the seed's "convexities" would begin; None if it does not happen
    /// before the shell ends.
    pub fn lobe_nonlinear_s(&self) -> Option<f64> {
        self.shell.lobe_nonlinear_s(self.breakup_time())
    }

    /// The same for the ℓ = 3 lobes (|D₃| = 1/2, Y₃ being 1 at its
    /// crests); None without them.
    pub fn l3_lobe_nonlinear_s(&self) -> Option<f64> {
        self.shell.l3_lobe_nonlinear_s(self.breakup_time())
    }
}

#[cfg(test)]
mod tests;
