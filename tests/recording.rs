//! MCAP recordings checked by independent readers (PyPI `mcap` +
//! `mcap-ros2-support`, Foxglove's; and `rosbags`), recovery of truncated
//! and killed recordings, replay timing, and replay into the rig.

mod common;
use common::{
    assert_close, ensure_mcap_readers, one_at_a_time, python_json, rig, run_isolated, scan_config,
    tmp_dir, wait_for_shots,
};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

fn tmp(name: &str) -> PathBuf {
    tmp_dir("rec", name)
}

/// What the independent readers found in `file`.
fn readers(file: &Path) -> Value {
    python_json("recording/readers.py", &[file.as_os_str()])
}

/// Messages Foxglove's reader decoded, over all topics.
fn mcap_decoded(r: &Value) -> u64 {
    r["mcap"]
        .as_object()
        .unwrap()
        .values()
        .map(|v| v.as_u64().unwrap())
        .sum()
}

fn info(file: &Path) -> Value {
    let o = Command::new(rig())
        .args(["info", "--json"])
        .arg(file)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs())
}

/// A shot's recording: both readers decode every message, and the values
/// equal what the shot reports in shot.json.
#[test]
fn a_recorded_shot_is_decoded_by_independent_readers() {
    let _serial = one_at_a_time();
    ensure_mcap_readers();
    let dir = tmp("shot");
    let o = Command::new(rig())
        .args([
            "shot",
            "--fidelity",
            "preview",
            "--end-t-star",
            "0.6",
            "--out",
        ])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let shot: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("shot.json")).unwrap()).unwrap();
    let file = PathBuf::from(shot["recording"].as_str().unwrap());
    assert!(file.starts_with(&dir) && file.extension().unwrap() == "mcap");
    let r = readers(&file);
    assert_eq!(r["profile"], "ros2");
    let inf = info(&file);
    let total = mcap_decoded(&r);
    assert_eq!(
        total,
        inf["messages"].as_u64().unwrap(),
        "mcap decoded every message"
    );
    assert_eq!(
        r["rosbags_decoded"].as_u64().unwrap(),
        total,
        "rosbags decoded every message"
    );
    for t in inf["topics"].as_array().unwrap() {
        let name = t["topic"].as_str().unwrap();
        assert_eq!(r["rosbags"][name][0], t["type_name"], "{name}");
        assert_eq!(r["rosbags"][name][1], t["messages"], "{name}");
    }
    let last = &r["last"];
    let shells = &last["/rig/target/shells"];
    assert_close(&shells["front"], &shot["front_transverse_m_s"]);
    assert_close(&shells["rear"], &shot["rear_longitudinal_m_s"]);
    assert_eq!(shells["spall"], shot["spall"]["detected"]);
    assert_eq!(shells["converged"], shot["velocities_converged"]);
    let pulse = &last["/rig/laser/pulse"];
    assert_close(&pulse["energy_j"], &shot["energy_j"]);
    assert!(close(
        pulse["intensity_w_m2"].as_f64().unwrap(),
        shot["intensity_w_cm2"].as_f64().unwrap() * 1e4
    ));
    let profiles = shot["profiles"].as_array().unwrap();
    assert_eq!(r["mcap"]["/rig/target/axial_profile"], profiles.len());
    let p = profiles.last().unwrap();
    let lp = &last["/rig/target/axial_profile"];
    assert_eq!(lp["bins"], p["x_over_r"].as_array().unwrap().len());
    let pmax = p["pressure_pa"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .fold(f64::MIN, f64::max);
    assert!(close(lp["max_pressure_pa"].as_f64().unwrap(), pmax));
    let cloud = &last["/rig/target/particles"];
    assert_eq!(
        cloud["fields"],
        serde_json::json!(["x", "y", "z", "radius"])
    );
    assert_eq!(
        cloud["bytes"].as_u64().unwrap(),
        16 * cloud["points"].as_u64().unwrap()
    );
    assert!(cloud["points"].as_u64().unwrap() >= shot["particles"].as_u64().unwrap());
    // The side camera's shadowgraph (512 px, mono8) of the late-time
    // droplet at its default 1 us delay, stamped at pulse + delay; black
    // pixels cover at least the 49 um drop (3 % of the 256 um field) and
    // not the whole field.
    let img = &last["/rig/camera/side/image_raw"];
    assert_eq!(
        (
            img["width"].as_u64(),
            img["encoding"].as_str(),
            img["frame_id"].as_str(),
            img["stamp_ns"].as_u64()
        ),
        (
            Some(512),
            Some("mono8"),
            Some("side_shadowgraph"),
            Some(1000)
        )
    );
    let dark = img["dark"].as_f64().unwrap() / img["n"].as_f64().unwrap();
    assert!(dark > 0.025 && dark < 0.95, "{dark}");
    assert_eq!(last["/rig/target/status"]["state"], "done");
    let meta = &inf["metadata"]["droplet_rig"];
    assert_eq!(meta["fidelity"], "preview");
    assert!(
        meta["config"]
            .as_str()
            .unwrap()
            .contains("\"end_t_star\": 0.6")
    );
    assert!(
        meta["software_version"]
            .as_str()
            .unwrap()
            .starts_with(env!("CARGO_PKG_VERSION"))
    );
}

