//! `droplet-rig`: the command-line entry point. Only this file owns process
//! state (threads, exit codes, the clock used for wall times).

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use std::path::PathBuf;

mod cli;

/// A virtual femtosecond-laser / liquid-tin-droplet experiment rig around a
/// contact-SPH solver.
#[derive(Parser)]
#[command(name = "droplet-rig", version, about, long_about = None)]
struct Cli {
    /// Worker threads for the solver (default: all cores).
    #[arg(long, global = true)]
    threads: Option<usize>,
    #[command(subcommand)]
    command: Command,
}

/// DDS and shot settings shared by `launch` and `node` (each overrides the file).
#[derive(clap::Args)]
struct RigFlags {
    /// DDS domain id (default: the file, then ROS_DOMAIN_ID, else 0).
    #[arg(long)]
    domain_id: Option<u16>,
    /// Service mapping: enhanced (Fast DDS, the Jazzy default) or cyclone (rmw_cyclonedds).
    #[arg(long, value_parser = ["enhanced", "cyclone"])]
    service_mapping: Option<String>,
    /// Shot resolution (default: the file's, else preview).
    #[arg(long, value_parser = crate::cli::choice::<droplet_rig::droplet::shot::Fidelity>())]
    fidelity: Option<droplet_rig::droplet::shot::Fidelity>,
    /// Each shot runs to t* = c0 t / R (default: the file's, else 3).
    #[arg(long)]
    end_t_star: Option<f64>,
    /// Stop after this many seconds (default: run until interrupted).
    #[arg(long)]
    duration_s: Option<f64>,
    /// Let DDS discovery use every network interface, not just 127.0.0.1.
    #[arg(long)]
    all_networks: bool,
    /// The run id in every shot id, run_id × 10^6 + n (default: the file's,
    /// else the start time in Unix milliseconds, so a restart repeats no id).
    #[arg(long)]
    run_id: Option<u64>,
}

impl RigFlags {
    fn args<'a>(&'a self, file: Option<&'a std::path::Path>) -> cli::launch::LaunchArgs<'a> {
        cli::launch::LaunchArgs {
            file,
            domain_id: self.domain_id,
            service_mapping: self.service_mapping.as_deref(),
            fidelity: self.fidelity,
            end_t_star: self.end_t_star,
            duration_s: self.duration_s,
            all_networks: self.all_networks,
            run_id: self.run_id,
        }
    }
}

