//! The solver: configuration, one time step, failure checks.
//!
//! A step (kick–drift–kick, one rate evaluation per step, second order):
//!
//! ```text
//! v½ = vⁿ + aⁿ dt/2,  ρ½ = ρⁿ + ρ̇ⁿ dt/2,  e½ = eⁿ + ėⁿ dt/2        (kick)
//! xⁿ⁺¹ = xⁿ + v½ dt                                               (drift)
//! predicted (v, ρ, e) = half-step values + rateⁿ dt/2 → rateⁿ⁺¹        (evaluate)
//! vⁿ⁺¹ = v½ + aⁿ⁺¹ dt/2,  ρⁿ⁺¹ = ρ½ + ρ̇ⁿ⁺¹ dt/2,  eⁿ⁺¹ = e½ + ėⁿ⁺¹ dt/2 (kick)
//! ```
//!
//! The evaluation is a fixed sequence of stages, each a function of plain
//! slices: EOS → halo (ghost) exchange → neighbour search over locals and
//! ghosts → gradients (MUSCL only) → gradient halo exchange → pair rates.
//! The solver owns only scratch memory and its configuration; there is no
//! global mutable state, no I/O and no clock.

use super::axisymmetric::{add_hoop_terms, break_hoops, reflect_across_the_axis, ring_radius};
use super::boundary::GhostTransform;
use super::boundary::{Boundary, Ghosts, build_ghosts, wrap_periodic};
use super::density::initial_summation_scale;
pub use super::density::{DensityModel, WHOLE_SUPPORT};
pub use super::error::SolverError;
use super::fracture::{TensileStrength, updated_loading_rate};
use super::geometry::Geometry;
use super::geometry::set_smoothing_lengths;
use super::kernel::{Dimension, Kernel, SUPPORT};
use super::neighbors::{ListKind, NeighbourList, build_neighbour_list};
pub use super::numerics::Numerics;
use super::particles::Particles;
use super::rates::{
    Gradients, PairFields, PairLoop, PairParticle, ParticleRates, gradients, summation_density,
};
use crate::materials::eos::{EquationOfState, Material};
use glam::DVec3;
use rayon::prelude::*;
use std::collections::HashSet;
use std::sync::atomic::{AtomicBool, Ordering};

/// Everything that defines a run: the space, the numerics, fracture, the
/// boundaries and the materials.
#[derive(Clone, Debug)]
pub struct SolverConfig {
    /// Spatial dimension.
    pub dimension: Dimension,
    /// The numerical method.
    pub numerics: Numerics,
    /// Pair fracture at −σ(ε̇) (None: the material carries any tension).
    pub fracture: Option<TensileStrength>,
    /// Mirror and periodic boundaries (free surface elsewhere).
    pub boundaries: Vec<Boundary>,
    /// Particles outside [min, max] stop the run.
    pub domain: Option<(DVec3, DVec3)>,
    /// Rotational symmetry about the x axis (`dimension` must be 2): x = z,
    /// y = r, each particle a ring of true mass ([`Geometry::Axisymmetric`]).
    pub axisymmetric: bool,
    /// Material table indexed by `Particles::material`.
    pub materials: Vec<Material>,
}

impl SolverConfig {
    /// The default numerics ([`Numerics::default`]; also those of a scene
    /// without `numerics`), no fracture, no boundaries.
    pub fn new(dimension: Dimension, materials: Vec<Material>) -> Self {
        SolverConfig {
            dimension,
            numerics: Numerics::default(),
            fracture: None,
            boundaries: Vec::new(),
            domain: None,
            axisymmetric: false,
            materials,
        }
    }

    /// The geometry the particles live in (Cartesian in `dimension`; the
    /// seam where a reduced geometry will plug in, [`Geometry`]).
    pub fn geometry(&self) -> Geometry {
        if self.axisymmetric {
            Geometry::Axisymmetric
        } else {
            Geometry::Cartesian(self.dimension)
        }
    }

    /// The boundaries the ghosts are made for: the configured ones, and in
    /// r–z the axis r = 0 as a mirror (a ring's image across the axis is
    /// itself: v_r → −v_r, same ρ, P, A; García-Senz et al. 2009, §3).
    pub fn ghost_boundaries(&self) -> Vec<Boundary> {
        let mut b = self.boundaries.clone();
        if self.axisymmetric {
            b.push(Boundary::Mirror {
                axis: super::boundary::Axis::Y,
                position: 0.0,
            });
        }
        b
    }
}

