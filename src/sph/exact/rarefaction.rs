//! Two rarefactions meeting in a heated slab (docs/physics.md §4.5(a)).
//!
//! A slab of Mie–Grüneisen material is at rest at ρ0 and uniform pressure P0
//! (isochoric heating, e0 = e(ρ0, P0)), with free surfaces on both sides. A
//! rarefaction fan runs in from each surface; the flow stays smooth, so it is
//! isentropic and follows the isentrope through (ρ0, e0),
//!
//! ```text
//! de/dρ = P(ρ, e)/ρ²
//! ```
//!
//! The Riemann invariants J± = u ± Φ(P), Φ(P) = ∫ dP/(ρ c) = ∫ c dρ/ρ, give
//!
//! ```text
//! free-surface velocity     U = ∫_{P=0}^{P0} dP/(ρ c)
//! centre (u = 0) pressure   ∫_{P_c}^{P0} dP/(ρ c) = 2U       (after both fans cross)
//! ```
//!
//! In the acoustic limit U = P0/(ρ0 c0) and P_c = −P0.
//!
//! We integrate (e, I) with I(ρ) = ∫_ρ^{ρ0} c/ρ' dρ' by classical RK4 in ρ
//! downward from ρ0 in fine fixed steps, and locate P = 0 and I = 2U by
//! bisection on the length of the last RK4 step. The sound speed is the
//! EOS's own (`EquationOfState::state`).

use crate::materials::eos::{EquationOfState, MieGruneisen};

/// Exact isentropic answer of the two-rarefaction spall test (SI),
/// docs/physics.md §4.5(a).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoRarefaction {
    /// Initial uniform pressure P0 (Pa).
    pub initial_pressure: f64,
    /// Initial specific internal energy e0 = e(ρ0, P0) (J/kg).
    pub initial_specific_energy: f64,
    /// Pressure at the slab centre after both fans have crossed it, P_c (Pa;
    /// negative = tension): ∫_{P_c}^{P0} dP/(ρc) = 2U.
    pub centre_pressure: f64,
    /// Free-surface velocity U = ∫_0^{P0} dP/(ρc) (m/s, outward).
    pub free_surface_velocity: f64,
}

/// One point of the isentrope through (ρ0, e0).
#[derive(Clone, Copy, Debug)]
struct Point {
    /// Density ρ.
    rho: f64,
    /// Specific internal energy e on the isentrope.
    e: f64,
    /// I(ρ) = ∫_ρ^{ρ0} c/ρ' dρ' = ∫_P^{P0} dP/(ρc).
    integral: f64,
}

/// Number of RK4 steps across the expected density range P0/c² (at least).
const STEPS_PER_RANGE: f64 = 2000.0;
/// Largest step as a fraction of ρ0.
const MAX_STEP_FRACTION: f64 = 1e-5;
/// The march gives up below this fraction of ρ0 (the target is never reached).
const MIN_DENSITY_FRACTION: f64 = 0.2;
/// Bisection iterations on the last step length (2^-60 of a step).
const BISECTION_ITER: usize = 60;

/// Right-hand side (de/dρ, dI/dρ) = (P/ρ², −c/ρ), with P and c from the EOS.
fn rhs(eos: &MieGruneisen, rho: f64, e: f64) -> (f64, f64) {
    let st = eos.state(rho, e);
    (st.pressure / (rho * rho), -st.sound_speed / rho)
}

/// One classical RK4 step of length `h` (negative: expansion).
fn rk4_step(eos: &MieGruneisen, y: Point, h: f64) -> Point {
    let (e1, i1) = rhs(eos, y.rho, y.e);
    let (e2, i2) = rhs(eos, y.rho + 0.5 * h, y.e + 0.5 * h * e1);
    let (e3, i3) = rhs(eos, y.rho + 0.5 * h, y.e + 0.5 * h * e2);
    let (e4, i4) = rhs(eos, y.rho + h, y.e + h * e3);
    Point {
        rho: y.rho + h,
        e: y.e + h / 6.0 * (e1 + 2.0 * e2 + 2.0 * e3 + e4),
        integral: y.integral + h / 6.0 * (i1 + 2.0 * i2 + 2.0 * i3 + i4),
    }
}

/// Marches from `start` in steps `h` until `reached` holds, then bisects the
/// length of the last step. Returns the crossing point, or `None` if the
/// density falls below `MIN_DENSITY_FRACTION · ρ0` first.
fn march_to<F: Fn(&Point) -> bool>(
    eos: &MieGruneisen,
    start: Point,
    h: f64,
    reached: F,
) -> Option<Point> {
    if reached(&start) {
        return Some(start);
    }
    let mut y = start;
    while y.rho > MIN_DENSITY_FRACTION * eos.rho0 {
        let next = rk4_step(eos, y, h);
        if reached(&next) {
            return Some(bisect_step(eos, y, h, &reached));
        }
        y = next;
    }
    None
}

