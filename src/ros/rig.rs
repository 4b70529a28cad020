//! The rig over ROS 2: one process, one DDS participant restricted to
//! loopback by default, one ROS 2 node per instrument, each a thin adapter.
//!
//! Topics (namespace `/rig` by default; types in `msgs/droplet_rig_msgs`):
//! - `/rig/laser/trigger` (FireTrigger, subscribed): fire on the next droplet;
//! - `/rig/laser/fire` (service Fire): the same with an answer;
//! - `/rig/droplet_generator/droplet` (Droplet), `/rig/laser/pulse`
//!   (LaserPulse), `/rig/target/shells` (ShellVelocities),
//!   `/rig/target/axial_profile` (AxialProfile), `/rig/target/status`
//!   (TargetStatus), `/rig/target/particles` (sensor_msgs/PointCloud2: the
//!   droplet at the end of the simulated window), `/rig/camera/<side|rear>/
//!   {image_raw, camera_info}` (sensor_msgs), `/clock` (rosgraph_msgs/Clock,
//!   sim time).
//!
//! QoS: reliable, volatile, keep-last 10 on every topic; keep-last 1024 on
//! the service request and reply topics, so bursts are answered, not lost.
//! Shots run one at a time on a worker thread. Every trigger (topic,
//! service, the launch config's scan) is accepted or refused in one place,
//! the laser's `Desk` over `rig::shots::ShotBook`, which gives the shot id
//! every later message carries; at most `queue_capacity` accepted shots are
//! open at once, and each ends `done` or `failed` (see `target.rs`).

use super::launch_config::{ClockMode, LaunchConfig, Mapping};
use super::matching::wait_for_readers;
use super::parameter_services::RigNode;
use super::parameters::{LiveParameters, live_parameters};
use super::replies::FireService;
use super::target::*;
pub use super::wire::Remaps;
use super::wire::{Tapped, Wiring, context, publisher, subscription};
use crate::droplet::shot::Fidelity;
use crate::interface::convert::*;
use crate::interface::msgs::*;
use crate::rig::camera::CameraTimings;
use crate::rig::droplet_generator::{DropletEvent, DropletGenerator, DropletGeneratorSettings};
use crate::rig::laser::{Laser, LaserSettings, PulseEvent};
use crate::rig::sequencer::{ScanPlan, ScanShot, Sequencer};
use crate::rig::shots::{Ending, NO_SHOT, RunId, ShotBook, is_busy};
use anyhow::Result;
use ros2_client::dds::ServiceMapping;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Sender, channel};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// How the rig is reached and run.
#[derive(Clone, Debug)]
pub struct RigOptions {
    /// DDS domain (ROS_DOMAIN_ID).
    pub domain_id: u16,
    /// Restrict DDS to 127.0.0.1 (default true).
    pub loopback_only: bool,
    /// Service wire mapping: Enhanced (Fast DDS, the Jazzy default RMW) or
    /// Cyclone (rmw_cyclonedds).
    pub service_mapping: ServiceMapping,
    /// Shot resolution.
    pub fidelity: Fidelity,
    /// The planner's resolution for the launch file's request, used while
    /// a shot runs in the geometry it was planned for (the fidelity's
    /// otherwise).
    pub planned: Option<crate::ros::launch_config::PlannedResolution>,
    /// End of each shot, t* = c0 t / R.
    pub end_t_star: f64,
    /// Heating depth of each shot.
    pub heating_depth: crate::droplet::shot::HeatingDepthRequest,
    /// At which droplet's strain rates each shot reads the tensile strength.
    pub strength_scale: crate::droplet::shot::StrengthScale,
    /// Seed of the instruments' random streams.
    pub seed: u64,
    /// Accepted shots that may be open (waiting or running) at once.
    pub queue_capacity: usize,
    /// The run id in every shot id (`run_id × 10⁶ + n`); None: the start
    /// time in Unix milliseconds.
    pub run_id: Option<u64>,
    /// Node namespace.
    pub namespace: String,
    /// Laser parameters.
    pub laser: LaserSettings,
    /// Droplet generator parameters.
    pub droplet_generator: DropletGeneratorSettings,
    /// A scan the rig runs by itself, publishing per-setting statistics.
    pub sequencer: Option<ScanPlan>,
    /// Pace droplet arrivals to wall time.
    pub wall_clock: bool,
    /// Camera delays and exposures (live parameters of `cameras`).
    pub cameras: CameraTimings,
    /// Topic and service remaps (full name → full name).
    pub remaps: Remaps,
    /// Topics to record (`all` or full names); empty: no recording.
    pub record_topics: Vec<String>,
    /// The recording; None: `recordings/rig-<UTC time>.mcap`.
    pub record_path: Option<std::path::PathBuf>,
    /// The launch config's text, stored in the recording's metadata.
    pub config_text: String,
    /// Write a Rerun `.rrd` next to the MCAP recording (when recording).
    pub rerun_file: bool,
    /// Live Rerun targets (viewers), whether or not recording.
    pub rerun_live: Vec<crate::viz::Target>,
    /// What the Rerun sink logs.
    pub rerun_options: crate::viz::SinkOptions,
}