/// Scratch owned by the solver between evaluations.
#[derive(Default)]
struct Scratch {
    ghosts: Ghosts,
    neighbours: NeighbourList,
    rates: Vec<ParticleRates>,
    /// Local positions and smoothing lengths when the list was built.
    list_position: Vec<DVec3>,
    list_smoothing_length: Vec<f64>,
    /// Skin of the current list (m).
    skin: f64,
    /// Number of neighbour-list builds so far.
    list_builds: u64,
    /// One flag per list entry: the pair's tensile connection is broken.
    broken_flags: Vec<AtomicBool>,
    /// r–z: the radius at which each ring's hoop connection broke (P ≤
    /// −σ(ε̇), or any tension past the spinodal; infinite while intact);
    /// one per local, kept from step to step (`axisymmetric::ring_radius`).
    hoop_break_radius: Vec<f64>,
    /// Every broken pair so far (survives list rebuilds; broken is for good).
    broken_pairs: HashSet<PairKey>,
    /// Distinct ghost transforms seen, so a ghost pair has a stable key.
    transforms: Vec<GhostTransform>,
}

/// A pair's identity across list rebuilds: (local i, local j or the ghost's
/// source, ghost transform id or `LOCAL`).
type PairKey = (u32, u32, u16);
const LOCAL: u16 = u16::MAX;

impl Scratch {
    /// A Verlet list built with skin δ holds every pair with r < 2h_ij as
    /// long as 2·max|Δx_i| + 2·max(Δh_i)₊ ≤ δ (ghosts are isometric images of
    /// their sources, so the bound covers them too).
    fn list_is_valid(&self, position: &[DVec3], h: &[f64]) -> bool {
        if self.list_position.len() != position.len() {
            return false;
        }
        let (dx, dh) = (0..position.len())
            .into_par_iter()
            .map(|i| {
                (
                    (position[i] - self.list_position[i]).length(),
                    (h[i] - self.list_smoothing_length[i]).max(0.0),
                )
            })
            .reduce(|| (0.0, 0.0), |a, b| (a.0.max(b.0), a.1.max(b.1)));
        2.0 * dx + 2.0 * dh <= self.skin
    }

    /// The key of list entry j of local i.
    fn key(&self, i: usize, j: usize, n: usize) -> PairKey {
        if j < n {
            (i.min(j) as u32, i.max(j) as u32, LOCAL)
        } else {
            let k = j - n;
            let t = self.ghosts.transform[k];
            let id = self
                .transforms
                .iter()
                .position(|u| *u == t)
                .expect("transform registered") as u16;
            (i as u32, self.ghosts.source[k], id)
        }
    }

    /// Locals within two supports of a seed: the seeds, their neighbours
    /// and those neighbours' neighbours in the current list (a ghost counts
    /// as its source).
    fn within_two_supports(&self, seeds: &[bool], n: usize) -> Vec<bool> {
        let nl = &self.neighbours;
        let source = |j: u32| {
            let j = j as usize;
            if j < n {
                j
            } else {
                self.ghosts.source[j - n] as usize
            }
        };
        let hop = |marked: &[bool]| {
            let mut out = marked.to_vec();
            for i in 0..n.min(nl.offsets.len().saturating_sub(1)) {
                for &j in nl.of(i) {
                    let j = source(j);
                    if marked[i] || marked[j] {
                        out[i] = true;
                        out[j] = true;
                    }
                }
            }
            out
        };
        if !seeds.iter().any(|&s| s) {
            return vec![false; n];
        }
        hop(&hop(seeds))
    }

    /// Move the flags of the current list into the persistent set.
    fn harvest_broken(&mut self, n: usize) {
        if !self.broken_flags.iter().any(|b| b.load(Ordering::Relaxed)) {
            return;
        }
        for i in 0..self.neighbours.offsets.len().saturating_sub(1) {
            for (k, &j) in self.neighbours.of(i).iter().enumerate() {
                if self.broken_flags[self.neighbours.offsets[i] + k].load(Ordering::Relaxed) {
                    let key = self.key(i, j as usize, n);
                    self.broken_pairs.insert(key);
                }
            }
        }
    }

