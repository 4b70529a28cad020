//! Recordings on the wire: `droplet-rig record` subscribes to a rig (in
//! this or another process) and writes what arrives; `droplet-rig replay`
//! republishes a recording with its original timing. Both use the typed
//! mirrors of `msgs` (CDR in, CDR out: the mirrors are field-exact, so the
//! bytes are those the rig sent).

use super::wire::{message_type_name, qos};
use crate::interface::cdr::decode_cdr;
use crate::interface::msgs::*;
use crate::record::writer::{cdr_bytes, now_ns};
use crate::record::{RecordedMessage, Recorder, RecordingSummary};
use anyhow::Result;
use ros2_client::dds::{Context, Node, Publisher, Subscription};
use ros2_client::{Name, NodeName, NodeOptions};
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

macro_rules! known_types {
    ($($t:ident),* $(,)?) => {
        /// A publisher of any rig message type.
        enum AnyPublisher { $($t(Publisher<$t>)),* }
        /// A subscription to any rig message type.
        enum AnySubscription { $($t(Subscription<$t>)),* }
        /// A decoded message of any rig message type.
        #[allow(clippy::large_enum_variant)]
        enum AnyMessage { $($t($t)),* }

        /// Whether the rig knows `type_name` (`pkg/msg/Type`).
        pub fn is_known_type(type_name: &str) -> bool {
            [$(<$t as RosType>::TYPE_NAME),*].contains(&type_name)
        }

        fn any_publisher(node: &mut Node, topic: &Name, type_name: &str) -> Result<Option<AnyPublisher>> {
            $(
                if type_name == <$t as RosType>::TYPE_NAME {
                    let t = node.create_topic(topic, message_type_name::<$t>(), &qos())?;
                    return Ok(Some(AnyPublisher::$t(node.create_publisher(&t, None)?)));
                }
            )*
            Ok(None)
        }

        fn any_subscription(node: &mut Node, topic: &Name, type_name: &str) -> Result<Option<AnySubscription>> {
            $(
                if type_name == <$t as RosType>::TYPE_NAME {
                    let t = node.create_topic(topic, message_type_name::<$t>(), &qos())?;
                    return Ok(Some(AnySubscription::$t(node.create_subscription(&t, None)?)));
                }
            )*
            Ok(None)
        }

        impl AnyPublisher {
            /// Decode `data` as this publisher's type; undecodable bytes are an error.
            fn decode(&self, data: &[u8]) -> Result<AnyMessage, String> {
                match self {
                    $(AnyPublisher::$t(_) => decode_cdr::<$t>(data).map(AnyMessage::$t),)*
                }
            }
            /// Publish a message decoded by [`AnyPublisher::decode`].
            fn publish(&self, m: AnyMessage) -> Result<(), String> {
                match (self, m) {
                    $((AnyPublisher::$t(p), AnyMessage::$t(m)) => p.publish(m).map_err(|e| format!("{e:?}")),)*
                    _ => Err("message decoded for another topic's type".into()),
                }
            }
        }

        impl AnySubscription {
            /// Every waiting message as CDR bytes, with its source timestamp (ns).
            fn take_cdr(&self) -> Vec<(Vec<u8>, Option<u64>)> {
                let mut out = Vec::new();
                match self {
                    $(AnySubscription::$t(s) => loop {
                        match s.take() {
                            Ok(Some((m, info))) => out.extend(cdr_bytes(&m).ok().map(|d| {
                                let sent = info.source_timestamp().map(|t| t.to_nanos().max(0) as u64);
                                (d, sent)
                            })),
                            Ok(None) => break,
                            Err(_) => continue,
                        }
                    },)*
                }
                out
            }
        }
    };
}

known_types!(
    Droplet,
    LaserPulse,
    ShellVelocities,
    AxialProfile,
    TargetStatus,
    SettingStatistics,
    FireTrigger,
    Clock,
    Image,
    CameraInfo,
    PointCloud2,
);

/// Every topic of a rig under namespace `ns`, with its type.
pub fn rig_topics(ns: &str) -> Vec<(String, &'static str)> {
    let ns = ns.trim_end_matches('/');
    let mut t: Vec<(String, &'static str)> = [
        ("droplet_generator/droplet", Droplet::TYPE_NAME),
        ("laser/trigger", FireTrigger::TYPE_NAME),
        ("laser/pulse", LaserPulse::TYPE_NAME),
        ("target/shells", ShellVelocities::TYPE_NAME),
        ("target/axial_profile", AxialProfile::TYPE_NAME),
        ("target/status", TargetStatus::TYPE_NAME),
        ("target/particles", PointCloud2::TYPE_NAME),
        ("sequencer/statistics", SettingStatistics::TYPE_NAME),
        ("camera/side/image_raw", Image::TYPE_NAME),
        ("camera/side/camera_info", CameraInfo::TYPE_NAME),
        ("camera/rear/image_raw", Image::TYPE_NAME),
        ("camera/rear/camera_info", CameraInfo::TYPE_NAME),
    ]
    .iter()
    .map(|(n, ty)| (format!("{ns}/{n}"), *ty))
    .collect();
    t.push(("/clock".into(), Clock::TYPE_NAME));
    t
}