/// Cut a file at `fraction` of its length.
fn truncate(src: &Path, fraction: f64, dst: &Path) {
    let b = std::fs::read(src).unwrap();
    std::fs::write(dst, &b[..(b.len() as f64 * fraction) as usize]).unwrap();
}

/// Recover `broken` into `fixed`; the messages kept, parsed from the report.
fn recover(broken: &Path, fixed: &Path) -> u64 {
    let o = Command::new(rig())
        .arg("recover")
        .arg(broken)
        .arg("-o")
        .arg(fixed)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = String::from_utf8_lossy(&o.stdout);
    s.split_whitespace().nth(1).unwrap().parse().unwrap()
}

/// A rig that records a sequencer scan (SIGTERM finishes the file), then a
/// rig killed with SIGKILL mid-scan: truncated copies of the first and the
/// killed file are recovered, and both readers read every recovered file.
#[test]
fn truncated_and_killed_recordings_are_recovered() {
    let _serial = one_at_a_time();
    ensure_mcap_readers();
    let dir = tmp("recover");
    let cfg = scan_config(&dir, 47, 4, ", record: [all]");
    let (full, killed) = (dir.join("full.mcap"), dir.join("killed.mcap"));
    let script = format!(
        "{rig} launch {cfg} --record-out {full} --duration-s 12 2>{dir}/a.log; \
         {rig} launch {cfg} --record-out {killed} > /dev/null 2>&1 & R=$!; sleep 6; kill -9 $R; wait $R; true",
        rig = rig(),
        cfg = cfg.display(),
        full = full.display(),
        killed = killed.display(),
        dir = dir.display()
    );
    let o = run_isolated(&script);
    assert!(o.status.success());
    // What the launch config does unasked is said at start-up: the file it
    // records to and the scan it starts.
    let log = std::fs::read_to_string(dir.join("a.log")).unwrap();
    assert!(
        log.contains(&format!("droplet-rig: recording to {}", full.display())),
        "{log}"
    );
    assert!(
        log.contains("droplet-rig: the launch config's scan starts now, unasked by any client: 8 shots: 2 energies × 1 delays × 4 repetitions"),
        "{log}"
    );
    let whole = info(&full);
    let n_full = whole["messages"].as_u64().unwrap();
    assert!(whole["chunks"].as_u64().unwrap() >= 3, "{whole}");
    assert!(
        whole["topics"]
            .as_array()
            .unwrap()
            .iter()
            .any(|t| t["topic"] == "/rig/sequencer/statistics")
    );
    let mut kept = Vec::new();
    for (name, frac) in [("half", 0.5), ("ninety", 0.9)] {
        let (cut, fixed) = (
            dir.join(format!("{name}.mcap")),
            dir.join(format!("{name}-fixed.mcap")),
        );
        truncate(&full, frac, &cut);
        let bad = Command::new(rig()).arg("info").arg(&cut).output().unwrap();
        assert!(!bad.status.success());
        assert!(String::from_utf8_lossy(&bad.stderr).contains("recover"));
        let k = recover(&cut, &fixed);
        assert!(k > 0 && k < n_full, "{name}: kept {k} of {n_full}");
        let r = readers(&fixed);
        let decoded = mcap_decoded(&r);
        assert_eq!(
            (decoded, r["rosbags_decoded"].as_u64().unwrap()),
            (k, k),
            "{name}"
        );
        kept.push(k);
    }
    assert!(
        kept[0] < kept[1],
        "more of the file, more messages: {kept:?}"
    );
    // kill -9: at most the open chunk (256 KiB or 1 s of messages) is lost.
    let k = recover(&killed, &dir.join("killed-fixed.mcap"));
    assert!(k > 0, "kill -9 lost everything");
    let r = readers(&dir.join("killed-fixed.mcap"));
    assert!(
        r["mcap"]["/rig/target/shells"].as_u64().unwrap() >= 1,
        "{r}"
    );
}

