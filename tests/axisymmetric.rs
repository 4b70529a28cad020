//! The droplet shot in r–z (`Symmetry::Axisymmetric`, the shot's default)
//! against the 3D quarter droplet, and the axis pitfalls: no ring at
//! r < 0, no wall heating on the axis.

use droplet_rig::droplet::setup::Symmetry;
use droplet_rig::droplet::shot::{ShotObserver, ShotResult, ShotSnapshot, ShotSpec, run_shot};

fn shot(symmetry: Symmetry, particles_per_radius: f64, end_t_star: f64) -> ShotResult {
    run_shot(
        &ShotSpec {
            symmetry,
            particles_per_radius: Some(particles_per_radius),
            end_t_star,
            ..ShotSpec::default()
        },
        &mut |_: f64| {},
    )
    .unwrap()
}

/// (peak pressure on the axis (Pa), its x/R) of each profile.
fn peaks(r: &ShotResult) -> Vec<(f64, f64, f64)> {
    r.profiles
        .iter()
        .map(|p| {
            let k = (0..p.pressure_pa.len())
                .max_by(|&a, &b| p.pressure_pa[a].total_cmp(&p.pressure_pa[b]))
                .unwrap();
            (p.t_star, p.pressure_pa[k], p.x_over_r[k])
        })
        .collect()
}

/// Before fracture sets in, the compression wave on the laser axis is the
/// same in r–z as in the 3D quarter on the same lattice spacing: at
/// R/dx = 12 the peak pressure at t* = 0.25, 0.5 and 1 agrees within 5 %
/// (measured 2.1, 1.0 and 2.9 %) and sits in the same bin of R/10 (±1),
/// and the initial peak pressure within 5 %. The r–z shot says which
/// geometry ran and revolves its rings into a whole droplet of as many
/// points as the 3D lattice (within 5 %).
#[test]
fn the_axial_wave_in_r_z_is_the_3d_quarters() {
    let rz = shot(Symmetry::Axisymmetric, 12.0, 1.0);
    let q = shot(Symmetry::Quarter, 12.0, 1.0);
    assert_eq!(rz.spec.symmetry, Symmetry::Axisymmetric);
    assert!(rz.particles * 5 < q.particles, "{} rings", rz.particles);
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(
        rel(rz.initial_peak_pressure_pa, q.initial_peak_pressure_pa) < 0.05,
        "{} vs {}",
        rz.initial_peak_pressure_pa,
        q.initial_peak_pressure_pa
    );
    for ((t, p_rz, x_rz), (_, p_q, x_q)) in peaks(&rz).into_iter().zip(peaks(&q)) {
        if t < 0.2 {
            continue;
        }
        assert!(rel(p_rz, p_q) < 0.05, "t* = {t}: {p_rz:e} vs {p_q:e} Pa");
        assert!((x_rz - x_q).abs() < 0.11, "t* = {t}: x/R {x_rz} vs {x_q}");
    }
    let (n_rz, n_q) = (rz.final_state.len() as f64, q.final_state.len() as f64);
    assert!(rel(n_rz, n_q) < 0.05, "{n_rz} revolved points vs {n_q}");
}

/// Watches every particle: the smallest distance from the axis seen, and
/// at the end the mass-weighted specific energy of the interior (initial
/// |x| < 0.4 R) by initial distance from the axis, in bins of dx.
struct AxisWatch {
    min_radius_over_dx: f64,
    rows: Vec<(f64, f64)>,
}

impl ShotObserver for AxisWatch {
    fn wants_snapshot(&mut self, _t: f64) -> bool {
        true
    }
    fn snapshot(&mut self, s: &ShotSnapshot) {
        let p = &s.sim.particles;
        let dx = s.probe.spacing_m;
        for x in &p.position {
            self.min_radius_over_dx = self.min_radius_over_dx.min(x.y.hypot(x.z) / dx);
        }
        self.rows = vec![(0.0, 0.0); 4];
        for (i, x0) in s.initial.iter().enumerate() {
            let row = (x0.y.hypot(x0.z) / dx) as usize;
            if x0.x.abs() < 0.4 * s.probe.radius_m && row < 4 {
                self.rows[row].0 += p.mass[i] * p.specific_energy[i];
                self.rows[row].1 += p.mass[i];
            }
        }
    }
}

fn watched(symmetry: Symmetry, end_t_star: f64) -> AxisWatch {
    let mut w = AxisWatch {
        min_radius_over_dx: f64::INFINITY,
        rows: Vec::new(),
    };
    run_shot(
        &ShotSpec {
            symmetry,
            particles_per_radius: Some(20.0),
            end_t_star,
            ..ShotSpec::default()
        },
        &mut w,
    )
    .unwrap();
    w
}

/// The axis pitfalls of r–z in the default shot (7.3e13 W/cm², R/dx = 20,
/// to t* = 3, through cavitation and spall): no ring ever stands at r < 0
/// (checked after every step), and the axis shows no wall heating: in the
/// droplet's interior no row of the first four from the axis holds more
/// than 1.1 times the 3D quarter's specific energy at the same distance
/// (a wall-heating error, as Noh's problem shows at a reflecting wall,
/// would add energy to the first rows in r–z). Measured: r–z/3D = 0.84,
/// 0.67, 0.90 and 0.89 at t* = 1.5–3 (0.95, 0.80, 0.88, 0.86 at t* = 1):
/// the rows near the axis hold less, not more (docs/numerics.md).
#[test]
fn no_ring_crosses_the_axis_and_the_axis_is_not_heated() {
    let rz = watched(Symmetry::Axisymmetric, 3.0);
    let q = watched(Symmetry::Quarter, 3.0);
    assert!(rz.min_radius_over_dx > 0.0, "{}", rz.min_radius_over_dx);
    let mean = |(s, m): (f64, f64)| s / m;
    for k in 0..4 {
        let (a, b) = (mean(rz.rows[k]), mean(q.rows[k]));
        assert!(b > 1e3, "row {k}: the interior must be heated ({b} J/kg)");
        assert!(
            a / b < 1.10,
            "row {k}: r–z {a:.4e} against 3D {b:.4e} J/kg (rows r–z {:?}, 3D {:?})",
            rz.rows,
            q.rows
        );
    }
}
