//! Diagnostics of a droplet shot, as data (no I/O).
//!
//! Frame as in `droplet`: centre at the origin, laser along +x, front pole
//! at x = −R, rear pole at x = +R; r⊥ = √(y² + z²) is the distance from the
//! laser axis. Particles are classified by their *initial* positions, so a
//! region (the rear cap, the front rim) is followed as a Lagrangian body.
//!
//! Every mean is mass-weighted. In the 3D droplet all particles weigh
//! ρ0 dx³, so that is the plain mean over particles; in the r–z droplet
//! (`Symmetry::Axisymmetric`) a particle is a ring of mass 2π r ρ dx², and
//! the mass weight makes each mean the one over the revolved body, as the
//! 3D droplet's is. The meridian plane of r–z is z = 0 of the 3D frame, so
//! r⊥ = √(y² + z²) = y there and the same selections apply.

// Loops index several parallel arrays of one particle at a time.
#![allow(clippy::needless_range_loop)]

use crate::sph::solver::Simulation;
use glam::DVec3;
use serde::Serialize;

/// Pressure, axial velocity and density against x/R along the laser axis
/// (seed Fig. 6), at reduced time t* = c0 t / R.
#[derive(Clone, Debug, Serialize)]
pub struct AxialProfile {
    /// t* = c0 t / R.
    pub t_star: f64,
    /// t (s).
    pub time_s: f64,
    /// Bin centres x/R (bins without particles are left out).
    pub x_over_r: Vec<f64>,
    /// Mean pressure per bin (Pa).
    pub pressure_pa: Vec<f64>,
    /// Mean v_x per bin (m/s).
    pub velocity_m_s: Vec<f64>,
    /// Mean density per bin (kg/m³).
    pub density_kg_m3: Vec<f64>,
}

/// The axial profile over particles with r⊥ < `band_m`, in bins of width
/// R/`bins_per_radius` from −2R to 2R.
pub fn axial_profile(
    sim: &Simulation,
    radius_m: f64,
    band_m: f64,
    bins_per_radius: usize,
    c0: f64,
) -> AxialProfile {
    let p = &sim.particles;
    let pressure = sim.pressures();
    let nb = 4 * bins_per_radius;
    let mut sums = vec![(0.0, 0.0, 0.0, 0.0); nb];
    for i in 0..p.len() {
        let x = p.position[i];
        if (x.y * x.y + x.z * x.z).sqrt() >= band_m {
            continue;
        }
        let b = ((x.x / radius_m + 2.0) * bins_per_radius as f64).floor();
        if b < 0.0 || b >= nb as f64 {
            continue;
        }
        let (s, m) = (&mut sums[b as usize], p.mass[i]);
        s.0 += m * pressure[i];
        s.1 += m * p.velocity[i].x;
        s.2 += m * p.density[i];
        s.3 += m;
    }
    let mut out = AxialProfile {
        t_star: c0 * sim.time_s / radius_m,
        time_s: sim.time_s,
        x_over_r: vec![],
        pressure_pa: vec![],
        velocity_m_s: vec![],
        density_kg_m3: vec![],
    };
    for (b, s) in sums.iter().enumerate().filter(|(_, s)| s.3 > 0.0) {
        let n = s.3;
        out.x_over_r
            .push((b as f64 + 0.5) / bins_per_radius as f64 - 2.0);
        out.pressure_pa.push(s.0 / n);
        out.velocity_m_s.push(s.1 / n);
        out.density_kg_m3.push(s.2 / n);
    }
    out
}

/// Pressure map in the plane through the laser axis (z ≈ 0), cells of R/`cells_per_radius`.
#[derive(Clone, Debug, Serialize)]
pub struct SliceMap {
    /// t* = c0 t / R.
    pub t_star: f64,
    /// Cell size / R.
    pub cell_over_r: f64,
    /// One entry per occupied cell: (x/R, y/R, mean pressure in Pa).
    pub cells: Vec<(f64, f64, f64)>,
}

