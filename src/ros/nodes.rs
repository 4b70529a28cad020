//! `droplet-rig node NAME --params FILE`: one instrument as its own ROS 2
//! process, talking to the others only over topics and services, as a
//! real rig's instruments do:
//!
//! ```text
//! droplet_generator --Droplet--> laser --LaserPulse--> target --PointCloud2--> cameras --Image
//!         \--Droplet--> target, clock (/clock)        \--ShellVelocities--> sequencer
//! sequencer --Fire service--> laser
//! ```
//!
//! A standalone rig runs on wall time: the droplet generator publishes each
//! droplet when it reaches the focus (10 Hz by default), counted from the
//! generator's start, and the clock node republishes those times on
//! `/clock`. Topic names, types and QoS are those of the one-process rig
//! (`rig.rs`), so a peer cannot tell the two apart.

use super::parameter_services::RigNode;
use super::parameters::{LiveParameters, live_parameters};
use super::replies::FireService;
use super::rig::{
    QUEUE_FULL, RigOptions, camera_publishers, check_trigger_energy, fire_response, publish_images,
    publish_shot, run_target, target_status,
};
use super::wire::{Tapped, Wiring, context, fire_client, publisher, subscription};
use crate::interface::convert::*;
use crate::interface::msgs::*;
use crate::rig::camera::CameraTimings;
use crate::rig::droplet_generator::{DropletEvent, DropletGenerator, DropletGeneratorSettings};
use crate::rig::laser::{Laser, LaserSettings, PulseEvent};
use crate::rig::sequencer::Sequencer;
use anyhow::{Result, bail};
use ros2_client::dds::{Context, Subscription};
use std::collections::{BTreeMap, VecDeque};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{TrySendError, sync_channel};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The instruments that run as standalone nodes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum NodeKind {
    /// Droplet stream at the focus.
    #[value(name = "droplet_generator")]
    DropletGenerator,
    /// Trigger topic, Fire service, pulses on the next droplet.
    Laser,
    /// The physics of each pulse.
    Target,
    /// Side and rear cameras.
    Cameras,
    /// `/clock` from the droplet arrivals.
    Clock,
    /// Runs the params file's scan through the Fire service.
    Sequencer,
}

impl NodeKind {
    /// The ROS node name.
    pub fn node_name(self) -> &'static str {
        match self {
            NodeKind::DropletGenerator => "droplet_generator",
            NodeKind::Laser => "laser",
            NodeKind::Target => "target",
            NodeKind::Cameras => "cameras",
            NodeKind::Clock => "clock",
            NodeKind::Sequencer => "sequencer",
        }
    }
}

/// One node's context: its ROS node, namespace and options.
struct Standalone {
    ctx: Context,
    node: RigNode,
    opts: RigOptions,
    wiring: Wiring,
}

impl Standalone {
    fn new(kind: NodeKind, opts: RigOptions, params: LiveParameters) -> Result<Self> {
        let ctx = context(opts.domain_id, opts.loopback_only)?;
        let node = super::parameter_services::node(
            &ctx,
            &opts.namespace,
            kind.node_name(),
            opts.service_mapping,
            params,
        )?;
        Ok(Standalone {
            ctx,
            node,
            wiring: Wiring {
                remaps: opts.remaps.clone(),
                recorder: None,
            },
            opts,
        })
    }
    /// `<ns>/<instrument>`.
    fn ns(&self, instrument: &str) -> String {
        format!("{}/{instrument}", self.opts.namespace)
    }
    fn publisher<M: RosType>(&mut self, instrument: &str, name: &str) -> Result<Tapped<M>> {
        let ns = self.ns(instrument);
        publisher(&self.wiring, &mut self.node, &ns, name)
    }
    fn subscription<M: RosType + 'static>(
        &mut self,
        instrument: &str,
        name: &str,
    ) -> Result<Subscription<M>> {
        let ns = self.ns(instrument);
        subscription(&self.wiring, &mut self.node, &ns, name)
    }
    fn fire_service(&mut self) -> Result<FireService> {
        let ns = self.ns("laser");
        FireService::new(
            &self.ctx,
            &mut self.node,
            self.opts.service_mapping,
            &self.wiring.remaps,
            &ns,
        )
    }
    fn fire_client(&mut self) -> Result<ros2_client::dds::Client<FireRequest, FireResponse>> {
        let ns = self.ns("laser");
        fire_client(
            &mut self.node,
            self.opts.service_mapping,
            &self.wiring.remaps,
            &ns,
        )
    }
    fn droplets(&mut self) -> Result<Subscription<Droplet>> {
        self.subscription("droplet_generator", "droplet")
    }
}

