//! Tests of the late-time model (split out of `model.rs`).

use super::*;
use crate::late_time::params::{DEFAULT_HOLE_GATE_M, MAX_HOLE_GATE_M};
use crate::late_time::shell_wall::HalfWalls;

fn osc(v0: f64) -> Oscillator {
    Oscillator {
        r0_m: 24.5e-6,
        v0_m_s: v0,
        omega: LateTimeParams::tin(24.5e-6, v0, 0.0).omega(),
    }
}

/// docs/physics.md §7's table for R0 = 24.5 µm (σ = 0.55 N/m; its m = 4.20e-10
/// kg is ρ = 6820, Table I's 6824):
/// ω = 2.565e5 1/s; v0 = 10 m/s: R_max 46.1 µm, t_max 3.94 µs,
/// t_collapse 10.06 µs; v0 = 50 m/s: 196.5 µm, 5.64 µs, 11.76 µs.
#[test]
fn the_oscillator_matches_the_tabulated_shell_times() {
    let o = osc(10.0);
    assert!((o.omega / 2.565e5 - 1.0).abs() < 1e-3, "{}", o.omega);
    for (v0, rmax, tmax, tc) in [
        (10.0, 46.1e-6, 3.94e-6, 10.06e-6),
        (50.0, 196.5e-6, 5.64e-6, 11.76e-6),
    ] {
        let o = osc(v0);
        assert!(
            (o.max_radius() / rmax - 1.0).abs() < 2e-3,
            "{v0}: {}",
            o.max_radius()
        );
        assert!(
            (o.time_of_max() / tmax - 1.0).abs() < 3e-3,
            "{v0}: {}",
            o.time_of_max()
        );
        assert!(
            (o.collapse_time() / tc - 1.0).abs() < 2e-3,
            "{v0}: {}",
            o.collapse_time()
        );
        // The closed forms agree with the motion itself.
        assert!((o.radius(o.time_of_max()) - o.max_radius()).abs() < 1e-12);
        assert!(o.velocity(o.time_of_max()).abs() < 1e-6);
        assert!(o.radius(o.collapse_time()).abs() < 1e-12);
    }
    // m R'' = -16 pi sigma R: the second derivative by finite differences.
    let o = osc(20.0);
    let (t, dt) = (2e-6, 1e-9);
    let acc = (o.radius(t + dt) - 2.0 * o.radius(t) + o.radius(t - dt)) / dt / dt;
    let m = 4.0 / 3.0 * std::f64::consts::PI * 6824.0 * 24.5e-6f64.powi(3);
    assert!((acc * m / (-16.0 * std::f64::consts::PI * 0.55 * o.radius(t)) - 1.0).abs() < 1e-4);
}

/// The section along E starts as the oscillator at v̄(1 + ε) and
/// across it at v̄(1 − ε) (to 1e-4 at 0.1 µs), then stays between the
/// round section and those oscillators (the ℓ = 2 curvature restores
/// the lobes) while mass flows into the lobes; at break-up the
/// fragments near E sit on the along-E radius b̄(1 + η) and move at
/// ḃ̄ + δ̇.
#[test]
fn the_polarisation_lobes_are_the_membrane_mode() {
    let (v, eps, alpha) = (120.0, 0.25, 0.4);
    let m = LateTimeModel::new(
        LateTimeParams::tin(24.5e-6, v, 200.0).with_transverse_contrast(eps, alpha),
    );
    let (along, across, round) = (osc(v * (1.0 + eps)), osc(v * (1.0 - eps)), osc(v));
    for t in [0.1e-6, 0.5e-6, 1e-6] {
        let LateTimeBody::Shell {
            transverse_m: b,
            front_ellipticity: eta,
            rear_ellipticity,
            e_field,
            ..
        } = m.body_at(t)
        else {
            panic!("a shell at {t}");
        };
        // Without a rear contrast of its own, both halves are alike.
        assert_eq!(rear_ellipticity, eta);
        assert!((b / round.radius(t) - 1.0).abs() < 1e-12, "{t}");
        let (b_e, b_p) = (b * (1.0 + eta), b * (1.0 - eta));
        if t == 0.1e-6 {
            assert!((b_e / along.radius(t) - 1.0).abs() < 1e-4, "{t}: {b_e}");
            assert!((b_p / across.radius(t) - 1.0).abs() < 1e-4, "{t}: {b_p}");
        } else {
            assert!(b < b_e && b_e < along.radius(t), "{t}: {b_e}");
            assert!(b > b_p && b_p > across.radius(t), "{t}: {b_p}");
        }
        assert!(
            m.lobe_mass_excess(t) > 0.0,
            "{t}: mass flows into the lobes"
        );
        assert!((e_field - DVec3::new(0.0, alpha.cos(), alpha.sin())).length() < 1e-15);
    }
    let tb = m.breakup_time().expect("120 m/s breaks up");
    let (lobe, lobe_rate) = m.shell.lobe_half(tb, Half::Front, &m.jets);
    let (want_r, want_v) = (round.radius(tb) + lobe, round.velocity(tb) + lobe_rate);
    let LateTimeBody::Fragments(frags) = m.body_at(tb) else {
        panic!()
    };
    let e = m.params().e_field();
    let near_e: Vec<_> = frags
        .iter()
        .filter(|f| {
            let t = DVec3::new(0.0, f.position_m.y, f.position_m.z);
            f.position_m.x.abs() < 0.05 * t.length() && t.normalize().dot(e).abs() > 0.999
        })
        .collect();
    assert!(!near_e.is_empty());
    for f in near_e {
        let t = DVec3::new(0.0, f.position_m.y, f.position_m.z).length();
        assert!((t / want_r - 1.0).abs() < 0.01, "{t} vs {want_r}");
        let vt = DVec3::new(0.0, f.velocity_m_s.y, f.velocity_m_s.z).length();
        assert!((vt / want_v - 1.0).abs() < 0.01, "{vt} vs {want_v}");
    }
    // No contrast: a round section.
    let plain = LateTimeModel::new(LateTimeParams::tin(24.5e-6, v, 200.0));
    assert_eq!(plain.transverse_ellipticity(1e-6), 0.0);
    assert_eq!(plain.lobe_nonlinear_s(), None);
}

