//! `droplet-rig study`: the speed–accuracy trade study (docs/study.md).

use anyhow::Result;
use droplet_rig::droplet::shot::{LaserInput, Polarization, ShotSpec};
use droplet_rig::study::{Study, StudyShot, Way, study};
use std::io::Write;
use std::path::{Path, PathBuf};

/// `study` options.
#[derive(clap::Args, Debug)]
pub struct StudyArgs {
    /// Pulse energies on target (J), in the laser's 0.08–1.66 mJ.
    #[arg(long, value_delimiter = ',', default_value = "8e-5,1.66e-3")]
    pub energies_j: Vec<f64>,
    /// Polarisation models (`shot --polarization`); each energy with each.
    #[arg(long, value_delimiter = ',', default_value = "ignored,circular")]
    pub polarizations: Vec<Polarization>,
    /// Experimental droplet diameters (m); each energy with each.
    #[arg(long, value_delimiter = ',', default_value = "49e-6")]
    pub diameters_m: Vec<f64>,
    /// Shots given one by one instead of the product of the three lists
    /// above: `ENERGY_J[/POLARIZATION[/DIAMETER_M]]`, repeatable
    /// (`--shot 1.66e-3/ignored --shot 8e-5/circular/30e-6`).
    #[arg(long = "shot", value_parser = parse_shot)]
    pub shot: Vec<(f64, Polarization, f64)>,
    /// The ways to answer each shot: a level (`preview`, `standard`,
    /// `fine`, `extra`), an R/dx, or either after `GEOMETRY:`
    /// (`quarter:20`, `axisymmetric:64`).
    #[arg(long, value_delimiter = ',', default_value = "preview,standard,fine", value_parser = Way::parse)]
    pub ways: Vec<Way>,
    /// The reference answer of each shot, written as a way: the finest
    /// rung of the convergence study (docs/validation.md) by default.
    #[arg(long, default_value = "192", value_parser = Way::parse)]
    pub reference: Way,
    /// Replicas of every answer and of the reference (1–16): the outputs
    /// are their means, with standard deviations.
    #[arg(long, default_value_t = 1)]
    pub replicas: u32,
    /// Simulated time of every shot (t* = c0 t / R).
    #[arg(long, default_value_t = 5.0)]
    pub end_t_star: f64,
    /// Output directory (study.csv, study.json, study.png).
    #[arg(long, default_value = "recordings/study")]
    pub out: PathBuf,
}

/// `ENERGY_J[/POLARIZATION[/DIAMETER_M]]` (ignored and 49 µm by default).
fn parse_shot(s: &str) -> Result<(f64, Polarization, f64), String> {
    let mut parts = s.split('/');
    let bad = |what: &str, v: &str| format!("--shot {s}: {what} `{v}`");
    let e = parts.next().unwrap_or("");
    let energy = e
        .parse::<f64>()
        .map_err(|_| bad("not an energy in J:", e))?;
    let polarization = match parts.next() {
        Some(p) => p
            .parse::<Polarization>()
            .map_err(|m| format!("--shot {s}: {m}"))?,
        None => Polarization::Ignored,
    };
    let diameter = match parts.next() {
        Some(d) => d
            .parse::<f64>()
            .map_err(|_| bad("not a diameter in m:", d))?,
        None => 49e-6,
    };
    if let Some(extra) = parts.next() {
        return Err(bad(
            "takes ENERGY_J[/POLARIZATION[/DIAMETER_M]], not",
            extra,
        ));
    }
    Ok((energy, polarization, diameter))
}

/// The shots of `--shot`, else the product of energies, polarisations and
/// diameters; each checked as a shot before anything runs.
fn shots(a: &StudyArgs) -> Result<Vec<StudyShot>> {
    let product: Vec<(f64, Polarization, f64)> = a
        .diameters_m
        .iter()
        .flat_map(|&d| {
            a.energies_j
                .iter()
                .flat_map(move |&e| a.polarizations.iter().map(move |&p| (e, p, d)))
        })
        .collect();
    let list = if a.shot.is_empty() { &product } else { &a.shot };
    let mut out = Vec::new();
    for &(e, p, d) in list {
        let spec = ShotSpec {
            laser: LaserInput::EnergyJ(e),
            polarization: p,
            droplet_diameter_m: d,
            end_t_star: a.end_t_star,
            ..ShotSpec::default()
        }
        .with_simplest_symmetry();
        spec.check()?;
        out.push(StudyShot {
            label: format!("{:.3} mJ, {p}, D = {:.0} um", e * 1e3, d * 1e6),
            spec,
        });
    }
    Ok(out)
}