/// The messages of a recording as (publish time ns, "topic bytes"), in
/// log-time (receive) order, read by Foxglove's reader.
fn timeline(file: &Path) -> Vec<(u64, String)> {
    let script = "import sys, json\nfrom mcap.reader import make_reader\nr = make_reader(open(sys.argv[1], 'rb'))\nprint(json.dumps([[m.publish_time, c.topic, m.data.hex()] for s, c, m in r.iter_messages(log_time_order=True)]))";
    let o = Command::new(common::python())
        .args(["-c", script])
        .arg(file)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: Vec<(u64, String, String)> = serde_json::from_slice(&o.stdout).unwrap();
    v.into_iter()
        .map(|(t, topic, data)| (t, format!("{topic} {data}")))
        .collect()
}

/// Replay at rate 1 and 10 into `droplet-rig record` (another process):
/// the same messages, byte for byte and in the order received, published
/// (DDS source timestamps, kept by `record` as the MCAP publish time) with
/// every recorded interval divided by the rate to within 1 ms, the median
/// to within 0.05 ms, and the whole span to within 1 ms.
///
/// Replay asks for real-time priority (root here). This 2-core VM can
/// still lose its CPU to the host for 1–8 ms when both cores are busy
/// (steal time, `benches/RESULTS.md`); even a real-time thread is then
/// late. A run whose replay reports such a delay (`late_max_s` > 1 ms) is
/// repeated, up to three runs in all.
#[test]
fn replay_keeps_order_and_timing() {
    let _serial = one_at_a_time();
    ensure_mcap_readers();
    let dir = tmp("replay");
    // A source recording: 30 triggers with irregular spacing, 5–80 ms.
    let src = dir.join("src.mcap");
    write_trigger_recording(
        &src,
        &(0..30).map(|k| 5 + (k * 37) % 76).collect::<Vec<u64>>(),
    );
    for rate in [1.0, 10.0] {
        let mut runs = Vec::new();
        for run in 0..3 {
            let t = replay_timing(&src, &dir.join(format!("rate{rate}-{run}.mcap")), rate);
            eprintln!("rate {rate}, run {run}: {t:?}");
            let stolen = t.late_max_ms > 1.0;
            runs.push(t);
            if !stolen {
                break;
            }
        }
        let t = runs.last().unwrap();
        assert!(
            t.worst_ms < 1.0 && t.median_ms < 0.05 && t.span_ms < 1.0,
            "rate {rate}: interval errors and span off the recording: {runs:?}"
        );
    }
}

/// How one replay kept the recorded timing, ms.
#[derive(Debug)]
#[allow(dead_code)] // read through Debug
struct ReplayTiming {
    /// The worst and the median interval error.
    worst_ms: f64,
    median_ms: f64,
    /// The error of the whole span.
    span_ms: f64,
    /// The replay's own report: the latest a message went out.
    late_max_ms: f64,
}

