//! Writers for `sim` results: particle CSVs and `summary.json`.

use crate::sph::{ConservedTotals, Simulation};
use anyhow::{Context, Result};
use serde::Serialize;
use std::io::Write;
use std::path::Path;

/// Header of every particle CSV (SI units).
pub const CSV_HEADER: &str = "x,y,z,vx,vy,vz,rho,p,e,m";

/// Write the particles of `sim` to `path` as CSV with [`CSV_HEADER`].
pub fn write_particles_csv(sim: &Simulation, path: &Path) -> Result<()> {
    let p = &sim.particles;
    let pressure = sim.pressures();
    let file =
        std::fs::File::create(path).with_context(|| format!("creating {}", path.display()))?;
    let mut w = std::io::BufWriter::new(file);
    writeln!(w, "{CSV_HEADER}")?;
    #[allow(clippy::needless_range_loop)] // one row reads many arrays
    for i in 0..p.len() {
        let (x, v) = (p.position[i], p.velocity[i]);
        writeln!(
            w,
            "{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e}",
            x.x,
            x.y,
            x.z,
            v.x,
            v.y,
            v.z,
            p.density[i],
            pressure[i],
            p.specific_energy[i],
            p.mass[i]
        )?;
    }
    w.flush()
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

/// File name of the particle CSV at output time `t_s`.
pub fn snapshot_name(t_s: f64) -> String {
    format!("particles_t{t_s:.6e}s.csv")
}

/// One written snapshot.
#[derive(Debug, Clone, Serialize)]
pub struct Snapshot {
    /// Time (s).
    pub t_s: f64,
    /// File name inside the output directory.
    pub file: String,
}

/// `summary.json` of a `sim` run.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// Scene name.
    pub scene: String,
    /// Number of particles.
    pub particles: usize,
    /// Steps taken.
    pub steps: u64,
    /// Simulated end time (s).
    pub t_end_s: f64,
    /// Wall-clock time of the run (s).
    pub wall_s: f64,
    /// |M − M0| / M0.
    pub mass_drift_rel: f64,
    /// |P − P0| / max(Σm|v| at start, at end); mirrors exchange momentum with the wall.
    pub momentum_drift_rel: f64,
    /// |E − E0| / |E0|, E = Σ m (e + v²/2).
    pub energy_drift_rel: f64,
    /// Mean neighbours per particle (within the kernel support) at the end.
    pub neighbours_per_particle: f64,
    /// Neighbour-list (Verlet) builds over the run.
    pub neighbour_list_builds: u64,
    /// EOS evaluations with an active guard (compression clamp or c floor).
    pub eos_guard_hits: u64,
    /// The step at which a guard was first active (null: never).
    pub eos_guard_first_step: Option<u64>,
    /// Snapshots written.
    pub outputs: Vec<Snapshot>,
}

/// Relative drifts (mass, momentum, energy) between two totals.
pub fn drifts(start: &ConservedTotals, end: &ConservedTotals) -> (f64, f64, f64) {
    let mass = (end.mass - start.mass).abs() / start.mass;
    let scale = start.momentum_scale.max(end.momentum_scale);
    let dp = (end.momentum - start.momentum).length();
    let momentum = if scale > 0.0 { dp / scale } else { dp };
    let energy = if start.energy != 0.0 {
        (end.energy - start.energy).abs() / start.energy.abs()
    } else {
        (end.energy - start.energy).abs()
    };
    (mass, momentum, energy)
}
