//! The speed–accuracy trade study: every way of answering a shot that a
//! request can name (geometry and resolution today), run on a set of shots,
//! its cost (wall time, peak memory, particles, steps) and the error of
//! each published output against a reference answer of the same shot
//! (docs/study.md). Pure computation; the CLI writes the table, the plots
//! and the file a planner reads.

pub mod outputs;
pub mod plan;

use crate::droplet::setup::Symmetry;
use crate::droplet::shot::{Fidelity, ShotError, ShotResult, ShotSpec};
use crate::stats::Running;
use outputs::{ErrorKind, error, outputs};
use plan::{ShotErrors, TradeTable, TradeWay};
use serde::Serialize;
use std::time::Instant;

/// How a way sets the resolution.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Resolution {
    /// A named fidelity level (its R/dx depends on the geometry).
    Level(Fidelity),
    /// Lattice particles per radius R/dx.
    ParticlesPerRadius(f64),
}

/// One way of answering a shot: a geometry (None: the shot's simplest,
/// r–z where it is axially symmetric) and a resolution.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Way {
    /// The geometry, or None for the shot's simplest.
    pub geometry: Option<Symmetry>,
    /// The resolution.
    pub resolution: Resolution,
}

impl Way {
    /// Parse `LEVEL`, `R/DX`, `GEOMETRY:LEVEL` or `GEOMETRY:R/DX`
    /// (`standard`, `128`, `quarter:20`, `axisymmetric:fine`); the error
    /// names what is allowed.
    pub fn parse(s: &str) -> Result<Way, String> {
        let (geometry, res) = match s.split_once(':') {
            Some((g, r)) => (Some(crate::choice::parse::<Symmetry>(g)?), r),
            None => (None, s),
        };
        let resolution = match res.parse::<f64>() {
            Ok(n) => {
                let (lo, hi) = crate::droplet::shot::PARTICLES_PER_RADIUS_RANGE;
                if !(lo..=hi).contains(&n) {
                    return Err(format!("R/dx must be in [{lo}, {hi}] (got {res})"));
                }
                Resolution::ParticlesPerRadius(n)
            }
            Err(_) => Resolution::Level(crate::choice::parse::<Fidelity>(res)?),
        };
        Ok(Way {
            geometry,
            resolution,
        })
    }

    /// The shot `spec` answered this way.
    pub fn apply(&self, spec: &ShotSpec) -> ShotSpec {
        let mut s = spec.clone().with_simplest_symmetry();
        if let Some(g) = self.geometry {
            s.symmetry = g;
        }
        match self.resolution {
            Resolution::Level(f) => {
                s.fidelity = f;
                s.particles_per_radius = None;
            }
            Resolution::ParticlesPerRadius(n) => s.particles_per_radius = Some(n),
        }
        s
    }

    /// The way as a user writes it.
    pub fn label(&self) -> String {
        let r = match self.resolution {
            Resolution::Level(f) => crate::choice::Choice::name(f).to_string(),
            Resolution::ParticlesPerRadius(n) => format!("{n}"),
        };
        match self.geometry {
            Some(g) => format!("{}:{r}", crate::choice::Choice::name(g)),
            None => r,
        }
    }
}

/// A shot of the study's set.
#[derive(Clone, Debug, Serialize)]
pub struct StudyShot {
    /// Short name (`1.66 mJ ignored`).
    pub label: String,
    /// The shot (its resolution and geometry are the way's).
    pub spec: ShotSpec,
}

/// What an answer cost.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Cost {
    /// Wall time of all its replicas (s).
    pub wall_s: f64,
    /// Peak resident memory over the replicas (bytes; None off Linux).
    pub peak_rss_bytes: Option<u64>,
    /// Particles (rings in r–z).
    pub particles: usize,
    /// Solver steps of replica 0.
    pub steps: u64,
    /// Geometry that ran.
    pub geometry: Symmetry,
    /// R/dx that ran.
    pub particles_per_radius: f64,
}

/// One output of one answer against the reference.
#[derive(Clone, Debug, Serialize)]
pub struct Compared {
    /// The output's name.
    pub output: &'static str,
    /// How its error is counted.
    pub kind: ErrorKind,
    /// Its value (the replicas' mean).
    pub value: f64,
    /// Sample standard deviation over the replicas (0 for one).
    pub std: f64,
    /// The reference's value.
    pub reference: f64,
    /// The reference's standard deviation over its replicas.
    pub reference_std: f64,
    /// The error ([`outputs::error`]).
    pub error: f64,
}