/// Bisection on the step length s ∈ (0, h] from `y` for the first point where
/// `reached` holds (it holds at s = h).
fn bisect_step<F: Fn(&Point) -> bool>(eos: &MieGruneisen, y: Point, h: f64, reached: &F) -> Point {
    let (mut lo, mut hi) = (0.0, h);
    for _ in 0..BISECTION_ITER {
        let mid = 0.5 * (lo + hi);
        if reached(&rk4_step(eos, y, mid)) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    rk4_step(eos, y, 0.5 * (lo + hi))
}

/// Step in ρ: fine compared with both ρ0 and the density range P0/c².
fn step_size(eos: &MieGruneisen, p0: f64, e0: f64) -> f64 {
    let c = eos.state(eos.rho0, e0).sound_speed;
    let range = p0 / (c * c);
    -(MAX_STEP_FRACTION * eos.rho0).min(range / STEPS_PER_RANGE)
}

/// Two rarefactions meeting in a slab (docs/physics.md §4.5(a)). The slab is at
/// rest at density ρ0 and uniform pressure `p0` > 0 (Pa; isochoric heating,
/// e0 = `eos.specific_energy(ρ0, p0)`), with free surfaces both sides.
///
/// Exact isentropic answer from the Riemann invariants u ± ∫ dP/(ρc) along
/// the isentrope de/dρ = P/ρ² through (ρ0, e0):
/// free-surface velocity U = ∫_{P=0}^{P0} dP/(ρc), and centre pressure P_c
/// after both fans cross from ∫_{P_c}^{P0} dP/(ρc) = 2U. With dP = c² dρ on
/// the isentrope the integrand is c dρ/ρ; c comes from the EOS's `state()`.
/// The isentrope is integrated by RK4 in ρ with steps ≤ 1e-5 ρ0, and the
/// crossings are found by bisection within the last step.
///
/// If the EOS guards are reached (sound-speed floor near the spinodal of the
/// same-formula tension branch) the answer follows the guarded EOS; if the
/// target is not reached above 0.2 ρ0, the unreached fields are NaN.
///
/// # Panics
/// If `p0` is not positive and finite.
pub fn two_rarefaction(eos: &MieGruneisen, p0: f64) -> TwoRarefaction {
    assert!(
        p0 > 0.0 && p0.is_finite(),
        "two_rarefaction: p0 must be > 0, got {p0}"
    );
    let e0 = eos.specific_energy(eos.rho0, p0);
    let h = step_size(eos, p0, e0);
    let start = Point {
        rho: eos.rho0,
        e: e0,
        integral: 0.0,
    };
    let pressure = |y: &Point| eos.state(y.rho, y.e).pressure;
    let surface = march_to(eos, start, h, |y| pressure(y) <= 0.0);
    let u_fs = surface.map_or(f64::NAN, |y| y.integral);
    let centre = surface.and_then(|y| march_to(eos, y, h, |z| z.integral >= 2.0 * u_fs));
    TwoRarefaction {
        initial_pressure: p0,
        initial_specific_energy: e0,
        centre_pressure: centre.map_or(f64::NAN, |y| pressure(&y)),
        free_surface_velocity: u_fs,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/physics.md §4.5(a) table [E], tin (option A, Γρ = const), within 0.5 %.
    #[test]
    fn tin_table_matches_physics_md() {
        let eos = MieGruneisen::tin();
        for (p0_gpa, pc_gpa, u_fs) in [
            (0.5, -0.482, 30.17),
            (1.0, -0.929, 60.85),
            (2.0, -1.712, 123.81),
            (4.0, -2.828, 256.2),
        ] {
            let r = two_rarefaction(&eos, p0_gpa * 1e9);
            let pc = r.centre_pressure / 1e9;
            assert!(
                (pc - pc_gpa).abs() < 5e-3 * pc_gpa.abs(),
                "P0={p0_gpa} GPa: P_c = {pc} GPa, table {pc_gpa}"
            );
            let u = r.free_surface_velocity;
            assert!(
                (u - u_fs).abs() < 5e-3 * u_fs,
                "P0={p0_gpa} GPa: U = {u}, table {u_fs}"
            );
        }
    }

    /// Acoustic limit: P_c = −P0 and U = P0/(ρ0 c0) for small P0.
    #[test]
    fn acoustic_limit() {
        let eos = MieGruneisen::tin();
        let p0 = 1e6;
        let r = two_rarefaction(&eos, p0);
        assert!(
            (r.centre_pressure + p0).abs() < 1e-3 * p0,
            "{}",
            r.centre_pressure
        );
        let u_ac = p0 / (eos.rho0 * eos.c0);
        assert!(
            (r.free_surface_velocity - u_ac).abs() < 1e-3 * u_ac,
            "{} vs {u_ac}",
            r.free_surface_velocity
        );
    }

    #[test]
    fn initial_energy_is_isochoric_heating() {
        let eos = MieGruneisen::tin();
        let r = two_rarefaction(&eos, 1e9);
        assert!((r.initial_specific_energy - 1e9 / (eos.gamma0 * eos.rho0)).abs() < 1e-6);
        assert_eq!(r.initial_pressure, 1e9);
    }

    /// The step is converged: halving it changes nothing visible.
    #[test]
    fn rk4_step_is_converged() {
        let eos = MieGruneisen::tin();
        let p0 = 2e9;
        let e0 = eos.specific_energy(eos.rho0, p0);
        let start = Point {
            rho: eos.rho0,
            e: e0,
            integral: 0.0,
        };
        let h = step_size(&eos, p0, e0);
        let at = |h: f64| march_to(&eos, start, h, |y| y.rho <= 0.9 * eos.rho0).unwrap();
        let (a, b) = (at(h), at(0.5 * h));
        assert!(
            (a.e - b.e).abs() < 1e-9 * e0 && (a.integral - b.integral).abs() < 1e-9 * a.integral
        );
    }
}