    /// Rebuild ghosts and the neighbour list with a fresh skin.
    fn rebuild(&mut self, cfg: &SolverConfig, position: &[DVec3], h: &[f64]) {
        let n = position.len();
        self.harvest_broken(self.list_position.len());
        let h_max = h.iter().cloned().fold(0.0, f64::max);
        self.skin = cfg.numerics.neighbour_skin * h_max;
        self.ghosts = build_ghosts(
            position,
            &cfg.ghost_boundaries(),
            SUPPORT * h_max + self.skin,
        );
        let g = &self.ghosts;
        let mut all_position = position.to_vec();
        all_position.extend_from_slice(&g.position);
        let mut all_h = h.to_vec();
        all_h.extend(g.source.iter().map(|&k| h[k as usize]));
        self.neighbours = build_neighbour_list(
            &all_position,
            &all_h,
            position.len(),
            cfg.dimension,
            self.skin,
            ListKind::Half,
        );
        self.list_position = position.to_vec();
        self.list_smoothing_length = h.to_vec();
        self.list_builds += 1;
        for t in &self.ghosts.transform {
            if !self.transforms.contains(t) {
                self.transforms.push(*t);
            }
        }
        self.broken_flags = if cfg.fracture.is_none() && self.broken_pairs.is_empty() {
            Vec::new()
        } else {
            let nl = &self.neighbours;
            (0..n)
                .flat_map(|i| nl.of(i).iter().map(move |&j| (i, j as usize)))
                .map(|(i, j)| AtomicBool::new(self.broken_pairs.contains(&self.key(i, j, n))))
                .collect()
        };
    }

    /// Number of distinct pairs broken so far: the persistent set plus the
    /// pairs flagged in the live list since its build.
    fn broken_pair_count(&self) -> usize {
        let n = self.list_position.len();
        let mut fresh = 0;
        for i in 0..n {
            for (k, &j) in self.neighbours.of(i).iter().enumerate() {
                let flagged = self.broken_flags.get(self.neighbours.offsets[i] + k);
                if flagged.is_some_and(|b| b.load(Ordering::Relaxed))
                    && !self.broken_pairs.contains(&self.key(i, j as usize, n))
                {
                    fresh += 1;
                }
            }
        }
        self.broken_pairs.len() + fresh
    }
}

/// A running simulation: the state, the clock and the solver scratch.
pub struct Simulation {
    /// The particle state.
    pub particles: Particles,
    /// Simulated time (s).
    pub time_s: f64,
    /// Steps taken.
    pub steps: u64,
    /// Number of EOS evaluations where a guard was active.
    pub eos_guard_hits: u64,
    /// The step count when a guard was first active (None: never).
    pub eos_guard_first_step: Option<u64>,
    config: SolverConfig,
    pair_loop: PairLoop,
    /// Per-material constants the pair loop reads, by material index.
    constants: Vec<MaterialConstants>,
    /// `DensityModel::InteriorSummation`: c_i of each particle that takes
    /// ρ_i = c_i ρ^sum_i, None for those on continuity (empty otherwise).
    summation_scale: Vec<Option<f64>>,
    scratch: Scratch,
}

/// What the pair loop needs of a material besides its EOS.
#[derive(Clone, Copy, Debug)]
struct MaterialConstants {
    /// Us–up slope s.
    shock_slope: f64,
    /// Reference sound speed for crack-face release (m/s).
    release_speed: f64,
    /// Density below which it holds no tension (kg/m³).
    spinodal_density: f64,
    /// Carries tension at all (a liquid, not a gas).
    holds_tension: bool,
}

impl MaterialConstants {
    fn of(m: &Material) -> Self {
        MaterialConstants {
            shock_slope: m.shock_slope(),
            release_speed: match m {
                Material::MieGruneisen(mg) => mg.c0,
                Material::IdealGas(_) => 0.0,
            },
            spinodal_density: m.spinodal_density(),
            holds_tension: matches!(m, Material::MieGruneisen(_)),
        }
    }
}

/// Mass, momentum and total energy of the local particles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConservedTotals {
    /// Σ m (kg).
    pub mass: f64,
    /// Σ m v (kg m/s).
    pub momentum: DVec3,
    /// Σ m |v| (kg m/s), the scale for momentum drift.
    pub momentum_scale: f64,
    /// Σ m (e + v²/2) (J).
    pub energy: f64,
}

