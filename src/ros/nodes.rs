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
use super::rig::{RigOptions, fire_response};
use super::target::*;
use super::wire::{Tapped, Wiring, context, drain, fire_client, publisher, subscription};
use crate::interface::convert::*;
use crate::interface::msgs::*;
use crate::rig::camera::CameraTimings;
use crate::rig::droplet_generator::{DropletEvent, DropletGenerator, DropletGeneratorSettings};
use crate::rig::laser::{Laser, LaserSettings, PulseEvent};
use crate::rig::sequencer::Sequencer;
use crate::rig::shots::{Ending, NO_SHOT, ShotBook, is_busy};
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
        let mut node = super::parameter_services::node(
            &ctx,
            &opts.namespace,
            kind.node_name(),
            opts.service_mapping,
            params,
        )?;
        let fqn = node.fully_qualified_name();
        super::rosout::forward_to(&ctx, &mut node, &fqn)?;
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

/// The laser node's state: the laser with its live settings, the shot
/// book (the one place shot ids are given, as in the one-process rig) and
/// the accepted triggers waiting for a droplet. A shot stays open in the
/// book until the target's status says `done` or `failed`, so the laser
/// accepts only what the target will run.
struct LaserState {
    laser: Laser,
    book: ShotBook,
    pending: VecDeque<(u64, f64)>,
}

impl LaserState {
    /// Accept a trigger: the shot id, or why it was refused.
    fn accept(&mut self, energy_j: f64) -> Result<u64, String> {
        let id = self.book.accept(energy_j, &self.laser)?;
        self.pending.push_back((id, energy_j));
        Ok(id)
    }
    /// Fire the oldest accepted trigger on `droplet`: the pulse, or the
    /// shot that failed and why (its settings changed since it was accepted).
    fn fire(&mut self, droplet: &DropletEvent) -> Option<Result<PulseEvent, (u64, String)>> {
        let (id, energy) = self.pending.pop_front()?;
        Some(match self.laser.arm(id, energy) {
            Ok(()) => self
                .laser
                .fire_on(droplet)
                .ok_or((id, "the laser did not fire".into())),
            Err(e) => {
                self.book.end(id);
                Err((id, unfireable(e)))
            }
        })
    }
    /// A TargetStatus: a `done` or `failed` shot leaves the book.
    fn observe(&mut self, status: &TargetStatus) {
        if matches!(status.state.as_str(), "done" | "failed") {
            self.book.end(status.shot_id);
        }
    }
    /// The node stops: the triggers that never fired, now ended.
    fn stop(&mut self) -> Vec<u64> {
        let ids: Vec<u64> = self.pending.drain(..).map(|(id, _)| id).collect();
        for id in &ids {
            self.book.end(*id);
        }
        ids
    }
}

fn laser(opts: RigOptions, stop: &AtomicBool) -> Result<()> {
    let state = Arc::new(Mutex::new(LaserState {
        laser: Laser::new(opts.laser.clone(), opts.seed.wrapping_add(1))?,
        book: ShotBook::new(opts.run()?, opts.queue_capacity),
        pending: VecDeque::new(),
    }));
    let params = live_parameters(
        &state,
        |s| s.laser.settings(),
        |s, new| s.laser.set_settings(new),
        LaserSettings::validate,
    );
    let mut n = Standalone::new(NodeKind::Laser, opts, params)?;
    let droplets = n.droplets()?;
    let triggers: Subscription<FireTrigger> = n.subscription("laser", "trigger")?;
    let statuses: Subscription<TargetStatus> = n.subscription("target", "status")?;
    let pulses: Tapped<LaserPulse> = n.publisher("laser", "pulse")?;
    let status: Tapped<TargetStatus> = n.publisher("target", "status")?;
    let mut fire = n.fire_service()?;
    // The laser's time: the last droplet's arrival (wall time of the generator).
    let mut t_s = 0.0;
    while !stop.load(Ordering::Relaxed) {
        let mut s = state.lock().expect("laser");
        for st in drain(&statuses, "TargetStatus") {
            s.observe(&st);
        }
        for t in drain(&triggers, "FireTrigger") {
            match s.accept(t.energy_j) {
                Ok(id) => status.publish(accepted_status(t_s, id, t.energy_j)),
                Err(m) => status.publish(refused_trigger_status(t_s, t.energy_j, &m)),
            }
        }
        fire.serve(|req| {
            let r = s.accept(req.energy_j);
            if let Ok(id) = r {
                status.publish(accepted_status(t_s, id, req.energy_j));
            }
            fire_response(r)
        });
        for d in drain(&droplets, "Droplet") {
            t_s = d.header.stamp.as_secs_f64();
            match s.fire(&droplet_event(&d)) {
                Some(Ok(p)) => pulses.publish(pulse_msg(&p, s.laser.settings())),
                Some(Err((id, why))) => {
                    status.publish(ending_status(t_s, id, &Ending::Failed(why)))
                }
                None => {}
            }
        }
        drop(s);
        std::thread::sleep(Duration::from_millis(2));
    }
    for id in state.lock().expect("laser").stop() {
        let why = "the laser stopped before the shot was fired".to_string();
        status.publish(ending_status(t_s, id, &Ending::Failed(why)));
    }
    linger();
    Ok(())
}