/// The slice map over particles with |z| < `thickness_m`.
pub fn slice_map(
    sim: &Simulation,
    radius_m: f64,
    thickness_m: f64,
    cells_per_radius: usize,
    c0: f64,
) -> SliceMap {
    let p = &sim.particles;
    let pressure = sim.pressures();
    let mut cells: std::collections::BTreeMap<(i64, i64), (f64, usize)> = Default::default();
    let k = cells_per_radius as f64 / radius_m;
    for i in 0..p.len() {
        let x = p.position[i];
        if x.z.abs() < thickness_m {
            let c = cells
                .entry(((x.x * k).floor() as i64, (x.y * k).floor() as i64))
                .or_default();
            c.0 += pressure[i];
            c.1 += 1;
        }
    }
    let cell = 1.0 / cells_per_radius as f64;
    SliceMap {
        t_star: c0 * sim.time_s / radius_m,
        cell_over_r: cell,
        cells: cells
            .iter()
            .map(|(&(a, b), &(s, n))| {
                (
                    (a as f64 + 0.5) * cell,
                    (b as f64 + 0.5) * cell,
                    s / n as f64,
                )
            })
            .collect(),
    }
}

/// The cavitation zone: interior particles (initial radius < 0.85 R) with
/// at least 30 % of their pairs broken.
#[derive(Clone, Debug, Serialize)]
pub struct Cavitation {
    /// Whether any interior particle is cavitated.
    pub present: bool,
    /// Broken pairs / all pairs within the kernel support, whole droplet.
    pub broken_pair_fraction: f64,
    /// Number of cavitated interior particles.
    pub zone_particles: usize,
    /// Extent of the zone along the axis, initial x/R (min, max), if present.
    pub zone_x_over_r: Option<(f64, f64)>,
    /// Largest initial distance from the axis of the zone's particles, r⊥/R,
    /// if present: with `zone_x_over_r`, the cavity's shape.
    pub zone_transverse_over_r: Option<f64>,
}

/// Spall at the rear pole: rear-cap particles (initial x > 0.5 R, r⊥ <
/// 0.35 R) with at least 30 % of their pairs broken.
#[derive(Clone, Debug, Serialize)]
pub struct Spall {
    /// Whether the rear cap has cracked.
    pub detected: bool,
    /// Depth of the crack below the rear pole, (R − x)/R of the outermost
    /// cracked particle (initial positions), if detected.
    pub depth_over_r: Option<f64>,
    /// Half-angle of the cracked rear cap (rad, from the rear pole): the
    /// 90th percentile of the initial polar angle of the cracked particles
    /// in the rear half's outer layer (initial r > 0.6 R, x > 0), if any.
    /// The spalled layer that becomes the rear shell covers this cap.
    pub cap_half_angle_rad: Option<f64>,
    /// Half-angle of the cap that drives the rear shell (rad, from the rear
    /// pole): the half-width at half-maximum of the rear outer layer's
    /// radial-speed excess over the front's transverse speed
    /// ([`half_width_at_half_excess`] of [`rear_radial_profile`]); `None`
    /// without spall or unless the rear pole outruns the front. Narrower
    /// than the cracked cap: the crack reaches further from the pole than
    /// the fast layer does.
    pub drive_half_angle_rad: Option<f64>,
}

/// Width of the polar-angle bins of [`rear_radial_profile`] (rad): 5°.
const PROFILE_BIN_RAD: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// The rear outer layer's mean radial speed by initial polar angle from
/// the rear pole: particles with initial x > 0 and initial radius r0 >
/// R − 2dx, speed v·x̂0 along their initial radius, in 5° bins; (bin
/// centre (rad), mean speed (m/s)) for the bins that hold particles,
/// pole first.
pub fn rear_radial_profile(
    sim: &Simulation,
    initial: &[DVec3],
    probe: &ShellProbe,
) -> Vec<(f64, f64)> {
    let n_bins = (std::f64::consts::FRAC_PI_2 / PROFILE_BIN_RAD).round() as usize;
    let mut bins = vec![(0.0, 0.0); n_bins];
    let layer = probe.radius_m - 2.0 * probe.spacing_m;
    let p = &sim.particles;
    for ((x0, v), m) in initial.iter().zip(&p.velocity).zip(&p.mass) {
        let r0 = x0.length();
        if x0.x <= 0.0 || r0 <= layer {
            continue;
        }
        let theta = (x0.x / r0).clamp(-1.0, 1.0).acos();
        let k = ((theta / PROFILE_BIN_RAD) as usize).min(n_bins - 1);
        bins[k].0 += m * v.dot(*x0 / r0);
        bins[k].1 += m;
    }
    bins.iter()
        .enumerate()
        .filter(|(_, b)| b.1 > 0.0)
        .map(|(k, b)| ((k as f64 + 0.5) * PROFILE_BIN_RAD, b.0 / b.1))
        .collect()
}