/// A slow, collapsing shell (10 m/s, ε = 0.3): the tension draws half
/// again the mean mass into the lobes after about 4 µs, before the
/// shell is back at R0 (7.9 µs): the linear model ends where the seed
/// sees convexities grow into jets at low intensity (from about 4 µs).
#[test]
fn a_collapsing_polarised_shell_gathers_its_mass_into_the_lobes() {
    let m = LateTimeModel::new(
        LateTimeParams::tin(24.5e-6, 10.0, 0.0).with_transverse_contrast(0.3, 0.0),
    );
    assert!(m.breakup_time().is_none());
    let t = m.lobe_nonlinear_s().expect("the lobes go nonlinear");
    assert!(
        t > 3e-6 && t < m.collapse_time(),
        "{t} (collapse {})",
        m.collapse_time()
    );
    assert!((m.lobe_mass_excess(t) - 0.5).abs() < 0.01);
}

/// A polarised shell whose lobes' crest still moves outwards at their
/// nonlinear onset (18 m/s, ε = 0.7) throws two jets along ±E that
/// stand out of the collapsed drop; a slow, weakly polarised one (10
/// m/s, ε = 0.3) has its crest falling back faster than the shell (u <
/// ḃ̄ at the onset) and throws none, nor does an unpolarised one.
#[test]
fn only_crests_that_outrun_the_collapse_become_jets() {
    let r0 = 24.5e-6;
    let angle = std::f64::consts::FRAC_PI_2; // E along z
    let m =
        LateTimeModel::new(LateTimeParams::tin(r0, 18.0, 0.0).with_transverse_contrast(0.7, angle));
    let tn = m.lobe_nonlinear_s().expect("nonlinear lobes");
    assert_eq!(m.jets().len(), 2);
    for j in m.jets() {
        assert_eq!(j.formed_s, tn);
        assert!(
            j.direction.dot(DVec3::Z).abs() > 1.0 - 1e-12,
            "{}",
            j.direction
        );
        assert!(j.launch_speed_m_s > 0.0);
    }
    // After the collapse: a drop of R0 and the jets beyond it.
    let t = 10e-6;
    assert!(t > m.collapse_time());
    let pieces = m.jets_at(t);
    let reach = pieces
        .iter()
        .map(|f| f.position_m.z.abs() + f.radius_m)
        .fold(0.0, f64::max);
    assert!(reach > r0 + 20e-6, "{reach}");
    assert!(pieces.iter().all(|f| f.position_m.y.abs() < 1e-12));
    // The shell is round once its lobes are the jets.
    assert_eq!(m.transverse_ellipticity(tn + 1e-7), 0.0);
    assert!(m.transverse_ellipticity(tn - 1e-7).abs() > 0.05);

    let slow =
        LateTimeModel::new(LateTimeParams::tin(r0, 10.0, 0.0).with_transverse_contrast(0.3, 0.0));
    assert!(slow.lobe_nonlinear_s().is_some());
    assert!(slow.jets().is_empty());
    assert!(slow.jets_at(7e-6).is_empty());
    let plain = LateTimeModel::new(LateTimeParams::tin(r0, 18.0, 0.0));
    assert!(plain.jets().is_empty());
}

/// Opposite rim contrasts (the SPH's cruciform signature) are the
/// ℓ = 3 lobes alone: each half's section starts at its own rim's
/// oscillators v̄(1 ± ε) (to 1e-4 at 0.1 µs), the front half stretched
/// across E and the rear half along it.
#[test]
fn opposite_rim_contrasts_stretch_the_halves_opposite_ways() {
    let (v, eps) = (60.0, 0.3);
    let m = LateTimeModel::new(
        LateTimeParams::tin(24.5e-6, v, 0.0)
            .with_transverse_contrast(-eps, 0.0)
            .with_rear_transverse_contrast(Some(eps)),
    );
    assert!(m.shell.lobes.is_none() && m.shell.lobes_l3.is_some());
    let t = 0.1e-6;
    let b = m.shell.transverse.radius(t);
    let (front, rear) = (m.transverse_ellipticity(t), m.rear_ellipticity(t));
    assert!((b * (1.0 + front) / osc(v * (1.0 - eps)).radius(t) - 1.0).abs() < 1e-4);
    assert!((b * (1.0 + rear) / osc(v * (1.0 + eps)).radius(t) - 1.0).abs() < 1e-4);
    assert!(
        front < -0.01 && (front + rear).abs() < 1e-12,
        "{front} {rear}"
    );
    // A rear contrast equal to the front's is the ℓ = 2 model.
    let same = LateTimeModel::new(
        LateTimeParams::tin(24.5e-6, v, 0.0)
            .with_transverse_contrast(eps, 0.0)
            .with_rear_transverse_contrast(Some(eps)),
    );
    let l2 =
        LateTimeModel::new(LateTimeParams::tin(24.5e-6, v, 0.0).with_transverse_contrast(eps, 0.0));
    assert!(same.shell.lobes_l3.is_none());
    for t in [0.5e-6, 2e-6] {
        assert_eq!(same.transverse_ellipticity(t), l2.transverse_ellipticity(t));
        assert_eq!(same.rear_ellipticity(t), l2.transverse_ellipticity(t));
    }
}