/// Borrowed particle state handed to one rate evaluation.
struct StateView<'a> {
    position: &'a [DVec3],
    velocity: &'a [DVec3],
    density: &'a [f64],
    energy: &'a [f64],
    mass: &'a [f64],
    smoothing_length: &'a [f64],
    material: &'a [u16],
    loading_rate: &'a [f64],
}

impl<'a> StateView<'a> {
    fn of(p: &'a Particles) -> Self {
        StateView {
            position: &p.position,
            velocity: &p.velocity,
            density: &p.density,
            energy: &p.specific_energy,
            mass: &p.mass,
            smoothing_length: &p.smoothing_length,
            material: &p.material,
            loading_rate: &p.loading_rate,
        }
    }
}

/// Half kick: v += a·dt, e += ė·dt and (continuity model) ρ += ρ̇·dt.
fn kick(p: &mut Particles, rates: &[ParticleRates], dt: f64, density: bool) {
    p.velocity
        .par_iter_mut()
        .zip(rates)
        .for_each(|(v, r)| *v += r.acceleration * dt);
    p.specific_energy
        .par_iter_mut()
        .zip(rates)
        .for_each(|(e, r)| *e += r.energy_rate * dt);
    if density {
        p.density
            .par_iter_mut()
            .zip(rates)
            .for_each(|(d, r)| *d += r.density_rate * dt);
    }
}

impl Simulation {
    /// Set up a run and evaluate the initial rates.
    pub fn new(config: SolverConfig, particles: Particles) -> Result<Self, SolverError> {
        let pair_loop = PairLoop {
            kernel: Kernel::new(config.numerics.kernel, config.geometry().kernel_dimension()),
            reconstruction: config.numerics.reconstruction,
            impedance: config.numerics.impedance,
            correction: config.numerics.gradient_correction,
            strong_compression_fallback: config.numerics.strong_compression_fallback,
            fracture: config.fracture.clone(),
        };
        let constants = config.materials.iter().map(MaterialConstants::of).collect();
        let mut sim = Simulation {
            particles,
            time_s: 0.0,
            steps: 0,
            eos_guard_hits: 0,
            eos_guard_first_step: None,
            config,
            pair_loop,
            constants,
            summation_scale: Vec::new(),
            scratch: Scratch::default(),
        };
        sim.check_state()?;
        let ev = evaluate(
            &sim.config,
            &sim.pair_loop,
            &sim.constants,
            &StateView::of(&sim.particles),
            &[],
            &mut sim.scratch,
        );
        if sim.config.numerics.density == DensityModel::InteriorSummation {
            sim.summation_scale = initial_summation_scale(
                &sim.particles.density,
                ev.density.as_deref().unwrap_or_default(),
            );
        }
        sim.absorb(ev);
        Ok(sim)
    }

    /// Particles that take their density from summation
    /// (`DensityModel::InteriorSummation`; all with `Summation`, none with
    /// `Continuity`).
    pub fn summation_particles(&self) -> usize {
        match self.config.numerics.density {
            DensityModel::Continuity => 0,
            DensityModel::Summation => self.particles.len(),
            DensityModel::InteriorSummation => {
                self.summation_scale.iter().filter(|c| c.is_some()).count()
            }
        }
    }

    /// Keep an evaluation's rates, guard count and (summation) densities.
    fn absorb(&mut self, ev: Evaluation) {
        self.scratch.rates = ev.rates;
        self.eos_guard_hits += ev.guard_hits;
        if ev.guard_hits > 0 && self.eos_guard_first_step.is_none() {
            self.eos_guard_first_step = Some(self.steps);
        }
        match (self.config.numerics.density, ev.density) {
            (DensityModel::Summation, Some(d)) => self.particles.density = d,
            (DensityModel::InteriorSummation, Some(d)) => {
                for (k, c) in self.summation_scale.iter_mut().enumerate() {
                    if ev.continuity_needed[k] {
                        *c = None;
                    }
                    if let Some(c) = c {
                        self.particles.density[k] = *c * d[k];
                    }
                }
            }
            _ => {}
        }
    }

    /// The configuration.
    pub fn config(&self) -> &SolverConfig {
        &self.config
    }

    /// Directed pairs within the kernel support at the last evaluation.
    pub fn pair_count(&self) -> usize {
        self.scratch
            .rates
            .iter()
            .map(|r| r.neighbours as usize)
            .sum()
    }

