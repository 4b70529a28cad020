//! `droplet-rig validate`: the shot physics against the seed's numbers.

use anyhow::Result;
use droplet_rig::droplet::shot::{Fidelity, ShotDensity, StrengthScale};
use droplet_rig::validate::validate;
use std::io::Write;
use std::path::Path;

/// The most replicas `validate --replicas` runs per velocity case.
const MAX_REPLICAS: u32 = 16;

/// `--replicas` of `validate` and `study`: 1 to [`MAX_REPLICAS`].
pub fn check_replicas(replicas: u32) -> Result<()> {
    if !(1..=MAX_REPLICAS).contains(&replicas) {
        anyhow::bail!("--replicas must be in [1, {MAX_REPLICAS}] (got {replicas})");
    }
    Ok(())
}

/// Run, print the table, write validation.json, fig9.csv and PNG plots.
pub fn run(
    fidelity: Fidelity,
    intensities: &[f64],
    replicas: u32,
    strength_scale: StrengthScale,
    density: ShotDensity,
    out: &Path,
) -> Result<()> {
    check_replicas(replicas)?;
    super::out_path::writable_files_in(out, &["validation.json", "fig9.csv"])?;
    let v = validate(
        fidelity.particles_per_radius(droplet_rig::droplet::setup::Symmetry::Axisymmetric),
        intensities,
        replicas,
        strength_scale,
        density,
        &mut |case| eprintln!("running {case} ..."),
    )?;
    println!(
        "{:<48} {:<52} {:>10} {:>10} {:>8} {:>6}",
        "case", "quantity", "seed", "emulator", "± std", "R/dx"
    );
    for c in &v.comparisons {
        println!(
            "{:<48} {:<52} {:>10.3} {:>10.3} {:>8.3} {:>6}",
            c.case, c.quantity, c.seed, c.simulated, c.simulated_std, c.particles_per_radius
        );
    }
    println!(
        "\nFig. 9 ({replicas} replicas, strength at the {} droplet's strain rates): intensity (W/cm^2), front transverse ± std (m/s), rear longitudinal ± std (m/s), converged",
        droplet_rig::choice::Choice::name(strength_scale)
    );
    let mut f = std::io::BufWriter::new(std::fs::File::create(out.join("fig9.csv"))?);
    writeln!(
        f,
        "intensity_w_cm2,front_transverse_m_s,rear_longitudinal_m_s,converged,front_std_m_s,rear_std_m_s,replicas"
    )?;
    for p in &v.fig9 {
        println!(
            "{:.3e} {:8.1} ± {:5.1} {:8.1} ± {:5.1} {}",
            p.intensity_w_cm2,
            p.front_transverse_m_s,
            p.front_std_m_s,
            p.rear_longitudinal_m_s,
            p.rear_std_m_s,
            p.converged
        );
        writeln!(
            f,
            "{},{},{},{},{},{},{}",
            p.intensity_w_cm2,
            p.front_transverse_m_s,
            p.rear_longitudinal_m_s,
            p.converged,
            p.front_std_m_s,
            p.rear_std_m_s,
            p.replicas
        )?;
    }
    std::fs::write(
        out.join("validation.json"),
        serde_json::to_string_pretty(&v)?,
    )?;
    let picks: Vec<_> = v
        .profiles_high
        .iter()
        .filter(|p| {
            [0.2, 0.5, 1.0, 1.5, 2.0, 3.0]
                .iter()
                .any(|t| (p.t_star - t).abs() < 0.05)
        })
        .cloned()
        .collect();
    droplet_rig::plots::axial_profiles(
        &picks,
        "D = 2 um, E_in0 = 3.75e6 J/kg: pressure on the axis",
        &out.join("axial_profiles_d2um_high.png"),
    )?;
    droplet_rig::plots::fig9(&v.fig9, &out.join("fig9.png"))?;
    Ok(())
}

/// `validate --resolutions`: the convergence study. Prints one row per
/// quantity (its value at each resolution, the observed order, the
/// Richardson estimate ± its uncertainty, the seed's value) and writes
/// convergence.json, convergence.csv and convergence.png to `out`.
pub fn run_convergence(
    resolutions: &[f64],
    intensities: &[f64],
    replicas: u32,
    strength_scale: StrengthScale,
    density: ShotDensity,
    out: &Path,
) -> Result<()> {
    use droplet_rig::droplet::shot::PARTICLES_PER_RADIUS_RANGE;
    check_replicas(replicas)?;
    let (lo, hi) = PARTICLES_PER_RADIUS_RANGE;
    if let Some(bad) = resolutions.iter().find(|n| !(lo..=hi).contains(*n)) {
        anyhow::bail!("--resolutions: each R/dx must be in [{lo}, {hi}] (got {bad})");
    }
    super::out_path::writable_files_in(
        out,
        &["convergence.json", "convergence.csv", "convergence.png"],
    )?;
    let started = std::time::Instant::now();
    let c = droplet_rig::convergence::convergence(
        resolutions,
        intensities,
        replicas,
        strength_scale,
        density,
        &mut |case| {
            eprintln!(
                "running {case} ... ({:.0} s)",
                started.elapsed().as_secs_f64()
            )
        },
    )?;
    let mut csv = std::io::BufWriter::new(std::fs::File::create(out.join("convergence.csv"))?);
    writeln!(
        csv,
        "case,quantity,seed,particles_per_radius,value,std,order,converged,uncertainty"
    )?;
    println!(
        "{:<44} {:<46} {:>40} {:>6} {:>18} {:>8}",
        "case", "quantity", "values at R/dx coarse to fine", "order", "converged ± unc.", "seed"
    );
    for s in &c.series {
        let e = s.estimate;
        let values: Vec<String> = s.values.iter().map(|v| format!("{v:.3}")).collect();
        println!(
            "{:<44} {:<46} {:>40} {:>6} {:>18} {:>8.3}",
            s.case,
            s.quantity,
            values.join(" "),
            e.order.map_or("-".into(), |p| format!("{p:.2}")),
            format!("{:.3} ± {:.3}", e.converged, e.uncertainty),
            s.seed
        );
        for ((n, v), d) in s.particles_per_radius.iter().zip(&s.values).zip(&s.std) {
            writeln!(
                csv,
                "\"{}\",\"{}\",{},{},{},{},{},{},{}",
                s.case,
                s.quantity,
                s.seed,
                n,
                v,
                d,
                e.order.map_or(String::new(), |p| p.to_string()),
                e.converged,
                e.uncertainty
            )?;
        }
    }
    println!(
        "resolutions {:?}, {replicas} replica(s), {:.0} s",
        resolutions,
        started.elapsed().as_secs_f64()
    );
    std::fs::write(
        out.join("convergence.json"),
        serde_json::to_string_pretty(&c)?,
    )?;
    droplet_rig::plots::convergence(&c.series, &out.join("convergence.png"))?;
    if let Some(s) = &c.stopped {
        anyhow::bail!(
            "the study stopped at {s}; the resolutions before it are in {}",
            out.join("convergence.json").display()
        );
    }
    Ok(())
}
