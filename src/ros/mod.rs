//! ROS 2 adapters over the instruments of `rig`: the message and service
//! types of the interface package `msgs/droplet_rig_msgs` (serde mirrors,
//! field order equal to the `.msg` files, so CDR serialisation matches),
//! conversions from instrument events, the one-process rig (`launch`) and
//! the standalone nodes (`node NAME`).

/// Recording from and replaying onto the wire (`record`, `replay`).
pub mod bag;
/// Instrument events to and from ROS 2 messages.
pub mod launch_config;
/// Waiting for readers before a first write.
pub mod matching;
/// Each instrument as its own ROS 2 process (`droplet-rig node`).
pub mod nodes;
/// The six rcl_interfaces parameter services of each node, in the rig's mapping.
pub mod parameter_services;
pub mod parameters;
/// Service servers whose replies are held until the client's reader is matched.
pub mod replies;
pub mod rig;
/// The rig's log lines on `/rosout`.
pub mod rosout;
/// The target's side of a shot, shared by both modes.
pub mod target;
/// Participant, QoS, names.
pub mod wire;
