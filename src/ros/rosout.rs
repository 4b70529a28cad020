//! The rig's log lines on `/rosout` (rcl_interfaces/msg/Log), as ROS tools
//! (`ros2 topic echo /rosout`, rqt_console) expect them, beside stderr.
//!
//! The library logs through the `log` facade; the binary's logger prints
//! each line on stderr and hands it to [`publish`], which writes it with
//! the writer [`forward_to`] made on a node (the laser in `launch`, the
//! node itself in `node NAME`). Until a node is named, lines go to stderr
//! only.
//!
//! The writer is the project's own, with rcl's /rosout profile (reliable,
//! transient local, keep last 1000, lifespan 10 s): ros2-client's built-in
//! one keeps only the last line, so of two lines logged back to back the
//! first could be replaced before a reader had it.

use ros2_client::builtin_interfaces::Time;
use ros2_client::dds::{Context, Node, Publisher};
use ros2_client::log::LogLevel;
use ros2_client::qos::{Durability, History, WhenFull};
use ros2_client::{Log, QosProfile};
use std::cell::Cell;
use std::sync::Mutex;

/// The writer of the process's log lines, and its logger name.
static ROSOUT: Mutex<Option<(Publisher<Log>, String)>> = Mutex::new(None);

thread_local! {
    /// Set while this thread publishes a line: DDS may log while it writes,
    /// and that line goes to stderr only instead of waiting on itself.
    static PUBLISHING: Cell<bool> = const { Cell::new(false) };
}

/// rcl's /rosout profile (`rcl_qos_profile_rosout_default`).
pub fn rosout_qos() -> QosProfile {
    let mut q = QosProfile::publisher_default()
        .reliability_reliable(WhenFull::DEFAULT)
        .durability(Durability::TransientLocal)
        .history(History::KeepLast { depth: 1000 });
    q.lifespan = Some(std::time::Duration::from_secs(10));
    q
}

/// Write this process's log lines to `/rosout` from `node` of `ctx`, under the
/// logger name of node `fqn` (`/rig/laser` → `rig.laser`, as rclcpp names a
/// node's logger). The node must be made without ros2-client's own rosout
/// writer (`NodeOptions::enable_rosout(false)`, as
/// `parameter_services::node` does).
pub fn forward_to(ctx: &Context, node: &mut Node, fqn: &str) -> anyhow::Result<()> {
    let topic = ctx.get_rosout_topic();
    let writer = node.create_publisher(&topic, Some(rosout_qos()))?;
    if let Ok(mut r) = ROSOUT.lock() {
        *r = Some((writer, logger_name(fqn)));
    }
    Ok(())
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

/// Publish one log line on `/rosout`, if a node was named. Waits for a
/// line another thread is publishing (none is dropped); a line logged while
/// this thread publishes goes to stderr only.
pub fn publish(record: &log::Record) {
    if PUBLISHING.with(|p| p.replace(true)) {
        return;
    }
    if let Ok(r) = ROSOUT.lock()
        && let Some((writer, name)) = r.as_ref()
    {
        let _ = writer.publish(Log {
            stamp: Time::now(),
            level: level(record.level()) as u8,
            name: name.clone(),
            msg: record.args().to_string(),
            file: record.file().unwrap_or("").into(),
            function: record.module_path().unwrap_or("").into(),
            line: record.line().unwrap_or(0),
        });
    }
    PUBLISHING.with(|p| p.set(false));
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