    /// r–z: rings whose hoop connection has broken (0 in Cartesian space).
    pub fn broken_hoops(&self) -> usize {
        self.scratch
            .hoop_break_radius
            .iter()
            .filter(|r| r.is_finite())
            .count()
    }

    /// Number of distinct particle pairs whose tensile connection has broken.
    pub fn broken_pairs(&self) -> usize {
        self.scratch.broken_pair_count()
    }

    /// Remove the particles with `keep[i] == false` (e.g. ablated material
    /// leaving the simulation). Broken-pair records follow the renumbering;
    /// the neighbour list is rebuilt at the next evaluation. Returns the
    /// removed mass (kg) and total energy Σ m (e + v²/2) (J).
    pub fn remove_particles(&mut self, keep: &[bool]) -> (f64, f64) {
        let p = &mut self.particles;
        let (mut mass, mut energy) = (0.0, 0.0);
        let mut new_index = vec![u32::MAX; p.len()];
        let mut next = 0u32;
        for i in 0..p.len() {
            if keep[i] {
                new_index[i] = next;
                next += 1;
            } else {
                mass += p.mass[i];
                energy += p.mass[i] * (p.specific_energy[i] + 0.5 * p.velocity[i].length_squared());
            }
        }
        if next as usize == p.len() {
            return (0.0, 0.0);
        }
        if !self.summation_scale.is_empty() {
            let removed: Vec<bool> = keep.iter().map(|k| !k).collect();
            let near = self.scratch.within_two_supports(&removed, p.len());
            for (c, near) in self.summation_scale.iter_mut().zip(near) {
                if near {
                    *c = None;
                }
            }
            super::particles::retain_by(&mut self.summation_scale, keep);
        }
        if self.scratch.hoop_break_radius.len() == keep.len() {
            super::particles::retain_by(&mut self.scratch.hoop_break_radius, keep);
        }
        self.scratch
            .harvest_broken(self.scratch.list_position.len());
        p.retain(keep);
        let mut rates = std::mem::take(&mut self.scratch.rates);
        super::particles::retain_by(&mut rates, keep);
        self.scratch.rates = rates;
        self.scratch.broken_pairs = self
            .scratch
            .broken_pairs
            .iter()
            .filter_map(|&(a, b, t)| {
                let (na, nb) = (new_index[a as usize], new_index[b as usize]);
                (na != u32::MAX && nb != u32::MAX).then(|| {
                    if t == LOCAL {
                        (na.min(nb), na.max(nb), t)
                    } else {
                        (na, nb, t)
                    }
                })
            })
            .collect();
        self.scratch.list_position.clear();
        self.scratch.broken_flags.clear();
        (mass, energy)
    }

    /// How many times the neighbour list has been built.
    pub fn neighbour_list_builds(&self) -> u64 {
        self.scratch.list_builds
    }

    /// Rates of the last evaluation (at the current state).
    pub fn rates(&self) -> &[ParticleRates] {
        &self.scratch.rates
    }

    /// Pressure of each particle at the current state (Pa).
    pub fn pressures(&self) -> Vec<f64> {
        let p = &self.particles;
        (0..p.len())
            .into_par_iter()
            .map(|i| {
                self.config.materials[p.material[i] as usize]
                    .state(p.density[i], p.specific_energy[i])
                    .pressure
            })
            .collect()
    }

    /// Conserved totals of the current state.
    pub fn totals(&self) -> ConservedTotals {
        let p = &self.particles;
        let mut t = ConservedTotals {
            mass: 0.0,
            momentum: DVec3::ZERO,
            momentum_scale: 0.0,
            energy: 0.0,
        };
        for i in 0..p.len() {
            let (m, v) = (p.mass[i], p.velocity[i]);
            t.mass += m;
            t.momentum += v * m;
            t.momentum_scale += m * v.length();
            t.energy += m * (p.specific_energy[i] + 0.5 * v.length_squared());
        }
        t
    }

