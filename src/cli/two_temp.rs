//! `droplet-rig two-temp`: the 2T skin-layer model (heating depth δR from
//! the absorbed fluence), its profiles, and the cached δR table.

use anyhow::{Context, Result, bail};
use droplet_rig::laser::two_temp::{TwoTempError, TwoTempParams, TwoTempResult, run, table};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Command-line options of `two-temp`.
#[derive(clap::Args)]
pub struct TwoTempArgs {
    /// Absorbed fluence F_abs (J/cm^2), in [1e-4, 0.8]: up to where the
    /// seed's fits hold (T_e <= 1e5 K), down to where the energy balance
    /// still closes.
    #[arg(
        long,
        required_unless_present = "rebuild_table",
        allow_negative_numbers = true
    )]
    pub fluence_j_cm2: Option<f64>,
    /// Write profiles.csv and profiles.png (T_e, T_i at the end, like the
    /// seed's Fig. 7) here.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Pulse duration tau_L of exp(-t^2/tau_L^2) (s).
    #[arg(long, default_value_t = 800e-15)]
    pub pulse_duration_s: f64,
    /// Optical skin depth delta of the laser source (m).
    #[arg(long, default_value_t = droplet_rig::laser::two_temp::SKIN_DEPTH_800NM_M)]
    pub skin_depth_m: f64,
    /// End time after the pulse peak (s).
    #[arg(long, default_value_t = 10e-12)]
    pub end_time_s: f64,
    /// Extrapolate the fits above T_e = 1e5 K instead of refusing (up to
    /// 10 J/cm^2; the result says `fits_exceeded`).
    #[arg(long)]
    pub allow_beyond_fits: bool,
    /// Rerun the model at the table's fluences and rewrite the cached
    /// heating-depth table (run from the repository root).
    #[arg(long, conflicts_with = "fluence_j_cm2")]
    pub rebuild_table: bool,
    /// The table file written by --rebuild-table.
    #[arg(long, default_value = table::TABLE_PATH)]
    pub table: PathBuf,
}

/// The option a 2T error is about, as a prefix (`--skin-depth-m: `); none
/// for a setting the command line does not give.
fn option_of(e: &TwoTempError) -> String {
    let field = match e {
        TwoTempError::Input(f) => f.field.as_str(),
        TwoTempError::TooHot { .. } => "fluence_j_m2",
        TwoTempError::Shallow { .. } => "depth_m",
    };
    match field {
        "fluence_j_m2" => "--fluence-j-cm2: ".into(),
        "pulse_duration_s" | "skin_depth_m" | "end_time_s" => {
            format!("--{}: ", field.replace('_', "-"))
        }
        _ => String::new(),
    }
}