/// How the target runs each shot (the launch block's `fidelity`,
/// `end_t_star`, `heating_depth` and `strength_scale`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct TargetShot {
    pub fidelity: Fidelity,
    /// The planned (geometry, R/dx), if the launch file made a request.
    pub planned: Option<(crate::droplet::setup::Symmetry, f64)>,
    pub end_t_star: f64,
    pub heating_depth: crate::droplet::shot::HeatingDepthRequest,
    pub strength_scale: crate::droplet::shot::StrengthScale,
}

impl RigOptions {
    /// The shot settings the target node uses.
    pub(crate) fn target_shot(&self) -> TargetShot {
        TargetShot {
            fidelity: self.fidelity,
            planned: self
                .planned
                .as_ref()
                .map(|p| (p.geometry, p.particles_per_radius)),
            end_t_star: self.end_t_star,
            heating_depth: self.heating_depth,
            strength_scale: self.strength_scale,
        }
    }

    /// This run's id: the one asked for, or the start time.
    pub(crate) fn run(&self) -> Result<RunId> {
        let run = match self.run_id {
            Some(id) => RunId::new(id)?,
            None => RunId::from_wall_clock(),
        };
        log::info!("run {}: shot ids {} onwards", run.get(), run.shot_id(1));
        Ok(run)
    }

    /// Options from a launch file (flags may override them afterwards).
    pub fn from_launch(cfg: &LaunchConfig) -> Self {
        let l = &cfg.launch;
        RigOptions {
            domain_id: l.domain_id.unwrap_or(RigOptions::default().domain_id),
            loopback_only: l.loopback_only,
            service_mapping: match l.service_mapping {
                Mapping::Enhanced => ServiceMapping::Enhanced,
                Mapping::Cyclone => ServiceMapping::Cyclone,
            },
            fidelity: l.fidelity,
            planned: l.planned.clone(),
            end_t_star: l.end_t_star,
            heating_depth: l.heating_depth,
            strength_scale: l.strength_scale,
            seed: l.seed,
            queue_capacity: l.queue_capacity,
            run_id: l.run_id,
            namespace: l.namespace.trim_end_matches('/').to_string(),
            laser: cfg.laser.clone(),
            droplet_generator: cfg.droplet_generator.clone(),
            sequencer: cfg.sequencer.clone(),
            wall_clock: l.clock == ClockMode::Wall,
            cameras: cfg.cameras.clone(),
            remaps: l.remap.clone(),
            record_topics: l.record.clone(),
            record_path: None,
            config_text: String::new(),
            rerun_file: true,
            rerun_live: Vec::new(),
            rerun_options: crate::viz::SinkOptions::default(),
        }
    }
}

