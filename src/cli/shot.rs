//! `droplet-rig shot`: one virtual shot without ROS.

use anyhow::{Context, Result};
use droplet_rig::droplet::setup::Symmetry;
use droplet_rig::droplet::shot::{Fidelity, LaserInput, ShotResult, ShotSpec, run_shot};
use droplet_rig::late_time::{Half, LateTimeModel};
use std::io::Write;
use std::path::Path;
use std::time::Instant;

/// Command-line options of `shot`.
#[derive(clap::Args)]
pub struct ShotArgs {
    /// Pulse energy on target (J); the laser's range is 8e-5 to 1.66e-3 J.
    #[arg(long, conflicts_with = "intensity_w_cm2")]
    pub energy_j: Option<f64>,
    /// Peak intensity I_L = 4E/(tau pi D_L^2) (W/cm^2) instead of an energy.
    #[arg(long)]
    pub intensity_w_cm2: Option<f64>,
    /// Experimental droplet diameter (m).
    #[arg(long, default_value_t = 49e-6)]
    pub diameter_m: f64,
    /// Radius of the simulated (scaled) droplet (m).
    #[arg(long, default_value_t = 1e-6)]
    pub sim_radius_m: f64,
    /// Resolution (a cost class): preview, standard, fine, extra are
    /// R/dx = 20, 64, 100, 200 in r-z and 12, 20, 32, 48 in the 3D quarter.
    #[arg(long, value_parser = crate::cli::choice::<droplet_rig::droplet::shot::Fidelity>(), default_value = "standard")]
    pub fidelity: Fidelity,
    /// Lattice particles per radius R/dx in place of the fidelity's
    /// (4-400; convergence studies).
    #[arg(long)]
    pub particles_per_radius: Option<f64>,
    /// Run until t* = c0 t / R.
    #[arg(long, default_value_t = 5.0)]
    pub end_t_star: f64,
    /// Geometry: `axisymmetric` (the r-z meridian plane, rings), `quarter`
    /// (3D, two mirror planes) or `full` (the whole 3D sphere). Default:
    /// axisymmetric, the quarter for linear polarisation (which is not
    /// symmetric about the laser axis).
    #[arg(long, value_parser = crate::cli::choice::<Symmetry>())]
    pub geometry: Option<Symmetry>,
    /// Accept pulse energies outside the real laser's range.
    #[arg(long)]
    pub allow_out_of_range: bool,
    /// Heating depth dR: a depth in m, `computed` (the cached 2T table at
    /// the absorbed fluence A*I_L*tau_L) or `fresh` (a new 2T run).
    #[arg(long, default_value = "7e-8")]
    pub heating_depth: droplet_rig::droplet::shot::HeatingDepthRequest,
    /// Polarisation of the pulse: `ignored` (the seed's cos(theta)
    /// deposition), `circular`, `linear` (E along +y) or `linear:<deg>`
    /// (E at deg from +y towards +z; 0 or 90 in the quarter droplet).
    /// Fresnel absorptance of liquid tin; the total absorbed energy is kept.
    #[arg(long, default_value = "ignored")]
    pub polarization: droplet_rig::droplet::shot::Polarization,
    /// At which droplet's strain rates the tensile strength is read:
    /// `simulated` (the scaled droplet's own, as the seed's runs) or
    /// `experimental` (rates × R_sim/R_exp, the droplet the shot stands for).
    #[arg(long, value_parser = crate::cli::choice::<droplet_rig::droplet::shot::StrengthScale>(), default_value = "simulated")]
    pub strength_scale: droplet_rig::droplet::shot::StrengthScale,
    /// The solver's density model: `continuity` (everywhere; the shot's
    /// default) or `interior_summation` (summation inside, continuity at
    /// free surfaces and cracks; converges on strong shocks, but stops on
    /// the energy floor at R/dx = 192; docs/numerics.md).
    #[arg(long, value_parser = crate::cli::choice::<droplet_rig::droplet::shot::ShotDensity>(), default_value = "continuity")]
    pub density: droplet_rig::droplet::shot::ShotDensity,
    /// Output directory.
    #[arg(long, default_value = "recordings/shot")]
    pub out: std::path::PathBuf,
    /// Shadowgraphs of the late-time droplet at these delays after the
    /// pulse (s, 0–100 µs), e.g. 1e-7,5e-7,2e-6: one PNG per camera and
    /// delay under OUT/camera/<view>/, their metadata in shot.json.
    #[arg(long, value_delimiter = ',')]
    pub camera_delays_s: Vec<f64>,
    /// Bits per shadowgraph pixel: 8 or 16.
    #[arg(long, default_value_t = 8)]
    pub camera_bit_depth: u8,
    /// Also run replicas 1..N−1 of the shot (1–64): the CFL number scaled
    /// by 1 + k·1e-4, which changes only the sequence of time steps and so
    /// samples the spread of the fracture's outcome; their mean, standard
    /// deviation and range go to shot.json `replicas` and the summary.
    #[arg(long, default_value_t = 1)]
    pub replicas: u32,
    #[command(flatten)]
    pub rerun: RerunArgs,
    /// A request instead of a resolution (`--tolerance`, `--budget-s`,
    /// `--outputs`): the planner picks the way (docs/study.md).
    #[command(flatten)]
    pub plan: super::plan::PlanArgs,
}

