//! Set-up shared by the integration tests: Python packages from PyPI and
//! network isolation for DDS.

#![allow(dead_code)]

use std::process::Command;

/// Make `import {modules}` work, installing `specs` with pip if it does not.
pub fn ensure_python(modules: &str, specs: &[&str]) {
    let ok = Command::new("python3")
        .args(["-c", &format!("import {modules}")])
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    if !ok {
        let st = Command::new("python3")
            .args(["-m", "pip", "install", "--quiet"])
            .args(specs)
            .status()
            .expect("python3 -m pip");
        assert!(st.success(), "pip install {specs:?} failed");
    }
}

/// The Cyclone DDS Python binding.
pub fn ensure_cyclonedds() {
    ensure_python("cyclonedds.domain", &["cyclonedds==11.0.1"]);
}

/// Foxglove's MCAP reader with ROS 2 decoding, and rosbags.
pub fn ensure_mcap_readers() {
    ensure_python(
        "mcap, mcap_ros2.decoder, rosbags.highlevel",
        &["mcap==1.6.0", "mcap-ros2-support==0.6.0", "rosbags==0.11.9"],
    );
}

fn netns_available() -> bool {
    Command::new("unshare")
        .args(["-n", "true"])
        .status()
        .map(|s| s.success())
        .unwrap_or(false)
}

/// Run a shell script in a fresh network namespace (only `lo`) where the
/// machine allows it, else directly (both DDS sides are loopback-only anyway).
pub fn run_isolated(script: &str) -> std::process::Output {
    let script = format!("ip link set lo up 2>/dev/null; {script}");
    if netns_available() {
        Command::new("unshare")
            .args(["-n", "sh", "-c", &script])
            .output()
            .unwrap()
    } else {
        Command::new("sh").args(["-c", &script]).output().unwrap()
    }
}

/// Tests of one file that take this guard run one at a time: DDS tests
/// with several processes load both cores, and a burst or a timing check
/// beside another such test measures the neighbour, not the rig.
pub fn one_at_a_time() -> std::sync::MutexGuard<'static, ()> {
    static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}
