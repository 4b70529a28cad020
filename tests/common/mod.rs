//! Set-up shared by the integration tests: Python packages from PyPI in
//! the tests' own virtual environment, and network isolation for DDS.

#![allow(dead_code)]

use std::path::PathBuf;
use std::process::Command;

/// The tests' virtual environment: `DROPLET_RIG_VENV`, else
/// `$HOME/.cache/droplet-rig/venv` (outside the clone, beside `.ci/run`'s
/// target directory, so later runs reuse it). The Python peers (Cyclone
/// DDS, the MCAP readers, the Rerun SDK) are installed there, never into
/// the system interpreter, which many distributions refuse to change.
pub fn venv() -> PathBuf {
    std::env::var_os("DROPLET_RIG_VENV")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(std::env::var_os("HOME").unwrap_or_else(|| "/tmp".into()))
                .join(".cache/droplet-rig/venv")
        })
}

/// A program of the virtual environment (`python3`, `rerun`), the
/// environment created first if it is not there (by `python3 -m venv` into
/// a private directory renamed into place, so concurrent tests never see
/// half of one).
pub fn venv_bin(program: &str) -> PathBuf {
    let dir = venv();
    if !dir.join("bin/python3").exists() {
        let tmp = dir.with_extension(
            format!(
                "tmp-{}-{:?}",
                std::process::id(),
                std::thread::current().id()
            )
            .replace(['(', ')'], ""),
        );
        let _ = std::fs::remove_dir_all(&tmp);
        std::fs::create_dir_all(dir.parent().expect("venv has a parent")).unwrap();
        let st = Command::new("python3")
            .args(["-m", "venv"])
            .arg(&tmp)
            .status()
            .expect("python3 -m venv");
        assert!(st.success(), "python3 -m venv {} failed", tmp.display());
        if std::fs::rename(&tmp, &dir).is_err() {
            // Another test made it first.
            let _ = std::fs::remove_dir_all(&tmp);
        }
    }
    dir.join("bin").join(program)
}

/// The virtual environment's interpreter.
pub fn python() -> PathBuf {
    venv_bin("python3")
}

/// Make `import {modules}` work in the tests' virtual environment,
/// installing `specs` there with pip if it does not.
pub fn ensure_python(modules: &str, specs: &[&str]) {
    let ok = Command::new(python())
        .args(["-c", &format!("import {modules}")])
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    if !ok {
        let st = Command::new(python())
            .args(["-m", "pip", "install", "--quiet"])
            .args(specs)
            .status()
            .expect("pip of the tests' virtual environment");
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
///
/// The virtual environment's `bin` comes first on the script's PATH, so its
/// `python3` and `rerun` are the ones the script runs.
pub fn run_isolated(script: &str) -> std::process::Output {
    let script = format!(
        "ip link set lo up 2>/dev/null; PATH='{}':\"$PATH\"; export PATH; {script}",
        venv_bin("").display()
    );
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

/// Assert two JSON numbers equal to 1e-12 relative: values copied
/// through a file, not recomputed.
#[track_caller]
pub fn assert_close(a: &serde_json::Value, b: &serde_json::Value) {
    let (x, y) = (
        a.as_f64().unwrap_or_else(|| panic!("{a} is not a number")),
        b.as_f64().unwrap_or_else(|| panic!("{b} is not a number")),
    );
    assert!((x - y).abs() <= 1e-12 * x.abs().max(y.abs()), "{x} != {y}");
}

/// The droplet-rig binary under test.
pub fn rig() -> &'static str {
    env!("CARGO_BIN_EXE_droplet-rig")
}

/// A fresh, empty temporary directory for test `name` of file `file`.
pub fn tmp_dir(file: &str, name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("droplet-rig-{file}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The package root of this checkout. `cargo test` sets
/// CARGO_MANIFEST_DIR when it runs a test binary; the compile-time value
/// is only the fallback, because cargo does not rebuild a test when the
/// same target directory serves a clone at another path (`.ci/run` keeps
/// it under `$HOME/.cache`), so the baked-in path can name another clone.
pub fn package_root() -> std::path::PathBuf {
    std::env::var_os("CARGO_MANIFEST_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| env!("CARGO_MANIFEST_DIR").into())
}

/// Run the Python script `tests/<script>` with `args`; its stdout as JSON.
pub fn python_json(script: &str, args: &[&std::ffi::OsStr]) -> serde_json::Value {
    let path = package_root().join("tests").join(script);
    let o = Command::new(python())
        .arg(&path)
        .args(args)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{script} {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).unwrap()
}

/// Write `dir/scan.yaml`: a preview rig (t* = 0.3) on DDS domain `domain`
/// whose sequencer fires 0.6 and 1.2 mJ, `repetitions` times each;
/// `launch_extra` is added to the `launch:` block.
pub fn scan_config(
    dir: &std::path::Path,
    domain: u16,
    repetitions: u32,
    launch_extra: &str,
) -> std::path::PathBuf {
    let cfg = dir.join("scan.yaml");
    std::fs::write(
        &cfg,
        format!(
            "launch: {{fidelity: preview, end_t_star: 0.3, domain_id: {domain}{launch_extra}}}\n/rig/sequencer:\n  ros__parameters: {{energies_j: [0.6e-3, 1.2e-3], delays_s: [1.0e-6], repetitions: {repetitions}}}\n"
        ),
    )
    .unwrap();
    cfg
}

/// A shell snippet that waits (up to 100 s) until the rig's log `log`
/// reports `n` finished shots.
///
/// The log may not exist yet when the loop starts: the background rig's
/// `2> log` is opened by its forked shell, which may not have run. A bare
/// `[ $(grep -c …) -lt n ]` then fails as a test and ended the loop at
/// once, so the caller's `kill -INT` reached the rig before it had
/// installed its SIGINT handler and was lost, and the rig ran on (the
/// flaky stall of `a_recording_rig_writes_an_rrd_beside_its_mcap`). A
/// missing log counts as no shots.
pub fn wait_for_shots(log: &std::path::Path, n: u32) -> String {
    format!(
        "i=0; k=0; while [ \"${{k:-0}}\" -lt {n} ] && [ $i -lt 400 ]; do i=$((i+1)); sleep 0.25; k=$(grep -c 'shot .* done' {log} 2>/dev/null); done",
        log = log.display()
    )
}

/// The JSON lines a peer printed, in order.
pub fn json_lines(stdout: &str) -> Vec<serde_json::Value> {
    stdout
        .lines()
        .filter(|l| l.starts_with('{'))
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}