#[derive(Subcommand)]
enum Command {
    /// Run a solver scene described in YAML and write summary.json and
    /// particle CSVs (x,y,z,vx,vy,vz,rho,p,e,m; SI units) into --out.
    Sim {
        /// Scene file (see docs/scene_schema.md).
        scene: PathBuf,
        /// Output directory (created if missing).
        #[arg(long, default_value = "recordings/sim")]
        out: PathBuf,
        /// Multiply every region's lattice spacing by this factor (resolution study).
        #[arg(long, default_value_t = 1.0)]
        spacing_scale: f64,
        /// Refuse scenes of more particles than this (default: what the
        /// machine's available memory holds at ~1.4 kB a particle).
        #[arg(long, allow_negative_numbers = true)]
        max_particles: Option<f64>,
        /// Refuse runs estimated (end time over the first stable time
        /// step) to take more steps than this.
        #[arg(long, default_value_t = 1e8, allow_negative_numbers = true)]
        max_steps: f64,
    },
    /// Run one virtual shot without ROS: the laser pulse heats the skin of a
    /// scaled tin droplet (similarity to the experimental droplet), contact
    /// SPH with rate-dependent fracture runs to --end-t-star, and DIR gets
    /// shot.json, axial profiles, pressure slices and shell velocities.
    /// Default: the seed's high-intensity setting (1.66 mJ, 7.3e13 W/cm^2).
    Shot(cli::shot::ShotArgs),
    /// Run the rig on ROS 2 in one process: droplet generator, laser,
    /// target, cameras, clock and sequencer nodes under /rig, DDS on
    /// loopback only unless --all-networks. Stops on Ctrl-C or after
    /// --duration-s.
    Launch {
        /// Launch config (launch_configs/*.yaml, ROS 2 ros__parameters layout).
        file: Option<PathBuf>,
        #[command(flatten)]
        rig: RigFlags,
        /// Record these topics to MCAP (`all`, or full names separated by
        /// commas); default: the file's `record:` list. `none` records nothing.
        #[arg(long, value_delimiter = ',')]
        record: Option<Vec<String>>,
        /// The recording (default: recordings/rig-<UTC time>.mcap).
        #[arg(long)]
        record_out: Option<PathBuf>,
        #[command(flatten)]
        rerun: cli::shot::RerunArgs,
    },
    /// Run one instrument as its own ROS 2 process (wall time), talking to
    /// the other nodes over topics and services; the params file is a
    /// launch config or a plain ROS 2 parameters file.
    Node {
        /// The instrument.
        #[arg(value_enum)]
        name: droplet_rig::ros::nodes::NodeKind,
        /// Parameters (ROS 2 ros__parameters layout, optionally with a `launch:` block).
        #[arg(long)]
        params: Option<PathBuf>,
        #[command(flatten)]
        rig: RigFlags,
    },
    /// Record rig topics from ROS 2 (this or another process) to MCAP, in
    /// the rosbag2 layout, until Ctrl-C or --duration-s.
    Record(cli::bag::RecordArgs),
    /// Republish an MCAP recording on ROS 2 with its original timing.
    Replay(cli::bag::ReplayArgs),
    /// Two-temperature model of the skin layer (seed, Appendices A-B):
    /// heating depth dR from the absorbed fluence, T_e/T_i profiles at 10
    /// ps (CSV, PNG with --out), or --rebuild-table for the cached dR table.
    TwoTemp(cli::two_temp::TwoTempArgs),
    /// Print a recording's topics, types, counts, duration and embedded
    /// configuration.
    Info {
        /// The recording.
        file: PathBuf,
        /// Print JSON instead.
        #[arg(long)]
        json: bool,
    },
    /// Rebuild an indexed recording from every complete chunk of a damaged
    /// one (e.g. after kill -9) and report how many messages it kept.
    Recover {
        /// The damaged recording.
        file: PathBuf,
        /// The rebuilt file.
        #[arg(short, long)]
        out: PathBuf,
    },
    /// Render an intensity × delay grid of side-camera shadowgraphs as one
    /// PNG (the seed's Fig. 2): one shot per intensity, the late-time model
    /// at each delay.
    ContactSheet(cli::contact_sheet::ContactSheetArgs),
    /// Shadowgraphs of the late-time (µs) model from given shell
    /// velocities, without a shot: the side and rear cameras at each delay
    /// (PNGs under OUT/camera/<view>/) and OUT/late_time.json with the
    /// model's break-up, collapse, lobes and jets.
    LateTime(cli::late_time::LateTimeArgs),
    /// The speed-accuracy trade study: each shot of a set (energies x
    /// polarisations x droplet diameters) answered each way (a level, an
    /// R/dx, a geometry) and by a reference; prints each way's cost and
    /// largest error per output and writes study.csv, study.json (the
    /// planner's file) and study.png into --out.
    Study(cli::study::StudyArgs),
    /// The planner: the cheapest way of answering a shot that meets a
    /// request (--tolerance on --outputs, --budget-s), from the trade
    /// table `study` writes (the shipped one by default); prints the way,
    /// its predicted wall time and errors. `shot` takes the same options.
    Plan {
        #[command(flatten)]
        request: cli::plan::PlanArgs,
        /// The shot's polarisation, which sets its geometry (r-z unless
        /// linear).
        #[arg(long, default_value = "ignored")]
        polarization: droplet_rig::droplet::shot::Polarization,
        /// The shot's pulse energy (J): the prediction rests on the studied
        /// shots nearest in energy on either side (default: on all).
        #[arg(long)]
        energy_j: Option<f64>,
    },
    /// Compare the shot physics with the seed's reported numbers (pressures
    /// of the D = 2 um runs, the D = 4 um rear velocity, Fig. 9 velocities
    /// against intensity); prints a table and writes validation.json,
    /// fig9.csv and PNG plots into --out.
    Validate {
        /// Resolution of every run.
        #[arg(long, value_parser = crate::cli::choice::<droplet_rig::droplet::shot::Fidelity>(), default_value = "standard")]
        fidelity: droplet_rig::droplet::shot::Fidelity,
        /// Fig. 9 intensities (W/cm^2).
        #[arg(
            long,
            value_delimiter = ',',
            default_value = "1.1e13,2e13,3e13,4.5e13,6e13,7.3e13"
        )]
        intensities_w_cm2: Vec<f64>,
        /// Replicas of each velocity case (1–16): the velocities are their
        /// means, with standard deviations (`shot --replicas`).
        #[arg(long, default_value_t = 1)]
        replicas: u32,
        /// At which droplet's strain rates the Fig. 9 shots read the
        /// tensile strength (`shot --strength-scale`).
        #[arg(long, value_parser = crate::cli::choice::<droplet_rig::droplet::shot::StrengthScale>(), default_value = "simulated")]
        strength_scale: droplet_rig::droplet::shot::StrengthScale,
        /// The density model of every shot (`shot --density`).
        #[arg(long, value_parser = crate::cli::choice::<droplet_rig::droplet::shot::ShotDensity>(), default_value = "continuity")]
        density: droplet_rig::droplet::shot::ShotDensity,
        /// A convergence study instead of one resolution: the validation at
        /// each of these R/dx (e.g. 32,48,64,96,128,192), with the observed
        /// order and a Richardson estimate of every quantity
        /// (convergence.json, .csv, .png in OUT).
        #[arg(long, value_delimiter = ',')]
        resolutions: Vec<f64>,
        /// Output directory.
        #[arg(long, default_value = "recordings/validation")]
        out: PathBuf,
    },
    /// Run the verification suite against exact solutions and print a table
    /// (case, N, error, observed order, tolerance, pass). Exits non-zero if
    /// any case fails.
    Verify {
        /// Run the reduced-size cases used by the test suite.
        #[arg(long)]
        quick: bool,
        /// Only run cases whose name contains this text.
        #[arg(long)]
        only: Option<String>,
        /// Also write the table as JSON here.
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// Measure pair-loop and full-step throughput of a 3D tin lattice
    /// (particle-updates/s, pair-interactions/s) on one thread and on all.
    Bench {
        /// Particle counts (approximate) to measure.
        #[arg(long, value_delimiter = ',', default_value = "100000,1000000")]
        particles: Vec<usize>,
        /// Timed repetitions per measurement (the best is reported).
        #[arg(long, default_value_t = 3)]
        repeats: usize,
        /// Write the results as JSON here.
        #[arg(long)]
        json: Option<PathBuf>,
        /// Measure the MCAP recorder's throughput instead of the solver.
        #[arg(long)]
        recording: bool,
        /// Measure shadowgraph rendering (1024 × 1024 frames) instead of the solver.
        #[arg(long)]
        shadowgraph: bool,
    },
}