    /// The stable time step at the current state (s) and its limiting particle:
    /// min over i of C h_i / v_sig,i, 0.25 sqrt(h_i/|a_i|) and 0.05 ρ_i/|ρ̇_i|
    /// (docs/physics.md §1.6).
    pub fn stable_time_step(&self) -> (f64, usize) {
        let p = &self.particles;
        let cfl = self.config.numerics.cfl;
        self.scratch
            .rates
            .par_iter()
            .enumerate()
            .map(|(i, r)| {
                let h = p.smoothing_length[i];
                let mut dt = cfl * h / r.signal_speed.max(f64::MIN_POSITIVE);
                let a = r.acceleration.length();
                if a > 0.0 {
                    dt = dt.min(0.25 * (h / a).sqrt());
                }
                if r.density_rate != 0.0 {
                    dt = dt.min(0.05 * p.density[i] / r.density_rate.abs());
                }
                (dt, i)
            })
            .reduce(
                || (f64::INFINITY, usize::MAX),
                |a, b| if b.0 < a.0 { b } else { a },
            )
    }

    /// Take one step of at most `dt_max_s`. Returns the step taken (s).
    pub fn step(&mut self, dt_max_s: f64) -> Result<f64, SolverError> {
        let (dt_stable, limiter) = self.stable_time_step();
        let dt = dt_stable.min(dt_max_s);
        if !(dt >= self.config.numerics.dt_floor_s) && dt_stable < dt_max_s {
            return Err(SolverError::TimeStepCollapse {
                step: self.steps,
                dt_s: dt,
                floor_s: self.config.numerics.dt_floor_s,
                particle: limiter,
            });
        }
        let half = 0.5 * dt;
        let old = std::mem::take(&mut self.scratch.rates);
        let summation = self.config.numerics.density == DensityModel::Summation;
        let p = &mut self.particles;
        kick(p, &old, half, !summation);
        p.position
            .par_iter_mut()
            .zip(&p.velocity)
            .for_each(|(x, v)| *x += *v * dt);
        wrap_periodic(&mut p.position, &self.config.boundaries);
        if self.config.axisymmetric {
            reflect_across_the_axis(p);
        }
        // Predicted state for the evaluation at the new positions.
        let mut predicted = p.clone();
        kick(&mut predicted, &old, half, !summation);
        set_smoothing_lengths(
            &mut predicted,
            self.config.geometry(),
            &self.config.numerics,
            &holds_tension(&self.constants),
            &self.scratch.hoop_break_radius,
        );
        p.smoothing_length.clone_from(&predicted.smoothing_length);
        let ev = evaluate(
            &self.config,
            &self.pair_loop,
            &self.constants,
            &StateView::of(&predicted),
            &self.summation_scale,
            &mut self.scratch,
        );
        // Final kick with the new rates; loading rates for the fracture strength.
        kick(&mut self.particles, &ev.rates, half, !summation);
        let p = &mut self.particles;
        p.loading_rate
            .par_iter_mut()
            .enumerate()
            .for_each(|(i, lr)| {
                *lr = updated_loading_rate(
                    *lr,
                    ev.rates[i].density_rate,
                    p.density[i],
                    ev.pressure[i],
                )
            });
        self.absorb(ev);
        set_smoothing_lengths(
            &mut self.particles,
            self.config.geometry(),
            &self.config.numerics,
            &holds_tension(&self.constants),
            &self.scratch.hoop_break_radius,
        );
        self.steps += 1;
        self.time_s += dt;
        self.check_state()?;
        Ok(dt)
    }

    /// Step until `t_end_s` is reached exactly.
    pub fn advance_to(&mut self, t_end_s: f64) -> Result<(), SolverError> {
        self.advance_to_observed(t_end_s, |_| {})
    }

    /// [`Self::advance_to`], calling `after_step` after each step (progress).
    pub fn advance_to_observed(
        &mut self,
        t_end_s: f64,
        mut after_step: impl FnMut(&Simulation),
    ) -> Result<(), SolverError> {
        while self.time_s < t_end_s {
            let remaining = t_end_s - self.time_s;
            if remaining <= 1e-12 * t_end_s.abs() {
                self.time_s = t_end_s;
                break;
            }
            self.step(remaining)?;
            after_step(self);
        }
        Ok(())
    }

    /// NaN, ρ ≤ 0, e < 0 (beyond the material's round-off tolerance), and
    /// domain checks on every particle; the first offender is reported.
    fn check_state(&self) -> Result<(), SolverError> {
        let p = &self.particles;
        let step = self.steps;
        let bad = (0..p.len())
            .into_par_iter()
            .find_first(|&i| self.particle_error(i).is_some());
        match bad {
            None => Ok(()),
            Some(i) => Err(self.particle_error(i).unwrap_or(SolverError::NonFinite {
                step,
                particle: i,
                quantity: "state",
                value: f64::NAN,
            })),
        }
    }

