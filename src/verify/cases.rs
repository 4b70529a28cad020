//! The verification cases. Each builds its scene from the shipped YAML,
//! runs the solver and scores the result against `sph::exact`.

use super::{Row, Size, Tolerance, observed_order};
use crate::materials::eos::MieGruneisen;
use crate::output::drifts;
use crate::scene::Scene;
use crate::sph::exact::hugoniot::shock_state;
use crate::sph::exact::ideal_gas_riemann::{IdealGasRiemann, Primitive};
use crate::sph::exact::noh::{noh_shock_radius, noh_solution};
use crate::sph::exact::rarefaction::two_rarefaction as exact_two_rarefaction;
use crate::sph::{Simulation, SolverConfig};
use anyhow::{Context, Result};
use glam::DVec3;

const SOD: &str = include_str!("../../tests/verification/sod/scene.yaml");
const TIN_IMPACT: &str = include_str!("../../tests/verification/tin_impact/scene.yaml");
const NOH_2D: &str = include_str!("../../tests/verification/noh_2d/scene.yaml");
const NOH_3D: &str = include_str!("../../tests/verification/noh_3d/scene.yaml");
const TWO_RAREFACTION: &str = include_str!("../../tests/verification/two_rarefaction/scene.yaml");
const FRACTURE_STRETCH: &str = include_str!("../../tests/verification/fracture_stretch/scene.yaml");
const STRONG_SHOCK: &str = include_str!("../../tests/verification/strong_shock/scene.yaml");
const NEAR_VACUUM: &str = include_str!("../../tests/verification/near_vacuum/scene.yaml");
const NOH_RZ: &str = include_str!("../../tests/verification/noh_rz/scene.yaml");
const NOH_CYL_RZ: &str = include_str!("../../tests/verification/noh_cyl_rz/scene.yaml");
const REST_RZ: &str = include_str!("../../tests/verification/rest_rz/scene.yaml");
const SOD_RZ: &str = include_str!("../../tests/verification/sod_rz/scene.yaml");
const BREATHING_RZ: &str = include_str!("../../tests/verification/breathing_rz/scene.yaml");

/// Parse a shipped scene and scale its lattice spacing.
fn scene(text: &str, spacing_scale: f64) -> Result<Scene> {
    let mut s = Scene::from_yaml(text).context("shipped verification scene")?;
    for r in &mut s.regions {
        r.spacing_m *= spacing_scale;
    }
    Ok(s)
}

fn simulation(s: &Scene) -> Result<Simulation> {
    let (config, particles): (SolverConfig, _) = s.build()?;
    Ok(Simulation::new(config, particles)?)
}

/// Toro's exact solution of an ideal-gas (γ = 1.4) Riemann problem between
/// left and right states (ρ, u, p).
fn gas_riemann(left: (f64, f64, f64), right: (f64, f64, f64)) -> Result<IdealGasRiemann> {
    let state = |(rho, u, p): (f64, f64, f64)| Primitive { rho, u, p };
    IdealGasRiemann::solve(1.4, state(left), state(right)).map_err(anyhow::Error::msg)
}

/// Toro's exact solution of the Sod problem (γ = 1.4, (1, 0, 1) | (0.125, 0, 0.1)).
fn sod_exact() -> Result<IdealGasRiemann> {
    gas_riemann((1.0, 0.0, 1.0), (0.125, 0.0, 0.1))
}