/// The half-width at half-maximum of a rear profile's excess over `v_b`
/// (rad): the first angle from the pole where `profile` (bin centre,
/// speed; [`rear_radial_profile`]) falls to (v_r + v_b)/2, linearly
/// interpolated between bin centres. That is θ_s of the late-time model's
/// rear surface v(θ) = v_b + (v_r − v_b)·2^(−(θ/θ_s)²)
/// ([`crate::late_time::rear_shape_kappa`]), which is half-way
/// at θ = θ_s. `None` unless v_r > v_b and the profile starts above and
/// then falls below the half-way speed.
pub fn half_width_at_half_excess(profile: &[(f64, f64)], v_b: f64, v_r: f64) -> Option<f64> {
    if !(v_r > v_b) {
        return None;
    }
    let half = 0.5 * (v_r + v_b);
    profile.windows(2).find_map(|w| {
        let ((a, va), (b, vb)) = (w[0], w[1]);
        (va > half && vb <= half).then(|| a + (b - a) * (va - half) / (va - vb))
    })
}

/// Shell expansion velocities as the seed's Fig. 9 defines them.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct ShellVelocities {
    /// t* = c0 t / R.
    pub t_star: f64,
    /// Transverse expansion velocity of the front shell (m/s): mean outward
    /// v⊥ of the front rim ([`ShellProbe::in_front_rim`]: initial polar
    /// angle 60–90° from the front pole, the two lattice spacings under the
    /// heated skin).
    pub front_transverse_m_s: f64,
    /// Longitudinal expansion velocity of the rear shell (m/s): mean v_x of
    /// the rear surface, the outer layer (initial x within two lattice
    /// spacings of the outermost initial x, r⊥ < 0.3 R) that spallation
    /// carries away.
    pub rear_longitudinal_m_s: f64,
}

/// A rim's transverse expansion by azimuth about the laser axis: the
/// rim's particles ([`ShellProbe::in_front_rim`], [`ShellProbe::in_rear_rim`])
/// split by the initial azimuth φ from a direction `e` across the axis
/// (the E field of a linearly polarised pulse,
/// [`crate::laser::heating::AngularAbsorption`]).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct RimAzimuthal {
    /// Mean outward v⊥ within 30° of `e` (cos²φ > 3/4) (m/s).
    pub along_m_s: f64,
    /// Mean outward v⊥ within 30° of the direction across `e` (cos²φ < 1/4) (m/s).
    pub across_m_s: f64,
    /// (along − across) / (along + across), clamped to [−1, 1]; 0 when the
    /// rim hardly expands (along + across < 1 m/s), where it means nothing.
    pub contrast: f64,
}

/// [`RimAzimuthal`] of the front rim (the
/// [`ShellVelocities::front_transverse_m_s`] selection,
/// [`ShellProbe::in_front_rim`]) for the unit direction `e` across the
/// laser axis.
pub fn front_azimuthal(
    sim: &Simulation,
    initial: &[DVec3],
    probe: &ShellProbe,
    e: DVec3,
) -> RimAzimuthal {
    rim_azimuthal(sim, initial, e, |x0| probe.in_front_rim(x0))
}

/// [`RimAzimuthal`] of the rear rim ([`ShellProbe::in_rear_rim`], just
/// behind the equator) for the unit direction `e` across the laser axis.
/// Under linear polarisation its sign is opposite to the front rim's
/// (docs/shot.md, "Polarisation"): together they are the m = 2 lobes of degrees
/// ℓ = 2 and 3 ([`crate::late_time`]).
pub fn rear_azimuthal(
    sim: &Simulation,
    initial: &[DVec3],
    probe: &ShellProbe,
    e: DVec3,
) -> RimAzimuthal {
    rim_azimuthal(sim, initial, e, |x0| probe.in_rear_rim(x0))
}