/// Let the last reliable samples be acknowledged before the node goes.
fn linger() {
    std::thread::sleep(super::wire::LINGER);
}

/// Droplets remembered by the target and the cameras, to match pulses.
const DROPLET_MEMORY: usize = 256;
/// How long a pulse waits for its droplet's message.
const DROPLET_WAIT: Duration = Duration::from_secs(2);

/// The target node: each pulse, matched with its droplet, is a shot on a
/// worker thread. Every pulse ends in exactly one `done` or `failed` on
/// the status topic (the laser counts its open shots by them).
fn target(opts: RigOptions, stop: &Arc<AtomicBool>) -> Result<()> {
    let mut n = Standalone::new(NodeKind::Target, opts, LiveParameters::none())?;
    let droplets = n.droplets()?;
    let pulses: Subscription<LaserPulse> = n.subscription("laser", "pulse")?;
    let shells = n.publisher("target", "shells")?;
    let profile = n.publisher("target", "axial_profile")?;
    let particles = n.publisher("target", "particles")?;
    let status: Arc<Tapped<TargetStatus>> = Arc::new(n.publisher("target", "status")?);
    let shot = n.opts.target_shot();
    // The shots this node has taken and not ended; whoever removes one
    // publishes its ending.
    let open: Arc<Mutex<std::collections::BTreeSet<u64>>> = Arc::default();
    let end = {
        let (open, status) = (open.clone(), status.clone());
        move |t_s: f64, id: u64, ending: Ending| {
            if open.lock().is_ok_and(|mut o| o.remove(&id)) {
                status.publish(ending_status(t_s, id, &ending));
            }
        }
    };
    let (queue, jobs) = sync_channel::<(PulseEvent, DropletEvent)>(n.opts.queue_capacity);
    let (worker_exit, worker_gone) = sync_channel::<()>(1);
    {
        let (end, status, stop) = (end.clone(), status.clone(), stop.clone());
        std::thread::spawn(move || {
            let _exit = worker_exit;
            while let Ok((pulse, droplet)) = jobs.recv() {
                let (t, id) = (pulse.time_s, pulse.shot_id);
                if stop.load(Ordering::Relaxed) {
                    end(
                        t,
                        id,
                        Ending::Failed("the target stopped before the shot ran".into()),
                    );
                    continue;
                }
                match run_target(&pulse, &droplet, &shot, &status, None) {
                    Ok(r) => {
                        publish_shot(id, t, &r, &shells, &profile, &particles);
                        end(t, id, Ending::Done);
                    }
                    Err(why) => end(t, id, Ending::Failed(why)),
                }
            }
        });
    }
    let mut known: BTreeMap<u64, DropletEvent> = BTreeMap::new();
    let mut waiting: Vec<(PulseEvent, Instant)> = Vec::new();
    // The target's time: the last pulse's stamp (stops are stamped there).
    let mut last_t = 0.0;
    while !stop.load(Ordering::Relaxed) {
        for d in drain(&droplets, "Droplet") {
            known.insert(d.droplet_id, droplet_event(&d));
            while known.len() > DROPLET_MEMORY {
                known.pop_first();
            }
        }
        for p in drain(&pulses, "LaserPulse") {
            let t = p.header.stamp.as_secs_f64();
            last_t = t;
            if p.shot_id != NO_SHOT && !open.lock().is_ok_and(|mut o| o.insert(p.shot_id)) {
                log::warn!("a second LaserPulse of shot {} was skipped", p.shot_id);
                continue;
            }
            match pulse_event(&p) {
                Ok(e) => waiting.push((e, Instant::now())),
                // A bad pulse fails its shot, by field; the node keeps running.
                Err(m) => end(t, p.shot_id, Ending::Failed(format!("LaserPulse: {m}"))),
            }
        }
        waiting.retain(|(p, since)| {
            let fail = |m: String| {
                end(p.time_s, p.shot_id, Ending::Failed(m));
                false
            };
            match known.get(&p.droplet_id) {
                Some(d) => match queue.try_send((*p, *d)) {
                    Ok(()) => false,
                    Err(TrySendError::Full(_)) => fail(format!(
                        "the target's queue ({} shots) is full: its queue_capacity is below the laser's",
                        n.opts.queue_capacity
                    )),
                    Err(TrySendError::Disconnected(_)) => fail("the target has stopped".into()),
                },
                None if since.elapsed() > DROPLET_WAIT => fail(format!(
                    "no Droplet message for droplet_id {} within {:?}",
                    p.droplet_id, DROPLET_WAIT
                )),
                None => true,
            }
        });
        std::thread::sleep(Duration::from_millis(5));
    }
    drop(queue);
    let _ = worker_gone.recv_timeout(STOP_GRACE);
    let still: Vec<u64> = open
        .lock()
        .map(|o| o.iter().copied().collect())
        .unwrap_or_default();
    for id in still {
        end(
            last_t,
            id,
            Ending::Failed("the target stopped before the shot ended".into()),
        );
    }
    linger();
    Ok(())
}