/// Sod shock tube (docs/physics.md §4.1): L1 density error against Toro's exact
/// solver at three resolutions and the observed order. Tolerance: order ≥ 0.6,
/// the lower end of what shock-capturing SPH shows for ρ (docs/physics.md §4).
pub fn sod(size: Size) -> Result<Vec<Row>> {
    let scales: &[f64] = match size {
        Size::Quick => &[2.0, 1.0, 0.5],
        Size::Full => &[1.0, 0.5, 0.25],
    };
    let exact = sod_exact()?;
    let mut rows = Vec::new();
    let (mut ns, mut errs) = (Vec::new(), Vec::new());
    for &k in scales {
        let s = scene(SOD, k)?;
        let mut sim = simulation(&s)?;
        let start = sim.totals();
        sim.advance_to(s.end_time_s)?;
        let t = sim.time_s;
        let p = &sim.particles;
        let l1 = (0..p.len())
            .map(|i| (p.density[i] - exact.sample(p.position[i].x / t).rho).abs())
            .sum::<f64>()
            / p.len() as f64;
        let n = p.len();
        let (_, _, de) = drifts(&start, &sim.totals());
        rows.push(Row::info("sod L1(rho)", n, l1, None));
        rows.push(Row::error_at_most("sod energy drift", n, de, 1e-3));
        ns.push(n as f64);
        errs.push(l1);
    }
    let order = observed_order(&ns, &errs);
    rows.push(Row {
        case: "sod L1(rho) convergence".into(),
        particles: *ns.last().unwrap() as usize,
        error: *errs.last().unwrap(),
        order: Some(order),
        tolerance: Some(Tolerance::OrderAtLeast(0.6)),
        pass: order >= 0.6,
    });
    Ok(rows)
}

/// One run of an ideal-gas (γ = 1.4) Riemann problem scored against
/// Toro's exact solution: the particles' (x, ρ) at t, the energy drift and
/// the L1 density error over |x| < `window` (normalised by max ρ_exact there).
struct GasRun {
    n: usize,
    x_over_t: Vec<f64>,
    density: Vec<f64>,
    l1: f64,
    energy_drift: f64,
}

fn gas_run(text: &str, scale: f64, exact: &IdealGasRiemann, window: f64) -> Result<GasRun> {
    let s = scene(text, scale)?;
    let mut sim = simulation(&s)?;
    let start = sim.totals();
    sim.advance_to(s.end_time_s)?;
    let t = sim.time_s;
    let p = &sim.particles;
    let sel: Vec<usize> = (0..p.len())
        .filter(|&i| p.position[i].x.abs() < window)
        .collect();
    anyhow::ensure!(!sel.is_empty(), "no particles in |x| < {window}");
    let exact_rho = |i: usize| exact.sample(p.position[i].x / t).rho;
    let max_exact = sel.iter().map(|&i| exact_rho(i)).fold(0.0, f64::max);
    let l1 = sel
        .iter()
        .map(|&i| (p.density[i] - exact_rho(i)).abs())
        .sum::<f64>()
        / (sel.len() as f64 * max_exact);
    let (_, _, energy_drift) = drifts(&start, &sim.totals());
    Ok(GasRun {
        n: p.len(),
        x_over_t: p.position.iter().map(|x| x.x / t).collect(),
        density: p.density.clone(),
        l1,
        energy_drift,
    })
}

/// The L1 rows of a resolution study and its observed-order row (≥ 0.6,
/// the criterion of the Sod case).
fn convergence_rows(name: &str, runs: &[GasRun]) -> Vec<Row> {
    let mut rows = Vec::new();
    for r in runs {
        rows.push(Row::info(format!("{name} L1(rho)"), r.n, r.l1, None));
        rows.push(Row::error_at_most(
            format!("{name} energy drift"),
            r.n,
            r.energy_drift,
            1e-3,
        ));
    }
    let ns: Vec<f64> = runs.iter().map(|r| r.n as f64).collect();
    let errs: Vec<f64> = runs.iter().map(|r| r.l1).collect();
    let order = observed_order(&ns, &errs);
    rows.push(Row {
        case: format!("{name} L1(rho) convergence"),
        particles: *ns.last().unwrap() as usize,
        error: *errs.last().unwrap(),
        order: Some(order),
        tolerance: Some(Tolerance::OrderAtLeast(0.6)),
        pass: order >= 0.6,
    });
    rows
}

/// Spacing scales of the 1D gas studies: three resolutions, doubling.
fn gas_scales(size: Size) -> &'static [f64] {
    match size {
        Size::Quick => &[2.0, 1.0, 0.5],
        Size::Full => &[1.0, 0.5, 0.25],
    }
}