/// The ℓ = 3 lobes' four jets (Grigoryev et al.'s cruciform): at the
/// onset |D₃| = 1/2, 54.7° from the axis, the front pair across E and
/// the rear pair along it (δ₃ > 0), each of [`jet_volume_l3`]; the
/// front pair outruns the collapse and reaches beyond R0 + 20 µm at
/// 10 µs. The jets and the shell's fragments keep the droplet's volume.
#[test]
fn the_l3_lobes_throw_four_jets_across_and_along_e() {
    let r0 = 24.5e-6;
    let m = LateTimeModel::new(
        LateTimeParams::tin(r0, 15.0, 0.0)
            .with_transverse_contrast(-0.7, 0.0)
            .with_rear_transverse_contrast(Some(0.7)),
    );
    let tn = m.l3_lobe_nonlinear_s().expect("nonlinear ℓ = 3 lobes");
    assert!(m.lobe_nonlinear_s().is_none());
    assert_eq!(m.jets().len(), 4);
    let [_, _, d] = m.shell.lobes_l3.as_ref().unwrap().at(tn);
    let c = 1.0 / 3f64.sqrt();
    for j in m.jets() {
        assert_eq!(j.formed_s, tn);
        assert!((j.volume_m3 / jet_volume_l3(m.shell.volume(), d) - 1.0).abs() < 1e-12);
        let k = j.direction;
        assert!((k.x.abs() - c).abs() < 1e-12, "{k}");
        if k.x > 0.0 {
            assert!(k.z.abs() < 1e-12, "rear jets along E (y): {k}");
        } else {
            assert!(k.y.abs() < 1e-12, "front jets across E: {k}");
        }
    }
    let front_reach = m
        .jets_at(10e-6)
        .iter()
        .filter(|f| f.position_m.x < 0.0)
        .map(|f| f.position_m.length() + f.radius_m)
        .fold(0.0, f64::max);
    assert!(front_reach > r0 + 20e-6, "{front_reach}");
    // The section is round (both halves) once the lobes are jets.
    assert_eq!(m.rear_ellipticity(tn + 1e-7), 0.0);
    assert!(m.rear_ellipticity(tn - 1e-7).abs() > 0.05);
    // Volume: a faster shell that throws ℓ = 3 jets and breaks up.
    let fast = LateTimeModel::new(
        LateTimeParams::tin(r0, 85.0, 0.0)
            .with_transverse_contrast(-0.31, 0.0)
            .with_rear_transverse_contrast(Some(0.22)),
    );
    let tb = fast.breakup_time().expect("85 m/s breaks up");
    assert!(fast.jets().len() == 4 && fast.jets()[0].formed_s < tb);
    let LateTimeBody::Fragments(f) = fast.body_at(tb + 1e-7) else {
        panic!("fragments after break-up")
    };
    let ball = |r: f64| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let shell: f64 = f.iter().map(|x| ball(x.radius_m)).sum();
    let jets: f64 = fast.jets().iter().map(|j| j.volume_m3).sum();
    assert!(((shell + jets) / ball(r0) - 1.0).abs() < 1e-9);
}

/// The base of a tilted jet is where its ray leaves the shell: the
/// sphere's radius for a round shell, the prolate half-ellipsoid's
/// closed form, and a point on the rear quadric ρ⊥² = b²(1 − u)(1 + κu)
/// for a near-cone (κ < −0.9).
#[test]
fn a_ray_leaves_the_shell_on_its_quadric() {
    let t = 1e-6;
    let sphere = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 30.0, 30.0));
    let r = sphere.shell.transverse.radius(t);
    for dir in [
        DVec3::new(0.6, 0.8, 0.0),
        DVec3::new(-0.6, 0.0, 0.8),
        DVec3::Y,
    ] {
        assert!((sphere.shell.shell_radius_along(dir, t) / r - 1.0).abs() < 1e-12);
    }
    let d = DVec3::new(0.6, 0.8, 0.0);
    let long = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 30.0, 90.0));
    let (a, b) = (long.shell.rear.radius(t), long.shell.transverse.radius(t));
    let want = 1.0 / (d.x * d.x / (a * a) + d.y * d.y / (b * b)).sqrt();
    assert!((long.shell.shell_radius_along(d, t) / want - 1.0).abs() < 1e-12);
    let t = 2e-6;
    let cone = LateTimeModel::new(
        LateTimeParams::tin(24.5e-6, 130.0, 500.0).with_rear_cap(Some(7.8f64.to_radians())),
    );
    let k = cone.rear_shape(t);
    assert!(k < -0.9, "{k}");
    let (a, b) = (cone.shell.rear.radius(t), cone.shell.transverse.radius(t));
    for d in [
        DVec3::new(0.6, 0.8, 0.0),
        DVec3::new(0.95, 0.0, 0.1).normalize(),
    ] {
        let rho = cone.shell.shell_radius_along(d, t);
        let (u, perp) = (rho * d.x / a, rho * (d.y * d.y + d.z * d.z).sqrt());
        let on = b * b * (1.0 - u) * (1.0 + k * u);
        assert!((perp * perp / on - 1.0).abs() < 1e-9, "{d}: {perp} {on}");
        assert!((0.0..=1.0).contains(&u));
    }
}