/// The most replicas `shot --replicas` runs.
const MAX_REPLICAS: u32 = 64;

/// Replicas 1..n−1 of `spec` beside `first` (replica 0): mean, standard
/// deviation, range and values of the shell velocities and the spalled
/// cap; None for n = 1.
fn replica_spread(
    spec: &ShotSpec,
    first: &ShotResult,
    n: u32,
) -> Result<Option<serde_json::Value>> {
    use droplet_rig::stats::Running;
    if n <= 1 {
        return Ok(None);
    }
    let sample = |r: &ShotResult| {
        [
            r.front_transverse_m_s,
            r.rear_longitudinal_m_s,
            r.spall.cap_half_angle_rad.map_or(0.0, f64::to_degrees),
        ]
    };
    let mut values = vec![sample(first)];
    for k in 1..n {
        eprintln!("droplet-rig: replica {k} of {}", n - 1);
        let r = run_shot(
            &ShotSpec {
                replica: k,
                ..spec.clone()
            },
            &mut |_: f64| {},
        )?;
        values.push(sample(&r));
    }
    let stats = |i: usize| {
        let xs: Vec<f64> = values.iter().map(|v| v[i]).collect();
        let mut run = Running::default();
        xs.iter().for_each(|x| run.push(*x));
        serde_json::json!({
            "mean": run.mean(),
            "std": run.std(),
            "min": xs.iter().cloned().fold(f64::INFINITY, f64::min),
            "max": xs.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
            "values": xs,
        })
    };
    Ok(Some(serde_json::json!({
        "count": n,
        "cfl_step_per_replica": droplet_rig::droplet::shot::REPLICA_CFL_STEP,
        "front_transverse_m_s": stats(0),
        "rear_longitudinal_m_s": stats(1),
        "spall_cap_half_angle_deg": stats(2),
    })))
}

/// The side and rear shadowgraph cameras at `delay_s`, range-checked.
pub(crate) fn shadowgraph_cameras(
    delay_s: f64,
    bit_depth: u8,
) -> Result<[droplet_rig::render::ShadowgraphCamera; 2]> {
    use droplet_rig::render::ShadowgraphCamera;
    let cams = [
        ShadowgraphCamera::side(delay_s),
        ShadowgraphCamera::rear(delay_s),
    ]
    .map(|c| ShadowgraphCamera { bit_depth, ..c });
    for c in &cams {
        c.validate()
            .map_err(|e| anyhow::anyhow!("--camera-delays-s / --camera-bit-depth: {e}"))?;
    }
    Ok(cams)
}