/// The outward transverse speeds of the particles whose initial position
/// satisfies `in_rim`, binned along and across `e`.
fn rim_azimuthal(
    sim: &Simulation,
    initial: &[DVec3],
    e: DVec3,
    in_rim: impl Fn(DVec3) -> bool,
) -> RimAzimuthal {
    let (mut along, mut across) = ((0.0, 0.0), (0.0, 0.0));
    // A ring of the r–z plane covers every azimuth: it counts in both bins.
    let rings = sim.config().axisymmetric;
    for (i, x0) in initial.iter().enumerate() {
        let t0 = DVec3::new(0.0, x0.y, x0.z);
        if !in_rim(*x0) || t0.length() == 0.0 {
            continue;
        }
        let (v, m) = (outward_transverse_speed(sim, i), sim.particles.mass[i]);
        let c2 = t0.normalize().dot(e).powi(2);
        if rings || c2 > 0.75 {
            along.0 += m * v;
            along.1 += m;
        }
        if rings || c2 < 0.25 {
            across.0 += m * v;
            across.1 += m;
        }
    }
    let mean = |b: (f64, f64)| if b.1 > 0.0 { b.0 / b.1 } else { 0.0 };
    let (a, c) = (mean(along), mean(across));
    RimAzimuthal {
        along_m_s: a,
        across_m_s: c,
        contrast: if a + c >= 1.0 {
            ((a - c) / (a + c)).clamp(-1.0, 1.0)
        } else {
            0.0
        },
    }
}

/// The outward transverse speed v⊥ (m/s) of particle `i` if it belongs
/// to the front rim ([`ShellProbe::in_front_rim`] of `initial_m`, its
/// initial position).
fn front_rim_speed(
    sim: &Simulation,
    initial_m: &DVec3,
    i: usize,
    probe: &ShellProbe,
) -> Option<f64> {
    probe
        .in_front_rim(*initial_m)
        .then(|| outward_transverse_speed(sim, i))
}

/// Particle `i`'s velocity along its outward direction across the laser
/// axis (m/s; 0 on the axis).
fn outward_transverse_speed(sim: &Simulation, i: usize) -> f64 {
    let (x, v) = (sim.particles.position[i], sim.particles.velocity[i]);
    let rp = (x.y * x.y + x.z * x.z).sqrt();
    if rp > 0.0 {
        (v.y * x.y + v.z * x.z) / rp
    } else {
        0.0
    }
}

/// Broken pairs over pairs within the kernel support of particle `i` (1
/// for a particle without neighbours).
pub fn broken_fraction(sim: &Simulation, i: usize) -> f64 {
    let r = &sim.rates()[i];
    if r.neighbours == 0 {
        1.0
    } else {
        r.broken as f64 / r.neighbours as f64
    }
}

/// Cavitation diagnostics; `initial` are the initial positions.
pub fn cavitation(sim: &Simulation, initial: &[DVec3], radius_m: f64) -> Cavitation {
    let rates = sim.rates();
    let (broken, all) = rates.iter().fold((0u64, 0u64), |a, r| {
        (a.0 + r.broken as u64, a.1 + r.neighbours as u64)
    });
    let members: Vec<usize> = (0..initial.len())
        .filter(|&i| initial[i].length() < 0.85 * radius_m && broken_fraction(sim, i) >= 0.3)
        .collect();
    let zone: Vec<f64> = members.iter().map(|&i| initial[i].x / radius_m).collect();
    let transverse = members
        .iter()
        .map(|&i| initial[i].y.hypot(initial[i].z) / radius_m)
        .fold(0.0, f64::max);
    Cavitation {
        present: !zone.is_empty(),
        broken_pair_fraction: if all > 0 {
            broken as f64 / all as f64
        } else {
            0.0
        },
        zone_particles: zone.len(),
        zone_x_over_r: (!zone.is_empty()).then(|| {
            (
                zone.iter().cloned().fold(f64::INFINITY, f64::min),
                zone.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
            )
        }),
        zone_transverse_over_r: (!zone.is_empty()).then_some(transverse),
    }
}