    fn particle_error(&self, i: usize) -> Option<SolverError> {
        let p = &self.particles;
        let step = self.steps;
        let (x, v, rho, e) = (
            p.position[i],
            p.velocity[i],
            p.density[i],
            p.specific_energy[i],
        );
        let nonfinite = |quantity: &'static str, value: f64| SolverError::NonFinite {
            step,
            particle: i,
            quantity,
            value,
        };
        for (name, val) in [
            ("x", x.x),
            ("y", x.y),
            ("z", x.z),
            ("vx", v.x),
            ("vy", v.y),
            ("vz", v.z),
        ] {
            if !val.is_finite() {
                return Some(nonfinite(name, val));
            }
        }
        if !rho.is_finite() {
            return Some(nonfinite("density", rho));
        }
        if !e.is_finite() {
            return Some(nonfinite("specific internal energy", e));
        }
        if rho <= 0.0 {
            return Some(SolverError::NegativeDensity {
                step,
                particle: i,
                value: rho,
            });
        }
        let material = &self.config.materials[p.material[i] as usize];
        if e < -negative_energy_tolerance(material) {
            return Some(SolverError::NegativeEnergy {
                step,
                particle: i,
                position_m: x.to_array(),
                value: e,
            });
        }
        if let Some((lo, hi)) = self.config.domain
            && (x.cmplt(lo).any() || x.cmpgt(hi).any())
        {
            return Some(SolverError::LeftDomain {
                step,
                particle: i,
                x: x.x,
                y: x.y,
                z: x.z,
            });
        }
        None
    }
}

/// How far below zero e may go before it counts as negative (below 0 K):
/// for Mie–Grüneisen e is measured from the reference state at T0, so the
/// floor is −Cv·T0 (a released tension state recompresses slightly below
/// e = 0 without leaving physics); for an ideal gas exactly 0.
fn negative_energy_tolerance(m: &Material) -> f64 {
    match m {
        Material::IdealGas(_) => 0.0,
        Material::MieGruneisen(mg) => -mg.minimum_specific_energy(),
    }
}

/// Whether each material (by index) holds tension.
fn holds_tension(constants: &[MaterialConstants]) -> Vec<bool> {
    constants.iter().map(|c| c.holds_tension).collect()
}

/// What one evaluation produces.
struct Evaluation {
    rates: Vec<ParticleRates>,
    guard_hits: u64,
    /// Summation densities ρ^sum of the locals (the summation models).
    density: Option<Vec<f64>>,
    /// `InteriorSummation`: locals whose support (or a neighbour's) holds a
    /// broken pair, a particle past the spinodal or one whose EOS state is
    /// guarded (past the compression clamp or at the sound-speed floor;
    /// docs/numerics.md, "Density") (empty otherwise).
    continuity_needed: Vec<bool>,
    /// Pressures of the locals at the evaluated state (Pa).
    pressure: Vec<f64>,
}

