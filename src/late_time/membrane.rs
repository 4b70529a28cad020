//! The axially symmetric liquid membrane of uneven wall, nonlinear: how a
//! thin pole lags, thickens and later thins under the shell's own surface
//! tension (the late-time model's "uneven walls evolve",
//! [`crate::late_time`]).
//!
//! The shell is a surface of revolution about the laser axis x with two
//! free faces, tension 2σ, no in-plane stiffness (a liquid sheet), no
//! viscosity, in vacuum: the thin-shell limit of docs/physics.md §7 without
//! its linearisation. Its meridian is N + 1 Lagrangian nodes, (x_i, r_i)
//! from the rear pole (i = 0, θ = 0 on +x) to the front pole (i = N),
//! both poles held on the axis. The energy is
//!
//! ```text
//! E = Σ_i ½ m_i (ẋ_i² + ṙ_i²) + 2σ Σ_j π (r_j + r_{j+1}) L_j
//! ```
//!
//! (frustum areas, L_j the segment length), and each node moves by
//! m_i ẍ_i = −∂E/∂x_i (velocity Verlet, which keeps E). The nodes start on
//! the sphere R0 at equal steps of θ, moving radially at v0, and carry the
//! mass of their stretch of θ (half a step either side), with mass per
//! solid angle μ̄·w(cos θ) (w of mean 1: the caller's wall).
//!
//! A wall is read over a material cap about each pole (the nodes within
//! [`CAP_RAD`] of the pole at the start): its mass over its area, over the
//! mean wall M/A. A liquid sheet has no tangential restoring force, so a
//! single node's neighbourhood drifts by a fixed share of the node
//! spacing whatever N is; the cap's mass over its area converges (a
//! test: a uniform wall's caps stay within 6e-3 of the mean over 8 µs
//! at N = 400, 2.1e-2 at N = 200).

/// Half-angle of the cap over which a pole's wall is read (rad): 6°.
pub const CAP_RAD: f64 = 6.0 * std::f64::consts::PI / 180.0;

/// One sample of the membrane: the poles, the equator and the caps' walls.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MembraneSample {
    /// Rear pole's x (m, > 0 while the pole is behind the centre).
    pub rear_pole_m: f64,
    /// Front pole's distance from the centre, −x (m).
    pub front_pole_m: f64,
    /// The equator's radius (the middle node's r, m).
    pub equator_m: f64,
    /// Rates of the three (m/s).
    pub rates_m_s: [f64; 3],
    /// The rear and the front caps' walls over the mean wall.
    pub wall_ratios: [f64; 2],
    /// Energy over the initial energy, minus 1 (the integrator's check).
    pub energy_drift: f64,
}

/// The membrane's history on a regular grid of times.
#[derive(Clone, Debug, PartialEq)]
pub struct Membrane {
    /// Sample spacing (s).
    pub sample_s: f64,
    samples: Vec<MembraneSample>,
}

/// The physical set-up: droplet radius R0 (m), density (kg/m³), surface
/// tension σ (N/m) and the initial radial speed v0 (m/s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MembraneSetup {
    /// R0 (m).
    pub radius_m: f64,
    /// ρ (kg/m³).
    pub density_kg_m3: f64,
    /// σ (N/m).
    pub surface_tension_n_m: f64,
    /// v0 (m/s).
    pub speed_m_s: f64,
}

/// Mutable state of the nodes.
struct Nodes {
    x: Vec<f64>,
    r: Vec<f64>,
    vx: Vec<f64>,
    vr: Vec<f64>,
    fx: Vec<f64>,
    fr: Vec<f64>,
    mass: Vec<f64>,
}

impl Membrane {
    /// Integrate the membrane of wall `wall(cos θ)` (mean 1 over the
    /// sphere; θ from the rear pole) with `segments` (even) steps of θ,
    /// time step `dt_s`, to `end_s`, sampling every `sample_s`; it stops
    /// early where the meridian folds (a radius below 0 or the poles
    /// crossing), keeping the samples so far.
    pub fn integrate(
        setup: MembraneSetup,
        wall: impl Fn(f64) -> f64,
        segments: usize,
        dt_s: f64,
        end_s: f64,
        sample_s: f64,
    ) -> Self {
        let n = segments.max(4) & !1;
        let mut nodes = Nodes::start(&setup, &wall, n);
        let caps = cap_masses(&setup, &wall, n);
        let e0 = nodes.energy(setup.surface_tension_n_m);
        let mass: f64 = nodes.mass.iter().sum();
        nodes.forces(setup.surface_tension_n_m);
        let every = (sample_s / dt_s).round().max(1.0) as usize;
        let steps = (end_s.max(0.0) / dt_s).ceil() as usize;
        let mut samples = Vec::with_capacity(steps / every + 2);
        for k in 0..=steps {
            if k % every == 0 {
                samples.push(nodes.sample(&setup, mass, caps, e0));
            }
            if k == steps || !nodes.step(setup.surface_tension_n_m, dt_s) {
                break;
            }
        }
        Membrane {
            sample_s: every as f64 * dt_s,
            samples,
        }
    }