/// Sleep up to `d`, in slices, returning early once `stop` is set.
fn sleep_unless_stopped(d: Duration, stop: &AtomicBool) {
    let end = Instant::now() + d;
    while !stop.load(Ordering::Relaxed) {
        let left = end.saturating_duration_since(Instant::now());
        if left.is_zero() {
            break;
        }
        std::thread::sleep(left.min(Duration::from_millis(20)));
    }
}

/// Every message waiting on `sub`; a malformed one is reported and skipped.
fn drain<M: ros2_client::Message + 'static>(sub: &Subscription<M>, what: &str) -> Vec<M> {
    let mut out = Vec::new();
    loop {
        match sub.take() {
            Ok(Some((m, _))) => out.push(m),
            Ok(None) => return out,
            Err(e) => log::warn!("a malformed {what} message was skipped: {e:?}"),
        }
    }
}

/// Run node `kind` until `stop` is set.
pub fn run_node(kind: NodeKind, opts: RigOptions, stop: Arc<AtomicBool>) -> Result<()> {
    match kind {
        NodeKind::DropletGenerator => droplet_generator(opts, &stop),
        NodeKind::Laser => laser(opts, &stop),
        NodeKind::Target => target(opts, &stop),
        NodeKind::Cameras => cameras(opts, &stop),
        NodeKind::Clock => clock(opts, &stop),
        NodeKind::Sequencer => sequencer(opts, &stop),
    }
}

/// Publish each droplet when it reaches the focus (wall time since start).
fn droplet_generator(opts: RigOptions, stop: &AtomicBool) -> Result<()> {
    let state = Arc::new(Mutex::new(DropletGenerator::new(
        opts.droplet_generator.clone(),
        opts.seed,
    )?));
    let params = live_parameters(
        &state,
        |g| g.settings(),
        |g, s| g.set_settings(s),
        DropletGeneratorSettings::validate,
    );
    let mut n = Standalone::new(NodeKind::DropletGenerator, opts, params)?;
    let droplets: Tapped<Droplet> = n.publisher("droplet_generator", "droplet")?;
    let start = Instant::now();
    while !stop.load(Ordering::Relaxed) {
        let d = state.lock().expect("generator").next_droplet();
        let due = start + Duration::from_secs_f64(d.arrival_time_s);
        sleep_unless_stopped(due.saturating_duration_since(Instant::now()), stop);
        if !stop.load(Ordering::Relaxed) {
            droplets.publish(droplet_msg(&d));
        }
    }
    Ok(())
}

/// The laser node: its settings as live parameters, triggers queued
/// (bounded), each fired on the next droplet that arrives.
struct LaserState {
    laser: Laser,
    pending: VecDeque<f64>,
    accepted: u64,
}

impl LaserState {
    /// Queue a trigger; the shot id it will get, or why it was refused.
    fn accept(&mut self, energy_j: f64, capacity: usize) -> Result<u64, String> {
        check_trigger_energy(energy_j)?;
        if self.pending.len() >= capacity {
            return Err(QUEUE_FULL.into());
        }
        self.pending.push_back(energy_j);
        self.accepted += 1;
        Ok(self.accepted - 1)
    }
    /// Fire the oldest trigger on `droplet`.
    fn fire(&mut self, droplet: &DropletEvent) -> Option<Result<PulseEvent, String>> {
        let energy = self.pending.pop_front()?;
        Some(match self.laser.arm(energy) {
            Ok(_) => Ok(self.laser.fire_on(droplet).expect("armed")),
            Err(e) => Err(e.to_string()),
        })
    }
}