/// Render `model` at each delay with the side and rear cameras: PNGs under
/// OUT/camera/<view>/, and the images' metadata with the model's
/// late-time events (break-up, collapse, lobes, jets).
pub(crate) fn write_model_shadowgraphs(
    model: &LateTimeModel,
    delays: &[f64],
    bit_depth: u8,
    out: &Path,
) -> Result<serde_json::Value> {
    use droplet_rig::render::{analysis::extents, png::write_png, render};
    let mut images = Vec::new();
    for &d in delays {
        for cam in shadowgraph_cameras(d, bit_depth)? {
            let frame = render(&cam, model)?;
            let file = out
                .join("camera")
                .join(&cam.name)
                .join(format!("delay_{:.0}ns.png", d * 1e9));
            write_png(&frame, &file)?;
            let e = extents(&frame);
            images.push(serde_json::json!({
                "camera": cam.name,
                "delay_s": d,
                "exposure_s": cam.exposure_s,
                "pixel_m": cam.object_pixel_m(),
                "width": cam.width,
                "height": cam.height,
                "bit_depth": cam.bit_depth,
                "numerical_aperture": cam.numerical_aperture,
                "file": file.display().to_string(),
                "silhouette_px": e.map(|e| [e.horizontal_px, e.vertical_px]),
            }));
        }
    }
    Ok(serde_json::json!({
        "images": images,
        "late_time": {
            "omega_1_s": model.params().omega(),
            "breakup_time_s": model.breakup_time(),
            "collapse_time_s": model.collapse_time(),
            "front_velocity_m_s": model.params().front_velocity_m_s,
            "rear_velocity_m_s": model.params().rear_velocity_m_s,
            "transverse_contrast": model.params().transverse_contrast,
            "rear_transverse_contrast": model.params().rear_transverse_contrast,
            "ring_mass_fraction": model.params().ring_mass_fraction,
            "thinnest_walls": model.params().thinnest_walls,
            "walls_evolve": model.params().walls_evolve,
            "hole_gate_m": model.params().hole_gate_m,
            "half_breakup": model.half_breakup().map(|(t, half)| serde_json::json!({
                "time_s": t,
                "half": half,
                "pole": pole_json(model, t, half),
            })),
            "breakup_pole": model.breakup_time().map(|t| {
                let last = model.half_breakup().map_or(Half::Rear, |(_, h)| h.other());
                serde_json::json!({ "half": last, "pole": pole_json(model, t, last) })
            }),
            "lobe_nonlinear_s": model.lobe_nonlinear_s(),
            "l3_lobe_nonlinear_s": model.l3_lobe_nonlinear_s(),
            "jets": model.jets().iter().map(|j| serde_json::json!({
                "formed_s": j.formed_s,
                "direction_yz": [j.direction.y, j.direction.z],
                "direction": [j.direction.x, j.direction.y, j.direction.z],
                "volume_m3": j.volume_m3,
                "launch_speed_m_s": j.launch_speed_m_s,
                "breakup_s": j.breakup_s,
                "absorbed_s": j.absorbed_s,
            })).collect::<Vec<_>>(),
        },
    }))
}

/// Rerun options of `shot` (and `launch`).
#[derive(clap::Args, Clone)]
pub struct RerunArgs {
    /// Write no .rrd file (and stream nowhere unless --rerun-connect/--rerun-spawn).
    #[arg(long)]
    pub no_rerun: bool,
    /// Also stream to a running Rerun viewer or server (default URL
    /// rerun+http://127.0.0.1:9876/proxy).
    #[arg(long, num_args = 0..=1, default_missing_value = droplet_rig::viz::sink::DEFAULT_URL)]
    pub rerun_connect: Option<String>,
    /// Also start a Rerun viewer (`rerun` on PATH) and stream to it.
    #[arg(long)]
    pub rerun_spawn: bool,
    /// Most particles per logged snapshot (every k-th beyond it).
    #[arg(long, default_value_t = 10_000)]
    pub rerun_max_points: usize,
    /// What colours the particles.
    #[arg(long, value_enum, default_value = "pressure")]
    pub rerun_colour: droplet_rig::viz::ColourBy,
    /// A snapshot of the particles every this much t*.
    #[arg(long, default_value_t = 0.25)]
    pub rerun_every_t_star: f64,
}

impl RerunArgs {
    /// The sink's targets: the .rrd file `rrd` unless --no-rerun, plus the live ones.
    pub fn targets(&self, rrd: &Path) -> Vec<droplet_rig::viz::Target> {
        use droplet_rig::viz::Target;
        let mut t = Vec::new();
        if !self.no_rerun {
            t.push(Target::File(rrd.to_path_buf()));
        }
        if let Some(url) = &self.rerun_connect {
            t.push(Target::Connect(url.clone()));
        }
        if self.rerun_spawn {
            t.push(Target::Spawn);
        }
        t
    }
    /// The sink's options.
    pub fn options(&self) -> droplet_rig::viz::SinkOptions {
        droplet_rig::viz::SinkOptions {
            max_points: self.rerun_max_points,
            colour_by: self.rerun_colour,
            every_t_star: self.rerun_every_t_star,
        }
    }
}

