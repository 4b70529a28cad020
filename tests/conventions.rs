//! ROS 2 conventions the rig keeps (issue 24 items 7 and 8), checked by an
//! independent Cyclone DDS client (tests/interop/conventions.py): a replay
//! loses no message to a subscriber that was already running, and a
//! malformed topic trigger is logged, on stderr and on `/rosout`, the same
//! way by `launch` and by `node laser`.

mod common;
use common::{ensure_cyclonedds, one_at_a_time, package_root, rig, run_isolated, tmp_dir};
use serde_json::Value;

fn last_json(stdout: &str) -> Value {
    common::json_lines(stdout).pop().expect("a JSON line")
}

/// The example shot recording's pulse is its first message (t = 0): a
/// subscriber running before the replay gets it, and every shells message.
#[test]
fn a_replay_loses_no_first_message_to_a_running_subscriber() {
    let _serial = one_at_a_time();
    ensure_cyclonedds();
    let peer = package_root().join("tests/interop/conventions.py");
    let example = package_root().join("recordings/example-shot-preview.mcap");
    let dir = tmp_dir("conventions", "replay");
    let mut counts = Vec::new();
    for run in 0..2 {
        let out = dir.join(format!("peer{run}.out"));
        let script = format!(
            "export ROS_DOMAIN_ID=55; python3 {peer} count 12 > {out} & P=$!; \
             for i in $(seq 100); do [ -s {out} ] && break; sleep 0.1; done; \
             {rig} replay {example} --topics /rig/laser/pulse,/rig/target/shells --wait-for-subscribers-s 10 || exit 3; wait $P; cat {out}",
            peer = peer.display(),
            out = out.display(),
            rig = rig(),
            example = example.display(),
        );
        let o = run_isolated(&script);
        let stdout = String::from_utf8_lossy(&o.stdout);
        assert!(
            o.status.success(),
            "{stdout}\n{}",
            String::from_utf8_lossy(&o.stderr)
        );
        counts.push(last_json(&stdout));
    }
    for c in &counts {
        assert_eq!(c["pulses"], 1, "the t = 0 pulse: {c}");
        assert_eq!(c["shells"], 9, "every ShellVelocities of the file: {c}");
    }
}

/// Malformed triggers the peer sends back to back (tests/interop/conventions.py).
const MALFORMED: usize = 20;

/// A burst of FireTrigger samples too short to decode: `launch` and `node
/// laser` each log every one (naming the message) on stderr and on
/// `/rosout` under the laser's logger name, lose none, and keep running.
#[test]
fn malformed_topic_triggers_are_logged_on_stderr_and_rosout_in_both_modes() {
    let _serial = one_at_a_time();
    ensure_cyclonedds();
    let peer = package_root().join("tests/interop/conventions.py");
    let dir = tmp_dir("conventions", "malformed");
    for (mode, cmd) in [("launch", "launch"), ("node", "node laser")] {
        let log = dir.join(format!("{mode}.log"));
        let script = format!(
            "export ROS_DOMAIN_ID=56; {rig} {cmd} > {log} 2>&1 & R=$!; timeout 60 python3 {peer} malformed_trigger; S=$?; \
             kill -0 $R || S=4; kill $R; wait $R; exit $S",
            rig = rig(),
            log = log.display(),
            peer = peer.display(),
        );
        let o = run_isolated(&script);
        let stdout = String::from_utf8_lossy(&o.stdout);
        let rig_log = std::fs::read_to_string(&log).unwrap_or_default();
        assert!(o.status.success(), "{mode}: {stdout}\n{rig_log}");
        assert_eq!(
            rig_log
                .matches("a malformed FireTrigger message was skipped")
                .count(),
            MALFORMED,
            "{mode}: {rig_log}"
        );
        let v = last_json(&stdout);
        let lines: Vec<&Value> = v["rosout"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|l| l[2].as_str().unwrap().contains("malformed FireTrigger"))
            .collect();
        assert_eq!(lines.len(), MALFORMED, "{mode}: /rosout {v}");
        for l in lines {
            assert_eq!(l[0], "rig.laser", "{mode}: logger name");
            assert_eq!(l[1], 30, "{mode}: WARN");
        }
    }
}