/// Run the study, print the per-way table, write the files.
pub fn run(a: StudyArgs) -> Result<()> {
    super::validate::check_replicas(a.replicas)?;
    let shots = shots(&a)?;
    for s in &shots {
        for w in a.ways.iter().chain([&a.reference]) {
            w.apply(&s.spec).check()?;
        }
    }
    super::out_path::writable_files_in(
        &a.out,
        &["study.csv", "study.json", "trade_table.json", "study.png"],
    )?;
    let s = study(
        &shots,
        &a.ways,
        &a.reference,
        a.replicas,
        &mut |shot, way| eprintln!("running {shot}: {way} ..."),
    )?;
    print_summary(&s);
    write_csv(&s, &a.out.join("study.csv"))?;
    let json = serde_json::json!({
        "date": humantime::format_rfc3339_seconds(std::time::SystemTime::now()).to_string(),
        "commit": commit(),
        "machine": machine(),
        "study": s,
    });
    std::fs::write(
        a.out.join("study.json"),
        serde_json::to_string_pretty(&json)?,
    )?;
    let table = serde_json::json!({
        "date": json["date"],
        "commit": json["commit"],
        "machine": json["machine"],
        "table": s.trade_table(),
    });
    std::fs::write(
        a.out.join("trade_table.json"),
        serde_json::to_string_pretty(&table)?,
    )?;
    droplet_rig::plots::study(&s, &a.out.join("study.png"))?;
    println!("wrote {}", a.out.display());
    Ok(())
}

/// Per way: cost and the largest error of each output over the shots.
fn print_summary(s: &Study) {
    let names: Vec<&str> = s.summary[0]
        .max_error
        .iter()
        .map(|(n, _)| n.as_str())
        .collect();
    println!("reference: {} ({} replicas)", s.reference_way, s.replicas);
    println!(
        "{:<20} {:>9} {:>9}  {}",
        "way",
        "wall_s",
        "max_s",
        names.join("  ")
    );
    for w in &s.summary {
        let errs: Vec<String> = w
            .max_error
            .iter()
            .map(|(_, e)| e.map_or("-".into(), |e| format!("{e:.3}")))
            .collect();
        println!(
            "{:<20} {:>9.1} {:>9.1}  {}",
            w.way,
            w.wall_s_mean,
            w.wall_s_max,
            errs.join("  ")
        );
    }
}

/// One line per shot, way and output, the reference rows included.
fn write_csv(s: &Study, path: &Path) -> Result<()> {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(
        f,
        "shot,way,reference,geometry,particles_per_radius,particles,steps,wall_s,peak_rss_mb,output,error_kind,value,std,reference_value,reference_std,error"
    )?;
    for (r, is_ref) in s
        .reference
        .iter()
        .map(|r| (r, true))
        .chain(s.rows.iter().map(|r| (r, false)))
    {
        for o in &r.outputs {
            writeln!(
                f,
                "\"{}\",{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                r.shot,
                r.way,
                is_ref,
                droplet_rig::choice::Choice::name(r.cost.geometry),
                r.cost.particles_per_radius,
                r.cost.particles,
                r.cost.steps,
                r.cost.wall_s,
                r.cost
                    .peak_rss_bytes
                    .map_or(String::new(), |b| format!("{:.1}", b as f64 / 1e6)),
                o.output,
                serde_json::to_value(o.kind)?.as_str().unwrap_or(""),
                o.value,
                o.std,
                o.reference,
                o.reference_std,
                o.error
            )?;
        }
    }
    Ok(())
}

/// The commit the binary's source tree is at, if it is a git checkout.
fn commit() -> String {
    std::process::Command::new("git")
        .args(["rev-parse", "--short", "HEAD"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".into())
}

/// CPU model and core count, from /proc/cpuinfo where there is one.
fn machine() -> String {
    let model = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    format!("{model}, {cores} cores")
}
