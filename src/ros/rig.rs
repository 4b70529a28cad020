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
//! Shots run one at a time on a worker thread; triggers wait in a bounded
//! queue, and a trigger that finds it full is refused with the reason.

use super::launch_config::{ClockMode, LaunchConfig, Mapping};
use super::parameter_services::RigNode;
use super::parameters::{LiveParameters, live_parameters};
use super::replies::FireService;
pub use super::wire::Remaps;
use super::wire::{Tapped, Wiring, context, header, publisher, subscription};
use crate::droplet::shot::{Fidelity, ShotResult, run_shot};
use crate::interface::convert::*;
use crate::interface::msgs::*;
use crate::rig::camera::CameraTimings;
use crate::rig::droplet_generator::{DropletGenerator, DropletGeneratorSettings};
use crate::rig::laser::{Laser, LaserSettings};
use crate::rig::sequencer::{ScanPlan, Sequencer};
use crate::rig::target::shot_spec;
use anyhow::Result;
use ros2_client::dds::ServiceMapping;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{SyncSender, TrySendError, sync_channel};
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
    /// End of each shot, t* = c0 t / R.
    pub end_t_star: f64,
    /// Heating depth of each shot.
    pub heating_depth: crate::droplet::shot::HeatingDepthRequest,
    /// At which droplet's strain rates each shot reads the tensile strength.
    pub strength_scale: crate::droplet::shot::StrengthScale,
    /// Seed of the instruments' random streams.
    pub seed: u64,
    /// Triggers that may wait for the target.
    pub queue_capacity: usize,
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
    pub end_t_star: f64,
    pub heating_depth: crate::droplet::shot::HeatingDepthRequest,
    pub strength_scale: crate::droplet::shot::StrengthScale,
}