/// The jets take their volume from the shell: a polarised shell that
/// throws jets and later breaks up keeps the droplet's volume over its
/// fragments and jets.
#[test]
fn jets_and_fragments_share_the_droplets_volume() {
    let m = LateTimeModel::new(
        LateTimeParams::tin(24.5e-6, 20.0, 0.0).with_transverse_contrast(0.9, 0.0),
    );
    let tb = m.breakup_time().expect("20 m/s breaks up");
    assert!(!m.jets().is_empty() && m.jets()[0].formed_s < tb);
    let LateTimeBody::Fragments(f) = m.body_at(tb + 1e-7) else {
        panic!("fragments after break-up")
    };
    let ball = |r: f64| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let shell: f64 = f.iter().map(|x| ball(x.radius_m)).sum();
    let jets: f64 = m.jets().iter().map(|j| j.volume_m3).sum();
    assert!(((shell + jets) / ball(24.5e-6) - 1.0).abs() < 1e-9);
}

#[test]
fn a_spherical_shell_thins_as_r0_cubed_over_3r_squared() {
    let m = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 10.0, 10.0));
    let t = 1e-6;
    let r = m.shell.transverse.radius(t);
    let h = m.thickness(t);
    // The spheroid's closed-form area is exact for a sphere.
    assert!(
        (h / (24.5e-6f64.powi(3) / (3.0 * r * r)) - 1.0).abs() < 1e-9,
        "{h}"
    );
}

#[test]
fn slow_shells_collapse_and_fast_ones_break_up_keeping_volume() {
    let slow = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 5.0, 5.0));
    assert!(slow.breakup_time().is_none(), "5 m/s: the shell collapses");
    assert!(matches!(slow.body_at(9e-6), LateTimeBody::Collapsed { .. }));
    assert!(matches!(slow.body_at(2e-6), LateTimeBody::Shell { .. }));
    let fast = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 100.0, 200.0));
    let tb = fast.breakup_time().expect("100 m/s: the shell breaks up");
    assert!(tb < fast.collapse_time());
    let LateTimeBody::Fragments(f) = fast.body_at(tb + 1e-6) else {
        panic!("fragments after break-up")
    };
    let v: f64 = f
        .iter()
        .map(|x| 4.0 / 3.0 * std::f64::consts::PI * x.radius_m.powi(3))
        .sum();
    let v0 = 4.0 / 3.0 * std::f64::consts::PI * 24.5e-6f64.powi(3);
    assert!((v / v0 - 1.0).abs() < 1e-9);
}

/// The rear half's area against closed forms: the cone (κ = −1)
/// π b √(a² + b²), the hemisphere (κ = 1, a = b) 2πb², and the prolate
/// half-spheroid (κ = 1, a > b) π b² + π a b asin(e)/e, e² = 1 − b²/a².
#[test]
fn the_rear_half_area_matches_closed_forms() {
    let (a, b) = (3.0e-5, 2.0e-5);
    let pi = std::f64::consts::PI;
    let cone = pi * b * (a * a + b * b).sqrt();
    let e = (1.0 - b * b / (a * a)).sqrt();
    let spheroid = pi * b * b + pi * a * b * e.asin() / e;
    // Oblate half (axis b < equator a), from the prolate one's partner
    // formula written independently: π a² + π b² atanh(e)/e.
    let oblate = pi * a * a + pi * b * b * e.atanh() / e;
    // The frusta sum (κ just below 1) and the closed forms.
    let k1 = 1.0 - 1e-12;
    for (got, want, what) in [
        (rear_half_area(a, b, -1.0), cone, "cone"),
        (rear_half_area(b, b, k1), 2.0 * pi * b * b, "hemisphere"),
        (rear_half_area(a, b, k1), spheroid, "half-spheroid"),
        (half_spheroid_area(a, b), spheroid, "closed-form prolate"),
        (half_spheroid_area(b, a), oblate, "closed-form oblate"),
        (rear_half_area(b, a, k1), oblate, "oblate"),
    ] {
        assert!((got / want - 1.0).abs() < 2e-4, "{what}: {got} vs {want}");
    }
    // Between the two, the area falls monotonically with κ.
    let areas: Vec<f64> = [-1.0, -0.5, 0.0, 0.5, 1.0]
        .iter()
        .map(|&k| rear_half_area(a, b, k))
        .collect();
    assert!(areas.windows(2).all(|w| w[0] < w[1]), "{areas:?}");
}

