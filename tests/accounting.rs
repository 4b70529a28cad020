//! Every accepted shot accounted for (issue 24 items 1–4), seen by an
//! independent Cyclone DDS client (tests/interop/accounting.py) in both
//! modes: service and topic triggers interleaved with out-of-range
//! requests, a head energy lowered while a shot above it waits, a burst,
//! and (in `launch`) a scan running beside them, a rig stopped with shots
//! open and a restarted rig. The client checks that every accepted id ends
//! in exactly one `done` or `failed`, that no id appears twice, and that
//! refusals carry NO_SHOT (0).

mod common;
use common::{ensure_cyclonedds, json_lines, one_at_a_time, rig, run_isolated, tmp_dir};
use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};

fn ids(v: &Value) -> Vec<u64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_u64().unwrap())
        .collect()
}

/// Each accepted id exactly once, each ended exactly once; every `done`
/// shot has its pulse and its shells; refusals carry NO_SHOT only. The
/// endings by id.
fn check_every_accepted_shot_ends_once(v: &Value) -> BTreeMap<u64, (String, String)> {
    assert_eq!(v["ok"], true, "not every accepted shot ended: {v}");
    let accepted = ids(&v["accepted"]);
    let unique: BTreeSet<u64> = accepted.iter().copied().collect();
    assert_eq!(unique.len(), accepted.len(), "an id accepted twice: {v}");
    assert!(!unique.contains(&0), "0 is NO_SHOT, never a shot: {v}");
    let mut endings = BTreeMap::new();
    for id in &accepted {
        let e = v["endings"][id.to_string()]
            .as_array()
            .unwrap_or_else(|| panic!("shot {id} never ended: {v}"));
        assert_eq!(e.len(), 1, "shot {id} ended {} times: {v}", e.len());
        let (state, why) = (e[0][0].as_str().unwrap(), e[0][1].as_str().unwrap());
        endings.insert(*id, (state.to_string(), why.to_string()));
    }
    let (pulses, shells) = (ids(&v["pulse_ids"]), ids(&v["shell_ids"]));
    let pulse_set: BTreeSet<u64> = pulses.iter().copied().collect();
    assert_eq!(pulse_set.len(), pulses.len(), "a pulse id twice: {v}");
    for (id, (state, _)) in &endings {
        if state == "done" {
            assert!(
                pulse_set.contains(id) && shells.contains(id),
                "done shot {id} without its pulse or shells: {v}"
            );
        }
    }
    for id in ids(&v["refused_status_ids"]) {
        assert_eq!(id, 0, "a refusal with a shot id: {v}");
    }
    endings
}