/// A full ROS name as a ros2-client `Name`.
fn name_of(full: &str) -> Result<Name> {
    let (ns, base) = full
        .rsplit_once('/')
        .ok_or_else(|| anyhow::anyhow!("topic {full:?} is not an absolute ROS name"))?;
    Ok(Name::new(if ns.is_empty() { "/" } else { ns }, base)?)
}

fn tool_node(ctx: &Context, name: &str) -> Result<Node> {
    Ok(ctx.new_node(NodeName::new("/", name)?, NodeOptions::new())?)
}

/// Record `topics` (full name, type) from the wire into `recorder` until
/// `stop`. Each message is stamped with its receive time (MCAP log time)
/// by the polling thread, and keeps the publisher's DDS source timestamp
/// as its publish time; a second thread writes and compresses, so closing
/// a chunk never delays a stamp.
pub fn record(
    ctx: &Context,
    topics: &[(String, String)],
    mut recorder: Recorder,
    stop: &AtomicBool,
) -> Result<RecordingSummary> {
    let mut node = tool_node(ctx, "droplet_rig_recorder")?;
    let mut subs = Vec::new();
    for (topic, ty) in topics {
        match any_subscription(&mut node, &name_of(topic)?, ty)? {
            Some(s) => subs.push((topic.clone(), ty.clone(), s)),
            None => anyhow::bail!("topic {topic}: type {ty} is not a rig message type"),
        }
    }
    let (tx, rx) = std::sync::mpsc::channel::<(usize, Vec<u8>, u64, Option<u64>)>();
    let names: Vec<(String, String)> = subs
        .iter()
        .map(|(t, ty, _)| (t.clone(), ty.clone()))
        .collect();
    let writer = std::thread::spawn(move || -> Result<RecordingSummary> {
        loop {
            match rx.recv_timeout(Duration::from_millis(100)) {
                Ok((k, data, t, sent)) => {
                    let (topic, ty) = &names[k];
                    recorder.record_cdr_sent(topic, ty, &data, t, sent.unwrap_or(t))?
                }
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {}
                Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => break,
            }
            recorder.tick()?;
        }
        Ok(recorder.finish()?)
    });
    while !stop.load(Ordering::Relaxed) {
        let mut idle = true;
        for (k, (_, _, s)) in subs.iter().enumerate() {
            for (data, sent) in s.take_cdr() {
                idle = false;
                if tx.send((k, data, now_ns(), sent)).is_err() {
                    break;
                }
            }
        }
        if idle {
            std::thread::sleep(Duration::from_millis(1));
        }
    }
    drop(tx);
    writer
        .join()
        .map_err(|_| anyhow::anyhow!("the recording thread panicked"))?
}

/// How a recording is played back.
#[derive(Clone, Debug)]
pub struct ReplayOptions {
    /// Speed factor (2: twice as fast), > 0.
    pub rate: f64,
    /// Skip this much of the recording's start (s).
    pub start_offset_s: f64,
    /// Start again at the end, until stopped.
    pub repeat: bool,
    /// Only these topics (empty: all).
    pub topics: Vec<String>,
    /// Publish `/clock` with each message's recorded time (for sim-time subscribers).
    pub clock: bool,
    /// Wait up to this long for each topic to have a subscriber before playing.
    pub wait_for_subscribers_s: f64,
    /// Ask for a raised priority for the replay thread ([`raise_priority`]).
    pub raise_priority: bool,
}

impl Default for ReplayOptions {
    fn default() -> Self {
        ReplayOptions {
            rate: 1.0,
            start_offset_s: 0.0,
            repeat: false,
            topics: Vec::new(),
            clock: false,
            raise_priority: true,
            wait_for_subscribers_s: 3.0,
        }
    }
}

