//! `droplet-rig two-temp` (the 2T skin-layer model) and the shot's
//! `--heating-depth computed|fresh`.

use droplet_rig::laser::two_temp::table::DepthTable;
use std::path::PathBuf;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_droplet-rig"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("droplet-rig-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(args: &[&str]) -> (bool, String, String) {
    let o = bin().args(args).output().unwrap();
    (
        o.status.success(),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// `--json`: one object; fluence_j_m2 = 1e4·F, the energy budget closes, δR
/// equals the committed table at a table fluence, T_e within the fits.
#[test]
fn two_temp_json_fields_are_consistent() {
    let (ok, out, err) = run(&["two-temp", "--fluence-j-cm2", "0.4", "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    let f = v["fluence_j_m2"].as_f64().unwrap();
    assert_eq!(f, 0.4 * 1e4);
    let e = &v["energy"];
    let laser = e["laser_j_m2"].as_f64().unwrap();
    let sum = e["electrons_j_m2"].as_f64().unwrap()
        + e["ions_j_m2"].as_f64().unwrap()
        + e["kinetic_j_m2"].as_f64().unwrap();
    assert!((laser - f).abs() / f < 1e-6, "{laser}");
    assert!((sum - laser).abs() / laser < 1e-10);
    assert!(v["energy_error_rel"].as_f64().unwrap() < 1e-10);
    let d = v["heating_depth_m"].as_f64().unwrap();
    let cached = DepthTable::cached().depth_at(f).unwrap();
    assert!(
        (d - cached).abs() / cached < 1e-5,
        "{d:e} vs table {cached:e}"
    );
    assert!(v["peak_te_k"].as_f64().unwrap() < 1e5);
    assert_eq!(v["fits_exceeded"], false);
    assert!((v["end_time_s"].as_f64().unwrap() - 1e-11).abs() < 1e-17);
}

/// Fluences ≤ 0, below 1e-4 J/cm² (where the energy balance fails), not
/// numbers or above the fits' range are refused naming the flag and the
/// valid range; `--allow-beyond-fits` runs 1 J/cm².
#[test]
fn two_temp_refuses_bad_fluences_with_the_range() {
    for f in ["0", "-1", "0.9", "nan", "1e-30"] {
        let (ok, _, err) = run(&["two-temp", "--fluence-j-cm2", f]);
        assert!(!ok, "{f} accepted");
        assert!(
            err.contains("--fluence-j-cm2") && err.contains("[1e-4, 0.8] J/cm^2"),
            "{f}: {err}"
        );
    }
    let (ok, _, err) = run(&["two-temp", "--fluence-j-cm2", "abc"]);
    assert!(!ok && err.contains("--fluence-j-cm2"), "{err}");
    let (ok, out, err) = run(&[
        "two-temp",
        "--fluence-j-cm2",
        "1",
        "--allow-beyond-fits",
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["fits_exceeded"], true);
}

/// `--out`: profiles.csv (a header and one numeric row per cell, depths
/// increasing, temperatures ≥ the initial 505 K) and a PNG that decodes.
#[test]
fn two_temp_out_writes_csv_and_png() {
    let dir = tmp("two_temp_out");
    let (ok, out, err) = run(&[
        "two-temp",
        "--fluence-j-cm2",
        "0.2",
        "--out",
        dir.to_str().unwrap(),
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    let csv = std::fs::read_to_string(dir.join("profiles.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "x_m,depth0_m,te_k,ti_k,teq_k,rho_kg_m3,pressure_pa,velocity_m_s"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len() as u64, v["cells"].as_u64().unwrap());
    for w in rows.windows(2) {
        assert!(w[1][1] > w[0][1] && w[1][0] > w[0][0]);
    }
    for r in &rows {
        assert_eq!(r.len(), 8);
        assert!(r[2] >= 504.999 && r[3] >= 504.999 && r[5] > 0.0, "{r:?}");
    }
    let png = std::fs::File::open(dir.join("profiles.png")).unwrap();
    let reader = png::Decoder::new(std::io::BufReader::new(png))
        .read_info()
        .unwrap();
    let info = reader.info();
    assert_eq!((info.width, info.height), (900, 560));
}

/// `--rebuild-table` writes the committed table exactly: a stale table
/// (model changed, table not rebuilt) fails here.
#[test]
fn two_temp_rebuilt_table_equals_the_committed_one() {
    let dir = tmp("two_temp_table");
    let path = dir.join("table.csv");
    let (ok, _, err) = run(&[
        "two-temp",
        "--rebuild-table",
        "--table",
        path.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let fresh = DepthTable::parse(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(fresh, DepthTable::cached());
}

/// `shot --heating-depth computed`: δR from the table at the absorbed
/// fluence A·I_L·τ_L = 0.125 × 4e16 W/m² × 800 fs = 4000 J/m², recorded in
/// shot.json with its origin; the default pulse (7.3 J/cm² absorbed) is
/// outside the table and refused naming the field and the range.
#[test]
fn shot_uses_the_computed_heating_depth() {
    let dir = tmp("shot_computed");
    let (ok, _, err) = run(&[
        "shot",
        "--intensity-w-cm2",
        "4e12",
        "--allow-out-of-range",
        "--heating-depth",
        "computed",
        "--fidelity",
        "preview",
        "--end-t-star",
        "0.2",
        "--no-rerun",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("shot.json")).unwrap()).unwrap();
    let o = &j["heating_depth_origin"];
    let f = o["absorbed_fluence_j_m2"].as_f64().unwrap();
    assert!((f - 4000.0).abs() < 1e-6, "{f}");
    let expected = DepthTable::cached().depth_at(4000.0).unwrap();
    assert_eq!(j["heating_depth_requested_m"].as_f64().unwrap(), expected);
    assert_eq!(o["setting"], "computed");
    assert!(o["source"].as_str().unwrap().starts_with("table"));
    assert_eq!(j["spec"]["heating_depth"], "computed");

    let dir = tmp("shot_computed_refused");
    let (ok, _, err) = run(&[
        "shot",
        "--heating-depth",
        "computed",
        "--fidelity",
        "preview",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(!ok);
    assert!(
        err.contains("heating_depth") && err.contains("0.05 to 0.8 J/cm^2"),
        "{err}"
    );
    assert!(!dir.join("shot.json").exists());
    let (ok, _, err) = run(&[
        "shot",
        "--heating-depth",
        "deep",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("computed_fresh"), "{err}");
}

#[test]
fn two_temp_has_help() {
    let (ok, out, _) = run(&["two-temp", "--help"]);
    assert!(ok && out.contains("--fluence-j-cm2") && out.contains("--rebuild-table"));
}

/// A launch config's `heating_depth:` takes a number or a word.
#[test]
fn two_temp_launch_config_heating_depth() {
    use droplet_rig::droplet::shot::HeatingDepth;
    use droplet_rig::ros::launch_config::LaunchConfig;
    let c = LaunchConfig::from_yaml("launch:\n  heating_depth: computed\n").unwrap();
    assert_eq!(c.launch.heating_depth.setting, HeatingDepth::Computed);
    let opts = droplet_rig::ros::rig::RigOptions::from_launch(&c);
    assert_eq!(opts.heating_depth.setting, HeatingDepth::Computed);
    let c = LaunchConfig::from_yaml("launch:\n  heating_depth: computed_fresh\n").unwrap();
    assert_eq!(c.launch.heating_depth.setting, HeatingDepth::ComputedFresh);
    let c = LaunchConfig::from_yaml("launch:\n  heating_depth: 9.0e-8\n").unwrap();
    assert_eq!(c.launch.heating_depth.setting, HeatingDepth::Given);
    assert_eq!(c.launch.heating_depth.depth_m, 9.0e-8);
    assert!(LaunchConfig::from_yaml("launch:\n  heating_depth: deep\n").is_err());
    assert!(LaunchConfig::from_yaml("launch:\n  heating_depth: -1.0\n").is_err());
    let c = LaunchConfig::from_yaml("launch:\n  fidelity: preview\n").unwrap();
    assert_eq!(c.launch.heating_depth.setting, HeatingDepth::Given);
    assert_eq!(c.launch.heating_depth.depth_m, 70e-9);
}

/// `two-temp --rebuild-table` writes by default to the file the binary
/// embeds: `table::TABLE_PATH` names the committed table, byte for byte.
#[test]
fn the_rebuild_path_is_the_embedded_table() {
    use droplet_rig::laser::two_temp::table::{TABLE_CSV, TABLE_PATH};
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let on_disk = std::fs::read_to_string(root.join(TABLE_PATH))
        .unwrap_or_else(|e| panic!("{TABLE_PATH}: {e}"));
    assert_eq!(on_disk, TABLE_CSV);
}

/// Each refusal names the option that is wrong, not the fluence: a pulse
/// duration out of range is `--pulse-duration-s`'s; and the advertised
/// lowest skin depth, 1 nm, runs (its surface cell is made half of it).
#[test]
fn two_temp_errors_name_the_option_that_is_wrong() {
    let (ok, _, err) = run(&[
        "two-temp",
        "--fluence-j-cm2",
        "0.4",
        "--pulse-duration-s",
        "1",
    ]);
    assert!(!ok);
    assert!(
        err.contains("--pulse-duration-s: ") && !err.contains("--fluence-j-cm2"),
        "{err}"
    );
    let (ok, out, err) = run(&[
        "two-temp",
        "--fluence-j-cm2",
        "0.2",
        "--skin-depth-m",
        "1e-9",
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["skin_depth_m"], 1e-9);
}