impl RigOptions {
    /// The shot settings the target node uses.
    pub(crate) fn target_shot(&self) -> TargetShot {
        TargetShot {
            fidelity: self.fidelity,
            end_t_star: self.end_t_star,
            heating_depth: self.heating_depth,
            strength_scale: self.strength_scale,
        }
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
            end_t_star: l.end_t_star,
            heating_depth: l.heating_depth,
            strength_scale: l.strength_scale,
            seed: l.seed,
            queue_capacity: l.queue_capacity,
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
            end_t_star: 3.0,
            heating_depth: Default::default(),
            strength_scale: Default::default(),
            seed: 1,
            queue_capacity: 8,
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

/// Each camera's image and camera-info publishers (side, then rear).
pub(crate) type CameraPublishers = Vec<(Tapped<Image>, Tapped<CameraInfo>)>;

/// The physics side of the rig: instruments and the simulated clock.
struct Bench {
    generator: DropletGenerator,
    laser: Laser,
    cameras: CameraTimings,
    time_s: f64,
}

/// A status message of shot `shot_id`.
pub(crate) fn target_status(
    t_s: f64,
    shot_id: u64,
    state: &str,
    progress: f64,
    message: String,
) -> TargetStatus {
    TargetStatus {
        header: header(t_s, "target"),
        shot_id,
        state: state.into(),
        progress,
        message,
    }
}

/// Run the shot of `pulse` on `droplet`, reporting progress on `status`
/// every 10 %; a failure is reported there too.
pub(crate) fn run_target(
    pulse: &crate::rig::laser::PulseEvent,
    droplet: &crate::rig::droplet_generator::DropletEvent,
    shot: &TargetShot,
    status: &Tapped<TargetStatus>,
    sink: Option<&mut crate::viz::RerunSink>,
) -> Option<ShotResult> {
    let t = pulse.time_s;
    status.publish(target_status(
        t,
        pulse.shot_id,
        "running",
        0.0,
        String::new(),
    ));
    let spec = crate::droplet::shot::ShotSpec {
        end_t_star: shot.end_t_star,
        strength_scale: shot.strength_scale,
        ..shot
            .heating_depth
            .apply(shot_spec(pulse, droplet, shot.fidelity))
    };
    let mut last = 0.0;
    let mut progress = |f: f64| {
        if f - last >= 0.1 {
            last = f;
            status.publish(target_status(t, pulse.shot_id, "running", f, String::new()));
        }
    };
    let result = match sink {
        Some(sink) => {
            sink.begin_shot(
                pulse.shot_id,
                pulse.energy_j,
                pulse.intensity_on_droplet_w_m2 * 1e-4,
                droplet.diameter_m,
            );
            run_shot(
                &spec,
                &mut crate::viz::WithProgress {
                    sink,
                    progress: &mut progress,
                },
            )
        }
        None => run_shot(&spec, &mut progress),
    };
    match result {
        Ok(r) => Some(r),
        Err(e) => {
            status.publish(target_status(
                t,
                pulse.shot_id,
                "failed",
                last,
                e.to_string(),
            ));
            None
        }
    }
}

/// Publish a finished shot: shell velocities, the axial profile, the
/// final particles, then `done`.
pub(crate) fn publish_shot(
    shot_id: u64,
    t_pulse_s: f64,
    r: &ShotResult,
    shells: &Tapped<ShellVelocities>,
    profile: &Tapped<AxialProfile>,
    particles: &Tapped<PointCloud2>,
    status: &Tapped<TargetStatus>,
) {
    shells.publish(shells_msg(t_pulse_s, shot_id, r));
    if let Some(p) = profile_msg(t_pulse_s, shot_id, r) {
        profile.publish(p);
    }
    particles.publish(particles_msg(
        t_pulse_s + r.t_end_experiment_s,
        &r.final_state,
    ));
    status.publish(target_status(
        t_pulse_s,
        shot_id,
        "done",
        1.0,
        String::new(),
    ));
}

/// Each camera's shadowgraph of the shot's late-time droplet at its delay
/// (`render`), stamped at the pulse plus the delay, with its CameraInfo.
pub(crate) fn publish_images(
    cameras: &CameraPublishers,
    timings: &CameraTimings,
    t_pulse_s: f64,
    model: &crate::late_time::LateTimeModel,
) {
    for (cam, (image, info)) in timings.cameras().iter().zip(cameras) {
        match shadowgraph_frame(&shadowgraph_camera(cam), t_pulse_s, model) {
            Ok((img, ci)) => {
                image.publish(img);
                info.publish(ci);
            }
            Err(e) => log::warn!("camera {}: {e}", cam.name),
        }
    }
}

/// Run one queued shot and publish everything it produces.
fn process(
    bench: &Mutex<Bench>,
    out: &Outputs,
    opts: &RigOptions,
    energy_j: f64,
    wall_start: std::time::Instant,
) -> Option<(f64, f64)> {
    let (droplet, pulse, laser_settings) = {
        let mut b = bench.lock().expect("bench lock");
        let t = b.time_s;
        let d = b.generator.next_droplet_after(t);
        // Validated when queued; a live parameter change cannot unarm it.
        b.laser.arm(energy_j).ok()?;
        let p = b.laser.fire_on(&d).expect("armed");
        b.time_s = d.arrival_time_s;
        (d, p, b.laser.settings().clone())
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
    let r = run_target(
        &pulse,
        &droplet,
        &opts.target_shot(),
        &out.status,
        sink.as_mut(),
    )?;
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
        &out.status,
    );
    publish_images(&out.cameras, &timings, t, &model);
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

/// Image and camera-info publishers of the side and rear cameras.
pub(crate) fn camera_publishers(
    wiring: &Wiring,
    node: &mut ros2_client::dds::Node,
    ns: &str,
) -> Result<CameraPublishers> {
    ["side", "rear"]
        .iter()
        .map(|name| {
            let ns_cam = format!("{ns}/camera/{name}");
            Ok((
                publisher(wiring, node, &ns_cam, "image_raw")?,
                publisher(wiring, node, &ns_cam, "camera_info")?,
            ))
        })
        .collect()
}

/// Work for the target.
enum Job {
    /// An external trigger (topic or service).
    Trigger(f64),
    /// A shot of the sequencer's scan.
    Scan(crate::rig::sequencer::ScanShot),
}

/// Check a trigger's energy against the laser's range.
pub(crate) fn check_trigger_energy(energy_j: f64) -> Result<(), String> {
    let (lo, hi) = crate::rig::laser::ENERGY_RANGE_J;
    if energy_j >= lo && energy_j <= hi {
        Ok(())
    } else {
        Err(format!(
            "energy_j must be in [{lo:e}, {hi:e}] J (got {energy_j:e})"
        ))
    }
}

/// Why a trigger that found the queue full was refused.
pub(crate) const QUEUE_FULL: &str = "the target is busy and the trigger queue is full; try again after the next TargetStatus 'done'";

/// Validate a trigger and queue it; the answer says why a trigger was refused.
fn enqueue(queue: &SyncSender<Job>, energy_j: f64) -> Result<(), String> {
    check_trigger_energy(energy_j)?;
    match queue.try_send(Job::Trigger(energy_j)) {
        Ok(()) => Ok(()),
        Err(TrySendError::Full(_)) => Err(QUEUE_FULL.into()),
        Err(TrySendError::Disconnected(_)) => Err("the target has stopped".into()),
    }
}

/// The answer to a Fire request: accepted with the shot id, or refused with the reason.
pub(crate) fn fire_response(result: Result<u64, String>) -> FireResponse {
    match result {
        Ok(shot_id) => FireResponse {
            accepted: true,
            shot_id,
            message: "armed: fires on the next droplet".into(),
        },
        Err(message) => FireResponse {
            accepted: false,
            shot_id: 0,
            message,
        },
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
        cameras: opts.cameras.clone(),
        time_s: 0.0,
    }));
    let new_node = |name: &str, p: LiveParameters| -> Result<RigNode> {
        super::parameter_services::node(&ctx, ns, name, opts.service_mapping, p)
    };
    let mut laser_node = new_node("laser", laser_parameters(&bench))?;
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
    // Refusals of topic triggers (which have no reply) go to the status topic.
    let refusals: Tapped<TargetStatus> = publisher(r, &mut laser_node, &sub("target"), "status")?;
    let mut fire = FireService::new(
        &ctx,
        &mut laser_node,
        opts.service_mapping,
        &r.remaps,
        &sub("laser"),
    )?;
    let (queue, jobs) = sync_channel::<Job>(opts.queue_capacity);
    let mut sequencer = match &opts.sequencer {
        Some(plan) => Some(Sequencer::new(plan.clone())?),
        None => None,
    };
    let worker = {
        let (bench, opts) = (bench.clone(), opts.clone());
        let wall_start = std::time::Instant::now();
        std::thread::spawn(move || {
            while let Ok(job) = jobs.recv() {
                match job {
                    Job::Trigger(energy) => {
                        process(&bench, &out, &opts, energy, wall_start);
                    }
                    Job::Scan(shot) => {
                        // The scan's delay is both cameras' delay for its shots.
                        if let Ok(mut b) = bench.lock() {
                            b.cameras.side_delay_s = shot.delay_s;
                            b.cameras.rear_delay_s = shot.delay_s;
                        }
                        let result = process(&bench, &out, &opts, shot.energy_j, wall_start);
                        if let (Some(seq), Some((front, rear))) = (sequencer.as_mut(), result)
                            && let Some(st) = record_scan_shot(seq, &shot, front, rear)
                        {
                            let t = bench.lock().map(|b| b.time_s).unwrap_or(0.0);
                            out.statistics.publish(statistics_msg(t, &st));
                        }
                    }
                }
            }
        })
    };
    if let Some(plan) = opts.sequencer.clone() {
        log::info!(
            "the launch config's scan starts now, unasked by any client: {} (its `{ns}/sequencer` block)",
            plan.describe()
        );
        // The sequencer drives the rig: every shot of the plan, waiting for
        // room in the queue (its own shots are never refused).
        let q = queue.clone();
        std::thread::spawn(move || {
            for shot in plan.shots() {
                if q.send(Job::Scan(shot)).is_err() {
                    break;
                }
            }
        });
    }
    let mut next_shot_id = 0u64;
    while !stop.load(Ordering::Relaxed) {
        let mut idle = true;
        while let Ok(Some((t, _))) = triggers.take() {
            idle = false;
            wiring.record(&trigger_topic, &t);
            // A topic has no answer: accepted triggers get the next shot id,
            // refusals are reported on the status topic with the reason.
            match enqueue(&queue, t.energy_j) {
                Ok(()) => next_shot_id += 1,
                Err(m) => {
                    refusals.publish(target_status(0.0, 0, "refused", 0.0, m));
                }
            }
        }
        let answered = fire.serve(|req| {
            fire_response(enqueue(&queue, req.energy_j).map(|()| {
                next_shot_id += 1;
                next_shot_id - 1
            }))
        });
        idle &= !answered;
        if idle {
            wiring.tick();
            std::thread::sleep(Duration::from_millis(5));
        }
    }
    drop(queue);
    let _ = worker.join();
    finish_recording(&wiring)
}