/// κ of a ballistic rear surface: a uniform velocity keeps the sphere
/// (κ = 1 at any cap); a wide cap gives the ellipsoid; a narrow cap
/// driven faster than the rim a cone; t = 0 is the undisturbed sphere.
#[test]
fn the_rear_shape_goes_from_ellipsoid_to_cone_as_the_cap_narrows() {
    let r0 = 24.5e-6;
    let deg = |d: f64| d.to_radians();
    assert!((rear_shape_kappa(r0, 50.0, 50.0, deg(10.0), 2e-6) - 1.0).abs() < 1e-3);
    assert!((rear_shape_kappa(r0, 130.0, 500.0, deg(10.0), 0.0) - 1.0).abs() < 1e-3);
    // The seed's velocities at 7.3e13 W/cm^2 (front 130, rear 500 m/s)
    // with the cap half-angles the SPH gives at R/dx = 20: 37 deg at
    // 7.3e13, 7.8 deg at 4e13 W/cm^2 (docs/notebook.md).
    let wide = rear_shape_kappa(r0, 130.0, 500.0, deg(37.0), 2e-6);
    let narrow = rear_shape_kappa(r0, 130.0, 500.0, deg(7.8), 2e-6);
    assert!(wide > 0.9, "wide cap: ellipsoid, kappa {wide}");
    assert!(narrow < -0.9, "narrow cap: cone, kappa {narrow}");
    let m = LateTimeModel::new(LateTimeParams::tin(r0, 130.0, 500.0).with_rear_cap(Some(deg(7.8))));
    let LateTimeBody::Shell { rear_shape, .. } = m.body_at(1e-6) else {
        panic!("a shell at 1 us")
    };
    assert!(rear_shape < 0.0, "{rear_shape}");
    // No cap given: the half-ellipsoid of before.
    let plain = LateTimeModel::new(LateTimeParams::tin(r0, 130.0, 500.0));
    assert_eq!(plain.rear_shape(1e-6), 1.0);
}

/// A shell that breaks up leaves its thick equatorial band as a ring
/// in the transverse plane, expanding beyond the cap fragments' rim
/// speed and later broken into drops that, with the caps' fragments,
/// hold the droplet's volume; a slow shell collapses and leaves none
/// (the seed's rear view: a ring at ≥ 1.8e13 W/cm², none at 1.1e13).
#[test]
fn a_breaking_shell_leaves_a_ring_and_a_collapsing_one_none() {
    let r0 = 24.5e-6;
    let m = LateTimeModel::new(LateTimeParams::tin(r0, 100.0, 200.0).with_ring(0.3));
    let tb = m.breakup_time().expect("100 m/s breaks up");
    let ring = m.ring().expect("a ring at break-up").clone();
    assert_eq!(ring.formed_s, tb);
    assert!((ring.radius_m - m.shell.transverse.radius(tb)).abs() < 1e-15);
    let t = tb + 0.5 * (ring.breakup_s - tb);
    let LateTimeBody::Fragments(f) = m.body_at(t) else {
        panic!("fragments")
    };
    let (rr, _) = ring.motion(t);
    let on_ring = f
        .iter()
        .filter(|p| {
            p.position_m.x.abs() < 1e-12
                && (p.position_m.y.hypot(p.position_m.z) - rr).abs() < 1e-12
        })
        .count();
    assert!(on_ring > 100, "{on_ring} ring pieces");
    let LateTimeBody::Fragments(after) = m.body_at(ring.breakup_s + 1e-6) else {
        panic!("fragments")
    };
    let pi = std::f64::consts::PI;
    let v: f64 = after
        .iter()
        .map(|x| 4.0 / 3.0 * pi * x.radius_m.powi(3))
        .sum();
    let v0 = 4.0 / 3.0 * pi * r0.powi(3);
    let drops = after.len() - m.breakup.as_ref().unwrap().1.len();
    // The caps' 70 % exactly, the ring's 30 % to one drop's share.
    assert!(
        (v / v0 - 1.0).abs() < 0.3 * 1.5 / drops as f64,
        "{v} of {v0}"
    );
    let slow = LateTimeModel::new(LateTimeParams::tin(r0, 5.0, 5.0).with_ring(0.3));
    assert!(slow.ring().is_none() && slow.breakup_time().is_none());
}

/// A wall thinner at the poles than on average (q < 1, held frozen)
/// breaks there first: the round shell's threshold falls to v0 >
/// ω√(qR0³/(3·1 µm) − R0²) (11.03 m/s at q = 1/2), while the mean
/// wall it reports is the uniform one's.
#[test]
fn a_thin_pole_lowers_the_break_up_threshold() {
    let r0 = 24.5e-6;
    let w = LateTimeParams::tin(r0, 1.0, 1.0).omega();
    let v_crit = |q: f64| w * (q * r0.powi(3) / (3.0 * 1e-6) - r0 * r0).sqrt();
    let (q, v) = (0.5, v_crit(0.5));
    assert!((v - 11.03).abs() < 0.01, "{v}");
    let round = |v: f64, q: f64| {
        LateTimeModel::new(
            LateTimeParams::tin(r0, v, v)
                .with_thinnest_wall(q)
                .with_frozen_walls(),
        )
    };
    assert!(round(v - 0.02, q).breakup_time().is_none());
    assert!(round(v + 0.02, q).breakup_time().is_some());
    assert!(round(v + 0.02, 1.0).breakup_time().is_none());
    let (thin, uniform) = (round(v - 0.02, q), round(v - 0.02, 1.0));
    assert_eq!(thin.thickness(2e-6), uniform.thickness(2e-6));
    for half in [Half::Front, Half::Rear] {
        let ratio = thin.thinnest_wall(2e-6, half) / uniform.thickness(2e-6);
        assert!((ratio - q).abs() < 1e-12);
    }
    // Both halves break together: no half first.
    assert!(round(v + 0.02, q).half_breakup().is_none());
    // Out-of-range ratios are clamped, not taken.
    assert_eq!(
        LateTimeParams::tin(r0, v, v)
            .with_thinnest_wall(f64::NAN)
            .thinnest_walls
            .rear,
        1.0
    );
    assert_eq!(
        LateTimeParams::tin(r0, v, v)
            .with_thinnest_wall(0.0)
            .thinnest_walls
            .front,
        0.01
    );
    assert_eq!(
        LateTimeParams::tin(r0, v, v)
            .with_thinnest_wall(3.0)
            .thinnest_walls
            .rear,
        2.0
    );
}

