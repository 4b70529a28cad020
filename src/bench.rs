//! Throughput measurements of the solver on a 3D liquid-tin lattice.
//!
//! The lattice is a cube of tin at ρ0 with h = 1.2 dx (cubic spline, ~55
//! neighbours), a small random velocity field and position jitter so that
//! the Riemann solver and limiter do real work. Timings use a caller-given
//! clock so this module stays free of process state.

use crate::materials::eos::EquationOfState;
use crate::materials::eos::{Material, MieGruneisen};
use crate::sph::kernel::{Dimension, Kernel, KernelKind};
use crate::sph::lattice::{Shape, fill};
use crate::sph::neighbors::{ListKind, build_neighbour_list};
use crate::sph::particles::Particles;
use crate::sph::rates::{
    GradientCorrection, PairFields, PairLoop, PairParticle, Reconstruction, gradients,
};
use crate::sph::riemann::Impedance;
use crate::sph::{Numerics, Simulation, SolverConfig};
use glam::DVec3;
use rand::{RngExt, SeedableRng};
use serde::Serialize;

/// A 3D tin cube of about `n` particles, spacing 100 nm.
pub fn tin_lattice(n: usize, seed: u64) -> (SolverConfig, Particles) {
    let side = (n as f64).cbrt().round().max(2.0);
    let dx = 1e-7;
    let l = side * dx;
    let pts = fill(
        Shape::Box {
            min: DVec3::ZERO,
            max: DVec3::splat(l),
        },
        dx,
        Dimension::Three,
        |_| true,
    );
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut p = Particles::default();
    let rho0 = MieGruneisen::tin().rho0;
    for x in pts {
        let jitter = DVec3::new(rng.random(), rng.random(), rng.random()) - 0.5;
        let v = (DVec3::new(rng.random(), rng.random(), rng.random()) - 0.5) * 20.0;
        p.push(
            x + jitter * 0.05 * dx,
            v,
            rho0 * (1.0 + 1e-3 * (rng.random::<f64>() - 0.5)),
            1e4,
            rho0 * dx * dx * dx,
            1.2 * dx,
            0,
        );
    }
    let config = SolverConfig::new(
        Dimension::Three,
        vec![Material::MieGruneisen(MieGruneisen::tin())],
    );
    (config, p)
}

/// Timings of one configuration.
#[derive(Clone, Debug, Serialize)]
pub struct BenchResult {
    /// Particles.
    pub particles: usize,
    /// Worker threads.
    pub threads: usize,
    /// Mean neighbours per particle.
    pub neighbours_per_particle: f64,
    /// Neighbour-list build (s).
    pub neighbour_search_s: f64,
    /// Pair loop, first order without correction: one rates pass (s).
    pub pair_loop_first_order_s: f64,
    /// The gradient pass alone (∇P, ∇v, correction matrix) (s).
    pub gradient_pass_s: f64,
    /// Pair loop with MUSCL reconstruction and pair-line gradient
    /// correction, the solver default (gradient pass + rates) (s).
    pub pair_loop_muscl_s: f64,
    /// One full step of the default (MUSCL) solver (s).
    pub step_s: f64,
    /// One full step with first-order states and no correction (s).
    pub step_first_order_s: f64,
    /// Particles / step time (default numerics).
    pub particle_updates_per_s: f64,
    /// Particles / step time (first order, no correction).
    pub particle_updates_first_order_per_s: f64,
    /// Particle–neighbour interactions per second in the default pair loop:
    /// each directed neighbour relation counts once per pass (gradient and
    /// rates), although the half-pair loops evaluate each pair once.
    pub pair_interactions_per_s: f64,
}

/// Best-of-`repeats` wall time of `f`, measured with `clock` (seconds).
fn best(repeats: usize, clock: &dyn Fn() -> f64, mut f: impl FnMut()) -> f64 {
    (0..repeats.max(1))
        .map(|_| {
            let t = clock();
            f();
            clock() - t
        })
        .fold(f64::INFINITY, f64::min)
}