/// Run the shot, show progress on a terminal, write the outputs.
pub fn run(a: ShotArgs) -> Result<()> {
    let mut spec = ShotSpec {
        droplet_diameter_m: a.diameter_m,
        sim_radius_m: a.sim_radius_m,
        fidelity: a.fidelity,
        particles_per_radius: a.particles_per_radius,
        end_t_star: a.end_t_star,
        symmetry: a
            .geometry
            .unwrap_or_else(|| Symmetry::simplest_for(a.polarization.simulated_absorption())),
        allow_out_of_range: a.allow_out_of_range,
        polarization: a.polarization,
        strength_scale: a.strength_scale,
        density: a.density,
        ..a.heating_depth.apply(ShotSpec::default())
    };
    if let Some(e) = a.energy_j {
        spec.laser = LaserInput::EnergyJ(e);
    }
    if let Some(i) = a.intensity_w_cm2 {
        spec.laser = LaserInput::IntensityWCm2(i);
    }
    let planned = if a.plan.requested() {
        if a.particles_per_radius.is_some() {
            anyhow::bail!(
                "--particles-per-radius names a resolution; --tolerance and --budget-s ask the planner for one: give one or the other"
            );
        }
        let (p, way, json) = super::plan::choose(&a.plan, spec.symmetry, spec.pulse_energy_j())?;
        spec = ShotSpec {
            symmetry: spec.symmetry,
            ..way.apply(&spec)
        };
        eprintln!(
            "droplet-rig: plan: `{}`, R/dx = {} (predicted ≤ {:.1} s)",
            p.way,
            spec.resolution(),
            p.predicted_wall_s
        );
        Some(json)
    } else {
        None
    };
    let bar = indicatif::ProgressBar::new(1000);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{spinner} shot [{bar:40}] {percent}% sim time, {elapsed} elapsed, eta {eta}",
        )
        .expect("valid template"),
    );
    for &d in &a.camera_delays_s {
        shadowgraph_cameras(d, a.camera_bit_depth)?;
    }
    if !(1..=MAX_REPLICAS).contains(&a.replicas) {
        anyhow::bail!(
            "--replicas must be in [1, {MAX_REPLICAS}] (got {})",
            a.replicas
        );
    }
    super::out_path::writable_files_in(&a.out, &["shot.json", "shell_velocities.csv"])?;
    let recording = droplet_rig::record::writer::timestamped_path(&a.out, "shot");
    let rrd = recording.with_extension("rrd");
    let targets = a.rerun.targets(&rrd);
    let mut sink = if targets.is_empty() {
        None
    } else {
        Some(droplet_rig::viz::RerunSink::new(
            &targets,
            a.rerun.options(),
        )?)
    };
    let wall = Instant::now();
    let mut progress = |f: f64| bar.set_position((f * 1000.0) as u64);
    let result = match sink.as_mut() {
        Some(sink) => run_shot(
            &spec,
            &mut droplet_rig::viz::WithProgress {
                sink,
                progress: &mut progress,
            },
        ),
        None => run_shot(&spec, &mut progress),
    };
    bar.finish_and_clear();
    let result = match result {
        Ok(r) => r,
        Err(droplet_rig::droplet::shot::ShotError::Solver {
            stopped: Some(st),
            t_star,
            diagnostic,
        }) => return Err(write_stopped(&st, &a.out, t_star, &diagnostic)),
        Err(e) => return Err(e.into()),
    };
    let wall_s = wall.elapsed().as_secs_f64();
    let cameras = droplet_rig::rig::camera::CameraTimings::default().cameras();
    // One late-time model of the shot, drawn by the recording's cameras,
    // the Rerun sink and `--camera-delays-s`.
    let model = droplet_rig::late_time::late_time_model(&result);
    if let Some(sink) = sink.as_mut() {
        sink.begin_shot(
            0,
            result.energy_j,
            result.intensity_w_cm2,
            result.spec.droplet_diameter_m,
        );
        sink.end_shot(&result, &model, &cameras);
        sink.finish()?;
    }
    write_recording(&result, &model, &spec, &recording, &cameras)?;
    let rrd_written = (!a.rerun.no_rerun).then_some(rrd.as_path());
    write_outputs(&result, wall_s, &a.out, &recording, rrd_written)?;
    if let Some(step) = result.eos_guard_first_step {
        eprintln!(
            "droplet-rig: {}",
            super::sim::guard_warning(result.eos_guard_hits, step)
        );
    }
    if !a.camera_delays_s.is_empty() {
        let cams =
            write_model_shadowgraphs(&model, &a.camera_delays_s, a.camera_bit_depth, &a.out)?;
        let path = a.out.join("shot.json");
        let mut j: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path)?)?;
        j["camera_images"] = cams["images"].clone();
        j["late_time"] = cams["late_time"].clone();
        std::fs::write(&path, serde_json::to_string_pretty(&j)?)?;
    }
    let mut s = summary(&result, wall_s);
    if let Some(plan) = planned {
        let path = a.out.join("shot.json");
        let mut j: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path)?)?;
        j["plan"] = plan.clone();
        std::fs::write(&path, serde_json::to_string_pretty(&j)?)?;
        s["plan"] = plan;
    }
    if let Some(spread) = replica_spread(&spec, &result, a.replicas)? {
        let path = a.out.join("shot.json");
        let mut j: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path)?)?;
        j["replicas"] = spread.clone();
        std::fs::write(&path, serde_json::to_string_pretty(&j)?)?;
        for key in ["front_transverse_m_s", "rear_longitudinal_m_s"] {
            let x = &spread[key];
            s["replicas"][key] = format!(
                "{:.1} ± {:.1} (range {:.1}–{:.1}, N = {})",
                x["mean"].as_f64().unwrap_or(f64::NAN),
                x["std"].as_f64().unwrap_or(f64::NAN),
                x["min"].as_f64().unwrap_or(f64::NAN),
                x["max"].as_f64().unwrap_or(f64::NAN),
                a.replicas
            )
            .into();
        }
    }
    s["recording"] = recording.display().to_string().into();
    if !a.rerun.no_rerun {
        s["rerun"] = rrd.display().to_string().into();
    }
    println!("{}", serde_json::to_string_pretty(&s)?);
    Ok(())
}