    /// The sample at t, linearly interpolated (the last beyond the span).
    pub fn at(&self, t: f64) -> MembraneSample {
        let x = (t / self.sample_s).max(0.0);
        let k = x.floor() as usize;
        if k + 1 >= self.samples.len() {
            return *self.samples.last().expect("the initial sample");
        }
        let f = x - k as f64;
        let (a, b) = (self.samples[k], self.samples[k + 1]);
        let mix = |p: f64, q: f64| p + f * (q - p);
        MembraneSample {
            rear_pole_m: mix(a.rear_pole_m, b.rear_pole_m),
            front_pole_m: mix(a.front_pole_m, b.front_pole_m),
            equator_m: mix(a.equator_m, b.equator_m),
            rates_m_s: std::array::from_fn(|i| mix(a.rates_m_s[i], b.rates_m_s[i])),
            wall_ratios: std::array::from_fn(|i| mix(a.wall_ratios[i], b.wall_ratios[i])),
            energy_drift: mix(a.energy_drift, b.energy_drift),
        }
    }

    /// The end of the sampled span (s).
    pub fn end_s(&self) -> f64 {
        (self.samples.len() - 1) as f64 * self.sample_s
    }
}

/// ∫ w dΩ · μ̄ over [c_lo, c_hi] in cos θ (kg): 2π μ̄ ∫ w dc, Simpson.
fn mass_between(setup: &MembraneSetup, wall: &impl Fn(f64) -> f64, c_lo: f64, c_hi: f64) -> f64 {
    let mu = setup.density_kg_m3 * setup.radius_m.powi(3) / 3.0;
    let m = 64;
    let h = (c_hi - c_lo) / m as f64;
    let sum: f64 = (0..=m)
        .map(|i| {
            let weight = if i == 0 || i == m {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            weight * wall(c_lo + i as f64 * h).max(0.0)
        })
        .sum();
    2.0 * std::f64::consts::PI * mu * sum * h / 3.0
}

/// The material caps' masses (rear, front) and their node counts: the
/// nodes within [`CAP_RAD`] of each pole.
fn cap_masses(setup: &MembraneSetup, wall: &impl Fn(f64) -> f64, n: usize) -> ([f64; 2], usize) {
    let k = ((CAP_RAD / std::f64::consts::PI * n as f64).round() as usize).max(1);
    let c = (k as f64 * std::f64::consts::PI / n as f64).cos();
    (
        [
            mass_between(setup, wall, c, 1.0),
            mass_between(setup, wall, -1.0, -c),
        ],
        k,
    )
}

impl Nodes {
    /// Nodes on the sphere R0 at equal steps of θ, moving radially at v0,
    /// each with the mass of its half-steps either side.
    fn start(setup: &MembraneSetup, wall: &impl Fn(f64) -> f64, n: usize) -> Self {
        let step = std::f64::consts::PI / n as f64;
        let (r0, v0) = (setup.radius_m, setup.speed_m_s);
        let th = |i: usize| i as f64 * step;
        let mut nodes = Nodes {
            x: (0..=n).map(|i| r0 * th(i).cos()).collect(),
            r: (0..=n).map(|i| r0 * th(i).sin()).collect(),
            vx: (0..=n).map(|i| v0 * th(i).cos()).collect(),
            vr: (0..=n).map(|i| v0 * th(i).sin()).collect(),
            fx: vec![0.0; n + 1],
            fr: vec![0.0; n + 1],
            mass: (0..=n)
                .map(|i| {
                    let lo = (th(i) - 0.5 * step).max(0.0);
                    let hi = (th(i) + 0.5 * step).min(std::f64::consts::PI);
                    mass_between(setup, wall, hi.cos(), lo.cos())
                })
                .collect(),
        };
        for v in [&mut nodes.r, &mut nodes.vr] {
            v[0] = 0.0;
            v[n] = 0.0;
        }
        nodes
    }

    /// Surface area Σ π (r_j + r_{j+1}) L_j (m²): of all segments with
    /// `None`, else of the `k` segments next to the rear pole (`false`)
    /// or the front pole (`true`).
    fn area(&self, span: Option<(usize, bool)>) -> f64 {
        let n = self.x.len() - 1;
        let seg = |j: usize| {
            let (dx, dr) = (self.x[j + 1] - self.x[j], self.r[j + 1] - self.r[j]);
            std::f64::consts::PI * (self.r[j] + self.r[j + 1]) * dx.hypot(dr)
        };
        match span {
            None => (0..n).map(seg).sum(),
            Some((k, false)) => (0..k).map(seg).sum(),
            Some((k, true)) => (n - k..n).map(seg).sum(),
        }
    }

    /// Kinetic plus surface energy (J).
    fn energy(&self, sigma: f64) -> f64 {
        let kinetic: f64 = (0..self.x.len())
            .map(|i| 0.5 * self.mass[i] * (self.vx[i].powi(2) + self.vr[i].powi(2)))
            .sum();
        kinetic + 2.0 * sigma * self.area(None)
    }

    /// f = −∂(2σA)/∂(x, r); the poles' radial force is dropped (they stay
    /// on the axis).
    fn forces(&mut self, sigma: f64) {
        let n = self.x.len() - 1;
        self.fx.iter_mut().for_each(|f| *f = 0.0);
        self.fr.iter_mut().for_each(|f| *f = 0.0);
        let pi = std::f64::consts::PI;
        for j in 0..n {
            let (dx, dr) = (self.x[j + 1] - self.x[j], self.r[j + 1] - self.r[j]);
            let len = dx.hypot(dr).max(1e-30);
            let s = self.r[j] + self.r[j + 1];
            let gx = pi * s * dx / len;
            let (gr_b, gr_a) = (pi * len + pi * s * dr / len, pi * len - pi * s * dr / len);
            self.fx[j + 1] -= 2.0 * sigma * gx;
            self.fx[j] += 2.0 * sigma * gx;
            self.fr[j + 1] -= 2.0 * sigma * gr_b;
            self.fr[j] -= 2.0 * sigma * gr_a;
        }
        self.fr[0] = 0.0;
        self.fr[n] = 0.0;
    }

    /// One velocity-Verlet step; false once the meridian folds.
    fn step(&mut self, sigma: f64, dt: f64) -> bool {
        let kick = |nodes: &mut Nodes| {
            for i in 0..nodes.x.len() {
                nodes.vx[i] += 0.5 * dt * nodes.fx[i] / nodes.mass[i];
                nodes.vr[i] += 0.5 * dt * nodes.fr[i] / nodes.mass[i];
            }
        };
        kick(self);
        for i in 0..self.x.len() {
            self.x[i] += dt * self.vx[i];
            self.r[i] += dt * self.vr[i];
        }
        self.forces(sigma);
        kick(self);
        let n = self.x.len() - 1;
        self.r[1..n].iter().all(|r| *r > 0.0) && self.x[0] > self.x[n]
    }

    /// The sample now: poles, equator, rates and the caps' walls.
    fn sample(
        &self,
        setup: &MembraneSetup,
        mass: f64,
        (caps, k): ([f64; 2], usize),
        e0: f64,
    ) -> MembraneSample {
        let n = self.x.len() - 1;
        let mean = mass / self.area(None);
        let ratio = |cap: f64, front: bool| cap / self.area(Some((k, front))) / mean;
        MembraneSample {
            rear_pole_m: self.x[0],
            front_pole_m: -self.x[n],
            equator_m: self.r[n / 2],
            rates_m_s: [self.vx[0], -self.vx[n], self.vr[n / 2]],
            wall_ratios: [ratio(caps[0], false), ratio(caps[1], true)],
            energy_drift: self.energy(setup.surface_tension_n_m) / e0 - 1.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tin(v0: f64) -> MembraneSetup {
        MembraneSetup {
            radius_m: 24.5e-6,
            density_kg_m3: 6824.0,
            surface_tension_n_m: 0.55,
            speed_m_s: v0,
        }
    }

    /// A uniform wall stays a sphere on the oscillator R0 cos ωt + (v0/ω)
    /// sin ωt (ω² = 12σ/(ρR0³); to 2e-3 R0 at N = 400 over 8 µs), keeping
    /// its energy (1e-6), and uniform to second order in the step: the
    /// caps' largest departure from the mean over 8 µs (it comes at the
    /// end, as the shell falls back) is 6.1e-3 at N = 400 against 2.1e-2
    /// at N = 200: under 1e-2 and more than 3× smaller.
    #[test]
    fn a_uniform_membrane_is_the_oscillator() {
        let s = tin(10.57);
        let w = (12.0 * 0.55 / (6824.0 * s.radius_m.powi(3))).sqrt();
        let run = |n: usize| Membrane::integrate(s, |_| 1.0, n, 2e-9, 8e-6, 1e-7);
        let worst = |m: &Membrane| {
            (0..=80)
                .flat_map(|k| m.at(k as f64 * 1e-7).wall_ratios)
                .map(|q| (q - 1.0).abs())
                .fold(0.0, f64::max)
        };
        let m = run(400);
        assert!((m.end_s() - 8e-6).abs() < 1e-12, "{}", m.end_s());
        for k in 0..=80 {
            let t = k as f64 * 1e-7;
            let r = s.radius_m * (w * t).cos() + 10.57 / w * (w * t).sin();
            let p = m.at(t);
            for x in [p.rear_pole_m, p.front_pole_m, p.equator_m] {
                assert!((x - r).abs() < 2e-3 * s.radius_m, "t {t}: {x} against {r}");
            }
            assert!(p.energy_drift.abs() < 1e-6, "t {t}: {}", p.energy_drift);
        }
        let (fine, coarse) = (worst(&m), worst(&run(200)));
        eprintln!("uniform caps: worst {coarse} at N = 200, {fine} at N = 400");
        assert!(fine < 1e-2 && coarse > 3.0 * fine, "{coarse} {fine}");
    }

    /// Small uneven walls are the linear ℓ = 2 shape mode of
    /// [`super::super::shell_lobes`] (an independent solution, RK4 on the
    /// linearised equations): with w = 1 − D·P₂(cos θ), D = 0.02, the rear
    /// pole's and the equator's displacements from the uniform shell are
    /// δ and −δ/2 of that mode from 1 to 6 µs, to 1.7 % and 0.9 % of δ
    /// (bound 3 %): the membrane's own nonlinearity is of order D = 2 %.
    #[test]
    fn small_uneven_walls_are_the_linear_l2_mode() {
        use super::super::shell_lobes::ShellMode;
        let (s, d) = (tin(10.57), 0.02);
        let w = (12.0 * 0.55 / (6824.0 * s.radius_m.powi(3))).sqrt();
        let base = |t: f64| {
            let (c, sn) = ((w * t).cos(), (w * t).sin());
            (
                s.radius_m * c + 10.57 / w * sn,
                -s.radius_m * w * sn + 10.57 * c,
            )
        };
        let wall = |c: f64| 1.0 - d * 0.5 * (3.0 * c * c - 1.0);
        let m = Membrane::integrate(s, wall, 400, 5e-9, 6e-6, 5e-8);
        let mode = ShellMode::integrate(2, w, base, [0.0, 0.0, d, 0.0], 6e-6, 1e-9);
        for k in 2..=12 {
            let t = k as f64 * 0.5e-6;
            let (r, delta) = (base(t).0, mode.at(t)[0]);
            let p = m.at(t);
            let (rear, equator) = (p.rear_pole_m - r, p.equator_m - r);
            assert!(delta < 0.0, "{delta}");
            assert!(
                (rear - delta).abs() < 0.03 * delta.abs(),
                "t {t}: {rear} {delta}"
            );
            assert!(
                (equator + 0.5 * delta).abs() < 0.03 * delta.abs(),
                "t {t}: {equator} {delta}"
            );
        }
    }

    /// The caps read the initial wall: w = 1 − 0.3 cos θ gives the rear
    /// cap (1 − 0.3·(1 + cos 6°)/2)/1 ≈ 0.70 and the front 1.30 (1e-3).
    #[test]
    fn the_caps_read_the_initial_wall() {
        let m = Membrane::integrate(tin(10.0), |c| 1.0 - 0.3 * c, 400, 2e-9, 0.0, 1e-7);
        let [rear, front] = m.at(0.0).wall_ratios;
        let c6 = CAP_RAD.cos();
        let expect = 1.0 - 0.3 * (1.0 + c6) / 2.0;
        assert!((rear - expect).abs() < 1e-3, "{rear} {expect}");
        assert!((front - (2.0 - expect)).abs() < 1e-3, "{front}");
    }
}
