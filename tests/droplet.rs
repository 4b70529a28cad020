//! Droplet scene: symmetry reduction and similarity scaling.

use droplet_rig::droplet::diagnostics::{AxialProfile, axial_profile};
use droplet_rig::droplet::setup::{DropletSpec, Heating, Symmetry};
use droplet_rig::laser::heating::AngularAbsorption;
use droplet_rig::materials::eos::{GruneisenModel, MieGruneisen};
use droplet_rig::sph::Simulation;
use droplet_rig::sph::fracture::TensileStrength;

fn eos() -> MieGruneisen {
    MieGruneisen {
        gruneisen_model: GruneisenModel::GammaConstant,
        ..MieGruneisen::tin()
    }
}

fn spec(radius: f64, symmetry: Symmetry, fracture: bool) -> DropletSpec {
    DropletSpec {
        radius_m: radius,
        spacing_m: radius / 8.0,
        heating_depth_m: radius / 4.0,
        heating: Heating::PerTotalMass(2e5),
        symmetry,
        fracture: fracture.then(TensileStrength::default),
        eos: eos(),
        absorption: AngularAbsorption::Cosine,
    }
}

fn run(s: &DropletSpec, t_star: f64) -> AxialProfile {
    let d = s.build().unwrap();
    let mut sim = Simulation::new(d.config, d.particles).unwrap();
    sim.advance_to(t_star * s.radius_m / s.eos.c0).unwrap();
    axial_profile(&sim, s.radius_m, 0.2 * s.radius_m, 8, s.eos.c0)
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// The quarter domain with mirror planes y = 0 and z = 0 gives the same
/// axial profiles as the full sphere (low resolution, fracture on).
#[test]
fn quarter_domain_matches_the_full_sphere() {
    let q = run(&spec(1e-6, Symmetry::Quarter, true), 1.0);
    let f = run(&spec(1e-6, Symmetry::Full, true), 1.0);
    assert_eq!(q.x_over_r, f.x_over_r);
    let scale = max_abs(&f.pressure_pa);
    assert!(
        scale > 1e9,
        "the shot must produce GPa pressures (got {scale:e})"
    );
    for k in 0..q.x_over_r.len() {
        assert!(
            (q.pressure_pa[k] - f.pressure_pa[k]).abs() < 0.02 * scale,
            "x/R {}: {} vs {}",
            q.x_over_r[k],
            q.pressure_pa[k],
            f.pressure_pa[k]
        );
        assert!((q.velocity_m_s[k] - f.velocity_m_s[k]).abs() < 0.02 * max_abs(&f.velocity_m_s));
    }
}

/// Similarity: D = 2 um and 4 um with every length scaled (R, dx, δR) and the
/// same energy per mass give the same profiles against x/R at the same t*.
/// Without fracture the equations have no length scale, so the reduced
/// profiles coincide to round-off; with the rate-dependent strength (rates
/// scale as 1/R) they may differ only where the material is in tension.
#[test]
fn scaled_droplets_give_coinciding_reduced_profiles() {
    let (small, big) = (
        run(&spec(1e-6, Symmetry::Quarter, false), 1.5),
        run(&spec(2e-6, Symmetry::Quarter, false), 1.5),
    );
    assert!((small.t_star - big.t_star).abs() < 1e-9);
    let scale = max_abs(&small.pressure_pa);
    for k in 0..small.x_over_r.len() {
        assert!((small.pressure_pa[k] - big.pressure_pa[k]).abs() < 1e-6 * scale);
        assert!(
            (small.velocity_m_s[k] - big.velocity_m_s[k]).abs()
                < 1e-6 * max_abs(&small.velocity_m_s)
        );
    }
}

/// The default 7.3e13 W/cm² shot at preview resolution throws its heated
/// skin off (it spalls where it passes the EOS spinodal): at t* = 4 the lit
/// skin (depth < δR, here widened to 2 dx) flies outward at over three
/// times the front shell's speed on mass average, while every particle of the
/// front rim the shell velocity is read from (the two spacings under the
/// skin) moves slower than 400 m/s.
#[test]
fn the_heated_skin_flies_off_and_the_front_rim_is_read_under_it() {
    use droplet_rig::droplet::shot::{Fidelity, ShotObserver, ShotSnapshot, ShotSpec, run_shot};
    struct End {
        t_end: f64,
        rim_max_m_s: f64,
        rim_count: usize,
    }
    impl ShotObserver for End {
        fn wants_snapshot(&mut self, t_star: f64) -> bool {
            t_star >= self.t_end - 1e-9
        }
        fn snapshot(&mut self, s: &ShotSnapshot) {
            let p = &s.sim.particles;
            for i in 0..p.len() {
                if s.probe.in_front_rim(s.initial[i]) {
                    let (x, v) = (p.position[i], p.velocity[i]);
                    let rp = (x.y * x.y + x.z * x.z).sqrt();
                    self.rim_max_m_s = self.rim_max_m_s.max((v.y * x.y + v.z * x.z) / rp);
                    self.rim_count += 1;
                }
            }
        }
    }
    let spec = ShotSpec {
        fidelity: Fidelity::Preview,
        symmetry: Symmetry::Quarter,
        end_t_star: 4.0,
        profile_t_star: vec![],
        ..ShotSpec::default()
    };
    let mut end = End {
        t_end: 4.0,
        rim_max_m_s: 0.0,
        rim_count: 0,
    };
    let r = run_shot(&spec, &mut end).unwrap();
    let skin = r.lit_skin;
    assert!(
        skin.mass_fraction > 0.02 && skin.mean_radial_speed_m_s > 3.0 * r.front_transverse_m_s,
        "lit skin {skin:?}, front shell {} m/s",
        r.front_transverse_m_s
    );
    assert!(end.rim_count > 20, "{} rim particles", end.rim_count);
    assert!(
        end.rim_max_m_s < 400.0,
        "fastest front-rim particle {} m/s",
        end.rim_max_m_s
    );
}

/// Replicas (`ShotSpec::replica`: the CFL number × (1 + k·1e-4)) sample
/// the spread of the fracture's outcome: over four preview shots at
/// 7.3e13 W/cm² in the default geometry (r–z, R/dx = 20) the front
/// velocity agrees within 5 % while the rear velocity spreads by more than
/// 10 % of its mean (measured: front 107.3–109.3, rear 168.9–195.2 m/s;
/// docs/validation.md). With `ShotDensity::InteriorSummation`
/// the same four agree within 2.5 % on the front (110.3–113.0 m/s) and
/// spread over 194–253 m/s on the rear, while in the 3D quarter at
/// R/dx = 12 its front spreads over 5.2 % (docs/numerics.md, "Density").
/// The same replica gives the same shot, and an index past 1000 is
/// refused by name.
#[test]
fn replicas_sample_the_spread_of_the_rear_velocity() {
    use droplet_rig::droplet::shot::{Fidelity, MAX_REPLICA, ShotError, ShotSpec, run_shot};
    let run = |replica: u32| {
        run_shot(
            &ShotSpec {
                fidelity: Fidelity::Preview,
                replica,
                ..ShotSpec::default()
            },
            &mut |_: f64| {},
        )
    };
    let shots: Vec<_> = (0..4).map(|k| run(k).unwrap()).collect();
    let (front, rear): (Vec<f64>, Vec<f64>) = shots
        .iter()
        .map(|r| (r.front_transverse_m_s, r.rear_longitudinal_m_s))
        .unzip();
    let range = |v: &[f64]| {
        let (lo, hi) = v
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(*x), b.max(*x))
            });
        (lo, hi)
    };
    let (f_lo, f_hi) = range(&front);
    let (r_lo, r_hi) = range(&rear);
    let r_mean = rear.iter().sum::<f64>() / rear.len() as f64;
    assert!(f_hi / f_lo < 1.05, "front {front:?}");
    assert!(r_hi - r_lo > 0.1 * r_mean, "rear {rear:?}");
    eprintln!("front {front:?}, rear {rear:?}");
    let again = run(2).unwrap();
    assert_eq!(again.rear_longitudinal_m_s, rear[2]);
    assert_eq!(again.front_transverse_m_s, front[2]);
    match run(MAX_REPLICA + 1) {
        Err(ShotError::Input(e)) => assert_eq!(e.field, "replica"),
        other => panic!("{other:?}"),
    }
}