impl Default for RigOptions {
    fn default() -> Self {
        RigOptions {
            domain_id: std::env::var("ROS_DOMAIN_ID")
                .ok()
                .and_then(|d| d.parse().ok())
                .unwrap_or(0),
            loopback_only: true,
            service_mapping: ServiceMapping::Enhanced,
            fidelity: Fidelity::Preview,
            planned: None,
            end_t_star: 3.0,
            heating_depth: Default::default(),
            strength_scale: Default::default(),
            seed: 1,
            queue_capacity: 8,
            run_id: None,
            namespace: "/rig".into(),
            laser: LaserSettings::default(),
            droplet_generator: DropletGeneratorSettings::default(),
            sequencer: None,
            wall_clock: false,
            cameras: CameraTimings::default(),
            remaps: Remaps::new(),
            record_topics: Vec::new(),
            record_path: None,
            config_text: String::new(),
            rerun_file: true,
            rerun_live: Vec::new(),
            rerun_options: crate::viz::SinkOptions::default(),
        }
    }
}

/// Publishers of the shot results (moved to the worker).
struct Outputs {
    droplet: Tapped<Droplet>,
    pulse: Tapped<LaserPulse>,
    shells: Tapped<ShellVelocities>,
    profile: Tapped<AxialProfile>,
    status: Tapped<TargetStatus>,
    particles: Tapped<PointCloud2>,
    clock: Tapped<Clock>,
    statistics: Tapped<SettingStatistics>,
    cameras: CameraPublishers,
    rerun: std::cell::RefCell<Option<crate::viz::RerunSink>>,
}

/// The physics side of the rig: instruments, the shot book and the
/// simulated clock.
struct Bench {
    generator: DropletGenerator,
    laser: Laser,
    book: ShotBook,
    cameras: CameraTimings,
    time_s: f64,
}

/// End shot `shot_id` in the book and, if this call ended it, publish
/// its ending on `status`.
fn end_shot(
    bench: &Mutex<Bench>,
    status: &Tapped<TargetStatus>,
    t_s: f64,
    shot_id: u64,
    ending: Ending,
) {
    let ended = bench
        .lock()
        .map(|mut b| b.book.end(shot_id))
        .unwrap_or(false);
    if ended {
        status.publish(ending_status(t_s, shot_id, &ending));
    }
}

/// Fire queued shot `job` on the next droplet: the droplet and the pulse,
/// or why the laser could not fire it now.
fn fire(
    bench: &Mutex<Bench>,
    job: &Job,
) -> Result<(DropletEvent, PulseEvent, LaserSettings), String> {
    let mut b = bench
        .lock()
        .map_err(|_| "the rig's state is poisoned".to_string())?;
    let t = b.time_s;
    let d = b.generator.next_droplet_after(t);
    b.laser.arm(job.shot_id, job.energy_j).map_err(unfireable)?;
    let p = b.laser.fire_on(&d).ok_or("the laser did not fire")?;
    b.time_s = d.arrival_time_s;
    Ok((d, p, b.laser.settings().clone()))
}

