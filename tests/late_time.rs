//! The late-time droplet from SPH shots: the spalled rear cap that shapes
//! the rear shell (seed §3, Figs. 3B–G) narrows as the intensity falls and
//! is gone below the spall threshold, and the late-time model built from
//! each shot carries it.

use droplet_rig::droplet::setup::Symmetry;
use droplet_rig::droplet::shot::{
    Fidelity, LaserInput, ShotDensity, ShotResult, ShotSpec, StrengthScale, run_shot,
};
use droplet_rig::late_time::late_time_model;
use droplet_rig::late_time::{Half, LateTimeBody, LateTimeModel};

/// A 3D-quarter preview shot at intensity `i` (W/cm²) to t* = 4, past the
/// shock's reflection at the rear (t* ≈ 2) and the spall. The trends these
/// tests state were measured in the 3D quarter at R/dx = 12 and 32
/// (docs/notebook.md, docs/validation.md); the r–z shot's are in the
/// convergence study (docs/validation.md, "Convergence").
fn shot(i: f64) -> ShotResult {
    run_shot(
        &ShotSpec {
            laser: LaserInput::IntensityWCm2(i),
            fidelity: Fidelity::Preview,
            symmetry: Symmetry::Quarter,
            end_t_star: 4.0,
            allow_out_of_range: true,
            ..ShotSpec::default()
        },
        &mut |_: f64| {},
    )
    .unwrap()
}

/// The same late-time model with a uniform wall (both halves' thinnest
/// wall the mean).
fn uniform_wall(m: &LateTimeModel) -> LateTimeModel {
    LateTimeModel::new(m.params().clone().with_thinnest_wall(1.0))
}

/// A fine 3D-quarter (R/dx = 32) shot at intensity `i` (W/cm²) to t* = 5,
/// with the continuity density (the shot's default, named here because
/// the trends below were measured and documented with it,
/// docs/late_time.md). With interior summation the same shots cross two
/// of the bounds (3e13: rear κ 0.684 against < 0.65; with the 49 µm
/// droplet's strength drive/crack 0.506 against < 0.5), and in r–z at
/// R/dx = 64 the picture differs more (the 1.5e13 rear spalls;
/// docs/late_time.md, "With interior summation").
fn fine_shot(i: f64, strength_scale: StrengthScale) -> ShotResult {
    run_shot(
        &ShotSpec {
            laser: LaserInput::IntensityWCm2(i),
            fidelity: Fidelity::Fine,
            symmetry: Symmetry::Quarter,
            allow_out_of_range: true,
            strength_scale,
            density: ShotDensity::Continuity,
            ..ShotSpec::default()
        },
        &mut |_: f64| {},
    )
    .unwrap()
}

/// At R/dx = 12: the cap is about 30° at 7.3e13 W/cm², about 5° at 4e13,
/// and there is no spall at 3e13 (the seed's rear shell survives down to
/// 1.5e13; docs/late_time.md states the difference).
#[test]
fn the_spalled_rear_cap_narrows_with_intensity_and_vanishes_without_spall() {
    let high = shot(7.3e13);
    let mid = shot(4e13);
    let low = shot(3e13);
    let cap = |r: &ShotResult| r.spall.cap_half_angle_rad.map(f64::to_degrees);
    let (ch, cm) = (
        cap(&high).expect("spall at 7.3e13"),
        cap(&mid).expect("spall at 4e13"),
    );
    assert!(ch > 20.0, "7.3e13: cap {ch} deg");
    assert!(
        cm < 0.5 * ch,
        "4e13: cap {cm} deg against {ch} deg at 7.3e13"
    );
    assert!(!low.spall.detected && cap(&low).is_none(), "3e13: no spall");
    // The model of the unspalled shot has no rear shell: its rear half
    // stays within R0 (a shell whose rear keeps R0, or the drop itself).
    let r0 = 0.5 * low.spec.droplet_diameter_m;
    let m = late_time_model(&low);
    let rear = match m.body_at(2e-6) {
        LateTimeBody::Shell { rear_m, .. } => rear_m,
        LateTimeBody::Collapsed { radius_m, .. } => radius_m,
        LateTimeBody::Fragments(_) => panic!("3e13: fragments at 2 us"),
    };
    assert!(rear <= r0 * (1.0 + 1e-12), "rear {rear} m");
    assert_eq!(m.rear_shape(2e-6), 1.0);
    // The spalled shots' models carry their caps (the shape itself depends
    // on the shells' velocities, tested in late_time): the cap
    // that drives the rear shell, else (a rear slower than the front, as
    // in these preview shots) the cracked cap.
    for r in [&high, &mid] {
        assert!(r.front_transverse_m_s > r.rear_longitudinal_m_s);
        assert_eq!(r.spall.drive_half_angle_rad, None);
        assert_eq!(
            late_time_model(r).params().rear_cap_half_angle_rad,
            r.spall.cap_half_angle_rad
        );
    }
}

