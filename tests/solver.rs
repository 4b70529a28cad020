//! Solver-level tests: conservation, boundaries, dimension-generic code
//! path, and failure diagnostics. Each builds its own small state.

use droplet_rig::materials::eos::{IdealGas, Material, MieGruneisen};
use droplet_rig::sph::boundary::{Axis, Boundary};
use droplet_rig::sph::kernel::Dimension;
use droplet_rig::sph::lattice::{Shape, fill};
use droplet_rig::sph::particles::Particles;
use droplet_rig::sph::solver::DensityModel;
use droplet_rig::sph::{Simulation, SolverConfig, SolverError};
use glam::DVec3;

fn config(dim: Dimension, boundaries: Vec<Boundary>, material: Material) -> SolverConfig {
    let mut c = SolverConfig {
        boundaries,
        ..SolverConfig::new(dim, vec![material])
    };
    c.numerics.dt_floor_s = 0.0;
    c
}

/// A pseudo-random but deterministic smooth field on [0, 1].
fn wave(x: DVec3, k: f64) -> f64 {
    (k * x.x + 0.3).sin() * (0.7 * k * x.y + 0.1).cos() + 0.5 * (1.3 * k * x.z).sin()
}

fn gas_box(dim: Dimension, dx: f64) -> Particles {
    let max = DVec3::new(
        1.0,
        if dim.count() > 1 { 1.0 } else { 0.0 },
        if dim.count() > 2 { 1.0 } else { 0.0 },
    );
    let mut p = Particles::default();
    for x in fill(
        Shape::Box {
            min: DVec3::ZERO,
            max,
        },
        dx,
        dim,
        |_| true,
    ) {
        let mut v = DVec3::new(wave(x, 6.3), wave(x + 0.2, 4.1), wave(x + 0.5, 3.7)) * 0.3;
        for a in dim.count()..3 {
            v[a] = 0.0;
        }
        let rho = 1.0 + 0.2 * wave(x, 2.0 * std::f64::consts::PI);
        p.push(
            x,
            v,
            rho,
            2.5 + 0.5 * wave(x, 5.0),
            rho * dim.power(dx),
            1.2 * dx,
            0,
        );
    }
    p
}

/// Momentum is conserved to round-off and total energy drifts only at the
/// integrator's order, in 1, 2 and 3 dimensions through the same code path
/// (free surfaces all round, so no wall takes momentum).
#[test]
fn momentum_to_round_off_and_bounded_energy_drift_in_every_dimension() {
    for (dim, dx) in [
        (Dimension::One, 0.005),
        (Dimension::Two, 0.04),
        (Dimension::Three, 0.1),
    ] {
        let p = gas_box(dim, dx);
        let mut sim = Simulation::new(
            config(dim, vec![], Material::IdealGas(IdealGas { gamma: 1.4 })),
            p,
        )
        .unwrap();
        let start = sim.totals();
        for _ in 0..40 {
            sim.step(f64::INFINITY).unwrap();
        }
        let end = sim.totals();
        let dp = (end.momentum - start.momentum).length() / start.momentum_scale;
        let de = (end.energy - start.energy).abs() / start.energy;
        assert!(dp < 1e-13, "{dim:?}: momentum drift {dp:e}");
        assert!(de < 1e-3, "{dim:?}: energy drift {de:e}");
        assert!(sim.time_s > 0.0);
    }
}

/// Halving dt (via the Courant number) reduces the energy drift by about
/// 4×: the integrator is second order.
#[test]
fn energy_drift_shrinks_at_second_order() {
    let drift = |cfl: f64| {
        let p = gas_box(Dimension::One, 0.005);
        let mut cfg = config(
            Dimension::One,
            vec![],
            Material::IdealGas(IdealGas { gamma: 1.4 }),
        );
        cfg.numerics.cfl = cfl;
        let mut sim = Simulation::new(cfg, p).unwrap();
        let e0 = sim.totals().energy;
        sim.advance_to(0.02).unwrap();
        (sim.totals().energy - e0).abs() / e0
    };
    let (a, b) = (drift(0.2), drift(0.1));
    let order = (a / b).log2();
    assert!(order > 1.5, "energy drift {a:e} -> {b:e}, order {order:.2}");
}

