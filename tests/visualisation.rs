//! Rerun output read back by the Rerun SDK itself (PyPI
//! `rerun-sdk[datafusion]==0.36.3`, installed when missing): `rerun rrd
//! verify` accepts the files, and the entities, timelines, time points
//! and values match the shot's JSON output. The live path streams to a
//! `rerun --bind 127.0.0.1 --save` server inside a fresh network namespace.

mod common;
use common::{
    assert_close, ensure_python, one_at_a_time, python_json, rig, run_isolated, scan_config,
    tmp_dir, wait_for_shots,
};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

fn ensure_rerun() {
    ensure_python("rerun.experimental", &["rerun-sdk[datafusion]==0.36.3"]);
    // The viewer CLI would otherwise offer to send usage data; nothing
    // leaves this machine.
    let _ = Command::new(common::venv_bin("rerun"))
        .args(["analytics", "disable"])
        .output();
}

fn tmp(name: &str) -> PathBuf {
    tmp_dir("viz", name)
}

/// What rerun-sdk reads from `rrd` along `sim_time`.
fn read_rrd(rrd: &Path) -> Value {
    read_rrd_on(rrd, "sim_time")
}

/// What rerun-sdk reads from `rrd` along timeline `index`.
fn read_rrd_on(rrd: &Path, index: &str) -> Value {
    python_json("viz/rrd_check.py", &[rrd.as_os_str(), index.as_ref()])
}

fn verify(rrd: &Path) {
    let o = Command::new(common::venv_bin("rerun"))
        .args(["rrd", "verify"])
        .arg(rrd)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "rerun rrd verify {}: {}{}",
        rrd.display(),
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

fn shot(dir: &Path, extra: &[&str]) -> Value {
    let o = Command::new(rig())
        .args([
            "shot",
            "--fidelity",
            "preview",
            "--end-t-star",
            "1.0",
            "--out",
        ])
        .arg(dir)
        .args(extra)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_str(&std::fs::read_to_string(dir.join("shot.json")).unwrap()).unwrap()
}

const SHOT_ENTITIES: &[&str] = &[
    "/droplet/particles",
    "/droplet/cavitated",
    "/droplet/pressure_slice",
    "/profiles/pressure_gpa",
    "/profiles/velocity_m_s",
    "/profiles/density_g_cm3",
    "/shells/front_transverse_m_s",
    "/shells/rear_longitudinal_m_s",
    "/energy/drift_rel",
    "/camera/side/image",
    "/camera/rear/image",
    "/rig/events",
    "/rig/laser/energy_j",
];

/// The `.rrd` a shot writes next to its MCAP: verified, with every entity
/// and timeline, one particle snapshot per 0.25 t*, and the final shell
/// velocities equal to shot.json.
#[test]
fn a_shot_writes_an_rrd_that_rerun_reads_back() {
    let _serial = one_at_a_time();
    ensure_rerun();
    let dir = tmp("shot");
    let j = shot(&dir, &[]);
    let rrd = PathBuf::from(j["rerun"].as_str().expect("shot.json names the .rrd"));
    assert_eq!(
        rrd.with_extension("mcap"),
        PathBuf::from(j["recording"].as_str().unwrap()),
        "the .rrd sits next to the MCAP"
    );
    verify(&rrd);
    let r = read_rrd(&rrd);
    for e in SHOT_ENTITIES {
        assert!(
            r["entities"].as_array().unwrap().iter().any(|x| x == e),
            "{e} missing: {}",
            r["entities"]
        );
    }
    for t in ["sim_time", "t_star_milli", "shot", "wall_time"] {
        assert!(
            r["timelines"].as_array().unwrap().iter().any(|x| x == t),
            "timeline {t}: {}",
            r["timelines"]
        );
    }
    // Snapshots at t* = 0+, 0.25, 0.5, 0.75 (and 1.0 if a step lands there).
    let snaps = r["rows"]["/droplet/particles:Points3D:positions"]
        .as_u64()
        .unwrap();
    assert!(
        (4..=5).contains(&snaps),
        "{snaps} particle snapshots over t* = 1 at 0.25"
    );
    assert_eq!(
        r["rows"]["/droplet/pressure_slice:Image:buffer"].as_u64(),
        Some(snaps)
    );
    assert_eq!(
        r["rows"]["/camera/side/image:Image:buffer"].as_u64(),
        Some(1)
    );
    // Each camera's shadowgraph (512 px) of the late-time droplet, on
    // sim_time at its default 1 us delay (1000 ns), not at the SPH window.
    for view in ["side", "rear"] {
        assert_eq!(
            r["images"][format!("/camera/{view}/image")],
            serde_json::json!({"at": [1000], "width": 512, "height": 512}),
            "{view}"
        );
    }
    let last = &r["last_scalar"];
    assert_close(
        &last["/shells/front_transverse_m_s"],
        &j["front_transverse_m_s"],
    );
    assert_close(
        &last["/shells/rear_longitudinal_m_s"],
        &j["rear_longitudinal_m_s"],
    );
    assert_close(&last["/energy/drift_rel"], &j["energy_drift_rel"]);
    assert_close(&last["/rig/laser/energy_j"], &j["energy_j"]);
    // --no-rerun writes none.
    let d2 = tmp("none");
    let j2 = shot(&d2, &["--no-rerun"]);
    assert!(j2.get("rerun").is_none());
    assert!(
        std::fs::read_dir(&d2)
            .unwrap()
            .all(|e| e.unwrap().path().extension().unwrap_or_default() != "rrd")
    );
}

/// `replay --to-rerun` converts a shot's MCAP: verified, the recorded
/// topics become the sink's entities, with the same final velocities.
#[test]
fn an_mcap_recording_converts_to_rrd() {
    let _serial = one_at_a_time();
    ensure_rerun();
    let dir = tmp("convert");
    let j = shot(&dir, &["--no-rerun"]);
    let rrd = dir.join("converted.rrd");
    let o = Command::new(rig())
        .args(["replay", j["recording"].as_str().unwrap(), "--to-rerun"])
        .arg(&rrd)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(
        report["skipped"].as_object().unwrap().is_empty(),
        "{report}"
    );
    verify(&rrd);
    let r = read_rrd(&rrd);
    for e in [
        "/droplet/particles",
        "/profiles/pressure_gpa",
        "/shells/front_transverse_m_s",
        "/camera/side/image",
        "/camera/rear/image",
        "/rig/events",
    ] {
        assert!(
            r["entities"].as_array().unwrap().iter().any(|x| x == e),
            "{e}: {}",
            r["entities"]
        );
    }
    let last = &r["last_scalar"];
    assert_close(
        &last["/shells/front_transverse_m_s"],
        &j["front_transverse_m_s"],
    );
    let bad = Command::new(rig())
        .args(["replay", "/dev/null", "--to-rerun"])
        .arg(dir.join("x.rrd"))
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("not an MCAP file"));
}