/// A linearly polarised preview shot at 7.3e13 W/cm²: the front rim
/// expands slower in the plane of the E field, where Fresnel p absorption
/// heats its skin most and the skin's recoil pushes it in (the thrown-off
/// skin itself is not counted), while the seed's cos θ and circular light
/// leave it round. The rear rim, just behind the equator, expands faster
/// along E (the opposite sign: the cruciform of the ℓ = 2 and ℓ = 3
/// lobes). E along z is the E-along-y shot turned by 90° about the laser
/// axis (end state included). The contrasts and the angle reach the rig's
/// `ShellVelocities` and the cameras' late-time model: the rear view's
/// silhouette is narrower along E.
#[test]
fn linear_polarisation_makes_the_front_rim_elliptical_across_e() {
    use droplet_rig::droplet::shot::Polarization;
    use droplet_rig::interface::convert::shells_msg;
    use droplet_rig::render::analysis::extents;
    use droplet_rig::render::{ShadowgraphCamera, render};
    let run = |p: Polarization| {
        run_shot(
            &ShotSpec {
                laser: LaserInput::IntensityWCm2(7.3e13),
                fidelity: Fidelity::Preview,
                end_t_star: 4.0,
                allow_out_of_range: true,
                polarization: p,
                ..ShotSpec::default()
            }
            .with_simplest_symmetry(),
            &mut |_: f64| {},
        )
        .unwrap()
    };
    let e_y = run(Polarization::Linear {
        e_field_angle_deg: 0.0,
    });
    let e_z = run(Polarization::Linear {
        e_field_angle_deg: 90.0,
    });
    let (cy, cz) = (e_y.front_azimuthal.contrast, e_z.front_azimuthal.contrast);
    assert!(
        cy < -0.05,
        "E along y: contrast {cy} ({:?})",
        e_y.front_azimuthal
    );
    assert_eq!(cy, cz, "E along y {cy}, along z {cz}");
    // The rear rim, just behind the equator, the other way round: faster
    // along E (the cruciform's rear arms).
    let (ry, rz) = (e_y.rear_azimuthal.contrast, e_z.rear_azimuthal.contrast);
    assert!(
        ry > 0.05,
        "E along y: rear contrast {ry} ({:?})",
        e_y.rear_azimuthal
    );
    assert_eq!(ry, rz);
    assert_eq!(e_y.final_state.len(), e_z.final_state.len());
    for ((p, _), (q, _)) in e_y.final_state.iter().zip(&e_z.final_state) {
        // (x, y, z) turned by 90° about x: (x, −z, y).
        assert!((*q - glam::DVec3::new(p.x, -p.z, p.y)).length() < 1e-12 * p.length().max(1e-9));
    }
    for p in [Polarization::Ignored, Polarization::Circular] {
        let r = run(p);
        let (c, c_rear) = (r.front_azimuthal.contrast, r.rear_azimuthal.contrast);
        assert!(
            c.abs() < 1e-9 && c_rear.abs() < 1e-9,
            "{p:?}: contrasts {c} {c_rear}"
        );
    }
    let aspect = |r: &ShotResult| {
        let sv = shells_msg(0.0, 1, r);
        assert_eq!(sv.front_azimuthal_contrast, r.front_azimuthal.contrast);
        assert_eq!(sv.rear_azimuthal_contrast, r.rear_azimuthal.contrast);
        let m = late_time_model(r);
        let cam = ShadowgraphCamera {
            width: 512,
            height: 512,
            ..ShadowgraphCamera::rear(5e-7)
        };
        let e = extents(&render(&cam, &m).unwrap()).unwrap();
        // Whole inside the 256 µm field (0.5 µm per pixel).
        assert!(e.horizontal_px < 500.0 && e.vertical_px < 500.0, "{e:?}");
        e.horizontal_px / e.vertical_px // columns along +y, rows along +z
    };
    let (ay, az) = (aspect(&e_y), aspect(&e_z));
    assert!(ay < 1.0 / 1.05 && az > 1.05, "aspect E∥y {ay}, E∥z {az}");
}