/// Run the subcommand.
pub fn run_cmd(a: TwoTempArgs) -> Result<()> {
    if a.rebuild_table {
        return rebuild(&a.table);
    }
    let f = a.fluence_j_cm2.expect("clap requires it");
    let p = TwoTempParams {
        fluence_j_m2: f * 1e4,
        pulse_duration_s: a.pulse_duration_s,
        skin_depth_m: a.skin_depth_m,
        end_time_s: a.end_time_s,
        allow_beyond_fits: a.allow_beyond_fits,
        // The surface cell resolves the skin: at most half of it.
        surface_cell_m: TwoTempParams::default()
            .surface_cell_m
            .min(0.5 * a.skin_depth_m),
        ..Default::default()
    };
    if let Some(out) = &a.out {
        super::out_path::writable_files_in(out, &["profiles.csv", "profiles.png"])?;
    }
    let start = Instant::now();
    let r = run(&p).map_err(|e| anyhow::anyhow!("{}{e}", option_of(&e)))?;
    let wall = start.elapsed().as_secs_f64();
    if let Some(out) = &a.out {
        write_outputs(&r, out)?;
    }
    if a.json {
        let v = serde_json::json!({
            "fluence_j_cm2": f,
            "fluence_j_m2": r.fluence_j_m2,
            "heating_depth_m": r.heating_depth_m,
            "heating_depth_eulerian_m": r.heating_depth_eulerian_m,
            "heating_depth_gaussian_m": r.heating_depth_gaussian_m,
            "blown_off_depth_m": r.blown_off_depth_m,
            "energy_error_rel": r.energy_error_rel,
            "energy": r.energy,
            "peak_te_k": r.peak_te_k,
            "peak_te_time_s": r.peak_te_time_s,
            "fits_exceeded": r.fits_exceeded,
            "max_rise_k": r.max_rise_k,
            "end_time_s": r.end_time_s,
            "steps": r.steps,
            "cells": r.cells,
            "wall_s": wall,
            "pulse_duration_s": p.pulse_duration_s,
            "skin_depth_m": p.skin_depth_m,
            "out": a.out.as_ref().map(|o| o.display().to_string()),
        });
        println!("{v}");
    } else {
        println!(
            "absorbed fluence {f} J/cm^2: heating depth dR = {:.2} nm (e-fold depth of the equilibrium temperature rise at {:.1} ps, initial depth; {:.2} nm below the surface now; Gaussian second-moment depth {:.2} nm), blown-off layer {:.1} nm",
            r.heating_depth_m * 1e9,
            r.end_time_s * 1e12,
            r.heating_depth_eulerian_m * 1e9,
            r.heating_depth_gaussian_m * 1e9,
            r.blown_off_depth_m * 1e9
        );
        println!(
            "peak T_e {:.0} K at {:.3} ps{}; energy error {:.2e} (laser {:.4e} J/m^2 = electrons {:.4e} + ions {:.4e} + kinetic {:.4e}); {} steps, {} cells, {:.2} s",
            r.peak_te_k,
            r.peak_te_time_s * 1e12,
            if r.fits_exceeded {
                " (above the fits' 1e5 K: extrapolated)"
            } else {
                ""
            },
            r.energy_error_rel,
            r.energy.laser_j_m2,
            r.energy.electrons_j_m2,
            r.energy.ions_j_m2,
            r.energy.kinetic_j_m2,
            r.steps,
            r.cells,
            wall
        );
        if let Some(out) = &a.out {
            println!("wrote {}/profiles.csv and profiles.png", out.display());
        }
    }
    Ok(())
}

fn write_outputs(r: &TwoTempResult, out: &Path) -> Result<()> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let path = out.join("profiles.csv");
    let mut f = std::io::BufWriter::new(
        std::fs::File::create(&path).with_context(|| format!("creating {}", path.display()))?,
    );
    writeln!(
        f,
        "x_m,depth0_m,te_k,ti_k,teq_k,rho_kg_m3,pressure_pa,velocity_m_s"
    )?;
    let p = &r.profiles;
    for c in 0..p.x_m.len() {
        writeln!(
            f,
            "{:e},{:e},{},{},{},{},{:e},{}",
            p.x_m[c],
            p.depth0_m[c],
            p.te_k[c],
            p.ti_k[c],
            p.teq_k[c],
            p.rho_kg_m3[c],
            p.pressure_pa[c],
            p.velocity_m_s[c]
        )?;
    }
    f.flush()?;
    droplet_rig::plots::two_temp_profiles(
        r,
        (4.0 * r.heating_depth_m).max(200e-9),
        &out.join("profiles.png"),
    )
}

fn rebuild(path: &Path) -> Result<()> {
    if !path
        .parent()
        .is_none_or(|d| d.as_os_str().is_empty() || d.is_dir())
    {
        bail!(
            "--table {}: its folder does not exist (run from the repository root)",
            path.display()
        );
    }
    let start = Instant::now();
    let results = table::build()?;
    let text = table::to_csv(&results);
    std::fs::write(path, &text).with_context(|| format!("writing {}", path.display()))?;
    for r in &results {
        println!(
            "F_abs {:>6.3} J/cm^2  dR {:7.2} nm  (Gaussian moment {:7.2} nm, blown off {:5.1} nm)  peak T_e {:7.0} K  energy error {:.1e}",
            r.fluence_j_m2 / 1e4,
            r.heating_depth_m * 1e9,
            r.heating_depth_gaussian_m * 1e9,
            r.blown_off_depth_m * 1e9,
            r.peak_te_k,
            r.energy_error_rel
        );
    }
    println!(
        "wrote {} ({} rows, {:.2} s); rebuild the binary to embed it",
        path.display(),
        results.len(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}