/// What a replay did.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct ReplayReport {
    /// Messages published.
    pub published: u64,
    /// Messages skipped: unknown types or undecodable bytes, by topic.
    pub skipped: BTreeMap<String, u64>,
    /// Passes through the recording.
    pub passes: u32,
    /// The latest a message was published after its due time, s: the
    /// scheduling delay of the replay thread plus the DDS write.
    pub late_max_s: f64,
    /// The replay thread's priority: "realtime" (SCHED_FIFO 1), "nice"
    /// (nice −10) or "normal" (refused, or not asked for).
    pub priority: &'static str,
}

/// The messages to play: filtered by topic, from the start offset on.
pub fn selection<'a>(
    messages: &'a [RecordedMessage],
    o: &ReplayOptions,
) -> Vec<&'a RecordedMessage> {
    let Some(t0) = messages.iter().map(|m| m.log_time_ns).min() else {
        return Vec::new();
    };
    let from = t0 + (o.start_offset_s * 1e9) as u64;
    let mut sel: Vec<&RecordedMessage> = messages
        .iter()
        .filter(|m| m.log_time_ns >= from)
        .filter(|m| o.topics.is_empty() || o.topics.contains(&m.topic))
        .collect();
    sel.sort_by_key(|m| m.log_time_ns);
    sel
}

/// Republish `messages` with their recorded spacing divided by the rate.
pub fn replay(
    ctx: &Context,
    messages: &[RecordedMessage],
    o: &ReplayOptions,
    stop: &AtomicBool,
) -> Result<ReplayReport> {
    anyhow::ensure!(
        o.rate > 0.0 && o.rate.is_finite() && o.rate <= 1000.0,
        "rate must be in (0, 1000] (got {})",
        o.rate
    );
    anyhow::ensure!(
        o.start_offset_s >= 0.0,
        "start offset must be ≥ 0 s (got {})",
        o.start_offset_s
    );
    let sel = selection(messages, o);
    let mut node = tool_node(ctx, "droplet_rig_replay")?;
    let mut report = ReplayReport::default();
    let mut pubs: BTreeMap<String, AnyPublisher> = BTreeMap::new();
    for m in &sel {
        if pubs.contains_key(&m.topic) || report.skipped.contains_key(&m.topic) {
            continue;
        }
        match any_publisher(&mut node, &name_of(&m.topic)?, &m.type_name)? {
            Some(p) => {
                pubs.insert(m.topic.clone(), p);
            }
            None => {
                log::warn!(
                    "replay: {} has type {}, not a rig message type: skipped",
                    m.topic,
                    m.type_name
                );
                report.skipped.insert(m.topic.clone(), 0);
            }
        }
    }
    let clock = if o.clock {
        let t = node.create_topic(&name_of("/clock")?, message_type_name::<Clock>(), &qos())?;
        Some(node.create_publisher::<Clock>(&t, None)?)
    } else {
        None
    };
    // A first message written before a running subscriber has matched the
    // writer is lost to it: wait (bounded) until each topic's readers have
    // been known long enough (`matching`).
    let topics: Vec<String> = pubs.keys().map(|t| format!("rt{t}")).collect();
    let limit = Duration::from_secs_f64(o.wait_for_subscribers_s.clamp(0.0, 3600.0));
    if !super::matching::wait_for_readers(&ctx.domain_participant(), &topics, limit, stop) {
        log::info!("replay: not every topic has a subscriber after {limit:?}; playing anyway");
    }
    report.priority = if o.raise_priority {
        raise_priority()
    } else {
        "normal"
    };
    loop {
        play_once(&sel, &pubs, clock.as_ref(), o.rate, stop, &mut report);
        report.passes += 1;
        if !o.repeat || stop.load(Ordering::Relaxed) || sel.is_empty() {
            break;
        }
    }
    // Linger so reliable samples are acknowledged before the participant goes.
    std::thread::sleep(Duration::from_millis(300));
    Ok(report)
}

/// Wait until `due`: sleep until [`SPIN_BEFORE_DUE`] ahead of it, then
/// spin. A sleeping thread wakes 0.15–0.3 ms late on the 2-core VM of
/// `benches/RESULTS.md` (timer slack and wake-up latency); a spinning one
/// is on time unless it is preempted.
fn wait_until(due: Instant) {
    if let Some(wake) = due.checked_sub(SPIN_BEFORE_DUE) {
        let left = wake.saturating_duration_since(Instant::now());
        if !left.is_zero() {
            std::thread::sleep(left);
        }
    }
    while Instant::now() < due {
        std::hint::spin_loop();
    }
}

/// How long before a message is due the replay thread stops sleeping.
const SPIN_BEFORE_DUE: Duration = Duration::from_micros(1500);

