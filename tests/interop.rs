//! Interop with an independent DDS implementation: the Eclipse Cyclone DDS
//! Python binding (PyPI `cyclonedds==11.0.1`, installed here if missing)
//! triggers shots by topic and by service, checks LaserPulse and
//! ShellVelocities, reads the rig's node names from ros_discovery_info, and
//! gets an out-of-range request refused (tests/interop/peer.py).
//!
//! Both sides are restricted to loopback; where `unshare -n` works (root),
//! the pair runs inside a fresh network namespace with only `lo` up, so no
//! DDS packet can leave the host.

mod common;
use common::{ensure_cyclonedds, json_lines, one_at_a_time, run_isolated};

/// The stdout of a script that must have succeeded; else a failure with
/// its stdout, stderr and `context`.
fn succeeded(out: &std::process::Output, context: &str) -> String {
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "peer failed:\n{stdout}\n{}\n{context}",
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

#[test]
fn cyclone_dds_peer_triggers_shots_and_reads_the_rig() {
    let _serial = one_at_a_time();
    ensure_cyclonedds();
    let root = common::package_root();
    let rig = env!("CARGO_BIN_EXE_droplet-rig");
    let peer = root.join("tests/interop/peer.py");
    let log = std::env::temp_dir().join(format!("droplet-rig-interop-{}.log", std::process::id()));
    // The laser linearly polarised at 90°: the new LaserPulse and
    // ShellVelocities fields must read back in an independent DDS.
    let cfg = std::env::temp_dir().join(format!("droplet-rig-interop-{}.yaml", std::process::id()));
    std::fs::write(
        &cfg,
        "/rig/laser:\n  ros__parameters:\n    polarization: \"linear:90\"\n",
    )
    .unwrap();
    // Domain 42 keeps the test apart from anything on the default domain.
    let script = format!(
        "ROS_DOMAIN_ID=42 {rig} launch {cfg} --service-mapping cyclone --run-id 0 --duration-s 120 --end-t-star 0.5 > {log} 2>&1 & RIG=$!; \
         ROS_DOMAIN_ID=42 timeout 60 python3 {peer} leave || exit 3; \
         ROS_DOMAIN_ID=42 timeout 110 python3 {peer}; S=$?; \
         [ $S -eq 0 ] && {{ ROS_DOMAIN_ID=42 timeout 110 python3 {peer} burst; S=$?; }}; \
         [ $S -eq 0 ] && {{ ROS_DOMAIN_ID=42 timeout 60 python3 {peer} malformed_request; S=$?; }}; \
         [ $S -eq 0 ] && {{ ROS_DOMAIN_ID=42 timeout 60 python3 {peer} late_reader; S=$?; }}; \
         kill -0 $RIG || S=4; grep -E '^VmHWM' /proc/$RIG/status; kill $RIG 2>/dev/null; wait $RIG 2>/dev/null; exit $S",
        log = log.display(),
        peer = peer.display(),
        cfg = cfg.display()
    );
    let out = run_isolated(&script);
    let rig_log = std::fs::read_to_string(&log).unwrap_or_default();
    let stdout = succeeded(&out, &format!("rig log:\n{rig_log}"));
    let results = json_lines(&stdout);
    assert_eq!(
        results.len(),
        5,
        "leave, check, burst, malformed and late-reader results: {stdout}"
    );
    assert_eq!(
        results[0]["left"], true,
        "a peer that vanished mid-shot; the rig kept running"
    );
    let burst = &results[2]["burst"];
    eprintln!("burst: {burst}");
    assert_eq!(burst["answered"], 1000);
    let (acc, refused) = (
        burst["accepted"].as_u64().unwrap(),
        burst["refused_queue_full"].as_u64().unwrap(),
    );
    assert_eq!(
        acc + refused,
        1000,
        "every request accepted or refused for a full queue"
    );
    assert!(
        (1..=10).contains(&acc),
        "the bounded queue (8) accepts only a few of a burst: {acc}"
    );
    // Replies to requests sent before the client's reply reader existed
    // were held until the rig matched it (src/ros/replies.rs), not lost.
    // Three undecodable requests: each skipped with a message naming it,
    // and the service still answers the late reader's 20 after them.
    assert_eq!(results[3]["malformed_requests"], 3);
    let skipped = rig_log
        .matches("a Fire request could not be read: Deserialization")
        .count();
    assert_eq!(skipped, 3, "rig log:\n{rig_log}");
    let late = &results[4]["late_reader"];
    eprintln!("late reader: {late}");
    assert_eq!(late["answered"], late["requests"]);
    // Memory stays bounded: the rig's peak resident set after the burst.
    let hwm_kb: u64 = stdout
        .lines()
        .find(|l| l.starts_with("VmHWM"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|v| v.parse().ok())
        .expect("the rig's VmHWM");
    eprintln!("rig peak memory after the burst: {hwm_kb} kB");
    assert!(hwm_kb < 500_000, "rig peak memory {hwm_kb} kB");
    let v = &results[1];
    assert_eq!(v["ok"], true);
    // Run 0 (`--run-id 0`) counts 1, 2, …: shot 1 was the vanished
    // peer's; then the topic and the service shots.
    assert_eq!(v["topic_shot"]["shot_id"], 2);
    let shot = &v["topic_shot"];
    assert_eq!(shot["polarization"], 1, "POLARIZATION_LINEAR: {shot}");
    let half_pi = std::f64::consts::FRAC_PI_2;
    for key in ["e_field_angle_rad", "shells_e_field_angle_rad"] {
        let a = shot[key].as_f64().unwrap();
        assert!((a - half_pi).abs() < 1e-12, "{key} {a}");
    }
    let c = shot["front_azimuthal_contrast"].as_f64().unwrap();
    assert!((-1.0..=1.0).contains(&c), "contrast {c}");
    assert_eq!(v["service_shot"]["shot_id"], 3);
    assert!(v["refusal"].as_str().unwrap().contains("[8e-5, 1.66e-3] J"));
    assert!(
        v["topic_refusal"].as_str().unwrap().contains("got -1e0"),
        "{}",
        v["topic_refusal"]
    );
    assert_eq!(v["parameter_service"], "rr/rig/laser/get_parametersReply");
    assert_eq!(v["image"]["frame_id"], "side_shadowgraph");
    let dark = v["image"]["dark_fraction"].as_f64().unwrap();
    // The late-time droplet at the 1 us default delay on the 256 um field
    // (512 px of 0.5 um): at least the 49 um drop (pi 24.5^2 / 256^2 = 3 %),
    // and not the whole field (its size follows the shot's shell
    // velocities, which depend on the short t* = 0.3-0.5 windows here).
    assert!(dark > 0.025 && dark < 0.95, "dark fraction {dark}");
    let nodes: Vec<String> = v["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n[1].as_str().unwrap().to_string())
        .collect();
    for n in ["laser", "droplet_generator", "target", "clock"] {
        assert!(
            nodes.iter().any(|x| x == n),
            "node {n} missing from {nodes:?}"
        );
    }
}

/// A launch config with a sequencer drives the rig by itself and publishes
/// one SettingStatistics per setting (here 2 energies x 1 delay x 3 shots),
/// on the topic its `remap` names.
#[test]
fn launch_config_scan_publishes_setting_statistics() {
    let _serial = one_at_a_time();
    ensure_cyclonedds();
    let root = common::package_root();
    let rig = env!("CARGO_BIN_EXE_droplet-rig");
    let peer = root.join("tests/interop/peer.py");
    let dir = std::env::temp_dir().join(format!("droplet-rig-scan-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cfg = dir.join("scan.yaml");
    std::fs::write(
        &cfg,
        "launch: {fidelity: preview, end_t_star: 0.3, domain_id: 43, remap: {/rig/sequencer/statistics: /lab/scan_statistics}}\n/rig/sequencer:\n  ros__parameters: {energies_j: [0.5e-3, 1.0e-3], delays_s: [1.0e-6], repetitions: 3}\n",
    )
    .unwrap();
    // The peer subscribes first; the rig starts its scan a moment later.
    let script = format!(
        "ROS_DOMAIN_ID=43 timeout 100 python3 {peer} scan 2 rt/lab/scan_statistics > {out} & P=$!; sleep 2; \
         {rig} launch {cfg} --duration-s 95 > /dev/null 2>&1 & RIG=$!; wait $P; S=$?; kill $RIG 2>/dev/null; wait $RIG 2>/dev/null; cat {out}; exit $S",
        peer = peer.display(),
        cfg = cfg.display(),
        out = dir.join("peer.out").display()
    );
    let out = run_isolated(&script);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(stdout.lines().rev().find(|l| l.starts_with('{')).unwrap()).unwrap();
    let stats = v["statistics"].as_array().unwrap();
    assert_eq!(stats.len(), 2, "{stdout}");
    // The subscriber was running before the rig: the scan waited for it,
    // so not even its first pulse was lost (issue 24 item 7).
    let pulses = v["pulse_ids"].as_array().unwrap();
    assert_eq!(pulses.len(), 6, "every pulse of the 6-shot scan: {stdout}");
    for (s, e) in stats.iter().zip([0.5e-3, 1.0e-3]) {
        assert_eq!(s["samples"], 3);
        assert_eq!(s["energy_j"].as_f64().unwrap(), e);
        assert_eq!(s["delay_s"].as_f64().unwrap(), 1.0e-6);
        assert!(
            s["front_std"].as_f64().unwrap() >= 0.0
                && s["front_mean"].as_f64().unwrap().is_finite()
        );
    }
}

/// `droplet-rig node NAME`: five instruments as five processes (five DDS
/// participants) form a rig that the independent peer cannot tell from the
/// one-process rig: the same checks pass. Then a sequencer node, given a
/// plain ROS 2 parameters file, runs its scan through the laser's Fire
/// service and publishes its statistics.
#[test]
fn standalone_nodes_form_a_rig() {
    let _serial = one_at_a_time();
    ensure_cyclonedds();
    let root = common::package_root();
    let rig = env!("CARGO_BIN_EXE_droplet-rig");
    let peer = root.join("tests/interop/peer.py");
    let dir = std::env::temp_dir().join(format!("droplet-rig-nodes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let params = dir.join("sequencer.yaml");
    std::fs::write(
        &params,
        "/rig/sequencer:\n  ros__parameters: {energies_j: [0.6e-3, 1.2e-3], delays_s: [2.0e-6], repetitions: 2}\n",
    )
    .unwrap();
    let node = |name: &str| {
        format!(
            "{rig} node {name} --service-mapping cyclone --run-id 0 --end-t-star 0.3 --duration-s 150 > {log} 2>&1 & PIDS=\"$PIDS $!\"; ",
            log = dir.join(format!("{name}.log")).display()
        )
    };
    let script = format!(
        "export ROS_DOMAIN_ID=45; PIDS=; {nodes} \
         timeout 100 python3 {peer} > {check}; S=$?; \
         if [ $S -eq 0 ]; then timeout 100 python3 {peer} scan 2 > {scan} & P=$!; sleep 2; \
           {rig} node sequencer --params {params} --service-mapping cyclone --duration-s 95 > {seqlog} 2>&1 & SEQ=$!; \
           wait $P; S=$?; fi; \
         for p in $PIDS; do kill -0 $p 2>/dev/null || echo \"node $p died\"; done; kill $PIDS $SEQ 2>/dev/null; wait; \
         cat {check} {scan}; exit $S",
        nodes = ["droplet_generator", "laser", "target", "cameras", "clock"]
            .map(node)
            .concat(),
        peer = peer.display(),
        params = params.display(),
        check = dir.join("check.out").display(),
        scan = dir.join("scan.out").display(),
        seqlog = dir.join("sequencer.log").display(),
    );
    let out = run_isolated(&script);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let logs: String = [
        "droplet_generator",
        "laser",
        "target",
        "cameras",
        "clock",
        "sequencer",
    ]
    .iter()
    .map(|n| {
        format!(
            "--- {n}:\n{}",
            std::fs::read_to_string(dir.join(format!("{n}.log"))).unwrap_or_default()
        )
    })
    .collect();
    assert!(out.status.success(), "{stdout}\n{logs}");
    let lines = json_lines(&stdout);
    assert_eq!(lines.len(), 2, "{stdout}");
    let (check, scan) = (&lines[0], &lines[1]);
    // Every node was still running when the peers finished.
    assert!(!stdout.contains("died"), "{stdout}\n{logs}");
    assert_eq!(check["ok"], true);
    assert_eq!(check["topic_shot"]["shot_id"], 1);
    assert_eq!(check["service_shot"]["shot_id"], 2);
    assert!(
        check["refusal"]
            .as_str()
            .unwrap()
            .contains("[8e-5, 1.66e-3] J")
    );
    assert_eq!(check["image"]["frame_id"], "side_shadowgraph");
    let dark = check["image"]["dark_fraction"].as_f64().unwrap();
    assert!(dark > 0.025 && dark < 0.95, "dark fraction {dark}");
    let stats = scan["statistics"].as_array().unwrap();
    assert_eq!(stats.len(), 2, "{scan}\n{logs}");
    for (s, e) in stats.iter().zip([0.6e-3, 1.2e-3]) {
        assert_eq!(s["samples"], 2);
        assert_eq!(s["energy_j"].as_f64().unwrap(), e);
        assert_eq!(s["delay_s"].as_f64().unwrap(), 2.0e-6);
    }
    // More energy, faster front shell (both settings well above threshold).
    assert!(
        stats[1]["front_mean"].as_f64().unwrap() > stats[0]["front_mean"].as_f64().unwrap(),
        "{scan}"
    );
}

/// On a `--service-mapping cyclone` rig, the parameter services answer in
/// the Cyclone mapping (as rmw_cyclonedds' `ros2 param` calls them): the
/// laser's parameters are listed, described with their unit and range,
/// read, set in range, and refused out of range with the field and range
/// (the instrument keeps its value); a standalone `node laser` answers the
/// same. Every participant announces only `rosgraph_msgs/msg/Clock` on
/// `/clock` (the standalone laser nothing).
#[test]
fn parameters_answer_in_the_cyclone_mapping_and_clock_has_one_type() {
    let _serial = one_at_a_time();
    ensure_cyclonedds();
    let dir = common::tmp_dir("interop", "parameters");
    let peer = common::package_root().join("tests/interop/peer.py");
    let run = |what: &str| {
        format!(
            "{rig} {what} --service-mapping cyclone --duration-s 60 > {log} 2>&1 & R=$!; \
             timeout 40 python3 {peer} parameters /rig/laser; S=$?; kill $R 2>/dev/null; wait $R 2>/dev/null; \
             [ $S -eq 0 ] || exit $S; ",
            rig = common::rig(),
            log = dir
                .join(format!("{}.log", what.replace(' ', "-")))
                .display(),
            peer = peer.display(),
        )
    };
    let script = format!(
        "export ROS_DOMAIN_ID=47; {}{}exit 0",
        run("launch"),
        run("node laser")
    );
    let out = run_isolated(&script);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let logs = ["launch", "node-laser"]
        .map(|n| std::fs::read_to_string(dir.join(format!("{n}.log"))).unwrap_or_default())
        .join("\n---\n");
    assert!(out.status.success(), "{stdout}\nrig logs:\n{logs}");
    let results = json_lines(&stdout);
    assert_eq!(results.len(), 2, "launch and node laser: {stdout}");
    for (r, clock) in results
        .iter()
        .zip([vec!["rosgraph_msgs::msg::dds_::Clock_"], vec![]])
    {
        eprintln!("{r}");
        let names: Vec<&str> = r["names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| n.as_str().unwrap())
            .collect();
        assert!(names.contains(&"wavelength_m") && names.contains(&"polarization"));
        assert_eq!(r["description"], "Wavelength (m)");
        assert_eq!(r["range"], serde_json::json!([7.8e-7, 8.2e-7]));
        assert_eq!(r["polarization_type"], 4, "STRING");
        assert!(
            r["polarization_constraints"]
                .as_str()
                .unwrap()
                .contains("linear:<deg>")
        );
        assert_eq!(r["before"], 8e-7);
        assert_eq!(r["in_range"], serde_json::json!([true, ""]));
        assert_eq!(r["out_of_range"][0], false);
        let reason = r["out_of_range"][1].as_str().unwrap();
        assert!(
            reason.contains("wavelength_m") && reason.contains("[7.8e-7, 8.2e-7] m"),
            "{reason}"
        );
        assert_eq!(r["after"], 8.1e-7, "the refused value was not applied");
        assert_eq!(r["clock_types"], serde_json::json!(clock));
    }
}

/// `replay --clock` publishes `rosgraph_msgs/msg/Clock` and its node
/// announces no other type on `/clock` (before, ros2-client's spinner added
/// a `builtin_interfaces/msg/Time` reader there).
#[test]
fn replay_announces_one_type_on_clock() {
    let _serial = one_at_a_time();
    ensure_cyclonedds();
    let root = common::package_root();
    let script = format!(
        "export ROS_DOMAIN_ID=47; timeout 30 python3 {peer} clock_types 6 & P=$!; sleep 1; \
         {rig} replay {rec} --clock --rate 10 --wait-for-subscribers-s 1 > /dev/null || exit 3; wait $P",
        peer = root.join("tests/interop/peer.py").display(),
        rig = common::rig(),
        rec = root.join("recordings/example-shot-preview.mcap").display(),
    );
    let stdout = succeeded(&run_isolated(&script), "");
    let lines = json_lines(&stdout);
    assert_eq!(
        lines.last().map(|l| &l["clock_types"]),
        Some(&serde_json::json!(["rosgraph_msgs::msg::dds_::Clock_"])),
        "{stdout}"
    );
}
