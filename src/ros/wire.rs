//! What every node shares on the wire: the DDS participant (loopback only by
//! default), QoS, ROS names with remaps, headers, and the node spinner.

use super::msgs::{FireRequest, FireResponse, Header, Time};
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

/// Reliable, volatile, keep-last 10: every topic of the rig.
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

/// A header stamped `t_s` (simulated seconds) in `frame`.
pub fn header(t_s: f64, frame: &str) -> Header {
    Header {
        stamp: Time::from_secs_f64(t_s),
        frame_id: frame.into(),
    }
}

/// The ROS name `ns/name`, or its remapped replacement.
pub fn remapped(remaps: &Remaps, ns: &str, name: &str) -> Result<Name> {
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

/// A topic `ns/name` (remapped) of type `ty` = (package, type).
fn topic(
    remaps: &Remaps,
    node: &mut Node,
    ns: &str,
    name: &str,
    ty: (&str, &str),
) -> Result<ros2_client::dds::rustdds::Topic> {
    Ok(node.create_topic(
        &remapped(remaps, ns, name)?,
        MessageTypeName::new(ty.0, ty.1),
        &qos(),
    )?)
}

/// A publisher on `ns/name` (remapped).
pub fn publisher<M: ros2_client::Message>(
    remaps: &Remaps,
    node: &mut Node,
    ns: &str,
    name: &str,
    ty: (&str, &str),
) -> Result<Publisher<M>> {
    let t = topic(remaps, node, ns, name, ty)?;
    Ok(node.create_publisher::<M>(&t, None)?)
}

/// A subscription to `ns/name` (remapped).
pub fn subscription<M: ros2_client::Message + 'static>(
    remaps: &Remaps,
    node: &mut Node,
    ns: &str,
    name: &str,
    ty: (&str, &str),
) -> Result<Subscription<M>> {
    let t = topic(remaps, node, ns, name, ty)?;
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

/// Run the node's spinner (parameter services, discovery info) on its own thread.
pub fn spin(node: &mut Node) -> Result<()> {
    let spinner = node.spinner()?;
    std::thread::spawn(move || {
        let _ = futures::executor::block_on(spinner.spin());
    });
    Ok(())
}