/// Ask the kernel to run the calling thread before the rest of the
/// machine, so that busy cores delay its messages less: real-time
/// SCHED_FIFO at priority 1, else nice −10. Both need CAP_SYS_NICE (root)
/// or an rtprio/nice limit; where refused, replay goes on unchanged. The
/// thread sleeps between messages and spins at most [`SPIN_BEFORE_DUE`]
/// before each, and the kernel's real-time throttling (95 % by default)
/// bounds it on a dense recording. Under a load of 5 on 2 cores (a build
/// beside it) it kept every interval within 0.03 ms, against 1–4 ms
/// at normal priority (`benches/RESULTS.md`).
#[cfg(target_os = "linux")]
pub fn raise_priority() -> &'static str {
    // SAFETY: system calls about the calling thread; `param` outlives the call.
    unsafe {
        let param = libc::sched_param { sched_priority: 1 };
        if libc::sched_setscheduler(0, libc::SCHED_FIFO, &param) == 0 {
            return "realtime";
        }
        if libc::setpriority(libc::PRIO_PROCESS, libc::gettid() as libc::id_t, -10) == 0 {
            return "nice";
        }
    }
    "normal"
}

/// Elsewhere replay keeps its priority.
#[cfg(not(target_os = "linux"))]
pub fn raise_priority() -> &'static str {
    "normal"
}

/// One pass: each message at start + (t − t0)/rate.
fn play_once(
    sel: &[&RecordedMessage],
    pubs: &BTreeMap<String, AnyPublisher>,
    clock: Option<&Publisher<Clock>>,
    rate: f64,
    stop: &AtomicBool,
    report: &mut ReplayReport,
) {
    let Some(first) = sel.first() else { return };
    let (t0, start) = (first.log_time_ns, Instant::now());
    for m in sel {
        if stop.load(Ordering::Relaxed) {
            return;
        }
        let due = start + Duration::from_secs_f64((m.log_time_ns - t0) as f64 * 1e-9 / rate);
        // Decode before the wait, so that the decoding time is not a delay.
        let decoded = match pubs.get(&m.topic).map(|p| (p, p.decode(&m.data))) {
            Some((p, Ok(d))) => (p, d),
            Some((_, Err(e))) => {
                log::warn!("replay: {}: message skipped: {e}", m.topic);
                *report.skipped.entry(m.topic.clone()).or_default() += 1;
                continue;
            }
            None => {
                *report.skipped.entry(m.topic.clone()).or_default() += 1;
                continue;
            }
        };
        wait_until(due);
        if let Some(c) = clock {
            let _ = c.publish(Clock {
                clock: Time::from_secs_f64(m.log_time_ns as f64 * 1e-9),
            });
        }
        let (p, d) = decoded;
        match p.publish(d) {
            Ok(()) => report.published += 1,
            Err(e) => {
                log::warn!("replay: {}: message skipped: {e}", m.topic);
                *report.skipped.entry(m.topic.clone()).or_default() += 1;
            }
        }
        report.late_max_s = report.late_max_s.max(due.elapsed().as_secs_f64());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cdr_round_trips_and_bad_bytes_are_refused() {
        let m = LaserPulse {
            shot_id: 3,
            energy_j: 1e-3,
            header: super::super::wire::header(1.5, "focus"),
            ..LaserPulse::default()
        };
        let back: LaserPulse = decode_cdr(&cdr_bytes(&m).unwrap()).unwrap();
        assert_eq!(back, m);
        assert!(
            decode_cdr::<LaserPulse>(&[0, 1])
                .unwrap_err()
                .contains("shorter")
        );
        assert!(decode_cdr::<LaserPulse>(&[0, 1, 0, 0, 1, 2]).is_err());
        assert!(is_known_type("sensor_msgs/msg/Image") && !is_known_type("std_msgs/msg/String"));
    }

    #[test]
    fn the_selection_applies_offset_and_topics_in_time_order() {
        let msg = |topic: &str, t: u64| RecordedMessage {
            topic: topic.into(),
            type_name: Clock::TYPE_NAME.into(),
            log_time_ns: t,
            data: Vec::new(),
        };
        let all = [
            msg("/a", 3_000_000_000),
            msg("/b", 1_000_000_000),
            msg("/a", 1_500_000_000),
        ];
        let o = ReplayOptions {
            start_offset_s: 0.4,
            topics: vec!["/a".into()],
            ..ReplayOptions::default()
        };
        let s: Vec<u64> = selection(&all, &o).iter().map(|m| m.log_time_ns).collect();
        assert_eq!(s, [1_500_000_000, 3_000_000_000]);
    }
}