/// Run one queued shot and publish everything it produces; its shell
/// velocities (front, rear) when it is done.
fn process(
    bench: &Mutex<Bench>,
    out: &Outputs,
    opts: &RigOptions,
    job: &Job,
    wall_start: std::time::Instant,
) -> Option<(f64, f64)> {
    let (droplet, pulse, laser_settings) = match fire(bench, job) {
        Ok(f) => f,
        Err(why) => {
            let t = bench.lock().map(|b| b.time_s).unwrap_or(0.0);
            end_shot(bench, &out.status, t, job.shot_id, Ending::Failed(why));
            return None;
        }
    };
    let t = droplet.arrival_time_s;
    if opts.wall_clock {
        // Hardware-in-the-loop: the droplet arrives at its wall time.
        let due = wall_start + Duration::from_secs_f64(t);
        std::thread::sleep(due.saturating_duration_since(std::time::Instant::now()));
    }
    out.clock.publish(Clock {
        clock: Time::from_secs_f64(t),
    });
    out.droplet.publish(droplet_msg(&droplet));
    out.pulse.publish(pulse_msg(&pulse, &laser_settings));
    let mut sink = out.rerun.borrow_mut();
    let r = match run_target(
        &pulse,
        &droplet,
        &opts.target_shot(),
        &out.status,
        sink.as_mut(),
    ) {
        Ok(r) => r,
        Err(why) => {
            end_shot(bench, &out.status, t, pulse.shot_id, Ending::Failed(why));
            return None;
        }
    };
    // One late-time model per shot, drawn by the ROS cameras and the Rerun
    // sink at the same (live or scanned) delays.
    let model = crate::late_time::late_time_model(&r);
    let timings = bench.lock().expect("bench lock").cameras.clone();
    if let Some(s) = sink.as_mut() {
        s.end_shot(&r, &model, &timings.cameras());
        if let Err(e) = s.finish() {
            log::warn!("rerun: {e}");
        }
    }
    publish_shot(
        pulse.shot_id,
        t,
        &r,
        &out.shells,
        &out.profile,
        &out.particles,
    );
    publish_images(&out.cameras, &timings, t, &model);
    end_shot(bench, &out.status, t, pulse.shot_id, Ending::Done);
    log::info!(
        "shot {} done: {:.3e} W/cm^2 on the droplet, front {:.1} m/s, rear {:.1} m/s",
        pulse.shot_id,
        r.intensity_w_cm2,
        r.front_transverse_m_s,
        r.rear_longitudinal_m_s
    );
    Some((r.front_transverse_m_s, r.rear_longitudinal_m_s))
}

/// The live parameters of the laser node.
fn laser_parameters(bench: &Arc<Mutex<Bench>>) -> LiveParameters {
    live_parameters(
        bench,
        |b| b.laser.settings(),
        |b, s| b.laser.set_settings(s),
        LaserSettings::validate,
    )
}

/// The live parameters of the droplet generator node.
fn generator_parameters(bench: &Arc<Mutex<Bench>>) -> LiveParameters {
    live_parameters(
        bench,
        |b| b.generator.settings(),
        |b, s| b.generator.set_settings(s),
        DropletGeneratorSettings::validate,
    )
}

/// The live parameters of the cameras node.
fn camera_parameters(bench: &Arc<Mutex<Bench>>) -> LiveParameters {
    live_parameters(
        bench,
        |b| &b.cameras,
        |b, s| {
            s.validate()?;
            b.cameras = s;
            Ok(())
        },
        CameraTimings::validate,
    )
}

/// An accepted shot waiting for the target.
struct Job {
    shot_id: u64,
    energy_j: f64,
    /// The scan's shot, when the launch config's scan asked for it.
    scan: Option<ScanShot>,
}

/// The answer to a Fire request: accepted with the shot id, or refused
/// with the reason and [`NO_SHOT`].
pub(crate) fn fire_response(result: Result<u64, String>) -> FireResponse {
    match result {
        Ok(shot_id) => FireResponse {
            accepted: true,
            shot_id,
            message: "armed: fires on the next droplet".into(),
        },
        Err(message) => FireResponse {
            accepted: false,
            shot_id: NO_SHOT,
            message,
        },
    }
}

/// The laser's side of the one-process rig: every trigger (topic,
/// service, scan) is accepted or refused here, through the shot book.
struct Desk {
    bench: Arc<Mutex<Bench>>,
    queue: Sender<Job>,
    /// The laser's writer on the target's status topic.
    status: Tapped<TargetStatus>,
}

impl Desk {
    /// Accept a trigger of `energy_j` (queued for the target, announced
    /// `accepted`), or say why not.
    fn accept(&self, energy_j: f64, scan: Option<ScanShot>) -> Result<u64, String> {
        let (shot_id, t) = {
            let mut b = self
                .bench
                .lock()
                .map_err(|_| "the rig's state is poisoned")?;
            let b = &mut *b;
            (b.book.accept(energy_j, &b.laser)?, b.time_s)
        };
        self.status.publish(accepted_status(t, shot_id, energy_j));
        let job = Job {
            shot_id,
            energy_j,
            scan,
        };
        if self.queue.send(job).is_err() {
            let why = Ending::Failed("the target has stopped".into());
            end_shot(&self.bench, &self.status, t, shot_id, why);
        }
        Ok(shot_id)
    }

