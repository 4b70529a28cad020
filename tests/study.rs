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
    let table: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("trade_table.json")).unwrap())
            .unwrap();
    let ways = table["table"]["ways"].as_array().unwrap();
    let names: Vec<&str> = ways.iter().map(|w| w["way"].as_str().unwrap()).collect();
    assert_eq!(names, ["12", "24", "axisymmetric:32", "32"]);
    assert_eq!(table["table"]["reference_way"], "32");
    for w in ways {
        assert_eq!(w["geometry"], "axisymmetric");
    }
    let reference = ways.iter().find(|w| w["way"] == "32").unwrap();
    for e in reference["max_error"].as_array().unwrap() {
        assert!(e[1].is_null() || e[1] == 0.0, "{e}");
    }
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

/// The rows of study.csv as maps from column to value.
fn csv_rows(path: &std::path::Path) -> Vec<std::collections::HashMap<String, String>> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = fields(lines.next().unwrap());
    lines
        .map(|l| header.iter().cloned().zip(fields(l)).collect())
        .collect()
}

/// The planner reads the table `study` wrote. `plan` picks the cheapest
/// way whose front and rear errors are both within the tolerance
/// (recomputed here from study.csv); `shot` with the same request runs
/// that way and reproduces the study's row for it, so its velocities are
/// within the predicted errors of the reference's. A request over its
/// budget is refused with what meeting it would cost; a resolution and a
/// request together, and an unknown output, are refused by name.
#[test]
fn the_planner_picks_from_the_study_and_the_shot_keeps_its_prediction() {
    let out = tmp("planner");
    let table = out.join("study/trade_table.json");
    let o = bin()
        .args([
            "study",
            "--shot",
            "1.66e-3/ignored",
            "--ways",
            "12,16,24",
            "--reference",
            "32",
            "--end-t-star",
            "2",
            "--out",
        ])
        .arg(out.join("study"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rows = csv_rows(&out.join("study/study.csv"));
    let get = |way: &str, output: &str, col: &str| -> f64 {
        rows.iter()
            .find(|r| r["way"] == way && r["output"] == output)
            .unwrap()[col]
            .parse()
            .unwrap()
    };
    let (front, rear) = ("front_transverse_m_s", "rear_longitudinal_m_s");
    let worst = |w: &str| get(w, front, "error").max(get(w, rear, "error"));
    let tolerance = worst("24");
    let expected = ["12", "16", "24", "32"]
        .into_iter()
        .filter(|w| worst(w) <= tolerance)
        .min_by(|a, b| get(a, front, "wall_s").total_cmp(&get(b, front, "wall_s")))
        .unwrap();
    let request = |cmd: &str| {
        let mut c = bin();
        c.args([cmd, "--trade-table"])
            .arg(&table)
            .args(["--tolerance", &tolerance.to_string(), "--outputs"])
            .arg(format!("{front},{rear}"));
        c
    };
    let o = request("plan").output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let p: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(p["way"], expected);
    let o = request("shot")
        .args(["--end-t-star", "2", "--no-rerun", "--out"])
        .arg(out.join("shot"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("shot/shot.json")).unwrap())
            .unwrap();
    assert_eq!(s["plan"]["way"], expected);
    for name in [front, rear] {
        let v = s[name].as_f64().unwrap();
        assert_eq!(v, get(expected, name, "value"), "{name}: the study's row");
        let reference = get(expected, name, "reference_value");
        let predicted = s["plan"]["predicted_errors"][name].as_f64().unwrap();
        assert!(
            (v - reference).abs() / reference <= predicted + 1e-12,
            "{name}"
        );
    }
    let budget = 0.5 * get(expected, front, "wall_s");
    let o = request("plan")
        .args(["--budget-s", &budget.to_string()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains(&format!("`{expected}`, takes up to")),
        "{err}"
    );
    let o = request("shot")
        .args(["--particles-per-radius", "20"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("--particles-per-radius"),
        "{err}"
    );
    let o = bin()
        .args(["plan", "--trade-table"])
        .arg(&table)
        .args(["--tolerance", "0.1", "--outputs", "bogus"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("`bogus` is not in the trade table"),
        "{err}"
    );
    // A damaged or foreign trade table is refused, naming what is wrong.
    for (text, want) in [
        ("{\"table\": [1, 2", "trade table: not JSON"),
        ("{\"date\": \"x\"}", "no `table` as `study` writes it"),
    ] {
        let bad = out.join("bad_table.json");
        std::fs::write(&bad, text).unwrap();
        let o = bin()
            .args(["plan", "--tolerance", "0.1", "--trade-table"])
            .arg(&bad)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(want), "{err}");
    }
}
