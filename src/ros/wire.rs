//! What every node shares on the wire: the DDS participant (loopback only by
//! default), QoS, ROS names with remaps, headers.

use crate::interface::msgs::{FireRequest, FireResponse, RosType};
use crate::record::SharedRecorder;
use crate::record::writer::now_ns;
use anyhow::{Context as _, Result};
use ros2_client::dds::rustdds::DomainParticipantBuilder;
use ros2_client::dds::{Client, Context, Node, Publisher, Server, ServiceMapping, Subscription};
use ros2_client::{MessageTypeName, Name};
use std::net::{IpAddr, Ipv4Addr};

/// Topic and service remaps: full name → full name.
pub type Remaps = std::collections::BTreeMap<String, String>;

/// The ROS 2 context on DDS domain `domain_id`; with `loopback_only`, every
/// locator (discovery and user traffic) is on 127.0.0.1.
pub fn context(domain_id: u16, loopback_only: bool) -> Result<Context> {
    let mut dp = DomainParticipantBuilder::new(domain_id);
    if loopback_only {
        dp = dp.with_only_networks([IpAddr::V4(Ipv4Addr::LOCALHOST)]);
    }
    Ok(Context::from_domain_participant(
        dp.build().context("creating the DDS participant")?,
    )?)
}

/// How long a stopping node keeps its participant after its last samples
/// (the endings of its open shots): a reliable sample lost on the way is
/// repaired after the writer's next heartbeat (RustDDS sends one every
/// 100 ms while samples are unacknowledged), and ros2-client's `Publisher`
/// offers no wait for acknowledgments. With 300 ms a stopped rig's last
/// `failed` status was lost about one run in five under the test suite's
/// load (tests/accounting.rs); a second leaves room for several repairs.
pub const LINGER: std::time::Duration = std::time::Duration::from_secs(1);

/// Reliable, volatile, keep-last 10: every topic of the rig (event streams
/// keep more, `RosType::HISTORY_DEPTH`).
pub fn qos() -> ros2_client::QosProfile {
    use ros2_client::qos::{Durability, History, WhenFull};
    ros2_client::QosProfile::publisher_default()
        .reliability_reliable(WhenFull::DEFAULT)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 })
}

/// Services keep up to 1024 requests and replies (reliable): a burst of
/// triggers is queued by DDS, not dropped, and each gets its answer.
pub fn service_qos() -> ros2_client::QosProfile {
    use ros2_client::qos::History;
    qos().history(History::KeepLast { depth: 1024 })
}

pub use crate::interface::msgs::header;

/// Topic remaps and the in-process recorder: how a node's endpoints are
/// named and whether what they carry is recorded.
#[derive(Clone, Default)]
pub struct Wiring {
    /// Full name → full name.
    pub remaps: Remaps,
    /// Where published (and received) messages are recorded, if anywhere.
    pub recorder: Option<SharedRecorder>,
}

impl Wiring {
    /// Record `msg` on `topic` now, if a recorder takes that topic; a
    /// recording error is reported and the rig goes on.
    pub fn record<M: RosType + serde::Serialize>(&self, topic: &str, msg: &M) {
        if let Some(rec) = &self.recorder
            && let Ok(mut r) = rec.lock()
            && let Err(e) = r.record(topic, msg, now_ns())
        {
            log::warn!("recording {topic}: {e}");
        }
    }
    /// Close the recorder's open chunk if it is older than its flush interval.
    pub fn tick(&self) {
        if let Some(rec) = &self.recorder
            && let Ok(mut r) = rec.lock()
            && let Err(e) = r.tick()
        {
            log::warn!("recording: {e}");
        }
    }
}

/// The full ROS name `ns/name`, or its remapped replacement.
pub fn full_name(remaps: &Remaps, ns: &str, name: &str) -> String {
    let full = format!("{}/{name}", ns.trim_end_matches('/'));
    remaps.get(&full).cloned().unwrap_or(full)
}

/// The ROS name `ns/name`, or its remapped replacement.
pub fn remapped(remaps: &Remaps, ns: &str, name: &str) -> Result<Name> {
    let full = full_name(remaps, ns, name);
    let (ns2, base) = full
        .rsplit_once('/')
        .ok_or_else(|| anyhow::anyhow!("{full:?} is not an absolute name"))?;
    Ok(Name::new(if ns2.is_empty() { "/" } else { ns2 }, base)?)
}