/// The seed's rear-shell trend at the finest fidelity the suite affords
/// (R/dx = 32, about 1 + 2 minutes here): at 3e13 W/cm² the rear still
/// spalls and runs ahead of the front, as the seed measures at every
/// intensity, and its late-time rear half has left the elongated
/// ellipsoid (κ < 0.65 at 2 µs with the 20° cap that drives the rear;
/// 0.72 with the 30° cracked cap; docs/notebook.md gives
/// the figures and how they moved when the hot skin stopped holding
/// tension past the spinodal); at 1.5e13 nothing spalls and the model
/// has no rear shell. The seed's rear shell shrinks at 1.5e13 and is gone
/// at 1.1e13; at R/dx = 12–20 it is gone already at 3e13 (docs/notebook.md).
#[test]
fn at_r_over_dx_32_the_rear_shell_survives_3e13_and_is_gone_at_1_5e13() {
    let fine = |i: f64| fine_shot(i, StrengthScale::Simulated);
    let mid = fine(3e13);
    assert!(mid.spall.detected, "3e13: spall");
    assert!(
        mid.rear_longitudinal_m_s > mid.front_transverse_m_s && mid.front_transverse_m_s > 5.0,
        "3e13: front {} rear {} m/s",
        mid.front_transverse_m_s,
        mid.rear_longitudinal_m_s
    );
    let m = late_time_model(&mid);
    let r0 = 0.5 * mid.spec.droplet_diameter_m;
    match m.body_at(2e-6) {
        LateTimeBody::Shell {
            rear_m, rear_shape, ..
        } => {
            assert!(rear_m > 1.1 * r0, "3e13: rear semi-axis {rear_m}");
            eprintln!(
                "3e13: front {} rear {} m/s, cap {:?} rad, rear semi-axis {rear_m} m, κ {rear_shape}",
                mid.front_transverse_m_s, mid.rear_longitudinal_m_s, mid.spall.cap_half_angle_rad
            );
            assert!(rear_shape < 0.65, "3e13: rear shape κ {rear_shape}");
        }
        other => panic!("3e13: not a shell at 2 us: {other:?}"),
    }
    let low = fine(1.5e13);
    assert!(!low.spall.detected, "1.5e13: no spall");
    assert!(
        low.rear_longitudinal_m_s < 5.0,
        "1.5e13: rear {} m/s",
        low.rear_longitudinal_m_s
    );
    let rear = match late_time_model(&low).body_at(2e-6) {
        LateTimeBody::Shell { rear_m, .. } => rear_m,
        LateTimeBody::Collapsed { radius_m, .. } => radius_m,
        LateTimeBody::Fragments(_) => panic!("1.5e13: fragments at 2 us"),
    };
    assert!(rear <= r0 * (1.0 + 1e-12), "1.5e13: rear {rear} m");
}