/// Periodic ghosts: a uniform state advected across a periodic 1D box stays
/// uniform, and total momentum stays exactly what it was.
#[test]
fn periodic_box_keeps_a_uniform_advected_state() {
    let mut p = Particles::default();
    let dx = 0.01;
    for x in fill(
        Shape::Box {
            min: DVec3::ZERO,
            max: DVec3::X,
        },
        dx,
        Dimension::One,
        |_| true,
    ) {
        p.push(x, DVec3::new(0.7, 0.0, 0.0), 1.0, 2.5, dx, 1.2 * dx, 0);
    }
    let b = vec![Boundary::Periodic {
        axis: Axis::X,
        min: 0.0,
        max: 1.0,
    }];
    let mut sim = Simulation::new(
        config(
            Dimension::One,
            b,
            Material::IdealGas(IdealGas { gamma: 1.4 }),
        ),
        p,
    )
    .unwrap();
    sim.advance_to(2.0).unwrap(); // 1.4 box crossings
    let p = &sim.particles;
    assert!(p.position.iter().all(|x| x.x >= 0.0 && x.x < 1.0));
    for i in 0..p.len() {
        assert!(
            (p.density[i] - 1.0).abs() < 1e-10,
            "rho[{i}] = {}",
            p.density[i]
        );
        assert!((p.velocity[i].x - 0.7).abs() < 1e-10);
    }
}

/// A mirror plane is equivalent to the mirrored full problem: a tin slab
/// heated to 1 GPa on [0, L] with a mirror at 0 matches the right half of the
/// free slab on [−L, L].
#[test]
fn mirror_plane_matches_the_full_symmetric_problem() {
    let eos = MieGruneisen::tin();
    let e0 = {
        use droplet_rig::materials::eos::EquationOfState;
        eos.specific_energy(eos.rho0, 1e9)
    };
    let dx = 1e-7;
    let make = |min: f64| {
        let mut p = Particles::default();
        for x in fill(
            Shape::Box {
                min: DVec3::splat(min),
                max: DVec3::splat(5e-6),
            },
            dx,
            Dimension::One,
            |_| true,
        ) {
            p.push(x, DVec3::ZERO, eos.rho0, e0, eos.rho0 * dx, 1.2 * dx, 0);
        }
        p
    };
    let mirror = vec![Boundary::Mirror {
        axis: Axis::X,
        position: 0.0,
    }];
    let mut half = Simulation::new(
        config(Dimension::One, mirror, Material::MieGruneisen(eos)),
        make(0.0),
    )
    .unwrap();
    let mut full = Simulation::new(
        config(Dimension::One, vec![], Material::MieGruneisen(eos)),
        make(-5e-6),
    )
    .unwrap();
    let t = 3e-9;
    half.advance_to(t).unwrap();
    full.advance_to(t).unwrap();
    let (ph, pf) = (half.pressures(), full.pressures());
    let n = half.particles.len();
    let off = full.particles.len() - n;
    let mut worst: f64 = 0.0;
    for i in 0..n {
        assert!(
            (half.particles.position[i].x - full.particles.position[off + i].x).abs() < 1e-3 * dx
        );
        worst = worst.max((ph[i] - pf[off + i]).abs());
    }
    // The two runs take different time steps; agreement is to integration error.
    assert!(worst < 2e-3 * 1e9, "max |P_half - P_full| = {worst:e} Pa");
}