/// The checks of the `account` run (both modes).
fn check_account(v: &Value) -> BTreeMap<u64, (String, String)> {
    let endings = check_every_accepted_shot_ends_once(v);
    assert_eq!(v["lowered"], true, "set_parameters head_energy_j 1e-3: {v}");
    assert_eq!(v["raised"], true);
    let r = &v["replies"];
    // Item 2: beside a running scan, external requests are accepted.
    for f in r["first"].as_array().unwrap() {
        assert_eq!(f["accepted"], true, "{v}");
    }
    // Item 1: the shot accepted at 1.5 mJ, then left above the lowered
    // head energy, fails with the reason; later ids do not shift.
    let high = r["high"]["shot_id"].as_u64().unwrap();
    assert_eq!(r["high"]["accepted"], true);
    let (state, why) = &endings[&high];
    assert_eq!(state, "failed", "{v}");
    assert!(why.contains("energy_j") && why.contains("1e-3"), "{why}");
    let above = &r["above_live"];
    assert_eq!(
        (above["accepted"].as_bool(), above["shot_id"].as_u64()),
        (Some(false), Some(0))
    );
    assert!(
        above["message"]
            .as_str()
            .unwrap()
            .contains("[8e-5, 1e-3] J"),
        "{v}"
    );
    assert_eq!(r["out_of_range"]["shot_id"], 0);
    // Topic refusals: NO_SHOT, with the energy asked for and the reason.
    let refused: Vec<&str> = v["refused_messages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m.as_str().unwrap())
        .collect();
    assert!(
        refused
            .iter()
            .any(|m| m.contains("energy_j 1.5e-3") && m.contains("[8e-5, 1e-3]")),
        "{refused:?}"
    );
    assert!(
        refused.iter().any(|m| m.contains("got -1e0")),
        "{refused:?}"
    );
    // The burst: each request answered, accepted or refused busy.
    let burst = r["burst"].as_array().unwrap();
    assert_eq!(burst.len(), 20);
    let accepted = burst.iter().filter(|b| b["accepted"] == true).count();
    let busy = burst
        .iter()
        .filter(|b| {
            b["message"]
                .as_str()
                .is_some_and(|m| m.starts_with("the rig is busy"))
        })
        .count();
    assert!(
        accepted >= 1 && accepted + busy == 20,
        "burst: {accepted} accepted, {busy} busy: {v}"
    );
    // Replies carry the ids of the shots that ran.
    let first: Vec<u64> = r["first"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["shot_id"].as_u64().unwrap())
        .collect();
    for id in &first {
        assert_eq!(endings[id].0, "done", "{v}");
    }
    // One run: every id has the run's digits.
    let runs: BTreeSet<u64> = endings.keys().map(|id| id / 1_000_000).collect();
    assert_eq!(runs.len(), 1, "{runs:?}");
    endings
}

fn run_script(script: &str) -> String {
    let o = run_isolated(script);
    let stdout = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(
        o.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    stdout
}

/// `launch`: a scan beside the client's triggers, then a rig stopped with
/// shots open, then a restart whose ids are new.
#[test]
fn launch_accounts_for_every_accepted_shot_across_a_stop_and_a_restart() {
    let _serial = one_at_a_time();
    ensure_cyclonedds();
    let dir = tmp_dir("accounting", "launch");
    let peer = common::package_root().join("tests/interop/accounting.py");
    let cfg = dir.join("rig.yaml");
    std::fs::write(
        &cfg,
        "launch: {fidelity: preview, end_t_star: 3, service_mapping: cyclone}\n/rig/sequencer:\n  ros__parameters: {energies_j: [0.5e-3], delays_s: [1.0e-6], repetitions: 3}\n",
    )
    .unwrap();
    let marker = dir.join("fired.json");
    let script = format!(
        "export ROS_DOMAIN_ID=53; \
         {rig} launch {cfg} > {dir}/a.log 2>&1 & R=$!; timeout 200 python3 {peer} account; S=$?; kill $R; wait $R; [ $S -eq 0 ] || exit $S; \
         {rig} launch --service-mapping cyclone --fidelity standard > {dir}/b.log 2>&1 & R=$!; \
         timeout 80 python3 {peer} stop {marker} & P=$!; \
         for i in $(seq 600); do [ -s {marker} ] && break; sleep 0.1; done; kill -TERM $R; wait $R; wait $P || exit 5; \
         {rig} launch --service-mapping cyclone --end-t-star 0.3 > {dir}/c.log 2>&1 & R=$!; timeout 80 python3 {peer} one; S=$?; kill $R; wait $R; exit $S",
        rig = rig(),
        cfg = cfg.display(),
        peer = peer.display(),
        marker = marker.display(),
        dir = dir.display(),
    );
    let stdout = run_script(&script);
    let lines = json_lines(&stdout);
    assert_eq!(lines.len(), 3, "{stdout}");
    let a = check_account(&lines[0]);
    // The scan's three shots ran beside the client's, each accounted for.
    let log = std::fs::read_to_string(dir.join("a.log")).unwrap();
    assert!(log.contains("the launch config's scan starts now"), "{log}");
    assert!(a.len() >= 3 + 1 + 1 + 3, "client and scan shots: {a:?}");
    // Stopped with shots open: each still ends, the unfinished ones failed
    // with the reason.
    let b = check_every_accepted_shot_ends_once(&lines[1]);
    for id in ids(&lines[1]["fired"]) {
        assert!(
            b.contains_key(&id),
            "fired shot {id} not accounted for: {}",
            lines[1]
        );
    }
    assert!(
        b.values()
            .any(|(s, why)| s == "failed" && why.contains("stopped")),
        "a stopped rig fails its open shots: {b:?}"
    );
    // The restarted rig: a new run, no id seen before.
    let c = check_every_accepted_shot_ends_once(&lines[2]);
    let restart = lines[2]["shot_id"].as_u64().unwrap();
    assert!(c.contains_key(&restart));
    assert!(!a.contains_key(&restart) && !b.contains_key(&restart));
    let run_of = |m: &BTreeMap<u64, (String, String)>| *m.keys().next().unwrap() / 1_000_000;
    assert!(
        run_of(&a) < run_of(&b) && run_of(&b) < restart / 1_000_000,
        "runs grow with time"
    );
}

/// Five standalone nodes and a sequencer node: the same client checks,
/// the same answers (back-pressure from the target to the laser).
#[test]
fn standalone_nodes_account_for_every_accepted_shot() {
    let _serial = one_at_a_time();
    ensure_cyclonedds();
    let dir = tmp_dir("accounting", "nodes");
    let peer = common::package_root().join("tests/interop/accounting.py");
    let params = dir.join("params.yaml");
    // One droplet a second: the shot above the lowered head energy is
    // still waiting for its droplet when the parameter changes.
    std::fs::write(
        &params,
        "/rig/droplet_generator:\n  ros__parameters: {frequency_hz: 1.0}\n/rig/sequencer:\n  ros__parameters: {energies_j: [0.5e-3], delays_s: [1.0e-6], repetitions: 2}\n",
    )
    .unwrap();
    let node = |name: &str| {
        format!(
            "{rig} node {name} --params {params} --service-mapping cyclone --end-t-star 0.3 > {dir}/{name}.log 2>&1 & PIDS=\"$PIDS $!\"; ",
            rig = rig(),
            params = params.display(),
            dir = dir.display()
        )
    };
    let script = format!(
        "export ROS_DOMAIN_ID=54; PIDS=; {nodes} timeout 200 python3 {peer} account; S=$?; \
         for p in $PIDS; do kill -0 $p 2>/dev/null || echo \"node $p died\"; done; kill $PIDS $SEQ 2>/dev/null; wait; exit $S",
        // The sequencer ends when its scan is done: not checked as alive.
        nodes = ["droplet_generator", "laser", "target", "cameras", "clock"]
            .map(node)
            .concat()
            + &node("sequencer").replace("PIDS=\"$PIDS $!\"", "SEQ=$!"),
        peer = peer.display(),
    );
    let stdout = run_script(&script);
    assert!(!stdout.contains("died"), "{stdout}");
    let lines = json_lines(&stdout);
    assert_eq!(lines.len(), 1, "{stdout}");
    check_account(&lines[0]);
}