/// Toro's test 3 (pressure ratio 1e5): the shock compresses the gas 6×, the
/// strong-shock limit (γ+1)/(γ−1). L1(ρ) at three resolutions with order
/// ≥ 0.6, and the mean density of the shocked shell (the middle 60 % between
/// contact and shock) within 1 % of ρ*_R = 5.99924 at the finest.
pub fn strong_shock(size: Size) -> Result<Vec<Row>> {
    let exact = gas_riemann((1.0, 0.0, 1000.0), (1.0, 0.0, 0.01))?;
    let runs = gas_scales(size)
        .iter()
        .map(|&k| gas_run(STRONG_SHOCK, k, &exact, 1.0))
        .collect::<Result<Vec<_>>>()?;
    let mut rows = convergence_rows("strong_shock", &runs);
    let ws = exact.wave_speeds();
    let (contact, shock) = (ws.contact, ws.right_head);
    let finest = runs.last().unwrap();
    let shell: Vec<f64> = (0..finest.n)
        .filter(|&i| {
            let f = (finest.x_over_t[i] - contact) / (shock - contact);
            f > 0.2 && f < 0.8
        })
        .map(|i| finest.density[i])
        .collect();
    anyhow::ensure!(!shell.is_empty(), "no particles in the shocked shell");
    let mean = shell.iter().sum::<f64>() / shell.len() as f64;
    let want = exact.rho_star_right;
    rows.push(Row::error_at_most(
        format!("strong_shock shocked rho ({want:.5})"),
        finest.n,
        (mean - want).abs() / want,
        1e-2,
    ));
    Ok(rows)
}

/// Toro's test 2 (the "123" problem): two rarefactions leave a near-vacuum
/// (ρ = 0.0219) at the centre. L1(ρ) over |x| < 0.5 at three resolutions
/// with order ≥ 0.6; the run must keep e > 0 throughout (the solver stops
/// on a negative internal energy). The density of the two particles nearest
/// the centre is reported beside the exact 0.02185.
pub fn near_vacuum(size: Size) -> Result<Vec<Row>> {
    let exact = gas_riemann((1.0, -2.0, 0.4), (1.0, 2.0, 0.4))?;
    let runs = gas_scales(size)
        .iter()
        .map(|&k| gas_run(NEAR_VACUUM, k, &exact, 0.5))
        .collect::<Result<Vec<_>>>()?;
    let mut rows = convergence_rows("near_vacuum", &runs);
    let want = exact.rho_star_left;
    for r in &runs {
        // The two particles nearest the centre (the star region |x/t| < 0.35
        // holds only a few: the gas there is 46× sparser than at t = 0).
        let mut by_distance: Vec<usize> = (0..r.n).collect();
        by_distance.sort_by(|&a, &b| r.x_over_t[a].abs().total_cmp(&r.x_over_t[b].abs()));
        let mean = by_distance[..2].iter().map(|&i| r.density[i]).sum::<f64>() / 2.0;
        rows.push(Row::info(
            format!("near_vacuum centre rho ({want:.5})"),
            r.n,
            (mean - want).abs() / want,
            None,
        ));
    }
    Ok(rows)
}

/// Position of the right-moving shock: the largest x > 0 where P crosses
/// half the Hugoniot pressure (linear interpolation between particles).
fn shock_position(x: &[f64], p: &[f64], half: f64) -> Option<f64> {
    let mut idx: Vec<usize> = (0..x.len()).filter(|&i| x[i] > 0.0).collect();
    idx.sort_by(|&a, &b| x[a].total_cmp(&x[b]));
    idx.windows(2)
        .rev()
        .find(|w| p[w[0]] >= half && p[w[1]] < half)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            x[a] + (half - p[a]) * (x[b] - x[a]) / (p[b] - p[a])
        })
}