fn laser(opts: RigOptions, stop: &AtomicBool) -> Result<()> {
    let state = Arc::new(Mutex::new(LaserState {
        laser: Laser::new(opts.laser.clone(), opts.seed.wrapping_add(1))?,
        pending: VecDeque::new(),
        accepted: 0,
    }));
    let params = live_parameters(
        &state,
        |s| s.laser.settings(),
        |s, new| s.laser.set_settings(new),
        LaserSettings::validate,
    );
    let capacity = opts.queue_capacity;
    let mut n = Standalone::new(NodeKind::Laser, opts, params)?;
    let droplets = n.droplets()?;
    let triggers: Subscription<FireTrigger> = n.subscription("laser", "trigger")?;
    let pulses: Tapped<LaserPulse> = n.publisher("laser", "pulse")?;
    let status: Tapped<TargetStatus> = n.publisher("target", "status")?;
    let mut fire = n.fire_service()?;
    while !stop.load(Ordering::Relaxed) {
        let mut s = state.lock().expect("laser");
        for t in drain(&triggers, "FireTrigger") {
            if let Err(m) = s.accept(t.energy_j, capacity) {
                status.publish(target_status(0.0, 0, "refused", 0.0, m));
            }
        }
        fire.serve(|req| fire_response(s.accept(req.energy_j, capacity)));
        for d in drain(&droplets, "Droplet") {
            match s.fire(&droplet_event(&d)) {
                Some(Ok(p)) => {
                    pulses.publish(pulse_msg(&p, s.laser.settings()));
                }
                Some(Err(m)) => {
                    status.publish(target_status(0.0, 0, "refused", 0.0, m));
                }
                None => {}
            }
        }
        drop(s);
        std::thread::sleep(Duration::from_millis(2));
    }
    Ok(())
}

/// Droplets remembered by the target and the cameras, to match pulses.
const DROPLET_MEMORY: usize = 256;
/// How long a pulse waits for its droplet's message.
const DROPLET_WAIT: Duration = Duration::from_secs(2);

/// The target node: each pulse, matched with its droplet, is a shot on a
/// worker thread; pulses wait in a bounded queue.
fn target(opts: RigOptions, stop: &AtomicBool) -> Result<()> {
    let mut n = Standalone::new(NodeKind::Target, opts, LiveParameters::none())?;
    let droplets = n.droplets()?;
    let pulses: Subscription<LaserPulse> = n.subscription("laser", "pulse")?;
    let shells = n.publisher("target", "shells")?;
    let profile = n.publisher("target", "axial_profile")?;
    let particles = n.publisher("target", "particles")?;
    let status: Tapped<TargetStatus> = n.publisher("target", "status")?;
    let worker_status: Tapped<TargetStatus> = n.publisher("target", "status")?;
    let shot = n.opts.target_shot();
    let (queue, jobs) = sync_channel::<(PulseEvent, DropletEvent)>(n.opts.queue_capacity);
    let worker = std::thread::spawn(move || {
        while let Ok((pulse, droplet)) = jobs.recv() {
            if let Some(r) = run_target(&pulse, &droplet, &shot, &worker_status, None) {
                publish_shot(
                    pulse.shot_id,
                    pulse.time_s,
                    &r,
                    &shells,
                    &profile,
                    &particles,
                    &worker_status,
                );
            }
        }
    });
    let mut known: BTreeMap<u64, DropletEvent> = BTreeMap::new();
    let mut waiting: Vec<(PulseEvent, Instant)> = Vec::new();
    while !stop.load(Ordering::Relaxed) {
        for d in drain(&droplets, "Droplet") {
            known.insert(d.droplet_id, droplet_event(&d));
            while known.len() > DROPLET_MEMORY {
                known.pop_first();
            }
        }
        for p in drain(&pulses, "LaserPulse") {
            match pulse_event(&p) {
                Ok(e) => waiting.push((e, Instant::now())),
                // A bad pulse is refused by field; the node keeps running.
                Err(m) => status.publish(target_status(
                    p.header.stamp.as_secs_f64(),
                    p.shot_id,
                    "refused",
                    0.0,
                    format!("LaserPulse: {m}"),
                )),
            }
        }
        waiting.retain(|(p, since)| {
            let refuse = |m: String| {
                status.publish(target_status(p.time_s, p.shot_id, "refused", 0.0, m));
                false
            };
            match known.get(&p.droplet_id) {
                Some(d) => match queue.try_send((*p, *d)) {
                    Ok(()) => false,
                    Err(TrySendError::Full(_)) => {
                        refuse("the target is busy and its queue is full".into())
                    }
                    Err(TrySendError::Disconnected(_)) => false,
                },
                None if since.elapsed() > DROPLET_WAIT => refuse(format!(
                    "no Droplet message for droplet_id {} within {:?}",
                    p.droplet_id, DROPLET_WAIT
                )),
                None => true,
            }
        });
        std::thread::sleep(Duration::from_millis(5));
    }
    drop(queue);
    let _ = worker.join();
    Ok(())
}

