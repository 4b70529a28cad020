//! ROS 2 adapters. Today: the message and service types of the interface
//! package `msgs/droplet_rig_msgs` (plain serde mirrors, field order equal
//! to the `.msg` files, so CDR serialisation matches); the nodes arrive
//! with the rest of the ROS 2 issue.

pub mod launch_config;
pub mod msgs;
pub mod parameters;
pub mod rig;