/// Tin planar impact at ±500 m/s (docs/physics.md §4.2): plateau P and ρ and the
/// shock speed in the material frame, each within 1 % of the Hugoniot;
/// momentum conserved to round-off; energy drift bounded.
pub fn tin_impact(size: Size) -> Result<Vec<Row>> {
    let s = scene(TIN_IMPACT, if size == Size::Quick { 2.0 } else { 1.0 })?;
    let hug = shock_state(&MieGruneisen::tin(), 500.0);
    let mut sim = simulation(&s)?;
    let start = sim.totals();
    let (mut ts, mut xs) = (Vec::new(), Vec::new());
    for &t in s
        .output_times_s
        .iter()
        .chain(std::iter::once(&s.end_time_s))
    {
        sim.advance_to(t)?;
        let x: Vec<f64> = sim.particles.position.iter().map(|p| p.x).collect();
        let xs_t =
            shock_position(&x, &sim.pressures(), 0.5 * hug.pressure).context("no shock found")?;
        ts.push(t);
        xs.push(xs_t);
    }
    // Lab-frame shock speed from a least-squares line; material frame adds up.
    let k = ts.len() as f64;
    let (mt, mx) = (ts.iter().sum::<f64>() / k, xs.iter().sum::<f64>() / k);
    let slope = ts
        .iter()
        .zip(&xs)
        .map(|(t, x)| (t - mt) * (x - mx))
        .sum::<f64>()
        / ts.iter().map(|t| (t - mt) * (t - mt)).sum::<f64>();
    let us = slope + hug.particle_velocity;
    let x_shock = *xs.last().unwrap();
    let p = sim.pressures();
    let parts = &sim.particles;
    let plateau: Vec<usize> = (0..parts.len())
        .filter(|&i| {
            let ax = parts.position[i].x.abs();
            ax > 0.25 * x_shock && ax < 0.75 * x_shock
        })
        .collect();
    let mean = |f: &dyn Fn(usize) -> f64| {
        plateau.iter().map(|&i| f(i)).sum::<f64>() / plateau.len() as f64
    };
    let p_mean = mean(&|i| p[i]);
    let rho_mean = mean(&|i| parts.density[i]);
    let n = parts.len();
    let (_, dp, de) = drifts(&start, &sim.totals());
    let acoustic = MieGruneisen::tin().rho0 * MieGruneisen::tin().c0 * hug.particle_velocity;
    Ok(vec![
        Row::error_at_most(
            "tin_impact plateau P (10.833 GPa)",
            n,
            (p_mean - hug.pressure).abs() / hug.pressure,
            0.01,
        ),
        Row::error_at_most(
            "tin_impact plateau rho (8099.5 kg/m3)",
            n,
            (rho_mean - hug.density).abs() / hug.density,
            0.01,
        ),
        Row::error_at_most(
            "tin_impact shock speed (3175 m/s)",
            n,
            (us - hug.shock_velocity).abs() / hug.shock_velocity,
            0.01,
        ),
        Row::error_at_most(
            "tin_impact plateau vs acoustic 8.36 GPa (must differ)",
            n,
            // Passes only when the plateau is closer to the Hugoniot than to the acoustic value.
            (p_mean - hug.pressure).abs() / (p_mean - acoustic).abs(),
            0.5,
        ),
        Row::error_at_most("tin_impact momentum drift", n, dp, 1e-12),
        Row::error_at_most("tin_impact energy drift", n, de, 1e-3),
    ])
}

/// Noh implosion (docs/physics.md §4.3), γ = 5/3, t = 0.6: mean post-shock
/// density over 0.25 r_s < r < 0.75 r_s (away from the origin's wall
/// heating) within 5 % of 16 (2D) or 10 % of 64 (3D); L1(ρ) on r < 0.5 with
/// and without r < 3h reported.
pub fn noh(dim: usize, size: Size) -> Result<Vec<Row>> {
    let (text, tol) = if dim == 2 {
        (NOH_2D, 0.05)
    } else {
        (NOH_3D, 0.10)
    };
    let scale = match (dim, size) {
        (2, Size::Quick) => 2.0,
        (_, Size::Quick) => 1.6,
        _ => 1.0,
    };
    let (rows, _) = noh_rows(&format!("noh_{dim}d"), text, dim, tol, scale, |x| {
        x.length()
    })?;
    Ok(rows)
}

/// Spherical Noh in r–z (`dimension: axisymmetric`, the quarter meridian):
/// scored as `noh_3d` (post-shock ρ within 5 % of 64, as in 2D), with the
/// energy drift within 1e-3.
pub fn noh_rz(size: Size) -> Result<Vec<Row>> {
    let scale = if size == Size::Quick { 2.0 } else { 1.0 };
    let (mut rows, drift) = noh_rows("noh_rz", NOH_RZ, 3, 0.05, scale, |x| x.length())?;
    let n = rows[0].particles;
    rows.push(Row::error_at_most("noh_rz energy drift", n, drift, 1e-3));
    Ok(rows)
}

