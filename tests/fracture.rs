//! Pair fracture at the rate-dependent tensile strength (docs/physics.md §4.5b).

use droplet_rig::materials::eos::{EquationOfState, Material, MieGruneisen, TensionBranch};
use droplet_rig::sph::fracture::TensileStrength;
use droplet_rig::sph::kernel::Dimension;
use droplet_rig::sph::lattice::{Shape, fill};
use droplet_rig::sph::particles::Particles;
use droplet_rig::sph::{Simulation, SolverConfig};
use glam::DVec3;

/// A tin slab at ρ0, P = 0, with v = ε̇ x, linear tension branch (so that
/// P = −ρ0 c0² ε̇ t exactly in uniform stretch), fracture on.
fn stretched_slab(rate: f64, t_f: f64) -> Simulation {
    let eos = MieGruneisen {
        tension_branch: TensionBranch::Linear,
        ..MieGruneisen::tin()
    };
    let reach = eos.c0 * t_f; // release travels this far by t_f
    let dx = reach / 20.0;
    let half = 10.0 * reach;
    let mut p = Particles::default();
    for x in fill(
        Shape::Box {
            min: DVec3::splat(-half),
            max: DVec3::splat(half),
        },
        dx,
        Dimension::One,
        |_| true,
    ) {
        p.push(
            x,
            DVec3::new(rate * x.x, 0.0, 0.0),
            eos.rho0,
            0.0,
            eos.rho0 * dx,
            1.2 * dx,
            0,
        );
    }
    fracturing_1d(eos, p)
}

/// A 1D simulation of `p` in `eos` with fracture on and no time-step floor.
fn fracturing_1d(eos: MieGruneisen, p: Particles) -> Simulation {
    let mut config = SolverConfig {
        fracture: Some(TensileStrength::default()),
        ..SolverConfig::new(Dimension::One, vec![Material::MieGruneisen(eos)])
    };
    config.numerics.dt_floor_s = 0.0;
    Simulation::new(config, p).unwrap()
}

/// A uniformly stretched slab breaks at t_f = σ(ε̇)/(ρ0 c0² ε̇) within 10 %,
/// at 1e8, 1e9 and 1e10 1/s (t_f = 214, 42.7 and 8.9 ps).
#[test]
fn stretched_slab_breaks_at_the_rate_dependent_strength() {
    let tin = MieGruneisen::tin();
    let strength = TensileStrength::default();
    for rate in [1e8, 1e9, 1e10] {
        let t_f = strength.at(rate) / (tin.rho0 * tin.c0 * tin.c0 * rate);
        let mut sim = stretched_slab(rate, t_f);
        while sim.broken_pairs() == 0 {
            assert!(sim.time_s < 2.0 * t_f, "rate {rate}: no fracture by 2 t_f");
            sim.step(t_f / 50.0).unwrap();
        }
        let err = (sim.time_s - t_f).abs() / t_f;
        eprintln!(
            "rate {rate:e}: first break at {:.4e} s, t_f = {t_f:.4e} s, error {:.2} %",
            sim.time_s,
            100.0 * err
        );
        assert!(
            err < 0.10,
            "rate {rate}: broke at {:e} s, expected {t_f:e} s ({:.1} %)",
            sim.time_s,
            100.0 * err
        );
    }
}

/// Once broken, the cracks carry no tension: at 3 t_f the stretched slab
/// has relaxed to above −σ everywhere, while the same slab without fracture
/// pulls at about −3σ in its interior.
#[test]
fn broken_pairs_carry_no_tension() {
    let tin = MieGruneisen::tin();
    let rate = 1e9;
    let sigma = TensileStrength::default().at(rate);
    let t_f = sigma / (tin.rho0 * tin.c0 * tin.c0 * rate);
    let mut sim = stretched_slab(rate, t_f);
    sim.advance_to(3.0 * t_f).unwrap();
    assert!(sim.broken_pairs() > 0);
    let p = sim.pressures();
    let min = p.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(
        min > -sigma,
        "most tensile pressure {min:e} Pa after fracture (sigma {sigma:e})"
    );
    // Control: fracture off.
    let mut intact = stretched_slab(rate, t_f);
    let mut cfg_off = intact.config().clone();
    cfg_off.fracture = None;
    intact = Simulation::new(cfg_off, intact.particles.clone()).unwrap();
    intact.advance_to(3.0 * t_f).unwrap();
    let centre_p = {
        let q = intact.pressures();
        let x = &intact.particles.position;
        let i = (0..q.len())
            .min_by(|&a, &b| x[a].x.abs().total_cmp(&x[b].x.abs()))
            .unwrap();
        q[i]
    };
    assert!(
        (centre_p + 3.0 * sigma).abs() < 0.1 * sigma,
        "intact centre {centre_p:e} Pa vs -3 sigma"
    );
    let _ = Material::MieGruneisen(tin).state(tin.rho0, 0.0);
}