/// Spall diagnostics; `initial` are the initial positions.
pub fn spall(sim: &Simulation, initial: &[DVec3], radius_m: f64) -> Spall {
    let cracked: Vec<f64> = (0..initial.len())
        .filter(|&i| {
            let x = initial[i];
            x.x > 0.5 * radius_m
                && (x.y * x.y + x.z * x.z).sqrt() < 0.35 * radius_m
                && broken_fraction(sim, i) >= 0.3
        })
        .map(|i| initial[i].x)
        .collect();
    let outer = cracked.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let angles: Vec<(f64, f64)> = (0..initial.len())
        .filter(|&i| {
            let x = initial[i];
            x.x > 0.0 && x.length() > 0.6 * radius_m && broken_fraction(sim, i) >= 0.3
        })
        .map(|i| {
            let theta = (initial[i].x / initial[i].length()).clamp(-1.0, 1.0).acos();
            (theta, sim.particles.mass[i])
        })
        .collect();
    Spall {
        detected: !cracked.is_empty(),
        depth_over_r: (!cracked.is_empty()).then(|| (radius_m - outer) / radius_m),
        cap_half_angle_rad: if cracked.is_empty() {
            None
        } else {
            weighted_quantile(angles, 0.9)
        },
        drive_half_angle_rad: None,
    }
}

/// The `q` quantile of `values` (value, weight): the first value in
/// ascending order past which the cumulative weight exceeds q of the
/// total (by more than the sum's rounding, 1e-9 relative). With equal
/// weights that is the entry at ⌊q n⌋ of the sorted values (the last one
/// at most); None without values.
fn weighted_quantile(mut values: Vec<(f64, f64)>, q: f64) -> Option<f64> {
    values.sort_by(|a, b| a.0.total_cmp(&b.0));
    let total: f64 = values.iter().map(|v| v.1).sum();
    let mut sum = 0.0;
    for &(v, w) in &values {
        sum += w;
        if sum > q * total * (1.0 + 1e-9) {
            return Some(v);
        }
    }
    values.last().map(|v| v.0)
}

/// Where the shell velocities are read, by initial position: the droplet's
/// radius, its lattice spacing and the depth of the heated skin δR.
#[derive(Clone, Copy, Debug)]
pub struct ShellProbe {
    /// Simulated radius R (m).
    pub radius_m: f64,
    /// Lattice spacing dx (m).
    pub spacing_m: f64,
    /// Heating depth δR actually used (m).
    pub skin_depth_m: f64,
}

impl ShellProbe {
    /// Whether a particle starting at `x0` belongs to the front rim: initial
    /// polar angle 60–90° from the front pole, initial radius in
    /// (R − δR − 2dx, R − δR], the two spacings of liquid under the heated
    /// skin. The skin itself spalls and flies off as a continuous fan at up
    /// to a few km/s (docs/shot.md, items 6–7), which the seed
    /// leaves out ("we neglect the ablated particles") and a shadowgraph
    /// does not show as the shell's edge.
    pub fn in_front_rim(&self, x0: DVec3) -> bool {
        let r0 = x0.length();
        let outer = self.radius_m - self.skin_depth_m;
        r0 > outer - 2.0 * self.spacing_m && r0 <= outer && (0.0..=0.5).contains(&(-x0.x / r0))
    }

    /// Whether a particle starting at `x0` belongs to the rear rim, the
    /// mirror of [`Self::in_front_rim`] across the equator: initial polar
    /// angle in (90°, 120°] from the front pole, initial radius in (R − 2dx, R]
    /// (the unlit hemisphere has no heated skin).
    pub fn in_rear_rim(&self, x0: DVec3) -> bool {
        let r0 = x0.length();
        r0 > self.radius_m - 2.0 * self.spacing_m
            && r0 <= self.radius_m
            && x0.x > 0.0
            && x0.x / r0 <= 0.5
    }

    /// Whether `x0` lies in the heated skin of the lit hemisphere: x < 0,
    /// initial radius > R − δR.
    pub fn in_lit_skin(&self, x0: DVec3) -> bool {
        x0.x < 0.0 && x0.length() > self.radius_m - self.skin_depth_m
    }
}

/// Shell velocities; `initial` are the initial positions. The rear-surface
/// layer is two spacings thick; the front rim is
/// [`ShellProbe::in_front_rim`].
pub fn shell_velocities(
    sim: &Simulation,
    initial: &[DVec3],
    probe: &ShellProbe,
    c0: f64,
) -> ShellVelocities {
    let p = &sim.particles;
    let radius_m = probe.radius_m;
    let layer_m = 2.0 * probe.spacing_m;
    let mean = |sel: &dyn Fn(usize) -> Option<f64>| {
        let (s, m) = (0..initial.len())
            .filter_map(|i| sel(i).map(|v| (v, p.mass[i])))
            .fold((0.0, 0.0), |a, (v, m)| (a.0 + m * v, a.1 + m));
        if m > 0.0 { s / m } else { 0.0 }
    };
    let front = mean(&|i| front_rim_speed(sim, &initial[i], i, probe));
    let near_axis = |x0: DVec3| (x0.y * x0.y + x0.z * x0.z).sqrt() < 0.3 * radius_m;
    let outer = initial
        .iter()
        .filter(|x| near_axis(**x))
        .map(|x| x.x)
        .fold(f64::NEG_INFINITY, f64::max);
    let rear = mean(&|i| {
        let x0 = initial[i];
        (near_axis(x0) && x0.x > outer - layer_m).then(|| p.velocity[i].x)
    });
    ShellVelocities {
        t_star: c0 * sim.time_s / radius_m,
        front_transverse_m_s: front,
        rear_longitudinal_m_s: rear,
    }
}