/// The key numbers printed to stdout.
fn summary(r: &ShotResult, wall_s: f64) -> serde_json::Value {
    serde_json::json!({
        "intensity_w_cm2": r.intensity_w_cm2,
        "absorbed_specific_energy_j_kg": r.absorbed_specific_energy_j_kg,
        "e_in0_j_kg": r.e_in0_j_kg,
        "initial_peak_pressure_gpa": r.initial_peak_pressure_pa / 1e9,
        "front_transverse_m_s": r.front_transverse_m_s,
        "rear_longitudinal_m_s": r.rear_longitudinal_m_s,
        "polarization": r.spec.polarization.to_string(),
        "strength_scale": r.spec.strength_scale,
        "density": r.spec.density,
        "front_azimuthal_contrast": r.front_azimuthal.contrast,
        "rear_azimuthal_contrast": r.rear_azimuthal.contrast,
        "velocities_converged": r.velocities_converged,
        "cavitation": r.cavitation.present,
        "spall": r.spall.detected,
        "geometry": droplet_rig::choice::Choice::name(r.spec.symmetry),
        "particles_per_radius": r.spec.resolution(),
        "particles": r.particles,
        "wall_s": wall_s,
    })
}

/// The shot as a ROS 2 MCAP recording at `path`.
fn write_recording(
    r: &ShotResult,
    model: &LateTimeModel,
    spec: &ShotSpec,
    path: &Path,
    cameras: &[droplet_rig::rig::camera::CameraSettings],
) -> Result<()> {
    use droplet_rig::record::{Provenance, Recorder, TopicFilter, writer};
    let provenance = Provenance {
        command: std::env::args().collect::<Vec<_>>().join(" "),
        config: serde_json::to_string_pretty(spec)?,
        config_format: "json".into(),
        fidelity: format!("{:?}", spec.fidelity).to_lowercase(),
        seed: 0,
    };
    let mut rec = Recorder::create(path, &provenance, TopicFilter::All)?;
    droplet_rig::record::shot::record_shot(&mut rec, "/rig", r, model, writer::now_ns(), cameras)?;
    rec.finish()?;
    Ok(())
}

