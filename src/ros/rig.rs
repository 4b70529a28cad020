//! The rig over ROS 2: one process, one DDS participant restricted to
//! loopback by default, one ROS 2 node per instrument, each a thin adapter.
//!
//! Topics (namespace `/rig` by default; types in `msgs/droplet_rig_msgs`):
//! - `/rig/laser/trigger` (FireTrigger, subscribed): fire on the next droplet;
//! - `/rig/laser/fire` (service Fire): the same with an answer;
//! - `/rig/droplet_generator/droplet` (Droplet), `/rig/laser/pulse`
//!   (LaserPulse), `/rig/target/shells` (ShellVelocities),
//!   `/rig/target/axial_profile` (AxialProfile), `/rig/target/status`
//!   (TargetStatus), `/clock` (rosgraph_msgs/Clock, sim time).
//!
//! QoS: reliable, volatile, keep-last 10 on every topic; keep-last 1024 on
//! the service request and reply topics, so bursts are answered, not lost.
//! Shots run one at a time on a worker thread; triggers wait in a bounded
//! queue, and a trigger that finds it full is refused with the reason.

use super::launch_config::{ClockMode, LaunchConfig, Mapping};
use super::msgs::*;
use super::parameters::{declared, with_parameter};
use crate::rig::camera::{CameraSettings, silhouette};
use crate::rig::droplet_generator::{DropletGenerator, DropletGeneratorSettings};
use crate::rig::laser::{Laser, LaserSettings};
use crate::rig::sequencer::{ScanPlan, Sequencer};
use crate::rig::target::shot_spec;
use crate::shot::{Fidelity, run_shot};
use anyhow::{Context as _, Result};
use ros2_client::dds::rustdds::DomainParticipantBuilder;
use ros2_client::dds::{Context, Node, Publisher, ServiceMapping};
use ros2_client::{MessageTypeName, Name, NodeName, NodeOptions, ServiceTypeName};
use std::net::{IpAddr, Ipv4Addr};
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
    /// Cameras.
    pub cameras: Vec<CameraSettings>,
    /// Topic and service remaps (full name → full name).
    pub remaps: Remaps,
}

impl RigOptions {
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
            seed: l.seed,
            queue_capacity: l.queue_capacity,
            namespace: l.namespace.trim_end_matches('/').to_string(),
            laser: cfg.laser.clone(),
            droplet_generator: cfg.droplet_generator.clone(),
            sequencer: cfg.sequencer.clone(),
            wall_clock: l.clock == ClockMode::Wall,
            cameras: vec![CameraSettings::side(), CameraSettings::rear()],
            remaps: l.remap.clone(),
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
            seed: 1,
            queue_capacity: 8,
            namespace: "/rig".into(),
            laser: LaserSettings::default(),
            droplet_generator: DropletGeneratorSettings::default(),
            sequencer: None,
            wall_clock: false,
            cameras: vec![CameraSettings::side(), CameraSettings::rear()],
            remaps: Remaps::new(),
        }
    }
}

fn qos() -> ros2_client::QosProfile {
    use ros2_client::qos::{Durability, History, WhenFull};
    ros2_client::QosProfile::publisher_default()
        .reliability_reliable(WhenFull::DEFAULT)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 })
}

/// Services keep up to 1024 requests and replies (reliable): a burst of
/// triggers is queued by DDS, not dropped, and each gets its answer.
fn service_qos() -> ros2_client::QosProfile {
    use ros2_client::qos::History;
    qos().history(History::KeepLast { depth: 1024 })
}

fn header(t_s: f64, frame: &str) -> Header {
    Header {
        stamp: Time::from_secs_f64(t_s),
        frame_id: frame.into(),
    }
}

/// Publishers of the shot results (moved to the worker).
struct Outputs {
    droplet: Publisher<Droplet>,
    pulse: Publisher<LaserPulse>,
    shells: Publisher<ShellVelocities>,
    profile: Publisher<AxialProfile>,
    status: Publisher<TargetStatus>,
    clock: Publisher<Clock>,
    statistics: Publisher<SettingStatistics>,
    cameras: Vec<(CameraSettings, Publisher<Image>, Publisher<CameraInfo>)>,
}