/// One rate evaluation, in fixed stages: halo exchange of positions →
/// neighbour search over locals + ghosts → (summation density) → EOS →
/// halo exchange of fields → gradients → gradient halo exchange → pair rates.
fn evaluate(
    cfg: &SolverConfig,
    pair_loop: &PairLoop,
    constants: &[MaterialConstants],
    s: &StateView,
    summation_scale: &[Option<f64>],
    scratch: &mut Scratch,
) -> Evaluation {
    let n = s.position.len();
    // Stages 1–2: halo exchange of positions and neighbour search over
    // locals + ghosts, reusing the Verlet list while it is valid.
    if !scratch.list_is_valid(s.position, s.smoothing_length) {
        scratch.rebuild(cfg, s.position, s.smoothing_length);
    }
    if cfg.axisymmetric && scratch.hoop_break_radius.len() != n {
        scratch.hoop_break_radius = vec![f64::INFINITY; n];
    }
    let g = &scratch.ghosts;
    let geometry = cfg.geometry();
    let break_radius = &scratch.hoop_break_radius;
    let mut records: Vec<PairParticle> = (0..n)
        .into_par_iter()
        .map(|i| PairParticle {
            ring: geometry.ring(ring_radius(s.position[i], break_radius.get(i))),
            position: s.position[i],
            velocity: s.velocity[i],
            density: s.density[i],
            mass: s.mass[i],
            smoothing_length: s.smoothing_length[i],
            shock_slope: constants[s.material[i] as usize].shock_slope,
            loading_rate: s.loading_rate[i],
            ..Default::default()
        })
        .collect();
    // A ghost carries its source's state. Its `ring` is that of where it
    // stands (times its source's broken-hoop share r_b/r, 1 while whole):
    // across the r–z axis 2π y < 0, so that the pair weight r̄_ij
    // (odd in y, as r is across the axis) keeps the pair sum
    // 2 Σ_j A_j r̄_ij ∇_i W_ij = ê_r up to the axis, and a uniform P at rest
    // stays at rest (with |x| the first rows were pushed out, ρ 15 % low).
    let ghost_image = |records: &[PairParticle], k: usize| {
        let (t, src) = (g.transform[k], records[g.source[k] as usize]);
        let position = t.position(src.position);
        PairParticle {
            position,
            velocity: t.vector(src.velocity),
            ring: geometry.ring(position) * src.ring / geometry.ring(src.position),
            ..src
        }
    };
    let images: Vec<PairParticle> = (0..g.len()).map(|k| ghost_image(&records, k)).collect();
    records.extend(images);
    // Stage 3: density (summation models only).
    let model = cfg.numerics.density;
    let summed = (model != DensityModel::Continuity).then(|| {
        let mut d = summation_density(
            &pair_loop.kernel,
            &PairFields {
                n_local: n,
                particles: &records,
            },
            &scratch.neighbours,
        );
        if geometry == Geometry::Axisymmetric {
            // Σ m W is the areal density η = 2π r ρ.
            d.iter_mut().zip(&records).for_each(|(d, r)| *d /= r.ring);
        }
        d
    });
    // Stage 4: EOS on locals.
    let guarded: Vec<bool> = records[..n]
        .par_iter_mut()
        .enumerate()
        .map(|(i, r)| {
            if let Some(d) = &summed {
                match model {
                    DensityModel::InteriorSummation => {
                        if let Some(Some(c)) = summation_scale.get(i) {
                            r.density = c * d[i];
                        }
                    }
                    _ => r.density = d[i],
                }
            }
            r.sph_density = r.density * r.ring;
            r.inv_density = 1.0 / r.sph_density;
            let st = cfg.materials[s.material[i] as usize].state(r.density, s.energy[i]);
            r.pressure = st.pressure;
            r.sound_speed = st.sound_speed;
            let k = &constants[s.material[i] as usize];
            r.release_impedance = r.density * st.sound_speed.max(k.release_speed);
            r.cavitated = r.density < k.spinodal_density;
            r.holds_tension = k.holds_tension;
            st.guarded
        })
        .collect();
    let guard_hits = guarded.iter().filter(|g| **g).count() as u64;
    // Stage 5: halo exchange of the fields.
    for k in 0..g.len() {
        records[n + k] = ghost_image(&records, k);
    }
    let fields = PairFields {
        n_local: n,
        particles: &records,
    };
    // Stages 6–7: gradients and their halo exchange.
    let grads = if pair_loop.needs_gradients() {
        let mut gr = gradients(
            &pair_loop.kernel,
            cfg.dimension.count(),
            &fields,
            &scratch.neighbours,
            &scratch.broken_flags,
        );
        let images: Vec<Gradients> = (0..g.len())
            .map(|k| gr[g.source[k] as usize].image(&g.transform[k]))
            .collect();
        gr.extend(images);
        gr
    } else {
        Vec::new()
    };
    // Stage 8: pair rates.
    let mut rates = pair_loop.rates(&fields, &scratch.neighbours, &grads, &scratch.broken_flags);
    if geometry == Geometry::Axisymmetric {
        if let Some(sigma) = &cfg.fracture {
            break_hoops(sigma, &records[..n], &mut scratch.hoop_break_radius);
        }
        add_hoop_terms(&mut rates, &records[..n], &scratch.hoop_break_radius);
    }
    let continuity_needed = if model == DensityModel::InteriorSummation {
        let seeds: Vec<bool> = (0..n)
            .map(|i| rates[i].broken > 0 || records[i].cavitated || guarded[i])
            .collect();
        scratch.within_two_supports(&seeds, n)
    } else {
        Vec::new()
    };
    Evaluation {
        rates,
        pressure: records[..n].iter().map(|r| r.pressure).collect(),
        guard_hits,
        density: summed,
        continuity_needed,
    }
}