/// The hole gate h_g sets the round shell's threshold: its thinnest
/// wall qR0³/(3R_max²) falls under h_g if and only if v0 >
/// ω√(qR0³/(3h_g) − R0²): 32.17 m/s at 0.3 µm, 16.82 m/s at the default
/// 1 µm, 9.46 m/s at 2.5 µm for a uniform wall. The model breaks 0.02
/// m/s above each and not 0.02 m/s below; out-of-range gates are
/// clamped.
#[test]
fn the_hole_gate_sets_the_break_up_threshold() {
    let r0 = 24.5e-6;
    let w = LateTimeParams::tin(r0, 1.0, 1.0).omega();
    let v_crit = |h: f64| w * (r0.powi(3) / (3.0 * h) - r0 * r0).sqrt();
    let round =
        |v: f64, h: f64| LateTimeModel::new(LateTimeParams::tin(r0, v, v).with_hole_gate(h));
    for (h, want) in [(0.3e-6, 32.17), (1e-6, 16.82), (2.5e-6, 9.46)] {
        let v = v_crit(h);
        assert!((v - want).abs() < 0.01, "gate {h}: {v}");
        assert!(round(v - 0.02, h).breakup_time().is_none(), "gate {h}");
        let tb = round(v + 0.02, h).breakup_time().expect("breaks");
        // Near its maximum, where the expansion has almost stopped.
        let o = round(v + 0.02, h);
        assert!(
            tb < o.collapse_time() && o.shell.transverse.velocity(tb) < 0.1 * v,
            "gate {h}: {tb}"
        );
    }
    assert_eq!(
        LateTimeParams::tin(r0, 1.0, 1.0).hole_gate_m,
        DEFAULT_HOLE_GATE_M
    );
    let p = LateTimeParams::tin(r0, 1.0, 1.0);
    assert_eq!(
        p.clone().with_hole_gate(1e-9).hole_gate_m,
        p.rupture_thickness_m
    );
    assert_eq!(p.clone().with_hole_gate(1.0).hole_gate_m, MAX_HOLE_GATE_M);
    assert_eq!(p.with_hole_gate(f64::NAN).hole_gate_m, DEFAULT_HOLE_GATE_M);
}