/// `shot.json` of a shot whose solver stopped: `stopped` with the reason,
/// the step and everything measured up to it; the error to exit with.
fn write_stopped(
    st: &droplet_rig::droplet::shot::StoppedShot,
    out: &Path,
    t_star: f64,
    diagnostic: &droplet_rig::sph::SolverError,
) -> anyhow::Error {
    let path = out.join("shot.json");
    let text = serde_json::to_string_pretty(&serde_json::json!({ "stopped": st }));
    let written = text
        .map_err(anyhow::Error::from)
        .and_then(|t| std::fs::write(&path, t).map_err(anyhow::Error::from));
    match written {
        Ok(()) => anyhow::anyhow!(
            "the solver stopped at t* = {t_star:.3}: {diagnostic}; what was measured up to step {} is in {}",
            st.step,
            path.display()
        ),
        Err(e) => anyhow::anyhow!(
            "the solver stopped at t* = {t_star:.3}: {diagnostic}; writing {} failed too: {e}",
            path.display()
        ),
    }
}

fn write_outputs(
    r: &ShotResult,
    wall_s: f64,
    out: &Path,
    recording: &Path,
    rrd: Option<&Path>,
) -> Result<()> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let mut json = serde_json::to_value(r)?;
    json["wall_s"] = wall_s.into();
    json["recording"] = recording.display().to_string().into();
    if let Some(p) = rrd {
        json["rerun"] = p.display().to_string().into();
    }
    std::fs::write(out.join("shot.json"), serde_json::to_string_pretty(&json)?)?;
    for p in &r.profiles {
        let mut f = std::io::BufWriter::new(std::fs::File::create(
            out.join(format!("axial_profile_tstar_{:.2}.csv", p.t_star)),
        )?);
        writeln!(f, "x_over_r,pressure_pa,velocity_m_s,density_kg_m3")?;
        for k in 0..p.x_over_r.len() {
            writeln!(
                f,
                "{},{:e},{:e},{:e}",
                p.x_over_r[k], p.pressure_pa[k], p.velocity_m_s[k], p.density_kg_m3[k]
            )?;
        }
    }
    for s in &r.slices {
        let mut f = std::io::BufWriter::new(std::fs::File::create(
            out.join(format!("slice_tstar_{:.2}.csv", s.t_star)),
        )?);
        writeln!(f, "x_over_r,y_over_r,pressure_pa")?;
        for (x, y, p) in &s.cells {
            writeln!(f, "{x},{y},{p:e}")?;
        }
    }
    droplet_rig::plots::viewer_panel(r, &out.join("viewer.png"))?;
    droplet_rig::plots::axial_profiles(
        &r.profiles,
        "Pressure on the laser axis",
        &out.join("axial_profiles.png"),
    )?;
    if let Some(s) = r
        .slices
        .iter()
        .min_by(|a, b| (a.t_star - 1.0).abs().total_cmp(&(b.t_star - 1.0).abs()))
    {
        droplet_rig::plots::slice(s, "Pressure through the axis", &out.join("slice.png"))?;
    }
    let mut f = std::io::BufWriter::new(std::fs::File::create(out.join("shell_velocities.csv"))?);
    writeln!(f, "t_star,front_transverse_m_s,rear_longitudinal_m_s")?;
    for h in &r.shell_history {
        writeln!(
            f,
            "{},{},{}",
            h.t_star, h.front_transverse_m_s, h.rear_longitudinal_m_s
        )?;
    }
    Ok(())
}

/// A pole's wall at t: its ratio to the mean wall and, where the wall
/// evolves, its mass ratio and its lag behind the mean shell (over R).
fn pole_json(model: &LateTimeModel, t: f64, half: Half) -> serde_json::Value {
    let state = model.pole_wall_state(t, half);
    serde_json::json!({
        "thinnest_wall_ratio": model.thinnest_wall_ratio(t, half),
        "mass_ratio": state.map(|s| s.0),
        "lag_over_r": state.map(|s| s.1),
    })
}