/// One shot answered one way.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// The shot's label.
    pub shot: String,
    /// The shot's pulse energy on target (J).
    pub energy_j: Option<f64>,
    /// The way's label.
    pub way: String,
    /// Its cost.
    pub cost: Cost,
    /// Its outputs against the reference.
    pub outputs: Vec<Compared>,
}

/// The study: one row per shot and way, and the reference rows.
#[derive(Clone, Debug, Serialize)]
pub struct Study {
    /// The reference way (its own rows have zero error by construction
    /// and are listed in `reference`).
    pub reference_way: String,
    /// Replicas per answer and per reference.
    pub replicas: u32,
    /// The reference answers' cost, one per shot.
    pub reference: Vec<Row>,
    /// Every shot answered every way.
    pub rows: Vec<Row>,
    /// Per way over the shots.
    pub summary: Vec<TradeWay>,
}

impl Study {
    /// What the planner reads: every way's summary and the reference's
    /// own (its errors 0 against itself, its cost as measured).
    pub fn trade_table(&self) -> TradeTable {
        let mut ways = self.summary.clone();
        ways.extend(summarise_rows(&self.reference_way, &self.reference));
        TradeTable {
            reference_way: self.reference_way.clone(),
            ways,
        }
    }
}

/// Peak resident memory since the last reset (Linux `VmHWM`).
fn peak_rss_bytes() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// Reset the peak-memory counter (Linux: `5` to `/proc/self/clear_refs`),
/// after handing the memory the last answer freed back to the system
/// (glibc's `malloc_trim`): the counter restarts from the resident memory
/// now, which without the trim still held the previous answer's heap (a
/// preview after an R/dx = 192 reference read 2.6 GB).
fn reset_peak_rss() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: malloc_trim only releases free heap pages; it touches no
    // live allocation.
    unsafe {
        libc::malloc_trim(0);
    }
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

/// `spec` answered `way`, `replicas` times (≥ 1), with its cost.
fn answer(spec: &ShotSpec, way: &Way, replicas: u32) -> Result<(Vec<ShotResult>, Cost), ShotError> {
    let s = way.apply(spec);
    reset_peak_rss();
    let t0 = Instant::now();
    let runs = crate::validate::replicated(&s, replicas)?;
    let cost = Cost {
        wall_s: t0.elapsed().as_secs_f64(),
        peak_rss_bytes: peak_rss_bytes(),
        particles: runs[0].particles,
        steps: runs[0].steps,
        geometry: s.symmetry,
        particles_per_radius: s.resolution(),
    };
    Ok((runs, cost))
}

/// Mean and sample standard deviation of each output over the runs (the
/// verdicts: the share of runs that say yes).
fn mean_outputs(runs: &[ShotResult]) -> Vec<(outputs::Output, f64)> {
    let per_run: Vec<_> = runs.iter().map(outputs).collect();
    (0..per_run[0].len())
        .map(|k| {
            let mut acc = Running::default();
            per_run.iter().for_each(|o| acc.push(o[k].value));
            let o = per_run[0][k];
            (
                outputs::Output {
                    value: acc.mean(),
                    ..o
                },
                acc.std(),
            )
        })
        .collect()
}

/// The outputs of `runs` against those of `reference`.
fn compared(runs: &[ShotResult], reference: &[(outputs::Output, f64)]) -> Vec<Compared> {
    mean_outputs(runs)
        .into_iter()
        .zip(reference)
        .map(|((o, std), (r, r_std))| Compared {
            output: o.name,
            kind: o.kind,
            value: o.value,
            std,
            reference: r.value,
            reference_std: *r_std,
            error: error(o.kind, o.value, r.value),
        })
        .collect()
}

/// Each way's mean and largest cost and its largest error per output.
fn summarise(ways: &[Way], rows: &[Row]) -> Vec<TradeWay> {
    ways.iter()
        .filter_map(|w| summarise_rows(&w.label(), rows))
        .collect()
}

