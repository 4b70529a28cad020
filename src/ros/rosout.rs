//! The rig's log lines on `/rosout` (rcl_interfaces/msg/Log), as ROS tools
//! (`ros2 topic echo /rosout`, rqt_console) expect them, beside stderr.
//!
//! The library logs through the `log` facade; the binary's logger prints
//! each line on stderr and hands it to [`publish`], which writes it with
//! the node named by [`forward_to`] (the laser in `launch`, the node
//! itself in `node NAME`). Until a node is named, lines go to stderr only.

use ros2_client::builtin_interfaces::Time;
use ros2_client::dds::{NodeLoggingHandle, RosoutRaw};
use ros2_client::log::LogLevel;
use std::sync::Mutex;

/// The node that writes the process's log lines, and its logger name.
static ROSOUT: Mutex<Option<(NodeLoggingHandle, String)>> = Mutex::new(None);

/// Write this process's log lines to `/rosout` through `handle`, under
/// the logger name of node `fqn` (`/rig/laser` → `rig.laser`, as rclcpp
/// names a node's logger).
pub fn forward_to(handle: NodeLoggingHandle, fqn: &str) {
    let name = logger_name(fqn);
    if let Ok(mut r) = ROSOUT.lock() {
        *r = Some((handle, name));
    }
}

/// Stop writing to `/rosout` (the node is going away).
pub fn stop_forwarding() {
    if let Ok(mut r) = ROSOUT.lock() {
        *r = None;
    }
}

/// rclcpp's logger name of a node: its namespace and name joined by dots.
pub fn logger_name(fqn: &str) -> String {
    fqn.trim_start_matches('/').replace('/', ".")
}

/// The /rosout level of a `log` level (rcl_interfaces/msg/Log: DEBUG 10,
/// INFO 20, WARN 30, ERROR 40).
pub fn level(l: log::Level) -> LogLevel {
    match l {
        log::Level::Error => LogLevel::Error,
        log::Level::Warn => LogLevel::Warn,
        log::Level::Info => LogLevel::Info,
        log::Level::Debug | log::Level::Trace => LogLevel::Debug,
    }
}

/// Publish one log line on `/rosout`, if a node was named.
pub fn publish(record: &log::Record) {
    let Ok(r) = ROSOUT.try_lock() else {
        return;
    };
    if let Some((handle, name)) = r.as_ref() {
        handle.rosout_raw(
            Time::now(),
            level(record.level()),
            name,
            &record.args().to_string(),
            record.file().unwrap_or(""),
            record.module_path().unwrap_or(""),
            record.line().unwrap_or(0),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn logger_names_and_levels_follow_rclcpp() {
        assert_eq!(logger_name("/rig/laser"), "rig.laser");
        assert_eq!(level(log::Level::Warn) as u8, 30);
        assert_eq!(level(log::Level::Error) as u8, 40);
        assert_eq!(level(log::Level::Trace) as u8, 10);
    }
}