/// Replay `src` at `rate` into `droplet-rig record` writing `out`, check
/// order and bytes, and measure the timing against the recording.
fn replay_timing(src: &Path, out: &Path, rate: f64) -> ReplayTiming {
    let original = timeline(src);
    let script = format!(
        "export ROS_DOMAIN_ID=48; {rig} record --topics /rig/laser/trigger -o {out} > /dev/null 2>&1 & R=$!; \
         {rig} replay {src} --rate {rate} --wait-for-subscribers-s 10; S=$?; sleep 0.5; kill -INT $R; wait $R; exit $S",
        rig = rig(),
        out = out.display(),
        src = src.display()
    );
    let o = run_isolated(&script);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report: Value = serde_json::from_slice(&o.stdout).unwrap();
    let got = timeline(out);
    assert_eq!(
        got.iter().map(|(_, m)| m).collect::<Vec<_>>(),
        original.iter().map(|(_, m)| m).collect::<Vec<_>>(),
        "rate {rate}: order and bytes"
    );
    let mut errors: Vec<f64> = (1..got.len())
        .map(|k| {
            let want = (original[k].0 - original[k - 1].0) as f64 / rate;
            let have = (got[k].0 - got[k - 1].0) as f64;
            (have - want).abs() * 1e-6
        })
        .collect();
    errors.sort_by(f64::total_cmp);
    let span = |t: &[(u64, String)]| (t[t.len() - 1].0 - t[0].0) as f64;
    ReplayTiming {
        worst_ms: *errors.last().unwrap(),
        median_ms: errors[errors.len() / 2],
        span_ms: (span(&got) - span(&original) / rate).abs() * 1e-6,
        late_max_ms: report["late_max_s"].as_f64().unwrap() * 1e3,
    }
}

/// A recording of `/rig/laser/trigger` with the given gaps (ms), written
/// through the library's recorder.
fn write_trigger_recording(path: &Path, gaps_ms: &[u64]) {
    use droplet_rig::interface::msgs::FireTrigger;
    use droplet_rig::record::{Provenance, Recorder, TopicFilter};
    let mut r = Recorder::create(path, &Provenance::default(), TopicFilter::All).unwrap();
    let mut t = 1_700_000_000_000_000_000u64;
    for (k, g) in gaps_ms.iter().enumerate() {
        t += g * 1_000_000;
        let m = FireTrigger {
            energy_j: 0.2e-3 + 1e-6 * k as f64,
        };
        r.record("/rig/laser/trigger", &m, t).unwrap();
    }
    r.finish().unwrap();
}

/// A recorded trigger sequence replayed into a running rig (its own
/// subscriber) at two fidelity levels: each rig records every trigger and
/// answers each with a shot, so the two new recordings compare shot by shot.
#[test]
fn replayed_triggers_drive_the_rig_at_a_new_fidelity() {
    let _serial = one_at_a_time();
    ensure_mcap_readers();
    let dir = tmp("retrigger");
    let src = dir.join("triggers.mcap");
    write_trigger_recording(&src, &[0, 400, 400]);
    let mut shells = Vec::new();
    for fidelity in ["preview", "standard"] {
        let out = dir.join(format!("{fidelity}.mcap"));
        let log = dir.join(format!("{fidelity}.log"));
        // The rig reports each finished shot on stderr; wait for three.
        let script = format!(
            "export ROS_DOMAIN_ID=49; {rig} launch --fidelity {fidelity} --end-t-star 0.3 --record-out {out} 2> {log} & R=$!; \
             {rig} replay {src} --wait-for-subscribers-s 10 || exit 3; {wait}; kill -INT $R; wait $R",
            wait = wait_for_shots(&log, 3),
            rig = rig(),
            out = out.display(),
            src = src.display(),
            log = log.display()
        );
        let o = run_isolated(&script);
        assert!(
            o.status.success(),
            "{}\n{}",
            String::from_utf8_lossy(&o.stderr),
            std::fs::read_to_string(&log).unwrap_or_default()
        );
        let r = readers(&out);
        assert_eq!(
            r["last"]["/rig/laser/trigger"],
            serde_json::json!([0.2e-3, 0.2e-3 + 1e-6, 0.2e-3 + 2e-6]),
            "{fidelity}: the rig recorded the replayed triggers"
        );
        assert_eq!(r["mcap"]["/rig/target/shells"], 3, "{fidelity}: {r}");
        assert_eq!(r["mcap"]["/rig/laser/pulse"], 3, "{fidelity}");
        shells.push(r["last"]["/rig/target/shells"]["front"].as_f64().unwrap());
    }
    assert!(shells.iter().all(|v| v.is_finite()));
    assert_ne!(shells[0], shells[1], "a new fidelity gives a new answer");
}