/// Mass and speed of the lit skin (in `shot::ShotResult`).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct LitSkin {
    /// Of the droplet's initial mass.
    pub mass_fraction: f64,
    /// Mass-weighted mean radial speed (m/s; 0 when there is none).
    pub mean_radial_speed_m_s: f64,
}

/// The particles of [`ShellProbe::in_lit_skin`] still simulated at the end.
pub fn lit_skin(
    sim: &Simulation,
    initial: &[DVec3],
    probe: &ShellProbe,
    total_mass: f64,
) -> LitSkin {
    let p = &sim.particles;
    let (mut m, mut mv) = (0.0, 0.0);
    let particles = p.position.iter().zip(&p.velocity).zip(&p.mass);
    for ((x, v), mass) in particles
        .zip(initial)
        .filter_map(|(q, x0)| probe.in_lit_skin(*x0).then_some(q))
    {
        m += mass;
        mv += mass * v.dot(x.normalize_or_zero());
    }
    LitSkin {
        mass_fraction: m / total_mass,
        mean_radial_speed_m_s: if m > 0.0 { mv / m } else { 0.0 },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Equal weights give the sorted values' entry at ⌊0.9 n⌋ (the rule
    /// the 3D droplet always used); a weight moves the quantile towards the
    /// heavy values, as a ring at larger r weighs more in r–z.
    #[test]
    fn the_weighted_quantile_of_equal_weights_is_the_plain_one() {
        for n in [1usize, 7, 10, 23, 40] {
            let v: Vec<(f64, f64)> = (0..n).rev().map(|k| (k as f64 * 0.1, 0.37)).collect();
            let plain = ((n * 9 / 10).min(n - 1)) as f64 * 0.1;
            assert_eq!(weighted_quantile(v, 0.9), Some(plain), "n = {n}");
        }
        let heavy_tail = vec![(1.0, 1.0), (2.0, 1.0), (3.0, 8.0)];
        assert_eq!(weighted_quantile(heavy_tail, 0.5), Some(3.0));
        assert_eq!(weighted_quantile(vec![], 0.9), None);
    }

    /// The late-time model's rear surface v(θ) = v_b + (v_r − v_b)·
    /// 2^(−(θ/θ_s)²), sampled at the 5° bin centres, gives back θ_s to
    /// the linear interpolation's error (< 0.3° for θ_s = 12–40°); a rear
    /// no faster than the front, or a profile that never falls to half
    /// way, has no half-width.
    #[test]
    fn the_half_width_of_the_model_profile_is_its_cap_angle() {
        let (v_b, v_r) = (47.5, 100.3);
        let profile = |cap: f64| -> Vec<(f64, f64)> {
            (0..18)
                .map(|k| {
                    let th = (k as f64 + 0.5) * PROFILE_BIN_RAD;
                    (th, v_b + (v_r - v_b) * 2f64.powf(-(th / cap).powi(2)))
                })
                .collect()
        };
        for cap_deg in [12.0f64, 20.0, 30.0, 40.0] {
            let got = half_width_at_half_excess(&profile(cap_deg.to_radians()), v_b, v_r)
                .expect("a half-width")
                .to_degrees();
            assert!((got - cap_deg).abs() < 0.3, "{cap_deg}°: {got}°");
        }
        assert_eq!(half_width_at_half_excess(&profile(0.3), v_r, v_b), None);
        let flat: Vec<(f64, f64)> = profile(0.3).iter().map(|&(t, _)| (t, v_r)).collect();
        assert_eq!(half_width_at_half_excess(&flat, v_b, v_r), None);
    }
}