    /// A topic trigger has no reply: its refusal goes to the status
    /// topic, with [`NO_SHOT`], the rig's time and the energy asked for.
    fn refuse_topic_trigger(&self, energy_j: f64, why: &str) {
        let t = self.bench.lock().map(|b| b.time_s).unwrap_or(0.0);
        self.status
            .publish(refused_trigger_status(t, energy_j, why));
    }
}

/// The rig is stopping: every shot still open fails with the reason.
fn fail_open_shots(bench: &Mutex<Bench>, status: &Tapped<TargetStatus>) {
    let (open, t) = match bench.lock() {
        Ok(mut b) => (b.book.end_all(), b.time_s),
        Err(_) => return,
    };
    for shot_id in open {
        let why = "the rig stopped before the shot ended".to_string();
        status.publish(ending_status(t, shot_id, &Ending::Failed(why)));
    }
}

/// The launch config's scan, one shot at a time through the desk (so
/// external triggers keep the rest of the capacity): the shot it waits
/// for, and the shots still to ask.
struct ScanRun {
    shots: std::collections::VecDeque<ScanShot>,
    waiting: Option<u64>,
}

impl ScanRun {
    /// Ask for the next shot once the last one has ended; false when the
    /// scan is over (or stopped on a refusal).
    fn step(&mut self, desk: &Desk) -> bool {
        if let Some(id) = self.waiting {
            if desk.bench.lock().is_ok_and(|b| b.book.is_open(id)) {
                return true;
            }
            self.waiting = None;
        }
        let Some(shot) = self.shots.front().copied() else {
            return false;
        };
        match desk.accept(shot.energy_j, Some(shot)) {
            Ok(id) => {
                self.shots.pop_front();
                self.waiting = Some(id);
                true
            }
            Err(m) if is_busy(&m) => true,
            Err(m) => {
                log::error!(
                    "the scan stopped: the laser refused its energy {:e} J: {m}",
                    shot.energy_j
                );
                false
            }
        }
    }
}

/// The rig's wiring: its remaps, and a recorder when topics are to be recorded.
fn wiring(opts: &RigOptions) -> Result<Wiring> {
    let recorder = if opts.record_topics.is_empty() {
        None
    } else {
        let path = opts.record_path.clone().unwrap_or_else(|| {
            crate::record::writer::timestamped_path(std::path::Path::new("recordings"), "rig")
        });
        let provenance = crate::record::Provenance {
            command: std::env::args().collect::<Vec<_>>().join(" "),
            config: opts.config_text.clone(),
            config_format: "yaml".into(),
            fidelity: format!("{:?}", opts.fidelity).to_lowercase(),
            seed: opts.seed,
        };
        let rec = crate::record::Recorder::create(
            &path,
            &provenance,
            crate::record::TopicFilter::from_list(&opts.record_topics),
        )?;
        log::info!("recording to {}", path.display());
        Some(Arc::new(Mutex::new(rec)))
    };
    Ok(Wiring {
        remaps: opts.remaps.clone(),
        recorder,
    })
}

/// The Rerun sink: a `.rrd` next to the MCAP recording (unless turned
/// off) and the live targets; None when there is neither.
fn rerun_sink(opts: &RigOptions, wiring: &Wiring) -> Result<Option<crate::viz::RerunSink>> {
    let mut targets = opts.rerun_live.clone();
    if opts.rerun_file
        && let Some(rec) = &wiring.recorder
    {
        let path = rec
            .lock()
            .map_err(|_| anyhow::anyhow!("recorder lock poisoned"))?
            .path()
            .with_extension("rrd");
        log::info!("Rerun recording to {}", path.display());
        targets.push(crate::viz::Target::File(path));
    }
    if targets.is_empty() {
        return Ok(None);
    }
    Ok(Some(crate::viz::RerunSink::new(
        &targets,
        opts.rerun_options.clone(),
    )?))
}