/// The example recording in the repository still opens: `info` and both
/// independent readers read every message.
#[test]
fn the_example_recording_still_reads() {
    let _serial = one_at_a_time();
    ensure_mcap_readers();
    let file = common::package_root().join("recordings/example-shot-preview.mcap");
    assert!(std::fs::metadata(&file).unwrap().len() <= 1_000_000);
    let inf = info(&file);
    let r = readers(&file);
    assert_eq!(r["rosbags_decoded"], inf["messages"]);
    assert_eq!(r["last"]["/rig/target/status"]["state"], "done");
    assert!(
        inf["metadata"]["droplet_rig"]["command"]
            .as_str()
            .unwrap()
            .contains("shot --fidelity preview")
    );
}

/// Offsets of the top-level chunk records of an MCAP file (opcode 0x06),
/// walked record by record (opcode, u64 length, body) up to the data end.
fn chunk_offsets(b: &[u8]) -> Vec<(usize, usize)> {
    let (mut pos, mut out) = (8, Vec::new());
    while pos + 9 <= b.len() {
        let len = u64::from_le_bytes(b[pos + 1..pos + 9].try_into().unwrap()) as usize;
        match b[pos] {
            0x0f => break,
            0x06 => out.push((pos, pos + 9 + len)),
            _ => {}
        }
        pos += 9 + len;
    }
    out
}

/// A flipped bit in the first chunk of the shipped example recording: its
/// readers refuse it (`info` lists it, `replay --to-rerun` names the
/// damage and `recover`); `recover` drops that chunk alone, says so, and
/// keeps every intact chunk after it, CRCs checked by Foxglove's reader;
/// and `recover a.mcap -o ./a.mcap` refuses to overwrite its input.
#[test]
fn a_corrupted_chunk_is_refused_dropped_and_the_input_never_overwritten() {
    ensure_mcap_readers();
    let dir = tmp("corrupt");
    let example = common::package_root().join("recordings/example-shot-preview.mcap");
    let good = std::fs::read(&example).unwrap();
    let chunks = chunk_offsets(&good);
    assert!(chunks.len() >= 3, "{chunks:?}");
    let mut bad = good.clone();
    let (start, end) = chunks[0];
    bad[(start + end) / 2] ^= 0x04;
    let broken = dir.join("a.mcap");
    std::fs::write(&broken, &bad).unwrap();
    let rrd = Command::new(rig())
        .arg("replay")
        .arg(&broken)
        .arg("--to-rerun")
        .arg(dir.join("a.rrd"))
        .output()
        .unwrap();
    assert!(!rrd.status.success());
    let err = String::from_utf8_lossy(&rrd.stderr);
    assert!(err.contains("recover") && err.contains("a.mcap"), "{err}");
    assert!(!dir.join("a.rrd").exists());
    // The same file under another spelling is refused, and left as it was.
    let same = Command::new(rig())
        .current_dir(&dir)
        .args(["recover", "a.mcap", "-o", "./a.mcap"])
        .output()
        .unwrap();
    assert!(!same.status.success());
    assert!(String::from_utf8_lossy(&same.stderr).contains("is the damaged file itself"));
    assert_eq!(std::fs::read(&broken).unwrap(), bad);
    let fixed = dir.join("fixed.mcap");
    let o = Command::new(rig())
        .arg("recover")
        .arg(&broken)
        .arg("-o")
        .arg(&fixed)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains(&format!("({} chunks)", chunks.len() - 1)),
        "{out}"
    );
    let dropped: Vec<&str> = out.lines().filter(|l| l.starts_with("dropped: ")).collect();
    assert_eq!(dropped.len(), 1, "{out}");
    assert!(
        dropped[0].contains(&format!("chunk at byte {start}")),
        "{out}"
    );
    // What is kept is the intact file's messages less the first chunk's.
    let whole = info(&example)["messages"].as_u64().unwrap();
    let kept = info(&fixed)["messages"].as_u64().unwrap();
    assert!(kept > 0 && kept < whole, "kept {kept} of {whole}");
    let r = readers(&fixed);
    assert_eq!(mcap_decoded(&r), kept, "{r}");
    assert!(!dir.join("fixed.mcap.partial").exists());
}
