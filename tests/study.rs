//! `droplet-rig study`: the speed–accuracy trade study's table, planner
//! file and plot, on shots small enough for the suite.

use std::path::PathBuf;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_droplet-rig"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("droplet-rig-study-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// One CSV line split at the commas outside quotes.
fn fields(line: &str) -> Vec<String> {
    let (mut out, mut cur, mut quoted) = (Vec::new(), String::new(), false);
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            ',' if !quoted => out.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    out.push(cur);
    out
}

/// Two shots (the seed's cos θ and circular polarisation) answered at
/// R/dx = 12 and 24 and at the reference's own R/dx = 32: every output of
/// the reference rows has error 0; an answer the way the reference is
/// answered reproduces it (error 0: a shot is deterministic); the errors
/// of the other ways are recomputed from the CSV's values; the planner
/// file's largest error per way and output is the largest over the shots;
/// the cost columns are filled; the plot is drawn.
#[test]
fn study_measures_each_way_against_the_reference() {
    let out = tmp("small");
    let o = bin()
        .args([
            "study",
            "--energies-j",
            "1.66e-3",
            "--polarizations",
            "ignored,circular",
            "--ways",
            "12,24,axisymmetric:32",
            "--reference",
            "32",
            "--end-t-star",
            "1",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("reference: 32") && stdout.contains("axisymmetric:32"),
        "{stdout}"
    );
    let csv = std::fs::read_to_string(out.join("study.csv")).unwrap();
    let mut lines = csv.lines();
    let header = fields(lines.next().unwrap());
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let rows: Vec<Vec<String>> = lines.map(fields).collect();
    // 2 shots × (reference + 3 ways) × 9 outputs.
    assert_eq!(rows.len(), 2 * 4 * 9);
    let num = |r: &Vec<String>, c: &str| r[col(c)].parse::<f64>().unwrap();
    for r in &rows {
        assert!(num(r, "wall_s") > 0.0 && num(r, "steps") > 0.0 && num(r, "particles") > 100.0);
        assert!(num(r, "peak_rss_mb") > 1.0, "{r:?}");
        let (v, reference, e) = (num(r, "value"), num(r, "reference_value"), num(r, "error"));
        let same_as_reference = r[col("reference")] == "true" || r[col("way")] == "axisymmetric:32";
        if same_as_reference {
            assert!(e == 0.0 || (e.is_nan() && v.is_nan()), "{r:?}");
            continue;
        }
        let want = match r[col("error_kind")].as_str() {
            "relative" => (v - reference).abs() / reference.abs(),
            "absolute" => (v - reference).abs(),
            "verdict" => ((v > 0.5) != (reference > 0.5)) as u8 as f64,
            k => panic!("kind {k}"),
        };
        assert!(
            (e - want).abs() <= 1e-12 * want.abs().max(1.0) || (e.is_nan() && want.is_nan()),
            "{r:?}"
        );
    }
    // The coarsest way is off the reference: its rear velocity differs.
    let rear_12: Vec<f64> = rows
        .iter()
        .filter(|r| r[col("way")] == "12" && r[col("output")] == "rear_longitudinal_m_s")
        .map(|r| num(r, "error"))
        .collect();
    assert!(
        rear_12.len() == 2 && rear_12.iter().all(|e| *e > 0.0),
        "{rear_12:?}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("study.json")).unwrap()).unwrap();
    assert!(json["commit"].is_string() && json["machine"].as_str().unwrap().contains("cores"));
    let summary = json["study"]["summary"].as_array().unwrap();
    assert_eq!(summary.len(), 3);
    let s12 = summary.iter().find(|s| s["way"] == "12").unwrap();
    let rear = s12["max_error"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p[0] == "rear_longitudinal_m_s")
        .unwrap()[1]
        .as_f64()
        .unwrap();
    assert_eq!(rear, rear_12.iter().cloned().fold(0.0, f64::max));
    assert!(out.join("study.png").metadata().unwrap().len() > 10_000);
}

/// Bad requests are refused before anything runs, naming what is allowed:
/// an unknown way, an R/dx outside [4, 400], an energy outside the laser's
/// range, too many replicas.
#[test]
fn study_refuses_bad_requests_by_name() {
    let out = tmp("bad");
    for (args, want) in [
        (vec!["--ways", "ultra"], "preview, standard, fine, extra"),
        (vec!["--reference", "500"], "R/dx must be in [4, 400]"),
        (vec!["--energies-j", "5e-3"], "energy_j"),
        (vec!["--replicas", "17"], "--replicas must be in [1, 16]"),
        (vec!["--shot", "1e-3/elliptic"], "elliptic"),
        (vec!["--shot", "1e-3/ignored/1e-2"], "droplet_diameter_m"),
    ] {
        let o = bin()
            .arg("study")
            .args(&args)
            .arg("--out")
            .arg(out.join("x"))
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(want), "{args:?}: {err}");
        assert!(!out.join("x").exists(), "{args:?}: nothing written");
    }
}

/// `--shot` gives the shots one by one, in place of the product of the
/// lists: its energy, polarisation and droplet diameter reach the shot
/// (the label, the geometry: r–z for circular, the 3D quarter for linear).
#[test]
fn study_takes_shots_one_by_one() {
    let out = tmp("one_by_one");
    let o = bin()
        .args([
            "study",
            "--shot",
            "1e-3/circular/30e-6",
            "--shot",
            "2e-4/linear",
            "--ways",
            "preview",
            "--reference",
            "14",
            "--end-t-star",
            "0.3",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("study.csv")).unwrap();
    let shots: std::collections::BTreeSet<(String, String)> = csv
        .lines()
        .skip(1)
        .map(|l| {
            let f = fields(l);
            (f[0].clone(), f[3].clone())
        })
        .collect();
    let want: std::collections::BTreeSet<(String, String)> = [
        ("1.000 mJ, circular, D = 30 um", "axisymmetric"),
        ("0.200 mJ, linear:0, D = 49 um", "quarter"),
    ]
    .iter()
    .map(|(a, b)| (a.to_string(), b.to_string()))
    .collect();
    assert_eq!(shots, want);
}