/// How long a stopping target waits for its running shot before failing it.
const STOP_GRACE: Duration = Duration::from_secs(2);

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
    let statuses: Subscription<TargetStatus> = n.subscription("target", "status")?;
    let statistics: Tapped<SettingStatistics> = n.publisher("sequencer", "statistics")?;
    let client = n.fire_client()?;
    log::info!("sequencer: the scan starts now: {}", plan.describe());
    for shot in plan.shots() {
        let Some(shot_id) = fire(&client, shot.energy_j, stop)? else {
            return Ok(());
        };
        let sv = match wait_for_shells(&shells, &statuses, shot_id, stop) {
            None => return Ok(()),
            Some(Err(why)) => {
                log::warn!(
                    "sequencer: shot {shot_id} of the scan failed ({why}); its setting misses a sample"
                );
                continue;
            }
            Some(Ok(sv)) => sv,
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
                    if !is_busy(&r.message) {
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

/// The ShellVelocities of shot `shot_id`, or why it failed (its
/// `failed` status); None once stopped.
fn wait_for_shells(
    shells: &Subscription<ShellVelocities>,
    statuses: &Subscription<TargetStatus>,
    shot_id: u64,
    stop: &AtomicBool,
) -> Option<Result<ShellVelocities, String>> {
    while !stop.load(Ordering::Relaxed) {
        if let Some(sv) = drain(shells, "ShellVelocities")
            .into_iter()
            .find(|s| s.shot_id == shot_id)
        {
            return Some(Ok(sv));
        }
        if let Some(st) = drain(statuses, "TargetStatus")
            .into_iter()
            .find(|s| s.shot_id == shot_id && s.state == "failed")
        {
            return Some(Err(st.message));
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rig::shots::RunId;

    fn state(head_energy_j: f64, capacity: usize) -> LaserState {
        LaserState {
            laser: Laser::new(
                LaserSettings {
                    head_energy_j,
                    ..Default::default()
                },
                1,
            )
            .unwrap(),
            book: ShotBook::new(RunId::new(3).unwrap(), capacity),
            pending: VecDeque::new(),
        }
    }

    fn status(shot_id: u64, state: &str) -> TargetStatus {
        target_status(0.0, shot_id, state, 1.0, String::new())
    }

    /// Triggers fire in order with the ids they were accepted with, and a
    /// shot stays open until the target's status ends it.
    #[test]
    fn the_laser_fires_in_order_and_counts_open_shots_until_they_end() {
        let mut s = state(1.66e-3, 2);
        assert_eq!(s.accept(1.0e-3), Ok(3_000_001));
        assert_eq!(s.accept(0.5e-3), Ok(3_000_002));
        assert!(is_busy(&s.accept(0.5e-3).unwrap_err()));
        assert!(s.accept(9.0).unwrap_err().contains("energy_j"));
        let d = DropletEvent::centred(7, 0.1, 49e-6);
        let p0 = s.fire(&d).unwrap().unwrap();
        let p1 = s.fire(&d).unwrap().unwrap();
        assert_eq!((p0.shot_id, p1.shot_id), (3_000_001, 3_000_002));
        assert!(
            p0.energy_j > 0.8e-3 && p1.energy_j < 0.6e-3,
            "fired in trigger order"
        );
        assert!(s.fire(&d).is_none(), "nothing pending: no pulse");
        // Fired but not ended: still busy (the target has not run them).
        assert!(is_busy(&s.accept(0.5e-3).unwrap_err()));
        s.observe(&status(p0.shot_id, "running"));
        assert!(is_busy(&s.accept(0.5e-3).unwrap_err()));
        s.observe(&status(p0.shot_id, "done"));
        assert_eq!(s.accept(0.5e-3), Ok(3_000_003));
        s.observe(&status(p1.shot_id, "failed"));
        assert_eq!(s.stop(), vec![3_000_003], "the unfired one ends at stop");
        assert!(s.book.end_all().is_empty());
    }

    /// Issue 24 item 1: a head energy lowered after a trigger was accepted
    /// fails that shot with the reason instead of losing it, and the ids of
    /// later shots do not shift.
    #[test]
    fn a_shot_the_laser_can_no_longer_fire_fails_with_the_reason() {
        let mut s = state(1.66e-3, 8);
        let id = s.accept(1.5e-3).unwrap();
        s.laser
            .set_settings(LaserSettings {
                head_energy_j: 1e-3,
                ..Default::default()
            })
            .unwrap();
        let d = DropletEvent::centred(1, 0.1, 49e-6);
        let (failed, why) = s.fire(&d).unwrap().unwrap_err();
        assert_eq!(failed, id);
        assert!(why.contains("energy_j") && why.contains("1e-3"), "{why}");
        assert!(s.accept(1.5e-3).unwrap_err().contains("[8e-5, 1e-3]"));
        let next = s.accept(0.9e-3).unwrap();
        assert_eq!(next, id + 1);
        assert_eq!(s.fire(&d).unwrap().unwrap().shot_id, next);
    }
}