/// Uneven walls evolve (module doc) on the nonlinear membrane
/// ([`super::membrane`]). At first each pole lags by the extra
/// deceleration of its missing mass: the same tension on q of the
/// mean mass per solid angle, δ ≈ −ω²(1/q − 1)(R0t²/2 + v0t³/6) (2 %
/// at 0.3 µs), and its wall thickens. The drawn shell lags at the thin
/// rear pole by that δ and widens at the equator (a 12 m/s shell at 2
/// µs, rear 0.5 and front 0.9). So until the maximum a round shell's
/// thin pole (q = 1/2) lies between q and the mean, and its break-up
/// threshold between the frozen 11.03 m/s and the uniform 16.82 m/s;
/// on the way back its pole thins below q. Its ring starts at the
/// drawn equator.
#[test]
fn uneven_walls_lag_and_thicken_on_the_way_out_and_thin_on_the_way_back() {
    let r0 = 24.5e-6;
    let (v0, t) = (17.0, 0.3e-6);
    let walls = HalfWalls {
        rear: 0.4,
        front: 0.9,
    };
    let m = LateTimeModel::new(LateTimeParams::tin(r0, v0, v0).with_thinnest_walls(walls));
    let w = m.params().omega();
    let r = m.shell.transverse.radius(t);
    for (half, q) in [(Half::Rear, 0.4), (Half::Front, 0.9)] {
        let (ratio, lag) = m.pole_wall_state(t, half).expect("an uneven wall");
        let expect = -w * w * (1.0 / q - 1.0) * (r0 * t * t / 2.0 + v0 * t.powi(3) / 6.0) / r;
        assert!(
            (lag / expect - 1.0).abs() < 0.02,
            "{half:?}: lag {lag} against {expect}"
        );
        let start = m.thinnest_wall_ratio(0.0, half);
        assert!(
            (start - q).abs() < 0.02 && ratio > start,
            "{half:?}: {start} {ratio}"
        );
    }
    // The drawn shell lags at the thin rear pole by the same δ and
    // widens at the thick equator.
    let m = LateTimeModel::new(LateTimeParams::tin(r0, 12.0, 12.0).with_thinnest_walls(
        HalfWalls {
            rear: 0.5,
            front: 0.9,
        },
    ));
    let frozen = LateTimeModel::new(m.params().clone().with_frozen_walls());
    let t3 = 2e-6;
    assert!(frozen.half_breakup().is_none_or(|(t, _)| t > t3));
    assert!(m.half_breakup().is_none_or(|(t, _)| t > t3));
    let shape = |m: &LateTimeModel| match m.body_at(t3) {
        LateTimeBody::Shell {
            rear_m,
            transverse_m,
            ..
        } => (rear_m, transverse_m),
        other => panic!("a shell at 2 us: {other:?}"),
    };
    let ((rear, across), (rear0, across0)) = (shape(&m), shape(&frozen));
    let (_, lag) = m.pole_wall_state(t3, Half::Rear).unwrap();
    let r3 = m.shell.transverse.radius(t3);
    assert!(
        (rear - rear0 - lag * r3).abs() < 1e-12 * r0,
        "{rear} {rear0}"
    );
    assert!(lag < -0.03 && across > across0, "{lag} {across} {across0}");
    // A round shell at q = 1/2, above the frozen threshold (11.03 m/s)
    // and below the uniform one (16.82 m/s).
    let round = |v: f64| {
        LateTimeModel::new(
            LateTimeParams::tin(r0, v, v)
                .with_thinnest_wall(0.5)
                .with_ring(0.3),
        )
    };
    let slow = round(11.05);
    let t_max = slow.transverse_time_of_max();
    for k in 1..=20 {
        let q = slow.thinnest_wall_ratio(k as f64 / 20.0 * t_max, Half::Rear);
        assert!(q > 0.5 && q < 1.0, "{q} at {k}/20 of t_max");
    }
    let late = slow.thinnest_wall_ratio(0.95 * slow.collapse_time(), Half::Rear);
    assert!(late < 0.5, "{late} on the way back");
    assert!(
        slow.breakup_time().is_none(),
        "the lagging pole holds at 11.05 m/s"
    );
    let fast = round(16.8);
    let tb = fast
        .breakup_time()
        .expect("still thinner than a uniform wall");
    // Its ring starts at the drawn (widened) equator, with its rate.
    let ring = fast.ring().expect("a ring at the break-up");
    let LateTimeBody::Shell { transverse_m, .. } = fast.body_at(tb - 1e-9) else {
        panic!("a shell just before the break-up")
    };
    let (_, [_, _, ub]) = fast.shell.membrane_offsets(tb);
    assert!(
        (ring.radius_m - transverse_m).abs() < 1e-3 * r0,
        "{} {transverse_m}",
        ring.radius_m
    );
    assert!(ub > 0.0 && ring.speed_m_s > fast.shell.transverse.velocity(tb));
    eprintln!(
        "q = 1/2: 11.05 m/s holds (q {late} at 0.95 of the collapse), 16.8 m/s breaks at {tb} s"
    );
}

/// A rear half thinner than the front breaks first (seed §3: "the rear
/// shell fragments faster than the front shell"): from its break-up
/// the shell is the front half alone, open at x = 0, and the rear
/// half's fragments, half the volume, all behind the centre, fly on
/// ballistically beside it; when the front breaks too, its fragments
/// hold the other half. A rear that breaks while the front never does
/// leaves the front half to collapse into a drop of half the volume.
#[test]
fn a_thin_rear_half_breaks_first_and_leaves_the_front_half_shell() {
    let r0: f64 = 24.5e-6;
    let pi = std::f64::consts::PI;
    let ball = |f: &Fragment| 4.0 / 3.0 * pi * f.radius_m.powi(3);
    let v0 = 4.0 / 3.0 * pi * r0.powi(3);
    let walls = |rear: f64, front: f64| HalfWalls { rear, front };
    let m = LateTimeModel::new(
        LateTimeParams::tin(r0, 60.0, 120.0)
            .with_thinnest_walls(walls(0.3, 1.0))
            .with_frozen_walls(),
    );
    let (tr, half) = m.half_breakup().expect("the rear breaks first");
    let tb = m.breakup_time().expect("the front breaks later");
    assert_eq!(half, Half::Rear);
    assert!(tr < tb, "{tr} {tb}");
    let uniform = LateTimeModel::new(LateTimeParams::tin(r0, 60.0, 120.0));
    assert_eq!(
        uniform.breakup_time(),
        Some(tb),
        "the front breaks as a uniform wall does"
    );
    let t = 0.5 * (tr + tb);
    let LateTimeBody::Shell {
        front_m, rear_m, ..
    } = m.body_at(t)
    else {
        panic!("the front half-shell between the break-ups")
    };
    assert!(front_m > r0 && rear_m == 0.0, "{front_m} {rear_m}");
    let rear: Vec<Fragment> = m.detached_at(t);
    assert!(rear.iter().all(|f| f.position_m.x > 0.0));
    let vol: f64 = rear.iter().map(ball).sum();
    assert!((vol / v0 - 0.5).abs() < 1e-9, "{vol}");
    // Ballistic from the rear's break-up.
    let later = m.detached_at(t + 1e-7);
    for (a, b) in rear.iter().zip(&later) {
        assert!((b.position_m - a.position_m - a.velocity_m_s * 1e-7).length() < 1e-15);
    }
    let LateTimeBody::Fragments(front) = m.body_at(tb + 1e-7) else {
        panic!("fragments after the front's break-up")
    };
    assert!(front.iter().all(|f| f.position_m.x < 0.0));
    let vol: f64 = front.iter().map(ball).sum();
    assert!((vol / v0 - 0.5).abs() < 1e-9, "{vol}");
    // A slow shell: only the thin rear breaks; the front collapses.
    let slow = LateTimeModel::new(
        LateTimeParams::tin(r0, 12.0, 12.0)
            .with_thinnest_walls(walls(0.4, 1.0))
            .with_frozen_walls(),
    );
    assert!(slow.half_breakup().is_some() && slow.breakup_time().is_none());
    let LateTimeBody::Collapsed { radius_m, .. } = slow.body_at(slow.collapse_time() + 1e-7) else {
        panic!("a drop")
    };
    assert!((radius_m / (r0 * 0.5f64.cbrt()) - 1.0).abs() < 1e-12);
}