/// Finish the recording, if any, and report it.
fn finish_recording(wiring: &Wiring) -> Result<()> {
    if let Some(rec) = &wiring.recorder {
        let mut r = rec
            .lock()
            .map_err(|_| anyhow::anyhow!("recorder lock poisoned"))?;
        let s = r.finish()?;
        log::info!(
            "recorded {} messages ({} bytes of CDR) to {}",
            s.messages,
            s.payload_bytes,
            s.path.display()
        );
    }
    Ok(())
}

/// Run the rig until `stop` is set.
pub fn run(opts: RigOptions, stop: Arc<AtomicBool>) -> Result<()> {
    let ctx = context(opts.domain_id, opts.loopback_only)?;
    let ns = opts.namespace.as_str();
    let sub = |node: &str| format!("{ns}/{node}");
    let bench = Arc::new(Mutex::new(Bench {
        generator: DropletGenerator::new(opts.droplet_generator.clone(), opts.seed)?,
        laser: Laser::new(opts.laser.clone(), opts.seed.wrapping_add(1))?,
        book: ShotBook::new(opts.run()?, opts.queue_capacity),
        cameras: opts.cameras.clone(),
        time_s: 0.0,
    }));
    let new_node = |name: &str, p: LiveParameters| -> Result<RigNode> {
        super::parameter_services::node(&ctx, ns, name, opts.service_mapping, p)
    };
    let mut laser_node = new_node("laser", laser_parameters(&bench))?;
    // The rig's log lines go to /rosout as the laser's (the node that
    // takes the triggers).
    let laser_fqn = laser_node.fully_qualified_name();
    super::rosout::forward_to(&ctx, &mut laser_node, &laser_fqn)?;
    let mut generator_node = new_node("droplet_generator", generator_parameters(&bench))?;
    let mut target_node = new_node("target", LiveParameters::none())?;
    let mut clock_node = new_node("clock", LiveParameters::none())?;
    let mut sequencer_node = new_node("sequencer", LiveParameters::none())?;
    let mut cameras_node = new_node("cameras", camera_parameters(&bench))?;
    let wiring = wiring(&opts)?;
    let r = &wiring;
    let out = Outputs {
        droplet: publisher(r, &mut generator_node, &sub("droplet_generator"), "droplet")?,
        pulse: publisher(r, &mut laser_node, &sub("laser"), "pulse")?,
        shells: publisher(r, &mut target_node, &sub("target"), "shells")?,
        profile: publisher(r, &mut target_node, &sub("target"), "axial_profile")?,
        status: publisher(r, &mut target_node, &sub("target"), "status")?,
        particles: publisher(r, &mut target_node, &sub("target"), "particles")?,
        clock: publisher(r, &mut clock_node, "/", "clock")?,
        statistics: publisher(r, &mut sequencer_node, &sub("sequencer"), "statistics")?,
        cameras: camera_publishers(r, &mut cameras_node, ns)?,
        rerun: std::cell::RefCell::new(rerun_sink(&opts, &wiring)?),
    };
    let trigger_topic = super::wire::full_name(&wiring.remaps, &sub("laser"), "trigger");
    let triggers: ros2_client::dds::Subscription<FireTrigger> =
        subscription(r, &mut laser_node, &sub("laser"), "trigger")?;
    // The laser's own status writer: accepted triggers, refused topic
    // triggers (which have no reply) and shots failed at stop.
    let laser_status: Tapped<TargetStatus> =
        publisher(r, &mut laser_node, &sub("target"), "status")?;
    let (pulse_topic, shells_topic) = (out.pulse.dds_topic(), out.shells.dds_topic());
    let mut fire = FireService::new(
        &ctx,
        &mut laser_node,
        opts.service_mapping,
        &r.remaps,
        &sub("laser"),
    )?;
    let (queue, jobs) = channel::<Job>();
    let mut sequencer = match &opts.sequencer {
        Some(plan) => Some(Sequencer::new(plan.clone())?),
        None => None,
    };
    let (worker_exit, worker_gone) = channel::<()>();
    {
        let (bench, opts, stop) = (bench.clone(), opts.clone(), stop.clone());
        let wall_start = std::time::Instant::now();
        std::thread::spawn(move || {
            let _exit = worker_exit;
            while let Ok(job) = jobs.recv() {
                if stop.load(Ordering::Relaxed) {
                    let t = bench.lock().map(|b| b.time_s).unwrap_or(0.0);
                    let why = Ending::Failed("the rig stopped before the shot was fired".into());
                    end_shot(&bench, &out.status, t, job.shot_id, why);
                    continue;
                }
                if let Some(shot) = &job.scan {
                    // The scan's delay is both cameras' delay for its shots.
                    if let Ok(mut b) = bench.lock() {
                        b.cameras.side_delay_s = shot.delay_s;
                        b.cameras.rear_delay_s = shot.delay_s;
                    }
                }
                let result = process(&bench, &out, &opts, &job, wall_start);
                if let (Some(shot), Some(seq), Some((front, rear))) =
                    (&job.scan, sequencer.as_mut(), result)
                    && let Some(st) = record_scan_shot(seq, shot, front, rear)
                {
                    let t = bench.lock().map(|b| b.time_s).unwrap_or(0.0);
                    out.statistics.publish(statistics_msg(t, &st));
                }
            }
        });
    }
    let desk = Desk {
        bench: bench.clone(),
        queue,
        status: laser_status,
    };
    let mut scan = opts.sequencer.clone().map(|plan| {
        log::info!(
            "the launch config's scan starts now, unasked by any client: {} (its `{ns}/sequencer` block)",
            plan.describe()
        );
        // A subscriber already running would lose the scan's first
        // messages to the discovery race: wait for readers (bounded).
        let topics = [pulse_topic.clone(), shells_topic.clone()];
        if !wait_for_readers(&ctx.domain_participant(), &topics, SCAN_READER_WAIT, &stop) {
            log::info!(
                "the scan starts without a subscriber of {} after {SCAN_READER_WAIT:?}",
                topics.join(" and ")
            );
        }
        ScanRun {
            shots: plan.shots().into(),
            waiting: None,
        }
    });
    while !stop.load(Ordering::Relaxed) {
        let mut idle = true;
        loop {
            match triggers.take() {
                Ok(Some((t, _))) => {
                    idle = false;
                    wiring.record(&trigger_topic, &t);
                    if let Err(m) = desk.accept(t.energy_j, None) {
                        desk.refuse_topic_trigger(t.energy_j, &m);
                    }
                }
                Ok(None) => break,
                Err(e) => {
                    log::warn!(
                        "a malformed FireTrigger message was skipped: {e:?} (on {trigger_topic})"
                    )
                }
            }
        }
        let answered = fire.serve(|req| fire_response(desk.accept(req.energy_j, None)));
        idle &= !answered;
        if let Some(s) = &mut scan
            && !s.step(&desk)
        {
            scan = None;
        }
        if idle {
            wiring.tick();
            std::thread::sleep(Duration::from_millis(5));
        }
    }
    // Stopping: the shot running gets a moment to end; every shot still
    // open then fails with the reason, and the recording is closed.
    let Desk { queue, status, .. } = desk;
    drop(queue);
    let _ = worker_gone.recv_timeout(STOP_GRACE);
    fail_open_shots(&bench, &status);
    // Let the last reliable samples be acknowledged before the participant goes.
    std::thread::sleep(super::wire::LINGER);
    super::rosout::stop_forwarding();
    finish_recording(&wiring)
}

/// How long a stopping rig waits for its running shot before failing it.
const STOP_GRACE: Duration = Duration::from_secs(2);
/// How long a scan waits for subscribers of its pulses and shells.
const SCAN_READER_WAIT: Duration = Duration::from_secs(2);