/// Cylindrical Noh in r–z: a column periodic along the axis whose whole
/// inflow converges onto the axis r = 0 (y), scored against the 2D
/// solution with r the distance from the axis (post-shock ρ within 5 % of
/// 16, as `noh_2d`), with the energy drift within 1e-3. Every ring of the
/// post-shock zone lies within r_s = t/3 of the axis, so this is the case
/// that tests the axis under strong compression.
pub fn noh_cyl_rz(size: Size) -> Result<Vec<Row>> {
    let scale = if size == Size::Quick { 2.0 } else { 1.0 };
    let (mut rows, drift) = noh_rows("noh_cyl_rz", NOH_CYL_RZ, 2, 0.05, scale, |x| x.y)?;
    let n = rows[0].particles;
    rows.push(Row::error_at_most(
        "noh_cyl_rz energy drift",
        n,
        drift,
        1e-3,
    ));
    Ok(rows)
}

/// Run a Noh scene and score it against the `dim`-dimensional solution at
/// r = `radius(x)` (|x| about the centre, or the distance from the axis):
/// the rows and the energy drift.
fn noh_rows(
    name: &str,
    text: &str,
    dim: usize,
    tol: f64,
    scale: f64,
    radius: fn(&DVec3) -> f64,
) -> Result<(Vec<Row>, f64)> {
    let s = scene(text, scale)?;
    let gamma = 5.0 / 3.0;
    let mut sim = simulation(&s)?;
    let start = sim.totals();
    sim.advance_to(s.end_time_s)?;
    let (_, _, drift) = drifts(&start, &sim.totals());
    let t = sim.time_s;
    let rs = noh_shock_radius(gamma, t);
    let p = &sim.particles;
    let post = noh_solution(dim, gamma, t, 0.5 * rs).rho;
    let r: Vec<f64> = p.position.iter().map(radius).collect();
    let shell: Vec<usize> = (0..p.len())
        .filter(|&i| r[i] > 0.25 * rs && r[i] < 0.75 * rs)
        .collect();
    anyhow::ensure!(!shell.is_empty(), "no particles in the post-shock shell");
    let mean = shell.iter().map(|&i| p.density[i]).sum::<f64>() / shell.len() as f64;
    let h_post = p
        .smoothing_length
        .iter()
        .zip(&r)
        .filter(|(_, r)| **r < rs)
        .map(|(h, _)| *h)
        .fold(0.0, f64::max);
    let l1 = |r_min: f64| {
        let sel: Vec<usize> = (0..p.len())
            .filter(|&i| r[i] < 0.5 && r[i] >= r_min)
            .collect();
        let max_exact = sel
            .iter()
            .map(|&i| noh_solution(dim, gamma, t, r[i]).rho)
            .fold(0.0, f64::max);
        sel.iter()
            .map(|&i| (p.density[i] - noh_solution(dim, gamma, t, r[i]).rho).abs())
            .sum::<f64>()
            / (sel.len() as f64 * max_exact)
    };
    let n = p.len();
    let rows = vec![
        Row::error_at_most(
            format!("{name} post-shock rho ({post:.0})"),
            n,
            (mean - post).abs() / post,
            tol,
        ),
        Row::info(format!("{name} L1(rho), r < 0.5"), n, l1(0.0), None),
        Row::info(
            format!("{name} L1(rho), 3h < r < 0.5"),
            n,
            l1(3.0 * h_post),
            None,
        ),
    ];
    Ok((rows, drift))
}

/// A uniform gas at rest in r–z (periodic along the axis, a wall at r = 1): after
/// t = 0.5, max |v|/c and max |ρ − 1| within 1e-10 (the hoop force balances
/// the pair sums on every ring, the axis rows included).
pub fn rest_rz(_size: Size) -> Result<Vec<Row>> {
    let s = scene(REST_RZ, 1.0)?;
    let mut sim = simulation(&s)?;
    sim.advance_to(s.end_time_s)?;
    let p = &sim.particles;
    let c = (1.4f64 * 1.0 / 1.0).sqrt();
    let speed = p.velocity.iter().map(|v| v.length()).fold(0.0, f64::max) / c;
    let density = p
        .density
        .iter()
        .map(|r| (r - 1.0).abs())
        .fold(0.0, f64::max);
    let n = p.len();
    Ok(vec![
        Row::error_at_most("rest_rz max |v|/c", n, speed, 1e-10),
        Row::error_at_most("rest_rz max |rho - 1|", n, density, 1e-10),
    ])
}