/// Measure one lattice size in the current rayon pool.
pub fn measure(n: usize, repeats: usize, clock: &dyn Fn() -> f64) -> BenchResult {
    let (config, particles) = tin_lattice(n, 1);
    let np = particles.len();
    let kernel = Kernel::new(KernelKind::CubicSpline, Dimension::Three);
    let eos = MieGruneisen::tin();
    let search = || {
        build_neighbour_list(
            &particles.position,
            &particles.smoothing_length,
            np,
            Dimension::Three,
            0.0,
            ListKind::Half,
        )
    };
    let mut nl = search();
    let neighbour_search_s = best(repeats, clock, || nl = search());
    let records: Vec<PairParticle> = (0..np)
        .map(|i| {
            let st = eos.state(particles.density[i], particles.specific_energy[i]);
            PairParticle {
                position: particles.position[i],
                velocity: particles.velocity[i],
                density: particles.density[i],
                sph_density: particles.density[i],
                inv_density: 1.0 / particles.density[i],
                ring: 1.0,
                pressure: st.pressure,
                sound_speed: st.sound_speed,
                mass: particles.mass[i],
                smoothing_length: particles.smoothing_length[i],
                shock_slope: eos.s,
                loading_rate: 0.0,
                release_impedance: particles.density[i] * eos.c0,
                cavitated: particles.density[i] < eos.spinodal_density(),
                holds_tension: true,
            }
        })
        .collect();
    let fields = PairFields {
        n_local: np,
        particles: &records,
    };
    let first = PairLoop {
        kernel,
        reconstruction: Reconstruction::FirstOrder,
        impedance: Impedance::Acoustic,
        correction: GradientCorrection::None,
        strong_compression_fallback: false,
        fracture: None,
    };
    let muscl = PairLoop {
        reconstruction: Reconstruction::Muscl,
        correction: GradientCorrection::PairLine,
        ..first.clone()
    };
    let pair_loop_first_order_s = best(repeats, clock, || {
        std::hint::black_box(first.rates(&fields, &nl, &[], &[]));
    });
    let gradient_pass_s = best(repeats, clock, || {
        std::hint::black_box(gradients(&kernel, 3, &fields, &nl, &[]));
    });
    let pair_loop_muscl_s = best(repeats, clock, || {
        let g = gradients(&kernel, 3, &fields, &nl, &[]);
        std::hint::black_box(muscl.rates(&fields, &nl, &g, &[]));
    });
    let time_steps = |config: SolverConfig| {
        let mut sim =
            Simulation::new(config, particles.clone()).expect("benchmark lattice is valid");
        best(repeats, clock, || {
            sim.step(f64::INFINITY).expect("benchmark step");
        })
    };
    let step_first_order_s = time_steps(SolverConfig {
        numerics: Numerics {
            reconstruction: Reconstruction::FirstOrder,
            gradient_correction: GradientCorrection::None,
            ..config.numerics.clone()
        },
        ..config.clone()
    });
    let step_s = time_steps(config);
    // Directed neighbour relations (each unordered pair twice).
    let directed = 2.0 * nl.pair_count() as f64;
    BenchResult {
        particles: np,
        threads: rayon::current_num_threads(),
        neighbours_per_particle: directed / np as f64,
        neighbour_search_s,
        pair_loop_first_order_s,
        gradient_pass_s,
        pair_loop_muscl_s,
        step_s,
        step_first_order_s,
        particle_updates_per_s: np as f64 / step_s,
        particle_updates_first_order_per_s: np as f64 / step_first_order_s,
        pair_interactions_per_s: 2.0 * directed / pair_loop_muscl_s,
    }
}

/// Throughput of the MCAP recorder on one message kind.
#[derive(Clone, Debug, serde::Serialize)]
pub struct RecordingBench {
    /// What was recorded.
    pub what: String,
    /// Messages written.
    pub messages: u64,
    /// CDR bytes per message.
    pub bytes_per_message: u64,
    /// Wall time including `finish` (s).
    pub wall_s: f64,
    /// Messages per second.
    pub messages_per_s: f64,
    /// CDR megabytes (1e6 B) per second, before compression.
    pub mb_per_s: f64,
    /// File size over CDR bytes (zstd).
    pub compression_ratio: f64,
}

/// Record `n` messages made by `make(k)` on `topic` into `path` and time
/// it (serialisation, chunking, zstd, indexes).
pub fn measure_recording<M: crate::interface::msgs::RosType + serde::Serialize>(
    what: &str,
    path: &std::path::Path,
    topic: &str,
    n: u64,
    make: impl Fn(u64) -> M,
    clock: &dyn Fn() -> f64,
) -> Result<RecordingBench, crate::record::RecordError> {
    use crate::record::{Provenance, Recorder, TopicFilter};
    let t0 = clock();
    let mut r = Recorder::create(path, &Provenance::default(), TopicFilter::All)?;
    for k in 0..n {
        r.record(topic, &make(k), 1_000_000_000 + k * 1_000_000)?;
    }
    let s = r.finish()?;
    let wall_s = clock() - t0;
    let file = std::fs::metadata(path).map(|m| m.len()).unwrap_or(0);
    Ok(RecordingBench {
        what: what.into(),
        messages: n,
        bytes_per_message: s.payload_bytes / n.max(1),
        wall_s,
        messages_per_s: n as f64 / wall_s,
        mb_per_s: s.payload_bytes as f64 / wall_s / 1e6,
        compression_ratio: file as f64 / s.payload_bytes.max(1) as f64,
    })
}