/// The rows of way `label` over the shots: mean and largest wall time,
/// largest peak memory, the geometry if every shot ran in the same one,
/// and per output the largest measured error (None if none was).
fn summarise_rows(label: &str, rows: &[Row]) -> Option<TradeWay> {
    let mine: Vec<&Row> = rows.iter().filter(|r| r.way == label).collect();
    let first = mine.first()?;
    let walls: Vec<f64> = mine.iter().map(|r| r.cost.wall_s).collect();
    let max_error = first
        .outputs
        .iter()
        .enumerate()
        .map(|(k, o)| {
            let e = mine
                .iter()
                .map(|r| r.outputs[k].error)
                .filter(|e| e.is_finite())
                .fold(None, |m: Option<f64>, e| Some(m.map_or(e, |m| m.max(e))));
            (o.output.to_string(), e)
        })
        .collect();
    let geometry = first.cost.geometry;
    let shots = mine
        .iter()
        .map(|r| ShotErrors {
            shot: r.shot.clone(),
            energy_j: r.energy_j,
            wall_s: r.cost.wall_s,
            errors: r
                .outputs
                .iter()
                .map(|o| (o.output.to_string(), o.error.is_finite().then_some(o.error)))
                .collect(),
        })
        .collect();
    Some(TradeWay {
        way: label.to_string(),
        wall_s_mean: walls.iter().sum::<f64>() / walls.len() as f64,
        wall_s_max: walls.iter().cloned().fold(0.0, f64::max),
        peak_rss_bytes_max: mine.iter().filter_map(|r| r.cost.peak_rss_bytes).max(),
        geometry: mine
            .iter()
            .all(|r| r.cost.geometry == geometry)
            .then_some(geometry),
        max_error,
        shots,
    })
}

/// Run the study: each shot answered by `reference` and by every way of
/// `ways`, each `replicas` times; `progress(shot, way)` names each answer
/// before it runs. A shot that fails in any way ends the study with its
/// error (the CLI reports it).
pub fn study(
    shots: &[StudyShot],
    ways: &[Way],
    reference: &Way,
    replicas: u32,
    progress: &mut dyn FnMut(&str, &str),
) -> Result<Study, ShotError> {
    let (mut refs, mut rows) = (Vec::new(), Vec::new());
    for shot in shots {
        progress(&shot.label, &format!("{} (reference)", reference.label()));
        // The reference's results (their end state is GBs at R/dx = 192)
        // are dropped here, before the ways run and measure their memory.
        let reference_outputs = {
            let (runs, cost) = answer(&shot.spec, reference, replicas)?;
            let outputs = mean_outputs(&runs);
            refs.push(Row {
                shot: shot.label.clone(),
                energy_j: shot.spec.pulse_energy_j(),
                way: reference.label(),
                cost,
                outputs: compared(&runs, &outputs),
            });
            outputs
        };
        for way in ways {
            progress(&shot.label, &way.label());
            let (runs, cost) = answer(&shot.spec, way, replicas)?;
            rows.push(Row {
                shot: shot.label.clone(),
                energy_j: shot.spec.pulse_energy_j(),
                way: way.label(),
                cost,
                outputs: compared(&runs, &reference_outputs),
            });
        }
    }
    Ok(Study {
        reference_way: reference.label(),
        replicas: replicas.max(1),
        summary: summarise(ways, &rows),
        reference: refs,
        rows,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Ways parse from what a user writes, print back as written, and set
    /// the geometry and resolution of a shot; bad ones name what is allowed.
    #[test]
    fn ways_parse_and_apply() {
        let w = Way::parse("quarter:20").unwrap();
        assert_eq!(w.label(), "quarter:20");
        let s = w.apply(&ShotSpec::default());
        assert_eq!((s.symmetry, s.resolution()), (Symmetry::Quarter, 20.0));
        let w = Way::parse("fine").unwrap();
        let s = w.apply(&ShotSpec::default());
        assert_eq!(
            (s.symmetry, s.resolution()),
            (Symmetry::Axisymmetric, 100.0)
        );
        assert_eq!(
            Way::parse("axisymmetric:preview").unwrap().label(),
            "axisymmetric:preview"
        );
        assert!(
            Way::parse("ultra")
                .unwrap_err()
                .contains("preview, standard, fine, extra")
        );
        assert!(
            Way::parse("2")
                .unwrap_err()
                .contains("R/dx must be in [4, 400]")
        );
        assert!(Way::parse("cube:20").unwrap_err().contains("axisymmetric"));
    }
}