/// The breathing mode of a free tin sphere in r–z: from P = A j0(πr/R) at
/// rest (A = 10 MPa), the pressure at the centre swings to its first
/// minimum at half the period 2R/c (Lamb; the n = 1 radial mode of a
/// sphere with P(R) = 0, kR = π). The measured period (twice the time of
/// that minimum, a parabola through the three samples around it) within
/// 2 % of 2R/c, c the sound speed at (ρ0, P = 0); the energy drift within
/// 1e-3.
pub fn breathing_rz(_size: Size) -> Result<Vec<Row>> {
    use crate::materials::eos::EquationOfState;
    let s = scene(BREATHING_RZ, 1.0)?;
    let (config, mut particles) = s.build()?;
    let radius = 1.0e-6;
    let amplitude = 1.0e7;
    let material = config.materials[0].clone();
    let rho0 = particles.density[0];
    for (x, e) in particles
        .position
        .iter()
        .zip(&mut particles.specific_energy)
    {
        let k = std::f64::consts::PI * x.length() / radius;
        let j0 = if k > 0.0 { k.sin() / k } else { 1.0 };
        *e = material.specific_energy(rho0, amplitude * j0);
    }
    let c = material
        .state(rho0, material.specific_energy(rho0, 0.0))
        .sound_speed;
    let period = 2.0 * radius / c;
    let mut sim = Simulation::new(config, particles)?;
    let start = sim.totals();
    let centre = |sim: &Simulation| {
        let p = sim.pressures();
        let near: Vec<f64> = (0..p.len())
            .filter(|&i| sim.particles.position[i].length() < 0.2 * radius)
            .map(|i| p[i])
            .collect();
        near.iter().sum::<f64>() / near.len().max(1) as f64
    };
    let mut samples = vec![(0.0, centre(&sim))];
    while sim.time_s < 0.75 * period {
        sim.step(period / 400.0)?;
        samples.push((sim.time_s, centre(&sim)));
    }
    let (_, _, drift) = drifts(&start, &sim.totals());
    let k = (1..samples.len() - 1)
        .min_by(|&a, &b| samples[a].1.total_cmp(&samples[b].1))
        .context("no samples")?;
    let t_min = parabola_vertex(samples[k - 1], samples[k], samples[k + 1]);
    let n = sim.particles.len();
    Ok(vec![
        Row::error_at_most(
            format!("breathing_rz period (2R/c = {:.1} ps)", period * 1e12),
            n,
            (2.0 * t_min - period).abs() / period,
            0.02,
        ),
        Row::error_at_most("breathing_rz energy drift", n, drift, 1e-3),
    ])
}

/// The abscissa of the vertex of the parabola through three points.
fn parabola_vertex(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    let d = (a.0 - b.0) * (a.0 - c.0) * (b.0 - c.0);
    let p = (c.0 * (b.1 - a.1) + b.0 * (a.1 - c.1) + a.0 * (c.1 - b.1)) / d;
    let q = (c.0 * c.0 * (a.1 - b.1) + b.0 * b.0 * (c.1 - a.1) + a.0 * a.0 * (b.1 - c.1)) / d;
    -q / (2.0 * p)
}