/// The live path: a shot streams to a `rerun --bind 127.0.0.1 --save`
/// server (loopback only, in a fresh network namespace) and the server's
/// file holds the same entities and final values.
#[test]
fn a_live_viewer_receives_the_shot() {
    let _serial = one_at_a_time();
    ensure_rerun();
    let dir = tmp("live");
    let live = dir.join("live.rrd");
    let script = format!(
        "setsid rerun --bind 127.0.0.1 --port 9877 --save {live} > {dir}/server.log 2>&1 & S=$!; \
         for i in $(seq 1 100); do (echo > /dev/tcp/127.0.0.1/9877) 2>/dev/null && break; sleep 0.1; done; \
         {rig} shot --fidelity preview --end-t-star 1.0 --out {dir} --no-rerun --rerun-connect rerun+http://127.0.0.1:9877/proxy > /dev/null; R=$?; \
         sleep 1; kill -INT -$S; sleep 1; kill -9 -$S 2>/dev/null; wait $S 2>/dev/null; exit $R",
        live = live.display(),
        dir = dir.display(),
        rig = rig()
    );
    let o = run_isolated(&format!("bash -c '{script}'"));
    assert!(
        o.status.success(),
        "{}\n{}",
        String::from_utf8_lossy(&o.stderr),
        std::fs::read_to_string(dir.join("server.log")).unwrap_or_default()
    );
    let j: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("shot.json")).unwrap()).unwrap();
    let r = read_rrd(&live);
    for e in SHOT_ENTITIES {
        assert!(
            r["entities"].as_array().unwrap().iter().any(|x| x == e),
            "{e} missing live: {}",
            r["entities"]
        );
    }
    assert_close(
        &r["last_scalar"]["/shells/front_transverse_m_s"],
        &j["front_transverse_m_s"],
    );
}

/// The wait before `kill -INT` holds while the rig's log does not exist
/// yet: it ends only once the log reports the shots. (It used to end at
/// once on a missing log, and the SIGINT then came before the rig's
/// handler and was lost.)
#[test]
fn the_wait_for_shots_outlasts_a_log_not_yet_created() {
    let dir = tmp("wait");
    let log = dir.join("late.log");
    let script = format!(
        "(sleep 1.5; echo 'droplet-rig: shot 0 done: x' > {log}) & {wait}; [ -e {log} ]",
        log = log.display(),
        wait = wait_for_shots(&log, 1)
    );
    let t0 = std::time::Instant::now();
    let o = Command::new("sh").args(["-c", &script]).output().unwrap();
    let waited = t0.elapsed().as_secs_f64();
    assert!(
        o.status.success(),
        "the log was not there when the wait ended"
    );
    assert!((1.5..30.0).contains(&waited), "waited {waited} s");
}

/// `launch` writes an `.rrd` next to its MCAP: one shot per `shot`
/// timeline value, each with its shell velocities and silhouettes.
#[test]
fn a_recording_rig_writes_an_rrd_beside_its_mcap() {
    let _serial = one_at_a_time();
    ensure_rerun();
    let dir = tmp("launch");
    let cfg = scan_config(&dir, 51, 1, "");
    let mcap = dir.join("rig.mcap");
    let log = dir.join("rig.log");
    let script = format!(
        "{rig} launch {cfg} --record-out {mcap} 2> {log} & R=$!; {wait}; kill -INT $R; wait $R",
        wait = wait_for_shots(&log, 2),
        rig = rig(),
        cfg = cfg.display(),
        mcap = mcap.display(),
        log = log.display()
    );
    let o = run_isolated(&script);
    assert!(
        o.status.success(),
        "{}",
        std::fs::read_to_string(&log).unwrap_or_default()
    );
    let rrd = mcap.with_extension("rrd");
    verify(&rrd);
    let r = read_rrd_on(&rrd, "shot");
    for e in [
        "/droplet/particles",
        "/shells/front_transverse_m_s",
        "/camera/side/image",
        "/rig/events",
    ] {
        assert!(
            r["entities"].as_array().unwrap().iter().any(|x| x == e),
            "{e}: {}",
            r["entities"]
        );
    }
    assert_eq!(
        r["rows"]["/camera/side/image:Image:buffer"].as_u64(),
        Some(2),
        "two shots"
    );
    assert!(
        r["timelines"]
            .as_array()
            .unwrap()
            .iter()
            .any(|x| x == "shot")
    );
}