fn main() {
    if let Err(e) = run() {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}

fn run() -> Result<()> {
    cli::logging::init();
    let cli = Cli::parse();
    if let Some(n) = cli.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .context("setting --threads")?;
    }
    match cli.command {
        Command::Sim {
            scene,
            out,
            spacing_scale,
            max_particles,
            max_steps,
        } => cli::sim::run(
            &scene,
            &out,
            spacing_scale,
            cli::sim::Limits {
                max_particles: max_particles.unwrap_or_else(cli::sim::memory_budget),
                max_steps,
            },
        ),
        Command::Shot(args) => cli::shot::run(args),
        Command::Study(args) => cli::study::run(args),
        Command::Plan {
            request,
            polarization,
            energy_j,
        } => cli::plan::run(
            &request,
            droplet_rig::droplet::setup::Symmetry::simplest_for(
                polarization.simulated_absorption(),
            ),
            energy_j,
        ),
        Command::Launch {
            file,
            rig,
            record,
            record_out,
            rerun,
        } => cli::launch::run(rig.args(file.as_deref()), record, record_out, &rerun),
        Command::Node { name, params, rig } => {
            cli::launch::run_one(name, rig.args(params.as_deref()))
        }
        Command::ContactSheet(a) => cli::contact_sheet::run(a),
        Command::LateTime(a) => cli::late_time::run(a),
        Command::Record(a) => cli::bag::run_record(a),
        Command::Replay(a) => cli::bag::run_replay(a),
        Command::TwoTemp(a) => cli::two_temp::run_cmd(a),
        Command::Info { file, json } => cli::bag::run_info(&file, json),
        Command::Recover { file, out } => cli::bag::run_recover(&file, &out),
        Command::Validate {
            resolutions,
            intensities_w_cm2,
            replicas,
            strength_scale,
            density,
            out,
            ..
        } if !resolutions.is_empty() => cli::validate::run_convergence(
            &resolutions,
            &intensities_w_cm2,
            replicas,
            strength_scale,
            density,
            &out,
        ),
        Command::Validate {
            fidelity,
            intensities_w_cm2,
            replicas,
            strength_scale,
            density,
            out,
            ..
        } => cli::validate::run(
            fidelity,
            &intensities_w_cm2,
            replicas,
            strength_scale,
            density,
            &out,
        ),
        Command::Verify { quick, only, json } => {
            cli::verify::run(quick, only.as_deref(), json.as_deref())
        }
        Command::Bench {
            recording: true,
            json,
            ..
        } => cli::bench::run_recording(json.as_deref()),
        Command::Bench {
            shadowgraph: true,
            repeats,
            ..
        } => cli::bench::run_shadowgraph(repeats),
        Command::Bench {
            particles,
            repeats,
            json,
            ..
        } => cli::bench::run(&particles, repeats, json.as_deref()),
    }
}