/// Topic and service remaps: full name → full name.
pub type Remaps = std::collections::BTreeMap<String, String>;

/// The ROS name `ns/name`, or its remapped replacement.
fn remapped(remaps: &Remaps, ns: &str, name: &str) -> Result<Name> {
    let full = format!("{}/{name}", ns.trim_end_matches('/'));
    match remaps.get(&full) {
        Some(to) => {
            let (ns2, base) = to
                .rsplit_once('/')
                .ok_or_else(|| anyhow::anyhow!("remap target {to:?} is not an absolute name"))?;
            Ok(Name::new(if ns2.is_empty() { "/" } else { ns2 }, base)?)
        }
        None => Ok(Name::new(ns, name)?),
    }
}

fn publisher<M: ros2_client::Message>(
    remaps: &Remaps,
    node: &mut Node,
    ns: &str,
    name: &str,
    ty: (&str, &str),
) -> Result<Publisher<M>> {
    let topic = node.create_topic(
        &remapped(remaps, ns, name)?,
        MessageTypeName::new(ty.0, ty.1),
        &qos(),
    )?;
    Ok(node.create_publisher::<M>(&topic, None)?)
}

fn spin(node: &mut Node) -> Result<()> {
    let spinner = node.spinner()?;
    std::thread::spawn(move || {
        let _ = futures::executor::block_on(spinner.spin());
    });
    Ok(())
}

/// The physics side of the rig: instruments and the simulated clock.
struct Bench {
    generator: DropletGenerator,
    laser: Laser,
    time_s: f64,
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
        let shot_id = match b.laser.arm(energy_j) {
            Ok(id) => id,
            Err(_) => return None, // validated when queued
        };
        let p = b.laser.fire_on(&d).expect("armed");
        b.time_s = d.arrival_time_s;
        let _ = shot_id;
        (d, p, b.laser.settings().clone())
    };
    let t = droplet.arrival_time_s;
    if opts.wall_clock {
        // Hardware-in-the-loop: the droplet arrives at its wall time.
        let due = wall_start + Duration::from_secs_f64(t);
        std::thread::sleep(due.saturating_duration_since(std::time::Instant::now()));
    }
    let _ = out.clock.publish(Clock {
        clock: Time::from_secs_f64(t),
    });
    let _ = out.droplet.publish(Droplet {
        header: header(t, "focus"),
        droplet_id: droplet.droplet_id,
        diameter_m: droplet.diameter_m,
        velocity_m_s: droplet.velocity_m_s,
        offset_x_m: droplet.offset_m.0,
        offset_y_m: droplet.offset_m.1,
    });
    let s = &laser_settings;
    let _ = out.pulse.publish(LaserPulse {
        header: header(t, "focus"),
        shot_id: pulse.shot_id,
        droplet_id: pulse.droplet_id,
        energy_j: pulse.energy_j,
        wavelength_m: s.wavelength_m,
        duration_s: s.duration_s,
        focal_diameter_m: s.focal_diameter_m,
        intensity_w_m2: pulse.intensity_w_m2,
        fluence_on_droplet_j_m2: pulse.fluence_on_droplet_j_m2,
        pointing_offset_m: pulse.pointing_offset_m,
    });
    let status = |state: &str, progress: f64, message: String| TargetStatus {
        header: header(t, "target"),
        shot_id: pulse.shot_id,
        state: state.into(),
        progress,
        message,
    };
    let _ = out.status.publish(status("running", 0.0, String::new()));
    let spec = crate::shot::ShotSpec {
        end_t_star: opts.end_t_star,
        ..shot_spec(&pulse, &droplet, opts.fidelity)
    };
    let mut last = 0.0;
    let result = run_shot(&spec, &mut |f| {
        if f - last >= 0.1 {
            last = f;
            let _ = out.status.publish(status("running", f, String::new()));
        }
    });
    match result {
        Ok(r) => {
            let _ = out.shells.publish(ShellVelocities {
                header: header(t, "droplet"),
                shot_id: pulse.shot_id,
                front_transverse_m_s: r.front_transverse_m_s,
                rear_longitudinal_m_s: r.rear_longitudinal_m_s,
                converged: r.velocities_converged,
                cavitation: r.cavitation.present,
                spall: r.spall.detected,
            });
            if let Some(p) = r.profiles.last() {
                let _ = out.profile.publish(AxialProfile {
                    header: header(t, "droplet"),
                    shot_id: pulse.shot_id,
                    t_star: p.t_star,
                    x_over_r: p.x_over_r.clone(),
                    pressure_pa: p.pressure_pa.clone(),
                    velocity_m_s: p.velocity_m_s.clone(),
                    density_kg_m3: p.density_kg_m3.clone(),
                });
            }
            publish_images(out, t, &r);
            let _ = out.status.publish(status("done", 1.0, String::new()));
            Some((r.front_transverse_m_s, r.rear_longitudinal_m_s))
        }
        Err(e) => {
            let _ = out.status.publish(status("failed", last, e.to_string()));
            None
        }
    }
}