/// The seed's rear view across the shell's break-up threshold (§3: a
/// ring at ≥ 1.8e13 W/cm², "jets are formed on the ring" at 1.5e13,
/// only jets at 1.1e13). A round shell breaks up iff its thinnest wall,
/// h = R0³/(3R_max²) at R_max² = R0² + (v0/ω)², is below the 1 µm gate
/// of the Taylor–Culick criterion: v0 > ω√(R0³/(3·1 µm) − R0²) = 16.82
/// m/s at R0 = 24.5 µm. With strong lobes (ε = 0.8, E along z) a shell
/// below it throws jets and collapses without a ring (16 m/s); one just
/// above throws jets at the lobes' onset, then breaks up into a ring the
/// jets reach beyond (17.25 m/s); a faster one breaks up before its
/// lobes go nonlinear, a ring without jets (19 m/s).
#[test]
fn at_the_break_up_threshold_the_ring_carries_jets() {
    let r0 = 24.5e-6;
    let w = LateTimeParams::tin(r0, 1.0, 1.0).omega();
    let v_crit = w * (r0.powi(3) / (3.0 * 1e-6) - r0 * r0).sqrt();
    assert!((v_crit - 16.82).abs() < 0.01, "{v_crit}");
    let round = |v: f64| LateTimeModel::new(LateTimeParams::tin(r0, v, v));
    assert!(round(v_crit - 0.02).breakup_time().is_none());
    assert!(round(v_crit + 0.02).breakup_time().is_some());
    let lobed = |v: f64| {
        LateTimeModel::new(
            LateTimeParams::tin(r0, v, v)
                .with_ring(0.3)
                .with_transverse_contrast(0.8, std::f64::consts::FRAC_PI_2),
        )
    };
    // The jets' reach along E (z) and the ring's outer radius at t (m).
    let reach = |m: &LateTimeModel, t: f64| {
        m.jets_at(t)
            .iter()
            .map(|f| f.position_m.z.abs() + f.radius_m)
            .fold(0.0, f64::max)
    };
    let ring_edge = |m: &LateTimeModel, t: f64| {
        let ring = m.ring().expect("a ring");
        ring.motion(t).0 + ring.tube_radius_at(t)
    };
    let jets_only = lobed(16.0);
    assert!(jets_only.breakup_time().is_none() && jets_only.ring().is_none());
    assert_eq!(jets_only.jets().len(), 2);
    assert!(reach(&jets_only, 6e-6) > r0 + 40e-6, "16 m/s: jets");
    let on_ring = lobed(17.25);
    let tb = on_ring.breakup_time().expect("17.25 m/s breaks up");
    let onset = on_ring.lobe_nonlinear_s().expect("onset");
    assert!(onset < tb, "onset {onset} break-up {tb}");
    assert_eq!(on_ring.jets().len(), 2);
    for t in [5e-6, 6e-6] {
        let (jets, edge) = (reach(&on_ring, t), ring_edge(&on_ring, t));
        assert!(
            jets > edge + 10e-6,
            "17.25 m/s at {t}: jets {jets} ring {edge}"
        );
    }
    let ring_only = lobed(19.0);
    assert!(ring_only.ring().is_some() && ring_only.jets().is_empty());
    assert!(ring_edge(&ring_only, 6e-6) > 3.0 * r0);
}

/// The seed's morphology trends, coarsely: with the rear velocity above
/// the front one (high intensity) the rear shell is elongated; it
/// shrinks as the rear velocity drops, and is gone without a spall
/// layer; a slow front expands little and collapses.
#[test]
fn morphology_follows_the_shell_velocities() {
    let ratio = |vf: f64, vr: f64| {
        LateTimeModel::new(LateTimeParams::tin(24.5e-6, vf, vr)).rear_to_front_ratio(2e-6)
    };
    let high = ratio(130.0, 500.0);
    let mid = ratio(60.0, 60.0);
    let low = ratio(20.0, 2.0);
    assert!(high > 2.0, "elongated rear at high intensity: {high}");
    assert!((mid - 1.0).abs() < 1e-9);
    assert!(low < 0.5, "no rear shell without spall: {low}");
    let slow = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 2.0, 0.0));
    let fast = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 30.0, 0.0));
    let extent = |m: &LateTimeModel| m.shell.transverse.max_radius();
    assert!(extent(&slow) < 1.1 * 24.5e-6, "{}", extent(&slow));
    assert!(extent(&fast) > 3.0 * 24.5e-6, "{}", extent(&fast));
    assert!(
        slow.breakup_time().is_none() && slow.collapse_time() < 10e-6,
        "a slow front collapses"
    );
}