/// The seed's rear-shell trend with the strength read at the 49 µm
/// droplet's strain rates (`StrengthScale::Experimental`, R/dx = 32, docs/validation.md,
/// "Strength at the 49 µm droplet's strain rates"): at 1.5e13 W/cm² the
/// rear still spalls but its shell has shrunk behind the front (rear
/// semi-axis 1.48 R0 against 1.70 R0 across at 2 µs); at 1.1e13 the rear
/// moves with the front (4.6 and 4.9 m/s), as the seed's expansion rates
/// coincide there, and the model has no rear shell (below its 5 m/s). With the simulated
/// droplet's strength nothing spalls at 1.5e13 (the test above).
///
/// The cone (seed §3, Figs. 3B–E): at 3e13 W/cm² the rear layer is
/// driven through a cap under half as wide as the cracked one (17.7°
/// against 49.2°), and the rear half is cone-like (κ = −0.69 at 2 µs).
///
/// The break-up at the thinnest walls (seed §4: the shell "begins to
/// break down at the poles"; §3: a ring in the rear view at ≥ 1.8e13
/// W/cm², none at 1.1e13): the 1.8e13 shell's rear half (its spall layer
/// 0.36 of the mean wall) breaks first, then its front (0.86), and the
/// equatorial band is left as a ring, where a uniform wall would collapse
/// whole. At 1.5e13 the rear half breaks first with frozen walls, after 2
/// µs (0.35; a uniform wall, never); with the walls evolving (docs/late_time.md,
/// "Uneven walls evolve") its lagging pole's thinnest wall is thicker.
/// The 1.1e13 shell collapses whole (docs/late_time.md, "Jets on the ring").
///
/// The hole gate (docs/late_time.md, "The hole gate"): with the default 1 µm the
/// evolving 1.5e13 shell breaks nowhere and leaves no ring, the seed's
/// disagreement; a 2.5 µm gate gives the seed's three rear views in its
/// order, no ring at 1.1e13 and a ring at 1.5e13 and 1.8e13.
#[test]
fn with_the_49_um_droplets_strength_the_rear_shell_shrinks_at_1_5e13_and_is_gone_at_1_1e13() {
    let fine = |i: f64| fine_shot(i, StrengthScale::Experimental);
    let coned = fine(3e13);
    let (drive, crack) = (
        coned
            .spall
            .drive_half_angle_rad
            .expect("3e13: a driven cap"),
        coned.spall.cap_half_angle_rad.expect("3e13: a cracked cap"),
    );
    assert!(drive < 0.5 * crack, "3e13: drive {drive} crack {crack} rad");
    match late_time_model(&coned).body_at(2e-6) {
        LateTimeBody::Shell { rear_shape, .. } => {
            eprintln!("3e13: drive {drive} crack {crack} rad, κ {rear_shape}");
            assert!(rear_shape < 0.0, "3e13: rear shape κ {rear_shape}");
        }
        other => panic!("3e13: not a shell at 2 us: {other:?}"),
    }
    let shrunk = fine(1.5e13);
    let r0 = 0.5 * shrunk.spec.droplet_diameter_m;
    assert!(shrunk.spall.detected, "1.5e13: spall");
    match late_time_model(&shrunk).body_at(2e-6) {
        LateTimeBody::Shell {
            rear_m,
            transverse_m,
            ..
        } => {
            eprintln!("1.5e13: rear {rear_m} m, across {transverse_m} m");
            assert!(rear_m > 1.2 * r0, "1.5e13: rear semi-axis {rear_m} m");
            assert!(
                rear_m < transverse_m,
                "1.5e13: rear {rear_m} across {transverse_m} m"
            );
        }
        other => panic!("1.5e13: not a shell at 2 us: {other:?}"),
    }
    let evolving = late_time_model(&shrunk);
    let rear_first = LateTimeModel::new(evolving.params().clone().with_frozen_walls());
    let q = rear_first.params().thinnest_walls;
    eprintln!("1.5e13: thinnest walls {q:?} of the mean");
    assert!(q.rear < 0.45 && q.front > 0.7, "1.5e13: {q:?}");
    let (t_rear, half) = rear_first
        .half_breakup()
        .expect("1.5e13: the rear half breaks");
    assert!(
        half == Half::Rear && t_rear > 2e-6,
        "1.5e13: {half:?} at {t_rear} s"
    );
    assert!(uniform_wall(&rear_first).half_breakup().is_none());
    assert!(uniform_wall(&rear_first).breakup_time().is_none());
    // Evolving, the thin rear pole lags and its wall thickens: its
    // thinnest over the shell's life is thicker than the frozen one's.
    let thinnest = |m: &LateTimeModel| {
        (0..2000)
            .map(|k| k as f64 * 1e-3 * m.collapse_time())
            .map(|t| m.thinnest_wall(t, Half::Rear))
            .fold(f64::INFINITY, f64::min)
    };
    let (h_evolving, h_frozen) = (thinnest(&evolving), thinnest(&rear_first));
    eprintln!("1.5e13: thinnest rear wall {h_evolving} m evolving, {h_frozen} m frozen");
    assert!(
        h_evolving > 1.1 * h_frozen,
        "1.5e13: {h_evolving} {h_frozen} m"
    );
    let gated = |m: &LateTimeModel| LateTimeModel::new(m.params().clone().with_hole_gate(2.5e-6));
    assert!(evolving.breakup_time().is_none() && evolving.ring().is_none());
    assert!(
        gated(&evolving).ring().is_some(),
        "1.5e13, 2.5 µm gate: a ring"
    );
    let ringed = late_time_model(&fine(1.8e13));
    assert!(
        gated(&ringed).ring().is_some(),
        "1.8e13, 2.5 µm gate: a ring"
    );
    let (_, half) = ringed.half_breakup().expect("1.8e13: a half breaks first");
    assert_eq!(half, Half::Rear, "1.8e13");
    assert!(
        ringed.breakup_time().is_some() && ringed.ring().is_some(),
        "1.8e13: a ring"
    );
    assert!(
        uniform_wall(&ringed).breakup_time().is_none(),
        "1.8e13, uniform wall"
    );
    let gone = fine(1.1e13);
    let (front, rear) = (gone.front_transverse_m_s, gone.rear_longitudinal_m_s);
    // The seed: "the front and rear shells expansion rates coincide".
    assert!(
        front > 2.0 && (rear - front).abs() < 0.15 * front,
        "1.1e13: front {front} rear {rear} m/s"
    );
    let rear = match late_time_model(&gone).body_at(2e-6) {
        LateTimeBody::Shell { rear_m, .. } => rear_m,
        LateTimeBody::Collapsed { radius_m, .. } => radius_m,
        LateTimeBody::Fragments(_) => panic!("1.1e13: fragments at 2 us"),
    };
    assert!(rear <= r0 * (1.0 + 1e-12), "1.1e13: rear {rear} m");
    let m = late_time_model(&gone);
    assert!(
        m.half_breakup().is_none() && m.breakup_time().is_none() && m.ring().is_none(),
        "1.1e13: no break-up, no ring"
    );
    let m = gated(&m);
    assert!(
        m.breakup_time().is_none() && m.ring().is_none(),
        "1.1e13, 2.5 µm gate: no ring"
    );
}
