//! The verification suite at reduced size: every row must meet its
//! tolerance. Exact answers come from `sph::exact` (tested against
//! docs/physics.md §4's independently computed tables in its unit tests).

use droplet_rig::verify::{Size, run_case};

fn assert_case_passes(name: &str) {
    let rows = run_case(name, Size::Quick).unwrap();
    assert!(!rows.is_empty());
    let failed: Vec<_> = rows.iter().filter(|r| !r.pass).collect();
    assert!(failed.is_empty(), "{name}: failing rows {failed:#?}");
}

#[test]
fn sod_converges_with_order_at_least_0_6() {
    assert_case_passes("sod");
}

/// Toro's test 3 with the default numerics (interior-summation density): the
/// 6× shock compression is reached and L1(ρ) converges.
#[test]
fn strong_shock_converges_to_the_six_fold_compression() {
    assert_case_passes("strong_shock");
}

/// Toro's test 2 with the default numerics (interior-summation density): the
/// near-vacuum keeps e > 0 and L1(ρ) converges.
#[test]
fn near_vacuum_rarefactions_converge_with_positive_energy() {
    assert_case_passes("near_vacuum");
}

/// The axisymmetric (r–z) geometry: a uniform gas at rest stays at rest to
/// round-off (axis rows included), Sod along z matches the planar solver,
/// spherical Noh reaches its post-shock density 64, cylindrical Noh (all
/// of it converging onto the axis) 16 with the energy drift within 1e-3
/// (1.3e-3 before the axis pairs' dissipation took the ring's own
/// circumference), and a free tin sphere breathes with the period 2R/c.
#[test]
fn the_r_z_geometry_holds_rest_matches_planar_sod_spherical_and_cylindrical_noh_and_the_breathing_sphere()
 {
    assert_case_passes("rest_rz");
    assert_case_passes("sod_rz");
    assert_case_passes("noh_rz");
    assert_case_passes("noh_cyl_rz");
    assert_case_passes("breathing_rz");
}

#[test]
fn tin_impact_matches_the_hugoniot() {
    assert_case_passes("tin_impact");
}

#[test]
fn two_rarefaction_tension_matches_the_isentrope() {
    assert_case_passes("two_rarefaction");
}

/// Noh post-shock density away from the origin (summation density, shock
/// impedance; see the case NOTE.md for why).
#[test]
fn noh_post_shock_density_in_2d_and_3d() {
    assert_case_passes("noh_2d");
    assert_case_passes("noh_3d");
}

/// The parts of the Noh solution the solver does reproduce (2D, quick):
/// shock radius, pre-shock compression and post-shock specific energy.
#[test]
fn noh_2d_shock_radius_preshock_density_and_energy() {
    use droplet_rig::scene::Scene;
    use droplet_rig::sph::Simulation;
    use droplet_rig::sph::exact::noh::{noh_shock_radius, noh_solution};
    let mut scene = Scene::from_yaml(include_str!("verification/noh_2d/scene.yaml")).unwrap();
    scene.regions[0].spacing_m *= 2.0;
    let (cfg, p) = scene.build().unwrap();
    let mut sim = Simulation::new(cfg, p).unwrap();
    sim.advance_to(scene.end_time_s).unwrap();
    let (g, t) = (5.0 / 3.0, sim.time_s);
    let rs = noh_shock_radius(g, t);
    let p = &sim.particles;
    let r: Vec<f64> = p.position.iter().map(|x| x.length()).collect();
    let mean = |lo: f64, hi: f64, f: &dyn Fn(usize) -> f64| {
        let sel: Vec<usize> = (0..p.len()).filter(|&i| r[i] > lo && r[i] < hi).collect();
        sel.iter().map(|&i| f(i)).sum::<f64>() / sel.len() as f64
    };
    // Pre-shock: rho = 1 + t/r at r = 1.5 r_s.
    let pre = mean(1.4 * rs, 1.6 * rs, &|i| p.density[i]);
    let pre_exact = noh_solution(2, g, t, 1.5 * rs).rho;
    assert!(
        (pre - pre_exact).abs() / pre_exact < 0.05,
        "pre-shock {pre} vs {pre_exact}"
    );
    // Post-shock specific energy u0^2/2 = 0.5.
    let e = mean(0.25 * rs, 0.75 * rs, &|i| p.specific_energy[i]);
    assert!((e - 0.5).abs() < 0.025, "post-shock e = {e}");
    // Shock radius: where the radial speed crosses 0.5.
    let ur = |i: usize| p.velocity[i].dot(p.position[i]) / r[i];
    let front = (0..p.len())
        .filter(|&i| ur(i) > -0.5)
        .map(|i| r[i])
        .fold(0.0, f64::max);
    assert!(
        (front - rs).abs() / rs < 0.15,
        "shock at {front}, exact {rs}"
    );
}

#[test]
fn stretched_slab_fracture_time() {
    assert_case_passes("fracture_stretch");
}
