//! The interface layer: what the rig's messages are and how its events
//! become them, with no DDS, no files and no viewer. `ros`, `record` and
//! `viz` all point down to it and never at each other through it.
//!
//! - [`msgs`]: Rust mirrors of the messages and services of
//!   `msgs/droplet_rig_msgs` and the standard ones the rig uses, with
//!   their ROS type names ([`msgs::RosType`]) and the header stamp;
//! - [`schemas`]: their ros2msg schema text, as MCAP stores it;
//! - [`cdr`]: the CDR bytes a message travels and is recorded in;
//! - [`convert`]: instrument events, shot results and shadowgraph frames
//!   ↔ messages (the same functions for the one-process rig, the
//!   standalone nodes and the recordings).

pub mod cdr;
pub mod convert;
pub mod msgs;
pub mod schemas;
