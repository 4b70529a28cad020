//! The `droplet-rig` binary: `sim` outputs, scene validation errors, help.

mod common;

use std::path::PathBuf;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_droplet-rig"))
}

/// Run the binary with `args`; it must succeed.
fn run_ok(args: &[&str]) -> std::process::Output {
    let st = bin().args(args).output().unwrap();
    assert!(
        st.status.success(),
        "{:?}: {}",
        args,
        String::from_utf8_lossy(&st.stderr)
    );
    st
}

/// Parse a JSON file.
/// `late-time` with `args`, E along z and one delay (10 µs) into `out`;
/// it must succeed; its late_time.json.
fn late_time_json(args: &[&str], out: &std::path::Path) -> serde_json::Value {
    let o = bin()
        .arg("late-time")
        .args(args)
        .args([
            "--e-field-angle-deg",
            "90",
            "--camera-delays-s",
            "1e-5",
            "--out",
        ])
        .arg(out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    read_json(&out.join("late_time.json"))
}

fn read_json(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("droplet-rig-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

const SMALL_SCENE: &str = "
name: small_impact
dimension: 1
materials:
  tin: {mie_gruneisen: {}}
regions:
  - material: tin
    shape: {box: {min_m: [-5.0e-6, 0, 0], max_m: [0.0, 0, 0]}}
    spacing_m: 2.5e-7
    density_kg_m3: 6824.0
    pressure_pa: 0.0
    velocity: {uniform: [500.0, 0, 0]}
  - material: tin
    shape: {box: {min_m: [0.0, 0, 0], max_m: [5.0e-6, 0, 0]}}
    spacing_m: 2.5e-7
    density_kg_m3: 6824.0
    pressure_pa: 0.0
    velocity: {uniform: [-500.0, 0, 0]}
end_time_s: 1.0e-9
output_times_s: [5.0e-10]
";

#[test]
fn sim_writes_summary_and_particle_csvs() {
    let dir = tmp("sim");
    let scene = dir.join("scene.yaml");
    std::fs::write(&scene, SMALL_SCENE).unwrap();
    let out = dir.join("out");
    run_ok(&[
        "sim",
        scene.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let summary = read_json(&out.join("summary.json"));
    assert_eq!(summary["particles"], 40);
    assert!(summary["steps"].as_u64().unwrap() > 10);
    assert!((summary["t_end_s"].as_f64().unwrap() - 1e-9).abs() < 1e-21);
    for key in [
        "wall_s",
        "mass_drift_rel",
        "momentum_drift_rel",
        "energy_drift_rel",
    ] {
        assert!(summary[key].as_f64().is_some(), "missing {key}");
    }
    assert!(summary["momentum_drift_rel"].as_f64().unwrap() < 1e-12);
    let csv = std::fs::read_to_string(out.join("particles.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next().unwrap(), "x,y,z,vx,vy,vz,rho,p,e,m");
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 40);
    // The impact compressed the middle: some pressure well above 1 GPa, none NaN.
    assert!(rows.iter().all(|r| r.iter().all(|v| v.is_finite())));
    assert!(rows.iter().any(|r| r[7] > 5e9));
    assert!(out.join("particles_t5.000000e-10s.csv").exists());
}

fn sim_error(scene: &str) -> String {
    let dir = tmp(&format!("bad{}", scene.len()));
    let path = dir.join("scene.yaml");
    std::fs::write(&path, scene).unwrap();
    let st = bin()
        .args([
            "sim",
            path.to_str().unwrap(),
            "--out",
            dir.join("o").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(!st.status.success());
    assert!(
        !dir.join("o").join("summary.json").exists(),
        "a bad scene must not run"
    );
    String::from_utf8_lossy(&st.stderr).to_string()
}

#[test]
fn bad_scenes_are_rejected_naming_field_and_range() {
    let region0 = "spacing_m: 2.5e-7\n    density_kg_m3: 6824.0\n    pressure_pa: 0.0\n    velocity: {uniform: [500.0";
    let region1 = "spacing_m: 2.5e-7\n    density_kg_m3: 6824.0\n    pressure_pa: 0.0\n    velocity: {uniform: [-500.0";
    let end = "end_time_s: 1.0e-9";
    let table = "fracture: {tensile_strength: {table: {strain_rates_s: [1.0e9, 1.0e4], strengths_pa: [1.0e8, 1.0e9], cap_pa: 1.0e10}}}";
    // (text to replace, replacement, substrings the error must contain)
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        (
            region1,
            region1.replace("spacing_m: 2.5e-7", "spacing_m: -1.0"),
            vec!["regions[1].spacing_m", "> 0"],
        ),
        (
            "dimension: 1",
            "dimension: 4".into(),
            vec!["dimension", "1, 2, 3 or axisymmetric"],
        ),
        (
            "dimension: 1",
            "dimension: axisymmetric\nboundaries: [{mirror: {axis: y, position_m: 0}}]".into(),
            vec!["boundaries[0]", "the axis r = 0 is a mirror"],
        ),
        (
            "material: tin\n    shape: {box: {min_m: [0.0",
            "material: steel\n    shape: {box: {min_m: [0.0".into(),
            vec!["regions[1].material", "tin"],
        ),
        (
            end,
            format!("{end}\nnumerics: {{cfl: 3.0}}"),
            vec!["numerics.cfl", "[0.000001, 1]"],
        ),
        (
            "dimension: 1",
            "dimension: 1\nboundaries: [{mirror: {axis: y, position_m: 0}}]".into(),
            vec!["boundaries[0].axis"],
        ),
        (
            region0,
            region0.replace(
                "pressure_pa: 0.0",
                "pressure_pa: 0.0\n    specific_energy: {uniform: 1.0}",
            ),
            vec!["regions[0].pressure_pa", "exactly one"],
        ),
        (
            end,
            format!("{end}\nspeed_of_light: 3"),
            vec!["unknown field", "speed_of_light"],
        ),
        (
            end,
            format!("{end}\n{table}"),
            vec!["fracture.tensile_strength", "increasing"],
        ),
        (end, "end_time_s: fast".into(), vec!["end_time_s"]),
    ];
    for (from, to, expect) in cases {
        assert!(
            SMALL_SCENE.contains(from),
            "test set-up: {from:?} not in the scene"
        );
        let e = sim_error(&SMALL_SCENE.replace(from, &to));
        assert!(expect.iter().all(|x| e.contains(x)), "{to:?}: {e}");
    }
}

#[test]
fn every_subcommand_has_help() {
    for sub in [
        "sim", "shot", "verify", "bench", "launch", "node", "validate",
    ] {
        let o = bin().args([sub, "--help"]).output().unwrap();
        assert!(o.status.success());
        let text = String::from_utf8_lossy(&o.stdout);
        assert!(text.len() > 200 && text.contains("Usage"), "{sub}: {text}");
    }
}

#[test]
fn verify_prints_the_table_for_a_case() {
    let o = bin()
        .args(["verify", "--quick", "--only", "two_rarefaction"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains("case")
            && text.contains("tolerance")
            && text.contains("two_rarefaction centre P")
    );
    assert!(
        text.lines().nth(1).unwrap().trim_end().ends_with("yes"),
        "{text}"
    );
}

#[test]
fn every_shipped_scene_parses_and_builds() {
    let root = common::package_root().join("tests/verification");
    let mut n = 0;
    for case in std::fs::read_dir(root).unwrap() {
        let case = case.unwrap().path();
        let text = std::fs::read_to_string(case.join("scene.yaml")).unwrap();
        let scene = droplet_rig::scene::Scene::from_yaml(&text)
            .unwrap_or_else(|e| panic!("{}: {e}", case.display()));
        let (_, p) = scene.build().unwrap();
        assert!(p.len() > 100);
        assert!(
            case.join("expected.yaml").exists() && case.join("NOTE.md").exists(),
            "{}",
            case.display()
        );
        n += 1;
    }
    assert_eq!(n, droplet_rig::verify::CASES.len());
}

#[test]
fn shot_writes_shot_json_and_profiles() {
    let dir = tmp("shot");
    let out = dir.join("out");
    run_ok(&[
        "shot",
        "--fidelity",
        "preview",
        "--end-t-star",
        "1.0",
        "--replicas",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    let shot = read_json(&out.join("shot.json"));
    // Replica 0 is the shot itself; the statistics are of both.
    let rear = &shot["replicas"]["rear_longitudinal_m_s"];
    assert_eq!(shot["replicas"]["count"], 2);
    assert_eq!(rear["values"][0], shot["rear_longitudinal_m_s"]);
    let v: Vec<f64> = (0..2)
        .map(|k| rear["values"][k].as_f64().unwrap())
        .collect();
    assert!((rear["mean"].as_f64().unwrap() - 0.5 * (v[0] + v[1])).abs() < 1e-9);
    assert!((rear["std"].as_f64().unwrap() - (v[0] - v[1]).abs() / 2f64.sqrt()).abs() < 1e-9);
    assert_eq!(shot["spec"]["replica"], 0);
    for key in [
        "front_transverse_m_s",
        "rear_longitudinal_m_s",
        "cavitation",
        "spall",
        "intensity_w_cm2",
        "absorbed_specific_energy_j_kg",
        "e_in0_j_kg",
        "sim_radius_m",
        "particles",
        "wall_s",
        "front_azimuthal",
    ] {
        assert!(!shot[key].is_null(), "shot.json lacks {key}");
    }
    // The seed's cos θ deposition by default, written in its text form.
    assert_eq!(shot["spec"]["polarization"], "ignored");
    // The tensile strength at the simulated droplet's rates by default.
    assert_eq!(shot["spec"]["strength_scale"], "simulated");
    // The continuity density by default (the solver's own default,
    // interior summation, fails at R/dx = 192; docs/numerics.md).
    assert_eq!(shot["spec"]["density"], "continuity");
    // Default pulse: 1.66 mJ, 800 fs, 60 um FWHM -> 7.34e13 W/cm^2.
    assert!((shot["intensity_w_cm2"].as_f64().unwrap() - 7.34e13).abs() < 0.01e13);
    // Absorbed: 0.125 * 3 I tau / (4 * 6980 * 24.5e-6) = 3.22e5 J/kg.
    assert!((shot["absorbed_specific_energy_j_kg"].as_f64().unwrap() - 3.22e5).abs() < 0.01e5);
    let csv = std::fs::read_to_string(out.join("axial_profile_tstar_1.00.csv")).unwrap();
    assert!(csv.starts_with("x_over_r,pressure_pa,velocity_m_s,density_kg_m3\n"));
    assert!(csv.lines().count() > 10);
    assert!(out.join("shell_velocities.csv").exists() && out.join("slice_tstar_1.00.csv").exists());
}

#[test]
fn shot_rejects_energies_outside_the_laser_range_unless_allowed() {
    let dir = tmp("shot_range");
    let st = bin()
        .args(["shot", "--energy-j", "5e-3", "--out", dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!st.status.success());
    let e = String::from_utf8_lossy(&st.stderr);
    assert!(
        e.contains("energy_j") && e.contains("allow-out-of-range") && e.contains("1.66e-3"),
        "{e}"
    );
    let st = bin()
        .args([
            "shot",
            "--energy-j",
            "5e-5",
            "--allow-out-of-range",
            "--fidelity",
            "preview",
            "--end-t-star",
            "0.3",
            "--out",
            dir.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let st = bin()
        .args(["shot", "--sim-radius-m=-1", "--out", dir.to_str().unwrap()])
        .output()
        .unwrap();
    let e = String::from_utf8_lossy(&st.stderr);
    assert!(!st.status.success() && e.contains("sim_radius_m"), "{e}");
}

/// `node NAME --params FILE`: a bad params file or a sequencer without a
/// scan is refused before any DDS traffic, naming the field.
#[test]
fn node_refuses_bad_params_naming_the_field() {
    let dir = tmp("node_params");
    let bad = dir.join("bad.yaml");
    std::fs::write(&bad, "/rig/laser:\n  ros__parameters: {duration_s: 1.0}\n").unwrap();
    let o = bin()
        .args(["node", "laser", "--params", bad.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(
        err.contains("/rig/laser.ros__parameters.duration_s") && err.contains("[1e-14, 1e-10]"),
        "{err}"
    );
    let o = bin()
        .args(["node", "sequencer", "--duration-s", "5"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(
        err.contains("node sequencer needs a scan") && err.contains("/rig/sequencer"),
        "{err}"
    );
}

/// Camera and viewer options out of range are refused before the shot
/// runs, naming the field and the range.
#[test]
fn shot_refuses_bad_camera_and_viewer_options() {
    let dir = tmp("shot_bad_camera");
    for (args, want) in [
        (
            vec!["--camera-delays-s=-1e-9"],
            "`delay_s`: must be in [0e0, 1e-4] s",
        ),
        (
            vec!["--camera-delays-s", "1e-6", "--camera-bit-depth", "12"],
            "`bit_depth`",
        ),
        (
            vec!["--rerun-max-points", "0"],
            "--rerun-max-points must be ≥ 1",
        ),
        (
            vec!["--polarization", "elliptic"],
            "polarization: `elliptic`",
        ),
        (vec!["--polarization", "linear:200"], "[0, 180) degrees"),
        (vec!["--replicas", "65"], "--replicas must be in [1, 64]"),
        (
            vec!["--strength-scale", "real"],
            "[possible values: simulated, experimental]",
        ),
        (
            vec!["--density", "summation"],
            "[possible values: continuity, interior_summation]",
        ),
    ] {
        let o = bin()
            .args([
                "shot",
                "--fidelity",
                "preview",
                "--out",
                dir.to_str().unwrap(),
            ])
            .args(&args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(want), "{args:?}: {err}");
    }
    assert!(!dir.join("shot.json").exists(), "no shot ran");
    let o = bin()
        .args(["contact-sheet", "--delays-s=-1e-6", "--out"])
        .arg(dir.join("sheet.png"))
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("delay_s"));
    let o = bin()
        .args(["contact-sheet", "--hole-gate-m", "0", "--out"])
        .arg(dir.join("sheet.png"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("--hole-gate-m must be in"),
        "{err}"
    );
    assert!(!dir.join("sheet.png").exists());
}

/// `contact-sheet` of 64-px frames with `args` into `out`; it must
/// succeed; its stderr (each row's velocities and late-time events).
fn contact_sheet_stderr(args: &[&str], out: &std::path::Path) -> String {
    let o = bin()
        .arg("contact-sheet")
        .args(args)
        .args(["--frame-px", "64", "--out"])
        .arg(out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(o.status.success(), "{err}");
    err
}

/// `contact-sheet --strength-scale experimental` runs its shots with the
/// 49 µm droplet's strength: the 7.3e13 W/cm² row's rear moves faster
/// than with the default (279 against 195 m/s at preview fidelity, r–z
/// R/dx = 20; the front only 124 against 110).
#[test]
fn contact_sheet_takes_the_strength_scale() {
    let dir = tmp("contact_strength");
    let rear = |scale: &str| {
        let err = contact_sheet_stderr(
            &[
                "--intensities-w-cm2",
                "7.3e13",
                "--delays-s",
                "1e-7",
                "--strength-scale",
                scale,
            ],
            &dir.join(format!("{scale}.png")),
        );
        let v = err
            .split("rear ")
            .nth(1)
            .and_then(|t| t.split(" m/s").next())
            .and_then(|t| t.parse::<f64>().ok());
        v.unwrap_or_else(|| panic!("no rear velocity in {err}"))
    };
    let (sim, exp) = (rear("simulated"), rear("experimental"));
    assert!(exp > 1.2 * sim, "rear {exp} against {sim} m/s");
}

/// `contact-sheet --hole-gate-m` reaches each row's late-time model: the
/// 1.5e13 W/cm² preview shot with the 49 µm droplet's strength (front 12.4
/// m/s in r–z at R/dx = 20) ends as a drop under the default 1 µm gate and breaks up under a
/// 2.5 µm one (the round shell's threshold 9.46 m/s; docs/late_time.md, "The hole
/// gate"), as the row's stderr line says.
#[test]
fn contact_sheet_takes_the_hole_gate() {
    let dir = tmp("contact_gate");
    let events = |gate: &str| {
        let err = contact_sheet_stderr(
            &[
                "--intensities-w-cm2",
                "1.5e13",
                "--strength-scale",
                "experimental",
                "--delays-s",
                "1e-6",
                "--hole-gate-m",
                gate,
            ],
            &dir.join(format!("{gate}.png")),
        );
        err.lines()
            .find_map(|l| l.split("late time: ").nth(1).map(str::to_string))
            .unwrap_or_else(|| panic!("no late-time line in {err}"))
    };
    let default = events("1e-6");
    assert!(default.starts_with("ends as a drop"), "{default}");
    let gated = events("2.5e-6");
    assert!(gated.contains("breaks up at"), "{gated}");
}

/// A rear-view contact sheet of one linearly polarised shot: one frame of
/// the requested size (plus the label margins), and the elliptical
/// section's silhouette, whole inside the frame, is narrower along E (+y,
/// the rear view's columns) than across it: the front rim expands slower
/// in E's plane (docs/shot.md, "Polarisation").
#[test]
fn contact_sheet_draws_the_rear_view_of_a_polarised_shot() {
    let dir = tmp("contact_rear");
    let out = dir.join("sheet.png");
    let o = bin()
        .args([
            "contact-sheet",
            "--view",
            "rear",
            "--polarization",
            "linear",
            "--intensities-w-cm2",
            "7.3e13",
            "--delays-s",
            "5e-7",
            "--frame-px",
            "200",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let dec = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&out).unwrap()));
    let mut reader = dec.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    // LEFT 150 + one frame 200 + gap 6; TOP 40 + 200 + 6.
    assert_eq!((info.width, info.height), (356, 246));
    // The frame's dark pixels (RGB grey < 128): wider than tall.
    let (mut c0, mut c1, mut r0, mut r1) = (u32::MAX, 0, u32::MAX, 0);
    for r in 40..240 {
        for c in 150..350 {
            if buf[((r * info.width + c) * 3) as usize] < 128 {
                (c0, c1, r0, r1) = (c0.min(c), c1.max(c), r0.min(r), r1.max(r));
            }
        }
    }
    assert!(c0 < c1 && r0 < r1, "a silhouette");
    assert!(
        c0 > 150 && c1 < 349 && r0 > 40 && r1 < 239,
        "the silhouette is clipped: columns {c0}..{c1}, rows {r0}..{r1}"
    );
    let (wide, tall) = ((c1 - c0 + 1) as f64, (r1 - r0 + 1) as f64);
    assert!(tall > 1.05 * wide, "{wide} x {tall} px");
}

/// `late-time` renders the µs model from given shell velocities: an 18 m/s
/// shell with contrast 0.7 and E along z throws two jets along ±z
/// (late_time.json), and at 10 µs the rear camera's silhouette (the
/// collapsed drop with its jets) is far taller than wide; a contrast, an
/// angle, a cap, a ring fraction, a thinnest-wall ratio or a diameter out of range is refused by
/// option name and range, writing nothing.
#[test]
fn late_time_renders_the_jets_of_given_shells() {
    let dir = tmp("late_time_jets");
    let j = late_time_json(
        &[
            "--front-transverse-m-s",
            "18",
            "--front-azimuthal-contrast",
            "0.7",
        ],
        &dir,
    );
    let jets = j["late_time"]["jets"].as_array().unwrap();
    assert_eq!(jets.len(), 2);
    let zs: Vec<f64> = jets
        .iter()
        .map(|x| x["direction_yz"][1].as_f64().unwrap())
        .collect();
    assert!(zs.iter().all(|z| (z.abs() - 1.0).abs() < 1e-9), "{zs:?}");
    assert!(zs[0] * zs[1] < 0.0);
    let rear = j["images"]
        .as_array()
        .unwrap()
        .iter()
        .find(|i| i["camera"] == "rear")
        .unwrap();
    assert!(std::path::Path::new(rear["file"].as_str().unwrap()).exists());
    let (w, h) = (
        rear["silhouette_px"][0].as_f64().unwrap(),
        rear["silhouette_px"][1].as_f64().unwrap(),
    );
    assert!(h > 1.5 * w, "{w} x {h} px");

    // Opposite rim contrasts: the ℓ = 3 lobes' four jets, the rear pair
    // along E (z here) and the front pair across it, 54.7° from the axis.
    let j = late_time_json(
        &[
            "--front-transverse-m-s",
            "15",
            "--rear-longitudinal-m-s",
            "15",
            "--front-azimuthal-contrast",
            "-0.7",
            "--rear-azimuthal-contrast",
            "0.7",
        ],
        &dir.join("cross"),
    );
    assert_eq!(j["late_time"]["rear_transverse_contrast"], 0.7);
    assert!(j["late_time"]["l3_lobe_nonlinear_s"].as_f64().is_some());
    let jets = j["late_time"]["jets"].as_array().unwrap();
    assert_eq!(jets.len(), 4);
    for jet in jets {
        let d: Vec<f64> = (0..3)
            .map(|k| jet["direction"][k].as_f64().unwrap())
            .collect();
        assert!((d[0].abs() - 1.0 / 3f64.sqrt()).abs() < 1e-9, "{d:?}");
        // Rear (x > 0) along E = z, front across it (y).
        let off_plane = if d[0] > 0.0 { d[1] } else { d[2] };
        assert!(off_plane.abs() < 1e-9, "{d:?}");
    }

    let bad = dir.join("bad");
    for (opt, value, want) in [
        (
            "--front-azimuthal-contrast",
            "2",
            "--front-azimuthal-contrast",
        ),
        (
            "--rear-azimuthal-contrast",
            "-1.5",
            "--rear-azimuthal-contrast",
        ),
        ("--e-field-angle-deg", "180", "[0, 180) deg"),
        ("--rear-cap-half-angle-deg", "95", "[0, 90] deg"),
        ("--ring-mass-fraction", "1.5", "--ring-mass-fraction"),
        (
            "--rear-thinnest-wall-ratio",
            "2.5",
            "--rear-thinnest-wall-ratio",
        ),
        ("--diameter-m", "0", "[1e-6, 1e-3] m"),
        (
            "--hole-gate-m",
            "2e-5",
            "--hole-gate-m must be in [7.5e-8, 1e-5] m",
        ),
    ] {
        let o = bin()
            .args(["late-time", "--front-transverse-m-s", "18", opt, value])
            .args(["--camera-delays-s", "1e-6", "--out"])
            .arg(&bad)
            .output()
            .unwrap();
        assert!(!o.status.success());
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(want), "{err}");
        assert!(!bad.exists());
    }
}

/// `late-time --rear-thinnest-wall-ratio/--front-thinnest-wall-ratio`: a
/// round 12 m/s shell collapses whole with a uniform wall (mean wall 1.8
/// µm at the most expansion). With `--frozen-walls` and the rear half's
/// thinnest wall half the mean (0.9 µm, under the 1 µm gate) the rear half
/// breaks alone, and with both halves' the whole shell breaks. With the
/// walls evolving (the default) the thin rear pole lags and its wall
/// thickens past the gate: nothing breaks, and late_time.json says which.
/// A hole gate of 2.5 µm (`--hole-gate-m`, threshold 9.46 m/s) breaks the
/// uniform shell, both halves at once before it collapses.
#[test]
fn late_time_breaks_each_half_at_its_thinnest_wall() {
    let dir = tmp("late_time_thin_wall");
    let round = [
        "--front-transverse-m-s",
        "12",
        "--rear-longitudinal-m-s",
        "12",
    ];
    let run = |extra: &[&str], name: &str| {
        late_time_json(&[&round[..], extra].concat(), &dir.join(name))["late_time"].clone()
    };
    let uniform = run(&[], "uniform");
    assert_eq!(uniform["thinnest_walls"]["rear"], 1.0);
    assert_eq!(uniform["hole_gate_m"], 1e-6);
    assert!(uniform["breakup_time_s"].is_null() && uniform["half_breakup"].is_null());
    let gated = run(&["--hole-gate-m", "2.5e-6"], "gated");
    assert_eq!(gated["hole_gate_m"], 2.5e-6);
    let tb = gated["breakup_time_s"]
        .as_f64()
        .expect("breaks under a 2.5 µm gate");
    assert!(gated["half_breakup"].is_null());
    assert!(
        tb > 1e-6 && tb < gated["collapse_time_s"].as_f64().unwrap(),
        "{tb}"
    );
    let rear = run(
        &["--rear-thinnest-wall-ratio", "0.5", "--frozen-walls"],
        "rear",
    );
    assert_eq!(rear["thinnest_walls"]["rear"], 0.5);
    assert_eq!(rear["walls_evolve"], false);
    assert_eq!(rear["half_breakup"]["half"], "Rear");
    let pole = &rear["half_breakup"]["pole"];
    assert!(pole["lag_over_r"].is_null() && pole["thinnest_wall_ratio"] == 0.5);
    assert!(rear["breakup_time_s"].is_null());
    let both = run(
        &[
            "--rear-thinnest-wall-ratio",
            "0.5",
            "--front-thinnest-wall-ratio",
            "0.5",
            "--frozen-walls",
        ],
        "both",
    );
    let tb = both["breakup_time_s"].as_f64().unwrap();
    assert!(tb < both["collapse_time_s"].as_f64().unwrap());
    assert!(both["half_breakup"].is_null());
    let evolving = run(&["--rear-thinnest-wall-ratio", "0.5"], "evolving");
    assert_eq!(evolving["walls_evolve"], true);
    assert!(
        evolving["half_breakup"].is_null() && evolving["breakup_time_s"].is_null(),
        "{evolving}"
    );
}

/// `validate --replicas 2` (preview, one Fig. 9 point): the velocity rows
/// and the Fig. 9 point are the means over two replicas with their
/// standard deviations, the same numbers `shot --replicas 2` gives for
/// that shot; the pressure rows are single runs; fig9.csv carries the
/// spread; `--replicas 17` is refused by name. Both run with the
/// strength at the 49 µm droplet's rates and interior-summation density,
/// so the equality also shows that
/// `validate --strength-scale` and `--density` reach the Fig. 9 shots.
#[test]
fn validate_reports_the_velocities_over_replicas() {
    let dir = tmp("validate_replicas");
    let (val, shot) = (dir.join("val"), dir.join("shot"));
    run_ok(&[
        "validate",
        "--fidelity",
        "preview",
        "--intensities-w-cm2",
        "7.3e13",
        "--replicas",
        "2",
        "--strength-scale",
        "experimental",
        "--density",
        "interior_summation",
        "--out",
        val.to_str().unwrap(),
    ]);
    run_ok(&[
        "shot",
        "--fidelity",
        "preview",
        "--intensity-w-cm2",
        "7.3e13",
        "--allow-out-of-range",
        "--no-rerun",
        "--replicas",
        "2",
        "--strength-scale",
        "experimental",
        "--density",
        "interior_summation",
        "--out",
        shot.to_str().unwrap(),
    ]);
    let v = read_json(&val.join("validation.json"));
    let s = read_json(&shot.join("shot.json"));
    let point = &v["fig9"][0];
    assert_eq!(point["replicas"], 2);
    assert_eq!(v["fig9_strength_scale"], "experimental");
    assert_eq!(v["density"], "interior_summation");
    assert_eq!(s["spec"]["density"], "interior_summation");
    for (p, key) in [
        ("front", "front_transverse_m_s"),
        ("rear", "rear_longitudinal_m_s"),
    ] {
        // Both through `stats::Running`, copied through JSON.
        common::assert_close(&point[key], &s["replicas"][key]["mean"]);
        common::assert_close(&point[format!("{p}_std_m_s")], &s["replicas"][key]["std"]);
    }
    let rows = v["comparisons"].as_array().unwrap();
    let rear_row = rows
        .iter()
        .find(|r| r["case"] == "Fig. 9 at 7.3e13 W/cm^2" && r["seed"] == 500.0)
        .unwrap();
    let rear = &s["replicas"]["rear_longitudinal_m_s"];
    common::assert_close(&rear_row["simulated"], &rear["mean"]);
    common::assert_close(&rear_row["simulated_std"], &rear["std"]);
    assert_eq!(rear_row["replicas"], 2);
    let pressure = rows.iter().find(|r| r["seed"] == 30.0).unwrap();
    assert_eq!(
        (&pressure["replicas"], &pressure["simulated_std"]),
        (&1.into(), &0.0.into())
    );
    let csv = std::fs::read_to_string(val.join("fig9.csv")).unwrap();
    assert!(csv.starts_with("intensity_w_cm2,front_transverse_m_s,rear_longitudinal_m_s,converged,front_std_m_s,rear_std_m_s,replicas\n"));
    let o = bin()
        .args(["validate", "--replicas", "17", "--out"])
        .arg(dir.join("bad"))
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--replicas must be in [1, 16]"));
    assert!(!dir.join("bad").exists());
    let o = bin()
        .args(["validate", "--density", "summation", "--out"])
        .arg(dir.join("bad"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success()
            && err.contains("--density")
            && err.contains("[possible values: continuity, interior_summation]"),
        "{err}"
    );
    assert!(!dir.join("bad").exists());
}

/// The geometry and resolution options refuse bad values before any
/// shot runs, naming the option or field and what is allowed: an unknown
/// geometry, an R/dx outside [4, 400], and r–z with a linearly polarised
/// pulse (not symmetric about the laser axis).
#[test]
fn shot_refuses_a_bad_geometry_or_resolution_by_name() {
    let dir = tmp("bad_geometry");
    for (args, want) in [
        (
            vec!["--geometry", "half"],
            vec!["--geometry", "axisymmetric, quarter, full"],
        ),
        (
            vec!["--particles-per-radius", "3"],
            vec!["particles_per_radius", "[4, 400]", "got 3"],
        ),
        (
            vec!["--geometry", "axisymmetric", "--polarization", "linear"],
            vec!["symmetry", "linearly polarised", "quarter or full"],
        ),
    ] {
        let o = bin()
            .arg("shot")
            .args(&args)
            .args(["--no-rerun", "--out"])
            .arg(&dir)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{args:?}: {err}");
        for w in want {
            assert!(err.contains(w), "{args:?}: want {w:?} in {err}");
        }
        assert!(!dir.join("shot.json").exists(), "{args:?}");
    }
}

/// `validate --resolutions` runs the validation at each R/dx: every
/// quantity's series has one value per resolution, coarse to fine, the
/// Fig. 9 rear at R/dx = 20 is `shot --particles-per-radius 20`'s (the
/// same shot), the table, the CSV and the PNG are written; an R/dx out of
/// [4, 400] is refused by name before anything runs.
#[test]
fn validate_resolutions_runs_the_convergence_study() {
    let dir = tmp("convergence");
    let (conv, shot) = (dir.join("conv"), dir.join("shot"));
    let o = run_ok(&[
        "validate",
        "--resolutions",
        "16,12,20",
        "--intensities-w-cm2",
        "7.3e13",
        "--out",
        conv.to_str().unwrap(),
    ]);
    let table = String::from_utf8_lossy(&o.stdout);
    assert!(table.contains("converged ± unc."), "{table}");
    run_ok(&[
        "shot",
        "--particles-per-radius",
        "20",
        "--intensity-w-cm2",
        "7.3e13",
        "--no-rerun",
        "--out",
        shot.to_str().unwrap(),
    ]);
    let c = read_json(&conv.join("convergence.json"));
    let s = read_json(&shot.join("shot.json"));
    assert_eq!(s["spec"]["symmetry"], "axisymmetric");
    let series = c["series"].as_array().unwrap();
    assert!(series.len() >= 10, "{}", series.len());
    for q in series {
        assert_eq!(
            q["particles_per_radius"],
            serde_json::json!([12.0, 16.0, 20.0]),
            "{q}"
        );
        assert_eq!(q["values"].as_array().unwrap().len(), 3, "{q}");
    }
    let rear = series
        .iter()
        .find(|q| q["case"] == "Fig. 9 at 7.3e13 W/cm^2" && q["seed"] == 500.0)
        .unwrap();
    common::assert_close(&rear["values"][2], &s["rear_longitudinal_m_s"]);
    let csv = std::fs::read_to_string(conv.join("convergence.csv")).unwrap();
    assert!(csv.starts_with(
        "case,quantity,seed,particles_per_radius,value,std,order,converged,uncertainty\n"
    ));
    assert!(conv.join("convergence.png").metadata().unwrap().len() > 10_000);
    let o = bin()
        .args(["validate", "--resolutions", "32,2", "--out"])
        .arg(dir.join("bad"))
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--resolutions") && err.contains("[4, 400]") && err.contains("got 2"),
        "{err}"
    );
    assert!(!dir.join("bad").exists());
}

/// `contact-sheet` keeps the laser's range as `shot` does: a row outside
/// 0.08–1.66 mJ on target (1e16 W/cm², or 1e9) is refused before any shot
/// runs, naming the option, the row and the range, and no PNG is written;
/// `--allow-out-of-range` runs it.
#[test]
fn contact_sheet_keeps_the_lasers_range() {
    let dir = tmp("sheet_range");
    let png = dir.join("sheet.png");
    for rows in ["1.1e13,1e16", "1e9"] {
        let o = bin()
            .args(["contact-sheet", "--intensities-w-cm2", rows, "--out"])
            .arg(&png)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{rows}: {err}");
        assert!(
            err.contains("--intensities-w-cm2")
                && err.contains("energy_j")
                && err.contains("[8e-5, 1.66e-3] J"),
            "{rows}: {err}"
        );
        assert!(!png.exists(), "{rows}: no shot may run");
    }
    let err = contact_sheet_stderr(
        &[
            "--intensities-w-cm2",
            "1e9",
            "--delays-s",
            "1e-6",
            "--allow-out-of-range",
        ],
        &png,
    );
    assert!(png.exists(), "{err}");
}

/// Refusals name what the user gave: a negative `--intensity-w-cm2` is the
/// intensity's (not `energy_j`); a `--pixel-m` out of range is its own
/// (not `magnification`); `late-time` takes a negative velocity in either
/// form and refuses it with its range instead of an "unexpected argument"
/// or a silent 0; a bad `--heating-depth` lists the word `--help` gives.
/// `--run-id` beyond what a uint64 shot id can hold is refused by name,
/// with the range, before any DDS participant is made; `launch.run_id`
/// likewise.
#[test]
fn a_run_id_out_of_range_is_refused_by_name() {
    for cmd in [&["launch"][..], &["node", "laser"][..]] {
        let o = bin()
            .args(cmd)
            .args(["--run-id", "18446744073709", "--duration-s", "1"])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            !o.status.success() && err.contains("--run-id") && err.contains("[0, 18446744073708]"),
            "{cmd:?}: {err}"
        );
        assert!(
            !err.contains("rig up"),
            "refused before the rig starts: {err}"
        );
    }
    let dir = tmp("run_id");
    let cfg = dir.join("rig.yaml");
    std::fs::write(&cfg, "launch: {run_id: 18446744073709}\n").unwrap();
    let o = bin().arg("launch").arg(&cfg).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("launch.run_id"),
        "{err}"
    );
}

#[test]
fn refusals_name_the_option_the_user_gave() {
    let dir = tmp("named_refusals");
    let out = |args: &[&str]| {
        let o = bin().args(args).output().unwrap();
        (
            o.status.success(),
            String::from_utf8_lossy(&o.stderr).to_string(),
        )
    };
    let (ok, err) = out(&[
        "shot",
        "--intensity-w-cm2=-1e13",
        "--fidelity",
        "preview",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        !ok && err.contains("intensity_w_cm2") && !err.contains("energy_j"),
        "{err}"
    );
    let png = dir.join("sheet.png");
    let (ok, err) = out(&[
        "contact-sheet",
        "--pixel-m",
        "1e-12",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(
        !ok && err.contains("--pixel-m") && err.contains("[5e-9, 5e-4] m"),
        "{err}"
    );
    assert!(!err.contains("magnification"), "{err}");
    for v in [
        ["--front-transverse-m-s", "-50"],
        ["--front-transverse-m-s=-50", ""],
    ] {
        let mut args = vec![
            "late-time",
            "--camera-delays-s",
            "1e-6",
            "--out",
            dir.to_str().unwrap(),
        ];
        args.extend(v.iter().filter(|s| !s.is_empty()));
        let (ok, err) = out(&args);
        assert!(
            !ok && err.contains("--front-transverse-m-s must be in [0, 1e4] m/s (got -50)"),
            "{v:?}: {err}"
        );
    }
    let (ok, err) = out(&[
        "shot",
        "--heating-depth",
        "bogus",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("`fresh`"), "{err}");
    assert!(!dir.join("shot.json").exists() && !png.exists());
}

/// Where a command will write is checked before it runs: `sim` whose
/// `summary.json` is taken by a folder, `contact-sheet --out` naming a
/// folder and `late-time --out` naming a file are refused at once, naming
/// the path, and nothing is computed or written.
#[test]
fn output_paths_are_checked_before_the_run() {
    let dir = tmp("out_paths");
    let sim_out = dir.join("sim");
    std::fs::create_dir_all(sim_out.join("summary.json")).unwrap();
    let scene = common::package_root().join("tests/verification/sod/scene.yaml");
    let o = bin()
        .arg("sim")
        .arg(&scene)
        .arg("--out")
        .arg(&sim_out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{err}");
    assert!(
        err.contains("summary.json") && err.contains("is a folder"),
        "{err}"
    );
    assert!(
        !sim_out.join("particles.csv").exists(),
        "the run must not start"
    );
    let o = bin()
        .args(["contact-sheet", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains(dir.to_str().unwrap()) && err.contains("is a folder"),
        "{err}"
    );
    let file = dir.join("taken");
    std::fs::write(&file, b"x").unwrap();
    let o = bin()
        .args([
            "late-time",
            "--front-transverse-m-s",
            "20",
            "--camera-delays-s",
            "1e-6",
            "--out",
        ])
        .arg(&file)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("taken") && err.contains("is a file"),
        "{err}"
    );
    assert_eq!(std::fs::read(&file).unwrap(), b"x");
}

/// A run in which the EOS guards fire says so: tin slabs colliding at
/// ±15 km/s (η past the compression clamp) exit 0 but warn on stderr with
/// the count and the first step, and `summary.json` carries both; the
/// ±500 m/s verification impact fires none and prints no warning.
#[test]
fn eos_guard_hits_are_reported() {
    let dir = tmp("guards");
    let base = std::fs::read_to_string(
        common::package_root().join("tests/verification/tin_impact/scene.yaml"),
    )
    .unwrap();
    let hard = base
        .replace("500.0, 0, 0", "15000.0, 0, 0")
        .replace("spacing_m: 2.5e-7", "spacing_m: 1.0e-6")
        .replace("end_time_s: 1.2e-8", "end_time_s: 2.0e-9")
        .replace(
            "output_times_s: [4.0e-9, 6.0e-9, 8.0e-9, 1.0e-8]",
            "output_times_s: []",
        );
    let soft = base
        .replace("spacing_m: 2.5e-7", "spacing_m: 1.0e-6")
        .replace(
            "output_times_s: [4.0e-9, 6.0e-9, 8.0e-9, 1.0e-8]",
            "output_times_s: []",
        );
    for (name, scene, fires) in [("hard", hard, true), ("soft", soft, false)] {
        let (path, out) = (dir.join(format!("{name}.yaml")), dir.join(name));
        std::fs::write(&path, scene).unwrap();
        let o = bin()
            .arg("sim")
            .arg(&path)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(o.status.success(), "{name}: {err}");
        let s: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap())
                .unwrap();
        let hits = s["eos_guard_hits"].as_u64().unwrap();
        if fires {
            let first = s["eos_guard_first_step"].as_u64().expect("the first step");
            assert!(hits > 1000, "{s}");
            assert!(
                err.contains(&format!(
                    "active in {hits} evaluations, first at step {first}"
                )),
                "{err}"
            );
        } else {
            assert_eq!(
                (hits, s["eos_guard_first_step"].is_null()),
                (0, true),
                "{s}"
            );
            assert!(!err.contains("warning"), "{err}");
        }
    }
}

/// A shot whose solver stops (0.1 J, 60 times the laser's range, run to
/// t* = 50 in the 3D quarter: a particle leaves the domain at t* ≈ 41)
/// exits non-zero and still writes `shot.json`: the reason, the step, and
/// the shell velocities and profiles of every profile time it reached (all
/// eight, t* = 0.25 to 5). In r–z (the default) the same shot runs as
/// far, to t* ≈ 32 where a particle leaves the domain, within seconds
/// (before the axis work weight of `sph::rates` a ring was crushed onto
/// the axis at t* ≈ 0.15 and the run crawled on at 1e-7 of its first time
/// step; the droplet's time-step floor now stops such a run). With
/// `--density interior_summation` it runs as far too, thanks to the guard
/// rule: a ring crushed past the Hugoniot clamp (η > 0.6) goes over to
/// continuity; without it a ring behind the pole reached ρ ≈ 4 ρ0, where
/// the Γ-constant Mie–Grüneisen cold pressure is negative, and the run
/// stopped on the time-step floor at t* = 0.11 (docs/numerics.md,
/// "Density").
#[test]
fn a_stopped_shot_writes_what_it_measured() {
    // The 0.1 J shot to t* = 50 with `extra` options: its stderr and the
    // `stopped` record of its shot.json; it must fail.
    let stopped = |name: &str, extra: &[&str]| {
        let dir = tmp(name);
        let o = bin()
            .args(["shot", "--fidelity", "preview", "--allow-out-of-range"])
            .args(["--energy-j", "0.1", "--end-t-star", "50", "--no-rerun"])
            .args(extra)
            .arg("--out")
            .arg(&dir)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr).to_string();
        assert!(!o.status.success(), "{err}");
        let j: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("shot.json")).unwrap()).unwrap();
        let st = j["stopped"].clone();
        assert!(
            st["reason"].as_str().unwrap().contains("left the domain"),
            "{st}"
        );
        (err, st)
    };
    let started = std::time::Instant::now();
    let (err, st) = stopped("stopped_shot_rz", &[]);
    assert!(started.elapsed().as_secs() < 60, "{err}");
    assert!(st["t_star"].as_f64().unwrap() > 5.0, "{st}");
    assert_eq!(st["shell_history"].as_array().unwrap().len(), 8, "{st}");
    assert_eq!(st["spec"]["symmetry"], "axisymmetric", "{st}");
    let (_, st) = stopped(
        "stopped_shot_rz_summed",
        &["--density", "interior_summation"],
    );
    assert!(st["t_star"].as_f64().unwrap() > 5.0, "{st}");
    assert_eq!(st["spec"]["density"], "interior_summation", "{st}");
    let (err, st) = stopped("stopped_shot", &["--geometry", "quarter"]);
    assert!(
        err.contains("the solver stopped at t*") && err.contains("shot.json"),
        "{err}"
    );
    assert!(st["step"].as_u64().unwrap() > 100, "{st}");
    let t = st["t_star"].as_f64().unwrap();
    assert!(t > 5.0 && t < 50.0, "{st}");
    assert_eq!(st["shell_history"].as_array().unwrap().len(), 8, "{st}");
    assert_eq!(st["profiles"].as_array().unwrap().len(), 8);
    assert!(
        st["shell_history"][7]["front_transverse_m_s"]
            .as_f64()
            .unwrap()
            > 0.0
    );
}

/// Scenes that cannot be run are refused before anything is made: a 1 m
/// sphere at 10 µm spacing (4e15 particles) with the count and the
/// memory, overlapping regions and a region outside `domain` naming the
/// regions, and an end time of 1e300 s with the steps it would take.
#[test]
fn scenes_beyond_the_machine_are_refused_before_the_run() {
    let dir = tmp("scene_budget");
    let sod =
        std::fs::read_to_string(common::package_root().join("tests/verification/sod/scene.yaml"))
            .unwrap();
    let run = |name: &str, text: &str| {
        let path = dir.join(format!("{name}.yaml"));
        std::fs::write(&path, text).unwrap();
        let o = bin()
            .arg("sim")
            .arg(&path)
            .arg("--out")
            .arg(dir.join(name))
            .output()
            .unwrap();
        assert!(!o.status.success(), "{name} ran");
        assert!(
            !dir.join(name).join("particles.csv").exists(),
            "{name} wrote particles"
        );
        String::from_utf8_lossy(&o.stderr).to_string()
    };
    let ball = "name: ball\ndimension: 3\nmaterials:\n  gas: {ideal_gas: {gamma: 1.4}}\nregions:\n  - material: gas\n    shape: {sphere: {centre_m: [0, 0, 0], radius_m: 1.0}}\n    spacing_m: 1.0e-5\n    density_kg_m3: 1.0\n    pressure_pa: 1.0e5\nend_time_s: 1.0e-3\n";
    let e = run("ball", ball);
    assert!(
        e.contains("4.189e15 particles") && e.contains("GB") && e.contains("--max-particles"),
        "{e}"
    );
    let over = sod.replacen("max_m: [0.0, 0, 0]", "max_m: [0.1, 0, 0]", 1);
    assert_ne!(over, sod, "the left region ends at x = 0");
    let e = run("overlap", &over);
    assert!(
        e.contains("regions[1] (right) overlaps regions[0] (left)"),
        "{e}"
    );
    let outside = sod.replace("max: [0.5, 0, 0]}", "max: [0.4, 0, 0]}");
    assert_ne!(outside, sod);
    let e = run("outside", &outside);
    assert!(
        e.contains("regions[1] (right) reaches outside `domain`"),
        "{e}"
    );
    let forever = sod.replace("end_time_s: 0.15", "end_time_s: 1.0e300");
    assert_ne!(forever, sod);
    let e = run("forever", &forever);
    assert!(
        e.contains("end_time_s = 1e300 s") && e.contains("--max-steps"),
        "{e}"
    );
}

/// `sim --max-particles` and `--max-steps` take only finite numbers > 0,
/// refused by name before the scene is read; an unknown
/// `DROPLET_RIG_LOG` is said on stderr (with the levels) and the command
/// still runs.
#[test]
fn sim_limits_and_the_log_level_are_checked() {
    let dir = tmp("sim_limits");
    let scene = common::package_root().join("tests/verification/sod/scene.yaml");
    for (option, v) in [
        ("--max-particles", "0"),
        ("--max-steps", "-5"),
        ("--max-steps", "nan"),
    ] {
        let o = bin()
            .arg("sim")
            .arg(&scene)
            .args([option, v, "--out"])
            .arg(dir.join("out"))
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{option} {v}: {err}");
        assert!(
            err.contains(&format!("{option} must be a finite number > 0")),
            "{err}"
        );
    }
    let o = bin()
        .env("DROPLET_RIG_LOG", "loud")
        .arg("--help")
        .output()
        .unwrap();
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("DROPLET_RIG_LOG=loud is not one of"));
}

/// `shot --density continuity` runs the shot's solver with the continuity
/// density and says so in `shot.json` and the summary; it is a different
/// shot (the r–z preview shot to t* = 3: front 102.1 m/s with interior
/// summation, 96.6 with continuity).
#[test]
fn shot_takes_the_density_model() {
    let run = |density: &str| {
        let dir = tmp(&format!("density_{density}"));
        let o = run_ok(&[
            "shot",
            "--fidelity",
            "preview",
            "--end-t-star",
            "3",
            "--no-rerun",
            "--density",
            density,
            "--out",
            dir.to_str().unwrap(),
        ]);
        let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(summary["density"], density, "{summary}");
        let shot: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("shot.json")).unwrap()).unwrap();
        assert_eq!(shot["spec"]["density"], density);
        shot["front_transverse_m_s"].as_f64().unwrap()
    };
    let (summed, continuity) = (run("interior_summation"), run("continuity"));
    assert!(
        (summed - continuity).abs() > 1e-3 * summed,
        "{summed} {continuity} m/s"
    );
}
