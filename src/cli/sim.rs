//! `droplet-rig sim SCENE.yaml --out DIR`.

use anyhow::{Context, Result, bail};
use droplet_rig::output::{Snapshot, Summary, drifts, snapshot_name, write_particles_csv};
use droplet_rig::scene::Scene;
use droplet_rig::sph::Simulation;
use std::path::Path;
use std::time::Instant;

/// What a `sim` run may cost before it is refused.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// Particles.
    pub max_particles: f64,
    /// Estimated solver steps.
    pub max_steps: f64,
}

/// The particles this machine's available memory holds
/// (`MemAvailable` of /proc/meminfo over [`BYTES_PER_PARTICLE`]); 1e7
/// where that cannot be read.
///
/// [`BYTES_PER_PARTICLE`]: droplet_rig::scene::extent::BYTES_PER_PARTICLE
pub fn memory_budget() -> f64 {
    let kib = std::fs::read_to_string("/proc/meminfo").ok().and_then(|m| {
        m.lines()
            .find(|l| l.starts_with("MemAvailable:"))
            .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
    });
    kib.map_or(1e7, |k| {
        k * 1024.0 / droplet_rig::scene::extent::BYTES_PER_PARTICLE
    })
}

/// Run a scene file and write its outputs.
pub fn run(scene_path: &Path, out: &Path, spacing_scale: f64, limits: Limits) -> Result<()> {
    let text = std::fs::read_to_string(scene_path)
        .with_context(|| format!("reading {}", scene_path.display()))?;
    let mut scene = Scene::from_yaml(&text)
        .with_context(|| format!("invalid scene {}", scene_path.display()))?;
    if !(spacing_scale > 0.0 && spacing_scale.is_finite()) {
        bail!("--spacing-scale must be a finite number > 0 (got {spacing_scale})");
    }
    for r in &mut scene.regions {
        r.spacing_m *= spacing_scale;
    }
    for (option, v) in [
        ("--max-particles", limits.max_particles),
        ("--max-steps", limits.max_steps),
    ] {
        if !(v > 0.0 && v.is_finite()) {
            bail!("{option} must be a finite number > 0 (got {v})");
        }
    }
    scene
        .check_budget(limits.max_particles)
        .with_context(|| format!("scene {}", scene_path.display()))?;
    let summary = run_scene(&scene, out, limits.max_steps)?;
    println!("{}", serde_json::to_string_pretty(&summary)?);
    Ok(())
}

/// Run a parsed scene, writing CSVs at each output time and
/// `summary.json`; refused before the first step when the end time over
/// the first stable time step exceeds `max_steps`; progress on stderr.
fn run_scene(scene: &Scene, out: &Path, max_steps: f64) -> Result<Summary> {
    super::out_path::writable_files_in(out, &["summary.json", "particles.csv"])?;
    let (config, particles) = scene.build()?;
    let wall = Instant::now();
    let mut sim = Simulation::new(config, particles)?;
    let (dt, _) = sim.stable_time_step();
    let steps = scene.end_time_s / dt;
    if !(steps <= max_steps) {
        bail!(
            "end_time_s = {:e} s is about {steps:.3e} steps of the first stable time step {dt:.3e} s, above --max-steps {max_steps:e}: shorten end_time_s or raise --max-steps",
            scene.end_time_s
        );
    }
    let bar = indicatif::ProgressBar::new(1000);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "sim {bar:40} {percent:>3}% t = {msg} s [{elapsed}]",
        )
        .expect("a valid template"),
    );
    let start = sim.totals();
    let mut times = scene.output_times_s.clone();
    times.push(scene.end_time_s);
    times.sort_by(f64::total_cmp);
    times.dedup();
    let mut outputs = Vec::new();
    for t in times {
        let end = scene.end_time_s;
        let advanced = sim.advance_to_observed(t, |s| {
            bar.set_position((1000.0 * s.time_s / end) as u64);
            bar.set_message(format!("{:.3e}", s.time_s));
        });
        if let Err(e) = advanced {
            bar.abandon();
            // Snapshots already written stay; the failed state (possibly NaN) is not written.
            let kept: Vec<_> = outputs.iter().map(|s: &Snapshot| s.file.clone()).collect();
            return Err(anyhow::Error::new(e).context(format!(
                "run stopped at t = {:e} s (snapshots kept: {kept:?})",
                sim.time_s
            )));
        }
        let file = if t == scene.end_time_s {
            "particles.csv".to_string()
        } else {
            snapshot_name(t)
        };
        write_particles_csv(&sim, &out.join(&file))?;
        if t == scene.end_time_s && scene.output_times_s.contains(&t) {
            std::fs::copy(out.join(&file), out.join(snapshot_name(t)))?;
        }
        outputs.push(Snapshot { t_s: t, file });
    }
    bar.finish_and_clear();
    let (mass_drift_rel, momentum_drift_rel, energy_drift_rel) = drifts(&start, &sim.totals());
    let summary = Summary {
        scene: scene.name.clone(),
        particles: sim.particles.len(),
        steps: sim.steps,
        t_end_s: sim.time_s,
        wall_s: wall.elapsed().as_secs_f64(),
        mass_drift_rel,
        momentum_drift_rel,
        energy_drift_rel,
        neighbours_per_particle: sim.pair_count() as f64 / sim.particles.len() as f64,
        neighbour_list_builds: sim.neighbour_list_builds(),
        eos_guard_hits: sim.eos_guard_hits,
        eos_guard_first_step: sim.eos_guard_first_step,
        outputs,
    };
    std::fs::write(
        out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?,
    )?;
    if let Some(step) = summary.eos_guard_first_step {
        eprintln!("{}", guard_warning(summary.eos_guard_hits, step));
    }
    Ok(summary)
}

/// The warning printed when the EOS guards fired: the count, the first
/// step, and what it means for the results.
pub(crate) fn guard_warning(hits: u64, first_step: u64) -> String {
    format!(
        "warning: the equation of state's guards (compression clamp, sound-speed floor) were active in {hits} evaluations, first at step {first_step}: the states there lie outside the EOS's validity and the results near them are not physical (eos_guard_hits in the summary)"
    )
}