/// The ROS 2 type name of `pkg/msg/Type`.
pub(crate) fn message_type_name<M: RosType>() -> MessageTypeName {
    let mut parts = M::TYPE_NAME.split('/');
    let (pkg, name) = (parts.next().unwrap_or(""), parts.next_back().unwrap_or(""));
    MessageTypeName::new(pkg, name)
}

/// A topic `ns/name` (remapped) of type `M`.
fn topic<M: RosType>(
    w: &Wiring,
    node: &mut Node,
    ns: &str,
    name: &str,
) -> Result<ros2_client::dds::rustdds::Topic> {
    use ros2_client::qos::{Durability, History};
    let mut q = qos().history(History::KeepLast {
        depth: M::HISTORY_DEPTH,
    });
    if M::TRANSIENT_LOCAL {
        q = q.durability(Durability::TransientLocal);
    }
    Ok(node.create_topic(
        &remapped(&w.remaps, ns, name)?,
        message_type_name::<M>(),
        &q,
    )?)
}

/// A publisher that records what it publishes when the wiring's recorder
/// takes its topic.
pub struct Tapped<M: RosType> {
    inner: Publisher<M>,
    topic: String,
    wiring: Option<Wiring>,
}

impl<M: RosType + serde::Serialize> Tapped<M> {
    /// Record (if tapped), then publish.
    pub fn publish(&self, msg: M) {
        if let Some(w) = &self.wiring {
            w.record(&self.topic, &msg);
        }
        if let Err(e) = self.inner.publish(msg) {
            log::warn!(
                "a {} message on {} was not sent: {e}",
                M::TYPE_NAME,
                self.topic
            );
        }
    }
    /// The full topic name.
    pub fn topic(&self) -> &str {
        &self.topic
    }
    /// The DDS topic name (`rt` + the ROS name).
    pub fn dds_topic(&self) -> String {
        format!("rt{}", self.topic)
    }
}

/// Every message waiting on `sub`; a malformed one is reported (naming
/// `what` and the error) and skipped.
pub fn drain<M: ros2_client::Message + 'static>(sub: &Subscription<M>, what: &str) -> Vec<M> {
    let mut out = Vec::new();
    loop {
        match sub.take() {
            Ok(Some((m, _))) => out.push(m),
            Ok(None) => return out,
            Err(e) => log::warn!("a malformed {what} message was skipped: {e:?}"),
        }
    }
}

/// A publisher on `ns/name` (remapped), recorded if the wiring's recorder
/// takes the topic.
pub fn publisher<M: RosType>(
    w: &Wiring,
    node: &mut Node,
    ns: &str,
    name: &str,
) -> Result<Tapped<M>> {
    let t = topic::<M>(w, node, ns, name)?;
    let full = full_name(&w.remaps, ns, name);
    let tapped = w
        .recorder
        .as_ref()
        .is_some_and(|r| r.lock().map(|r| r.wants(&full)).unwrap_or(false));
    Ok(Tapped {
        inner: node.create_publisher::<M>(&t, None)?,
        topic: full,
        wiring: tapped.then(|| w.clone()),
    })
}

/// A subscription to `ns/name` (remapped), and the topic's full name.
pub fn subscription<M: RosType + 'static>(
    w: &Wiring,
    node: &mut Node,
    ns: &str,
    name: &str,
) -> Result<Subscription<M>> {
    let t = topic::<M>(w, node, ns, name)?;
    Ok(node.create_subscription::<M>(&t, None)?)
}

/// The laser's `Fire` service name `<laser_ns>/fire` (remapped) and type.
fn fire_service(remaps: &Remaps, laser_ns: &str) -> Result<(Name, ros2_client::ServiceTypeName)> {
    Ok((
        remapped(remaps, laser_ns, "fire")?,
        ros2_client::ServiceTypeName::new("droplet_rig_msgs", "Fire"),
    ))
}

/// The server of the laser's `Fire` service.
pub fn fire_server(
    node: &mut Node,
    mapping: ServiceMapping,
    remaps: &Remaps,
    laser_ns: &str,
) -> Result<Server<FireRequest, FireResponse>> {
    let (name, ty) = fire_service(remaps, laser_ns)?;
    Ok(node.create_server(mapping, &name, &ty, service_qos(), service_qos())?)
}

/// A client of the laser's `Fire` service.
pub fn fire_client(
    node: &mut Node,
    mapping: ServiceMapping,
    remaps: &Remaps,
    laser_ns: &str,
) -> Result<Client<FireRequest, FireResponse>> {
    let (name, ty) = fire_service(remaps, laser_ns)?;
    Ok(node.create_client(mapping, &name, &ty, service_qos(), service_qos())?)
}