/// A 1D tin slab at rest at density `rho`, in uniform tension `p_pa`
/// (same-formula tension branch, fracture on), 200 particles 10 nm apart.
fn slab_in_tension(rho: f64, p_pa: f64) -> Simulation {
    let eos = MieGruneisen::tin();
    let e = eos.specific_energy(rho, p_pa);
    let dx = 10e-9;
    let mut p = Particles::default();
    for k in 0..200 {
        let x = DVec3::new((k as f64 - 99.5) * dx, 0.0, 0.0);
        p.push(x, DVec3::ZERO, rho, e, rho * dx, 1.2 * dx, 0);
    }
    fracturing_1d(eos, p)
}

/// Past the spinodal (ρ < ρ_sp = ρ0 s/(1 + s) = 4039 kg/m³) a liquid holds
/// no tension: a slab at 0.5 ρ0 pulling at −0.05 GPa breaks nearly every
/// pair in its first step, while the same tension at 0.95 ρ0, below the
/// quasi-static strength σ0 = 0.12 GPa, holds for 20 steps.
#[test]
fn a_liquid_past_the_spinodal_holds_no_tension() {
    let tin = MieGruneisen::tin();
    let p = -0.05e9;
    assert!(p > -TensileStrength::default().at(0.0));
    let mut cavitated = slab_in_tension(0.5 * tin.rho0, p);
    cavitated.step(1.0).unwrap();
    let pairs = cavitated.pair_count() / 2;
    assert!(
        cavitated.broken_pairs() as f64 >= 0.9 * pairs as f64,
        "past the spinodal: {} of {pairs} pairs broken",
        cavitated.broken_pairs()
    );
    let mut intact = slab_in_tension(0.95 * tin.rho0, p);
    for _ in 0..20 {
        intact.step(1.0).unwrap();
    }
    assert_eq!(
        intact.broken_pairs(),
        0,
        "above the spinodal the slab holds"
    );
}

/// Removing particles (ablation) keeps the broken-pair records of the rest
/// and the run continues.
#[test]
fn removing_particles_keeps_the_cracks_of_the_rest() {
    let tin = MieGruneisen::tin();
    let rate = 1e9;
    let t_f = TensileStrength::default().at(rate) / (tin.rho0 * tin.c0 * tin.c0 * rate);
    let mut sim = stretched_slab(rate, t_f);
    sim.advance_to(2.0 * t_f).unwrap();
    let before = sim.broken_pairs();
    assert!(before > 0);
    let n = sim.particles.len();
    let mass0: f64 = sim.particles.mass.iter().sum();
    let keep: Vec<bool> = (0..n).map(|i| sim.particles.position[i].x > 0.0).collect();
    let (removed_mass, _) = sim.remove_particles(&keep);
    assert!((removed_mass - 0.5 * mass0).abs() < 0.02 * mass0);
    assert_eq!(sim.particles.len(), keep.iter().filter(|k| **k).count());
    sim.step(t_f / 50.0).unwrap();
    let after = sim.broken_pairs();
    assert!(
        after > 0 && after < before,
        "broken pairs {before} -> {after}"
    );
}

/// A tin ring (a torus of cross-section radius 0.25 µm at r = 1 µm, in r–z
/// about the x axis)
/// flying outward at 3000 m/s: its hoop stretches at 3e9 1/s. Without
/// fracture the hoop tension (mean P −2.3 GPa at 60 ps) decelerates it;
/// with fracture its rings break in hoop tension, carry none after, and
/// the ring coasts. (In r–z the hoop is not a pair of the meridian plane:
/// without the hoop break the ring could not fail.)
#[test]
fn an_expanding_ring_breaks_in_hoop_tension_and_coasts() {
    let yaml = |fracture: &str| {
        format!(
            "name: ring\ndimension: axisymmetric\nmaterials:\n  tin: {{mie_gruneisen: {{}}}}\n{fracture}\
             regions:\n  - material: tin\n    shape: {{sphere: {{centre_m: [0, 1.0e-6, 0], radius_m: 2.5e-7}}}}\n    \
             spacing_m: 2.5e-8\n    density_kg_m3: 6824.0\n    pressure_pa: 0.0\n    \
             velocity: {{uniform: [0, 3000.0, 0]}}\nend_time_s: 6.0e-11\n"
        )
    };
    let run = |fracture: &str| {
        let scene = droplet_rig::scene::Scene::from_yaml(&yaml(fracture)).unwrap();
        let (config, particles) = scene.build().unwrap();
        let mut sim = Simulation::new(config, particles).unwrap();
        sim.advance_to(scene.end_time_s).unwrap();
        let p = &sim.particles;
        let m: f64 = p.mass.iter().sum();
        let v_r = p
            .mass
            .iter()
            .zip(&p.velocity)
            .map(|(m, v)| m * v.y)
            .sum::<f64>()
            / m;
        (sim.broken_hoops(), v_r, p.len())
    };
    let (broken, coasting, n) = run("fracture: {}\n");
    let (intact, decelerated, _) = run("");
    assert_eq!(intact, 0);
    assert!(
        broken > n / 2,
        "{broken} of {n} rings broke in hoop tension"
    );
    assert!(coasting > 2999.0, "the broken ring coasts: {coasting} m/s");
    assert!(
        decelerated < 2995.0,
        "the intact ring is held back: {decelerated} m/s"
    );
}