/// The cameras node: for each shot's ShellVelocities, the shadowgraph of
/// its late-time droplet (the droplet's diameter from its Droplet message,
/// matched through the LaserPulse), stamped at the pulse plus each
/// camera's delay.
fn cameras(opts: RigOptions, stop: &AtomicBool) -> Result<()> {
    let state = Arc::new(Mutex::new(opts.cameras.clone()));
    let params = live_parameters(
        &state,
        |t| t,
        |t, new| {
            new.validate()?;
            *t = new;
            Ok(())
        },
        CameraTimings::validate,
    );
    let mut n = Standalone::new(NodeKind::Cameras, opts, params)?;
    let droplets = n.droplets()?;
    let pulses: Subscription<LaserPulse> = n.subscription("laser", "pulse")?;
    let shells: Subscription<ShellVelocities> = n.subscription("target", "shells")?;
    let ns = n.opts.namespace.clone();
    let publishers = camera_publishers(&n.wiring, &mut n.node, &ns)?;
    let mut diameters: BTreeMap<u64, f64> = BTreeMap::new();
    let mut shots: BTreeMap<u64, (f64, u64)> = BTreeMap::new();
    while !stop.load(Ordering::Relaxed) {
        for d in drain(&droplets, "Droplet") {
            diameters.insert(d.droplet_id, d.diameter_m);
            while diameters.len() > DROPLET_MEMORY {
                diameters.pop_first();
            }
        }
        for p in drain(&pulses, "LaserPulse") {
            shots.insert(p.shot_id, (p.header.stamp.as_secs_f64(), p.droplet_id));
            while shots.len() > DROPLET_MEMORY {
                shots.pop_first();
            }
        }
        for sv in drain(&shells, "ShellVelocities") {
            if let Err(e) = check_shells(&sv) {
                log::warn!(
                    "cameras: ShellVelocities of shot {} skipped: {e}",
                    sv.shot_id
                );
                continue;
            }
            let (t_pulse, droplet) = shots
                .get(&sv.shot_id)
                .copied()
                .unwrap_or((sv.header.stamp.as_secs_f64(), u64::MAX));
            let diameter = diameters.get(&droplet).copied().unwrap_or(49e-6);
            let model = crate::late_time::LateTimeModel::new(shell_state(&sv).params(diameter));
            let timings = state.lock().expect("cameras").clone();
            publish_images(&publishers, &timings, t_pulse, &model);
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    Ok(())
}

/// The clock node: `/clock` at each droplet's arrival.
fn clock(opts: RigOptions, stop: &AtomicBool) -> Result<()> {
    let mut n = Standalone::new(NodeKind::Clock, opts, LiveParameters::none())?;
    let droplets = n.droplets()?;
    let clock: Tapped<Clock> = publisher(&n.wiring, &mut n.node, "/", "clock")?;
    while !stop.load(Ordering::Relaxed) {
        for d in drain(&droplets, "Droplet") {
            clock.publish(Clock {
                clock: d.header.stamp,
            });
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    Ok(())
}

/// How long the sequencer waits for a Fire reply before asking again.
const REPLY_WAIT: Duration = Duration::from_secs(3);

/// The sequencer node: every shot of the plan through the laser's Fire
/// service, one at a time, waiting for its ShellVelocities; statistics per
/// setting once its repetitions are in.
fn sequencer(opts: RigOptions, stop: &AtomicBool) -> Result<()> {
    let Some(plan) = opts.sequencer.clone() else {
        bail!(
            "node sequencer needs a scan: `{}/sequencer: {{ros__parameters: {{energies_j: [...], delays_s: [...], repetitions: N}}}}` in the params file",
            opts.namespace
        );
    };
    let mut seq = Sequencer::new(plan.clone())?;
    let mut n = Standalone::new(NodeKind::Sequencer, opts, LiveParameters::none())?;
    let shells: Subscription<ShellVelocities> = n.subscription("target", "shells")?;
    let statistics: Tapped<SettingStatistics> = n.publisher("sequencer", "statistics")?;
    let client = n.fire_client()?;
    log::info!("sequencer: the scan starts now: {}", plan.describe());
    for shot in plan.shots() {
        let Some(shot_id) = fire(&client, shot.energy_j, stop)? else {
            return Ok(());
        };
        let Some(sv) = wait_for_shells(&shells, shot_id, stop) else {
            return Ok(());
        };
        if let Some(st) = record_scan_shot(
            &mut seq,
            &shot,
            sv.front_transverse_m_s,
            sv.rear_longitudinal_m_s,
        ) {
            statistics.publish(statistics_msg(sv.header.stamp.as_secs_f64(), &st));
        }
    }
    // Linger so the last statistics reach late subscribers' acks.
    sleep_unless_stopped(Duration::from_millis(500), stop);
    Ok(())
}

/// Ask the laser to fire until it accepts (a full queue is retried, a lost
/// request asked again); the shot id, or None once stopped.
fn fire(
    client: &ros2_client::dds::Client<FireRequest, FireResponse>,
    energy_j: f64,
    stop: &AtomicBool,
) -> Result<Option<u64>> {
    while !stop.load(Ordering::Relaxed) {
        let Ok(id) = client.send_request(FireRequest { energy_j }) else {
            sleep_unless_stopped(REPLY_WAIT, stop);
            continue;
        };
        let asked = Instant::now();
        while asked.elapsed() < REPLY_WAIT && !stop.load(Ordering::Relaxed) {
            match client.receive_response() {
                Ok(Some((rid, r))) if rid == id => {
                    if r.accepted {
                        return Ok(Some(r.shot_id));
                    }
                    if r.message != QUEUE_FULL {
                        bail!(
                            "the laser refused the scan's energy {energy_j:e} J: {}",
                            r.message
                        );
                    }
                    break;
                }
                _ => std::thread::sleep(Duration::from_millis(10)),
            }
        }
        sleep_unless_stopped(Duration::from_millis(200), stop);
    }
    Ok(None)
}

/// The ShellVelocities of shot `shot_id`, or None once stopped.
fn wait_for_shells(
    shells: &Subscription<ShellVelocities>,
    shot_id: u64,
    stop: &AtomicBool,
) -> Option<ShellVelocities> {
    while !stop.load(Ordering::Relaxed) {
        if let Some(sv) = drain(shells, "ShellVelocities")
            .into_iter()
            .find(|s| s.shot_id == shot_id)
        {
            return Some(sv);
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_laser_queue_is_bounded_and_fires_in_order() {
        let mut s = LaserState {
            laser: Laser::new(LaserSettings::default(), 1).unwrap(),
            pending: VecDeque::new(),
            accepted: 0,
        };
        assert_eq!(s.accept(1.0e-3, 2), Ok(0));
        assert_eq!(s.accept(0.5e-3, 2), Ok(1));
        assert_eq!(s.accept(0.5e-3, 2), Err(QUEUE_FULL.to_string()));
        assert!(s.accept(9.0, 2).unwrap_err().contains("energy_j"));
        let d = DropletEvent::centred(7, 0.1, 49e-6);
        let p0 = s.fire(&d).unwrap().unwrap();
        let p1 = s.fire(&d).unwrap().unwrap();
        assert_eq!(
            (p0.shot_id, p1.shot_id),
            (0, 1),
            "shot ids are the accepted ids"
        );
        assert!(
            p0.energy_j > 0.8e-3 && p1.energy_j < 0.6e-3,
            "fired in trigger order"
        );
        assert!(s.fire(&d).is_none(), "nothing pending: no pulse");
    }
}