/// The same 3D-quarter preview shot (7.3e13 W/cm², R/dx = 12) with the tensile
/// strength read at the 49 µm droplet's strain rates, 24.5 times slower
/// than the simulated 2 µm droplet's (0.88 instead of 2.32 GPa at
/// 2.45e9 1/s): the weaker tin cavitates and spalls with less of the
/// pulse's energy spent, so the front rim is faster (106 against 79 m/s
/// here, docs/validation.md) and the rear too (108 against 37 m/s; the
/// rear spreads by 18 % between replicas at this resolution, so it is
/// asked to be faster by a margin well beyond that).
#[test]
fn strength_at_the_experimental_droplets_rates_speeds_both_shells() {
    use droplet_rig::droplet::shot::{Fidelity, ShotSpec, StrengthScale, run_shot};
    let run = |strength_scale| {
        run_shot(
            &ShotSpec {
                fidelity: Fidelity::Preview,
                symmetry: Symmetry::Quarter,
                strength_scale,
                ..ShotSpec::default()
            },
            &mut |_: f64| {},
        )
        .unwrap()
    };
    let (sim, exp) = (
        run(StrengthScale::Simulated),
        run(StrengthScale::Experimental),
    );
    assert_eq!(exp.spec.strength_scale, StrengthScale::Experimental);
    assert!(
        exp.front_transverse_m_s > 1.2 * sim.front_transverse_m_s,
        "front {} against {} m/s",
        exp.front_transverse_m_s,
        sim.front_transverse_m_s
    );
    assert!(
        exp.rear_longitudinal_m_s > 2.0 * sim.rear_longitudinal_m_s,
        "rear {} against {} m/s",
        exp.rear_longitudinal_m_s,
        sim.rear_longitudinal_m_s
    );
}