/// Node options that declare every numeric field of an instrument's
/// settings as a live parameter, check a new value against the
/// instrument's ranges (`validate`) and apply it to the running instrument.
fn parameter_options<S>(
    initial: &S,
    bench: &Arc<Mutex<Bench>>,
    get: fn(&Bench) -> &S,
    set: fn(&mut Bench, S) -> Result<(), crate::rig::RangeError>,
    validate: fn(&S) -> Result<(), crate::rig::RangeError>,
) -> NodeOptions
where
    S: serde::Serialize + serde::de::DeserializeOwned + 'static,
{
    let mut o = NodeOptions::new();
    for (name, value) in declared(initial) {
        o = o.declare_parameter(&name, value);
    }
    let (b1, b2) = (bench.clone(), bench.clone());
    o.parameter_validator(Box::new(move |name, value| {
        let b = b1.lock().map_err(|_| "rig stopped".to_string())?;
        with_parameter(get(&b), name, value, validate).map(|_| ())
    }))
    .parameter_set_action(Box::new(move |name, value| {
        let mut b = b2.lock().map_err(|_| "rig stopped".to_string())?;
        let new = with_parameter(get(&b), name, value, validate)?;
        set(&mut b, new).map_err(|e| e.to_string())
    }))
}

/// The laser node's options (its settings as live parameters).
fn laser_parameters(opts: &RigOptions, bench: &Arc<Mutex<Bench>>) -> NodeOptions {
    parameter_options(
        &opts.laser,
        bench,
        |b| b.laser.settings(),
        |b, s| b.laser.set_settings(s),
        LaserSettings::validate,
    )
}

/// The droplet generator node's options (its settings as live parameters).
fn generator_parameters(opts: &RigOptions, bench: &Arc<Mutex<Bench>>) -> NodeOptions {
    parameter_options(
        &opts.droplet_generator,
        bench,
        |b| b.generator.settings(),
        |b, s| b.generator.set_settings(s),
        DropletGeneratorSettings::validate,
    )
}

/// Each camera's silhouette of the shot's last simulated state, stamped at
/// the pulse time plus the camera delay, capped at the simulated window.
fn publish_images(out: &Outputs, t_pulse: f64, r: &crate::shot::ShotResult) {
    for (cam, image_pub, info_pub) in &out.cameras {
        let stamp = t_pulse + cam.delay_s.min(r.t_end_experiment_s);
        let frame = format!("{}_silhouette", cam.name);
        let _ = image_pub.publish(Image {
            header: header(stamp, &frame),
            height: cam.height,
            width: cam.width,
            encoding: "mono8".into(),
            is_bigendian: 0,
            step: cam.width,
            data: silhouette(cam, &r.final_state),
        });
        let k = cam.intrinsics();
        let _ = info_pub.publish(CameraInfo {
            header: header(stamp, &frame),
            height: cam.height,
            width: cam.width,
            distortion_model: "plumb_bob".into(),
            d: vec![0.0; 5],
            k,
            r: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            p: [
                k[0], 0.0, k[2], 0.0, 0.0, k[4], k[5], 0.0, 0.0, 0.0, 1.0, 0.0,
            ],
            binning_x: 0,
            binning_y: 0,
            roi: RegionOfInterest::default(),
        });
    }
}