fn one_particle_sim(e: f64, v: DVec3) -> Result<Simulation, SolverError> {
    let mut p = Particles::default();
    p.push(DVec3::ZERO, v, 1.0, e, 0.01, 0.012, 0);
    p.push(
        DVec3::new(0.01, 0.0, 0.0),
        DVec3::ZERO,
        1.0,
        1.0,
        0.01,
        0.012,
        0,
    );
    Simulation::new(
        config(
            Dimension::One,
            vec![],
            Material::IdealGas(IdealGas { gamma: 1.4 }),
        ),
        p,
    )
}

#[test]
fn negative_energy_names_the_particle() {
    let err = one_particle_sim(-1.0, DVec3::ZERO).err().unwrap();
    assert_eq!(
        err,
        SolverError::NegativeEnergy {
            step: 0,
            particle: 0,
            position_m: [0.0; 3],
            value: -1.0
        }
    );
    assert!(
        err.to_string()
            .contains("particle 0 at (0.0000e0, 0.0000e0, 0.0000e0) m")
    );
}

#[test]
fn nan_velocity_names_the_particle_and_quantity() {
    let err = one_particle_sim(1.0, DVec3::new(f64::NAN, 0.0, 0.0))
        .err()
        .unwrap();
    assert!(
        matches!(
            err,
            SolverError::NonFinite {
                particle: 0,
                quantity: "vx",
                ..
            }
        ),
        "{err}"
    );
}

#[test]
fn time_step_collapse_stops_the_run() {
    let p = gas_box(Dimension::One, 0.01);
    let mut cfg = config(
        Dimension::One,
        vec![],
        Material::IdealGas(IdealGas { gamma: 1.4 }),
    );
    cfg.numerics.dt_floor_s = 1.0; // far above any stable step
    let mut sim = Simulation::new(cfg, p).unwrap();
    let err = sim.step(f64::INFINITY).unwrap_err();
    assert!(
        matches!(err, SolverError::TimeStepCollapse { step: 0, .. }),
        "{err}"
    );
}

#[test]
fn leaving_the_domain_stops_the_run() {
    let mut p = Particles::default();
    for x in fill(
        Shape::Box {
            min: DVec3::ZERO,
            max: DVec3::X * 0.1,
        },
        0.01,
        Dimension::One,
        |_| true,
    ) {
        p.push(x, DVec3::new(1.0, 0.0, 0.0), 1.0, 1.0, 0.01, 0.012, 0);
    }
    let mut cfg = config(
        Dimension::One,
        vec![],
        Material::IdealGas(IdealGas { gamma: 1.4 }),
    );
    cfg.domain = Some((DVec3::splat(-1.0), DVec3::splat(0.2)));
    let mut sim = Simulation::new(cfg, p).unwrap();
    let err = sim.advance_to(1.0).unwrap_err();
    match err {
        SolverError::LeftDomain { x, .. } => assert!(x > 0.2),
        other => panic!("unexpected {other}"),
    }
}