/// Sod along the axis in r–z: L1(ρ) (all particles, sampled at z/t) within 1.5× the
/// L1 of the 1D solver at the same spacings, energy drift within 1e-3, and
/// the largest radial speed for information (exactly 0 would be planar).
pub fn sod_rz(_size: Size) -> Result<Vec<Row>> {
    let exact = sod_exact()?;
    let s = scene(SOD_RZ, 1.0)?;
    let mut sim = simulation(&s)?;
    let start = sim.totals();
    sim.advance_to(s.end_time_s)?;
    let (_, _, drift) = drifts(&start, &sim.totals());
    let t = sim.time_s;
    let p = &sim.particles;
    let l1 = (0..p.len())
        .map(|i| (p.density[i] - exact.sample(p.position[i].x / t).rho).abs())
        .sum::<f64>()
        / p.len() as f64;
    let v_r = p.velocity.iter().map(|v| v.y.abs()).fold(0.0, f64::max);
    // The planar solver at the same spacings (the 1D Sod scene at scale 2).
    let planar = scene(SOD, 2.0)?;
    let mut sim1 = simulation(&planar)?;
    sim1.advance_to(planar.end_time_s)?;
    let q = &sim1.particles;
    let l1_planar = (0..q.len())
        .map(|i| (q.density[i] - exact.sample(q.position[i].x / sim1.time_s).rho).abs())
        .sum::<f64>()
        / q.len() as f64;
    let n = p.len();
    Ok(vec![
        Row::info("sod_rz L1(rho), the 1D solver", q.len(), l1_planar, None),
        Row::error_at_most("sod_rz L1(rho) / 1D L1", n, l1 / l1_planar, 1.5),
        Row::error_at_most("sod_rz energy drift", n, drift, 1e-3),
        Row::info("sod_rz max |v_r| / u*", n, v_r / exact.u_star, None),
    ])
}

/// Two rarefactions meeting in a tin slab at P0 = 1 GPa (docs/physics.md §4.5a),
/// fracture off: mean pressure over |x| < 0.1 L at t = 0.75 L/c0 within 5 %
/// of the exact isentropic centre tension.
pub fn two_rarefaction(size: Size) -> Result<Vec<Row>> {
    let s = scene(TWO_RAREFACTION, if size == Size::Quick { 2.0 } else { 1.0 })?;
    let exact = exact_two_rarefaction(&MieGruneisen::tin(), 1e9);
    let mut sim = simulation(&s)?;
    sim.advance_to(s.end_time_s)?;
    let p = sim.pressures();
    let x: Vec<f64> = sim.particles.position.iter().map(|v| v.x).collect();
    let half_width = 0.1 * 20e-6;
    let sel: Vec<usize> = (0..x.len()).filter(|&i| x[i].abs() < half_width).collect();
    let mean = sel.iter().map(|&i| p[i]).sum::<f64>() / sel.len() as f64;
    let n = x.len();
    Ok(vec![Row::error_at_most(
        format!(
            "two_rarefaction centre P ({:.3} GPa)",
            exact.centre_pressure / 1e9
        ),
        n,
        (mean - exact.centre_pressure).abs() / exact.centre_pressure.abs(),
        0.05,
    )])
}

/// Uniformly stretched tin slab with fracture (docs/physics.md §4.5b): the first
/// pair breaks at t_f = σ(ε̇)/(ρ0 c0² ε̇) within 10 %, at 1e8, 1e9 and 1e10
/// 1/s. The shipped scene is the 1e9 case; the others rescale it.
pub fn fracture_stretch(_size: Size) -> Result<Vec<Row>> {
    use crate::scene::schema::{ShapeSpec, VelocityField};
    use crate::sph::fracture::TensileStrength;
    let tin = MieGruneisen::tin();
    let sigma = TensileStrength::default();
    let mut rows = Vec::new();
    for rate in [1e8, 1e9, 1e10] {
        let t_f = sigma.at(rate) / (tin.rho0 * tin.c0 * tin.c0 * rate);
        let reach = tin.c0 * t_f;
        let mut s = Scene::from_yaml(FRACTURE_STRETCH)?;
        let r = &mut s.regions[0];
        r.spacing_m = reach / 20.0;
        r.shape = ShapeSpec::Box {
            min_m: [-10.0 * reach, 0.0, 0.0],
            max_m: [10.0 * reach, 0.0, 0.0],
        };
        r.velocity = VelocityField::Stretch {
            axis: crate::sph::boundary::Axis::X,
            rate_s: rate,
            centre_m: 0.0,
        };
        let mut sim = simulation(&s)?;
        while sim.broken_pairs() == 0 && sim.time_s < 2.0 * t_f {
            sim.step(t_f / 50.0)?;
        }
        let err = if sim.broken_pairs() > 0 {
            (sim.time_s - t_f).abs() / t_f
        } else {
            f64::INFINITY
        };
        rows.push(Row::error_at_most(
            format!(
                "fracture_stretch t_f at {rate:.0e} 1/s ({:.1} ps)",
                t_f * 1e12
            ),
            sim.particles.len(),
            err,
            0.10,
        ));
    }
    Ok(rows)
}