/// Work for the target.
enum Job {
    /// An external trigger (topic or service).
    Trigger(f64),
    /// A shot of the sequencer's scan.
    Scan(crate::rig::sequencer::ScanShot),
}

/// Validate a trigger and queue it; the answer says why a trigger was refused.
fn enqueue(queue: &SyncSender<Job>, energy_j: f64) -> Result<(), String> {
    let (lo, hi) = crate::rig::laser::ENERGY_RANGE_J;
    if !(energy_j >= lo && energy_j <= hi) {
        return Err(format!(
            "energy_j must be in [{lo:e}, {hi:e}] J (got {energy_j:e})"
        ));
    }
    match queue.try_send(Job::Trigger(energy_j)) {
        Ok(()) => Ok(()),
        Err(TrySendError::Full(_)) => Err("the target is busy and the trigger queue is full; try again after the next TargetStatus 'done'".into()),
        Err(TrySendError::Disconnected(_)) => Err("the target has stopped".into()),
    }
}

/// Run the rig until `stop` is set.
pub fn run(opts: RigOptions, stop: Arc<AtomicBool>) -> Result<()> {
    let mut dp = DomainParticipantBuilder::new(opts.domain_id);
    if opts.loopback_only {
        dp = dp.with_only_networks([IpAddr::V4(Ipv4Addr::LOCALHOST)]);
    }
    let ctx =
        Context::from_domain_participant(dp.build().context("creating the DDS participant")?)?;
    let ns = opts.namespace.as_str();
    let sub = |node: &str| format!("{ns}/{node}");
    let node = |name: &str| {
        ctx.new_node(
            NodeName::new(ns, name).map_err(|e| anyhow::anyhow!("node name: {e:?}"))?,
            NodeOptions::new(),
        )
        .map_err(anyhow::Error::from)
    };
    let bench = Arc::new(Mutex::new(Bench {
        generator: DropletGenerator::new(opts.droplet_generator.clone(), opts.seed)?,
        laser: Laser::new(opts.laser.clone(), opts.seed.wrapping_add(1))?,
        time_s: 0.0,
    }));
    let (mut laser_node, mut generator_node, mut target_node, mut clock_node, mut sequencer_node) = (
        ctx.new_node(NodeName::new(ns, "laser")?, laser_parameters(&opts, &bench))?,
        ctx.new_node(
            NodeName::new(ns, "droplet_generator")?,
            generator_parameters(&opts, &bench),
        )?,
        node("target")?,
        node("clock")?,
        node("sequencer")?,
    );
    let mut cameras_node = node("cameras")?;
    let pkg = "droplet_rig_msgs";
    let out = Outputs {
        droplet: publisher(
            &opts.remaps,
            &mut generator_node,
            &sub("droplet_generator"),
            "droplet",
            (pkg, "Droplet"),
        )?,
        pulse: publisher(
            &opts.remaps,
            &mut laser_node,
            &sub("laser"),
            "pulse",
            (pkg, "LaserPulse"),
        )?,
        shells: publisher(
            &opts.remaps,
            &mut target_node,
            &sub("target"),
            "shells",
            (pkg, "ShellVelocities"),
        )?,
        profile: publisher(
            &opts.remaps,
            &mut target_node,
            &sub("target"),
            "axial_profile",
            (pkg, "AxialProfile"),
        )?,
        status: publisher(
            &opts.remaps,
            &mut target_node,
            &sub("target"),
            "status",
            (pkg, "TargetStatus"),
        )?,
        clock: publisher(
            &opts.remaps,
            &mut clock_node,
            "/",
            "clock",
            ("rosgraph_msgs", "Clock"),
        )?,
        statistics: publisher(
            &opts.remaps,
            &mut sequencer_node,
            &sub("sequencer"),
            "statistics",
            (pkg, "SettingStatistics"),
        )?,
        cameras: opts
            .cameras
            .iter()
            .map(|c| -> Result<_> {
                let ns_cam = format!("{ns}/camera/{}", c.name);
                Ok((
                    c.clone(),
                    publisher(
                        &opts.remaps,
                        &mut cameras_node,
                        &ns_cam,
                        "image_raw",
                        ("sensor_msgs", "Image"),
                    )?,
                    publisher(
                        &opts.remaps,
                        &mut cameras_node,
                        &ns_cam,
                        "camera_info",
                        ("sensor_msgs", "CameraInfo"),
                    )?,
                ))
            })
            .collect::<Result<Vec<_>>>()?,
    };
    let trigger_topic = laser_node.create_topic(
        &remapped(&opts.remaps, &sub("laser"), "trigger")?,
        MessageTypeName::new(pkg, "FireTrigger"),
        &qos(),
    )?;
    let triggers = laser_node.create_subscription::<FireTrigger>(&trigger_topic, None)?;
    // Refusals of topic triggers (which have no reply) go to the status topic.
    let refusals: Publisher<TargetStatus> = publisher(
        &opts.remaps,
        &mut laser_node,
        &sub("target"),
        "status",
        (pkg, "TargetStatus"),
    )?;
    let server = laser_node.create_server::<FireRequest, FireResponse>(
        opts.service_mapping,
        &remapped(&opts.remaps, &sub("laser"), "fire")?,
        &ServiceTypeName::new(pkg, "Fire"),
        service_qos(),
        service_qos(),
    )?;
    for n in [
        &mut laser_node,
        &mut generator_node,
        &mut target_node,
        &mut clock_node,
        &mut sequencer_node,
        &mut cameras_node,
    ] {
        spin(n)?;
    }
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
                        let result = process(&bench, &out, &opts, shot.energy_j, wall_start);
                        if let (Some(seq), Some((front, rear))) = (sequencer.as_mut(), result) {
                            let st = seq.record(&shot, front, rear);
                            if st.front.count() == seq.plan().repetitions {
                                let t = bench.lock().map(|b| b.time_s).unwrap_or(0.0);
                                let _ = out.statistics.publish(SettingStatistics {
                                    header: header(t, "sequencer"),
                                    energy_j: st.energy_j,
                                    delay_s: st.delay_s,
                                    samples: st.front.count(),
                                    front_transverse_mean_m_s: st.front.mean(),
                                    front_transverse_std_m_s: st.front.std(),
                                    rear_longitudinal_mean_m_s: st.rear.mean(),
                                    rear_longitudinal_std_m_s: st.rear.std(),
                                });
                            }
                        }
                    }
                }
            }
        })
    };
    if let Some(plan) = opts.sequencer.clone() {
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
            // A topic has no answer: accepted triggers get the next shot id,
            // refusals are reported on the status topic with the reason.
            match enqueue(&queue, t.energy_j) {
                Ok(()) => next_shot_id += 1,
                Err(m) => {
                    let _ = refusals.publish(TargetStatus {
                        header: header(0.0, "laser"),
                        shot_id: 0,
                        state: "refused".into(),
                        progress: 0.0,
                        message: m,
                    });
                }
            }
        }
        while let Ok(Some((id, req))) = server.receive_request() {
            idle = false;
            let resp = match enqueue(&queue, req.energy_j) {
                Ok(()) => {
                    next_shot_id += 1;
                    FireResponse {
                        accepted: true,
                        shot_id: next_shot_id - 1,
                        message: "armed: fires on the next droplet".into(),
                    }
                }
                Err(m) => FireResponse {
                    accepted: false,
                    shot_id: 0,
                    message: m,
                },
            };
            let _ = server.send_response(id, resp);
        }
        if idle {
            std::thread::sleep(Duration::from_millis(5));
        }
    }
    drop(queue);
    let _ = worker.join();
    Ok(())
}