/// Planar Noh (two cold slabs at ±1, γ = 5/3): exact post-shock ρ = 4 with
/// e = 0.5. Summation density reproduces it; the continuity form
/// under-compresses across so strong a shock (3.25 measured), which is why
/// the Noh verification scenes use `density: summation`.
#[test]
fn planar_noh_post_shock_state_with_summation_density() {
    use droplet_rig::sph::solver::DensityModel;
    let gas = Material::IdealGas(IdealGas { gamma: 5.0 / 3.0 });
    let dx = 0.01;
    let run = |density: DensityModel| {
        let mut p = Particles::default();
        for x in fill(
            Shape::Box {
                min: DVec3::splat(-1.0),
                max: DVec3::splat(1.0),
            },
            dx,
            Dimension::One,
            |_| true,
        ) {
            let v = if x.x < 0.0 { 1.0 } else { -1.0 };
            p.push(x, DVec3::new(v, 0.0, 0.0), 1.0, 1.5e-12, dx, 1.2 * dx, 0);
        }
        let mut cfg = config(Dimension::One, vec![], gas.clone());
        cfg.numerics.impedance = droplet_rig::sph::riemann::Impedance::Shock;
        cfg.numerics.density = density;
        let mut sim = Simulation::new(cfg, p).unwrap();
        sim.advance_to(0.6).unwrap();
        let sel: Vec<usize> = (0..sim.particles.len())
            .filter(|&i| (0.03..0.15).contains(&sim.particles.position[i].x))
            .collect();
        let mean = |f: &[f64]| sel.iter().map(|&i| f[i]).sum::<f64>() / sel.len() as f64;
        (
            mean(&sim.particles.density),
            mean(&sim.particles.specific_energy),
        )
    };
    let (rho, e) = run(DensityModel::Summation);
    assert!((rho - 4.0).abs() < 0.08, "summation: rho = {rho}");
    assert!((e - 0.5).abs() < 0.01, "summation: e = {e}");
    let (rho_c, _) = run(DensityModel::Continuity);
    assert!(
        rho_c < 3.6,
        "continuity density is known to under-compress here (got {rho_c})"
    );
}

/// A tin slab at rest with free faces, `density: interior_summation`: the interior takes summation density, the layer
/// within the kernel of each face stays on continuity, and after 200 steps
/// every density is still ρ0 to 1e-9 (summation at the faces would sit up
/// to 50 % low there and pull the faces inward).
#[test]
fn a_slab_at_rest_keeps_its_density_with_summation_inside_and_continuity_at_the_faces() {
    let tin = MieGruneisen::tin();
    let (dx, n) = (1e-8, 200);
    let rho0 = tin.rho0;
    let mut p = Particles::default();
    for k in 0..n {
        let x = (k as f64 + 0.5) * dx;
        p.push(
            DVec3::new(x, 0.0, 0.0),
            DVec3::ZERO,
            rho0,
            0.0,
            rho0 * dx,
            1.2 * dx,
            0,
        );
    }
    let mut cfg = config(Dimension::One, vec![], Material::MieGruneisen(tin));
    cfg.numerics.density = DensityModel::InteriorSummation;
    let mut sim = Simulation::new(cfg, p).unwrap();
    let inside = sim.summation_particles();
    assert!(
        (n - 8..n - 1).contains(&inside),
        "{inside} of {n} particles on summation: the face layers should be 1–4 particles each"
    );
    for _ in 0..200 {
        sim.step(f64::INFINITY).unwrap();
    }
    let worst = sim
        .particles
        .density
        .iter()
        .map(|r| (r - rho0).abs() / rho0)
        .fold(0.0, f64::max);
    assert!(worst < 1e-9, "density moved by {worst:e} of rho0 at rest");
    assert_eq!(sim.summation_particles(), inside);
}

/// Two gas particles flying apart: the acoustic pair pressure would be
/// negative (a gas pulling on itself); a gas holds no tension, so the pair
/// opens a vacuum and exerts no force, and the particles coast.
#[test]
fn gas_particles_flying_apart_exert_no_tension() {
    let mut p = Particles::default();
    p.push(
        DVec3::ZERO,
        DVec3::new(-5.0, 0.0, 0.0),
        1.0,
        0.1,
        0.01,
        0.012,
        0,
    );
    p.push(
        DVec3::new(0.01, 0.0, 0.0),
        DVec3::new(5.0, 0.0, 0.0),
        1.0,
        0.1,
        0.01,
        0.012,
        0,
    );
    let mut sim = Simulation::new(
        config(
            Dimension::One,
            vec![],
            Material::IdealGas(IdealGas { gamma: 1.4 }),
        ),
        p,
    )
    .unwrap();
    sim.step(1e-5).unwrap();
    let v = &sim.particles.velocity;
    // P = 0.04 pushes them apart a little; tension would slow them down.
    assert!(v[0].x <= -5.0 && v[1].x >= 5.0, "{:?}", v);
}
