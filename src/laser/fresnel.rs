//! Fresnel absorption of a laser by a metal surface, by polarisation and
//! angle of incidence (Born & Wolf, *Principles of Optics*, §1.5 and §14.2).
//!
//! The seed heats the skin layer with Q(θ) ∝ cos θ "if one ignores light
//! polarization" (seed, Eq. energI-3D and the text after it). A linearly
//! polarised pulse is absorbed differently in the plane of E (p light at
//! oblique incidence) and across it (s light), which breaks the axial
//! symmetry; Grigoryev et al. 2022 (arXiv:2204.05144, same laboratory as the
//! seed) tie the cruciform jets of Sn–In droplets to exactly this
//! angle-dependent deposition.
//!
//! From vacuum onto a medium of complex index ñ = n + ik (ε = ñ²), at
//! incidence θ, with w = √(ε − sin²θ) (Im w ≥ 0):
//!
//! ```text
//! r_s = (cos θ − w) / (cos θ + w)          A_s = 1 − |r_s|²
//! r_p = (ε cos θ − w) / (ε cos θ + w)      A_p = 1 − |r_p|²
//! ```
//!
//! At normal incidence both give A(0) = 4n / ((n + 1)² + k²).

use num_complex::Complex64;

/// A medium by its complex refractive index ñ = n + ik at the laser's
/// wavelength.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Metal {
    /// n, the real part of ñ.
    pub n: f64,
    /// k, the extinction coefficient.
    pub k: f64,
}

impl Metal {
    /// ε = ñ².
    fn permittivity(&self) -> Complex64 {
        Complex64::new(self.n, self.k).powi(2)
    }

    /// w = √(ε − sin²θ), the branch with Im w ≥ 0 (a wave decaying into
    /// the metal).
    fn normal_wavenumber(&self, theta_rad: f64) -> Complex64 {
        let w = (self.permittivity() - theta_rad.sin().powi(2)).sqrt();
        if w.im < 0.0 { -w } else { w }
    }

    /// Absorptance of s light (E perpendicular to the plane of incidence).
    pub fn absorptance_s(&self, theta_rad: f64) -> f64 {
        let c = Complex64::new(theta_rad.cos(), 0.0);
        let w = self.normal_wavenumber(theta_rad);
        1.0 - ((c - w) / (c + w)).norm_sqr()
    }

    /// Absorptance of p light (E in the plane of incidence).
    pub fn absorptance_p(&self, theta_rad: f64) -> f64 {
        let e = self.permittivity();
        let c = theta_rad.cos();
        let w = self.normal_wavenumber(theta_rad);
        1.0 - ((e * c - w) / (e * c + w)).norm_sqr()
    }

    /// Absorptance at normal incidence, 4n / ((n + 1)² + k²).
    pub fn absorptance_normal(&self) -> f64 {
        4.0 * self.n / ((self.n + 1.0).powi(2) + self.k * self.k)
    }

    /// Absorptance of light whose E field makes the angle φ with the plane
    /// of incidence: A_p cos²φ + A_s sin²φ (the two are independent).
    pub fn absorptance(&self, theta_rad: f64, cos2_phi: f64) -> f64 {
        let c2 = cos2_phi.clamp(0.0, 1.0);
        self.absorptance_p(theta_rad) * c2 + self.absorptance_s(theta_rad) * (1.0 - c2)
    }

    /// The medium with the Drude permittivity
    /// ε = 1 − ω_p² / (ω² + iγω), ω_p² = n_e e² / (ε0 m_e).
    pub fn drude(electron_density_m3: f64, collision_rate_s: f64, wavelength_m: f64) -> Metal {
        let wp2 =
            electron_density_m3 * ELEMENTARY_CHARGE_C.powi(2) / (EPSILON_0 * ELECTRON_MASS_KG);
        let omega = 2.0 * std::f64::consts::PI * SPEED_OF_LIGHT_M_S / wavelength_m;
        let eps = Complex64::new(1.0, 0.0)
            - wp2 / Complex64::new(omega * omega, collision_rate_s * omega);
        let nk = eps.sqrt();
        Metal {
            n: nk.re,
            k: nk.im.abs(),
        }
    }

    /// Liquid tin at the Ti:sapphire wavelength (800 nm), Drude estimate:
    /// four free electrons per atom at the liquid density 6980 kg/m³
    /// (n_e = 1.42e29 m⁻³, ħω_p = 14 eV) and the collision rate
    /// γ = ε0 ω_p² ρ_dc from the DC resistivity of liquid tin at its melting
    /// point, about 48 µΩ cm (ħγ = 1.2 eV). It gives ñ ≈ 2.6 + 7.4i and
    /// A(0) ≈ 0.15, between the seed's fitted 0.125 and the ~20 % it
    /// quotes from Siegel (1976). An estimate: the interband part of ε is
    /// left out.
    pub fn liquid_tin_800nm() -> Metal {
        let atoms_m3 =
            crate::materials::tin::LIQUID_DENSITY_KG_M3 / TIN_MOLAR_MASS_KG_MOL * AVOGADRO_MOL;
        let ne = TIN_FREE_ELECTRONS_PER_ATOM * atoms_m3;
        let wp2 = ne * ELEMENTARY_CHARGE_C.powi(2) / (EPSILON_0 * ELECTRON_MASS_KG);
        let gamma = EPSILON_0 * wp2 * LIQUID_TIN_RESISTIVITY_OHM_M;
        Metal::drude(ne, gamma, 800e-9)
    }
}

/// Valence (5s²5p²) electrons per tin atom, taken as free.
pub const TIN_FREE_ELECTRONS_PER_ATOM: f64 = 4.0;
/// Molar mass of tin (kg/mol).
pub const TIN_MOLAR_MASS_KG_MOL: f64 = 0.118_71;
/// DC resistivity of liquid tin near its melting point (Ω m), about
/// 48 µΩ cm (handbook value, about 2.1 times the solid's at 505 K).
pub const LIQUID_TIN_RESISTIVITY_OHM_M: f64 = 48e-8;
const ELEMENTARY_CHARGE_C: f64 = 1.602_176_634e-19;
const EPSILON_0: f64 = 8.854_187_812_8e-12;
const ELECTRON_MASS_KG: f64 = 9.109_383_7e-31;
const SPEED_OF_LIGHT_M_S: f64 = 299_792_458.0;
const AVOGADRO_MOL: f64 = 6.022_140_76e23;

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    /// Both polarisations give the closed form 4n/((n+1)² + k²) at θ = 0.
    #[test]
    fn normal_incidence_matches_the_closed_form() {
        for m in [
            Metal { n: 2.6, k: 7.4 },
            Metal { n: 0.2, k: 3.0 },
            Metal { n: 1.5, k: 0.0 },
        ] {
            let a0 = m.absorptance_normal();
            assert!((m.absorptance_s(0.0) - a0).abs() < 1e-12, "{m:?}");
            assert!((m.absorptance_p(0.0) - a0).abs() < 1e-12, "{m:?}");
        }
        // For a dielectric 1 − A is the reflectance ((n − 1)/(n + 1))² = 4 %.
        let glass = Metal { n: 1.5, k: 0.0 };
        assert!((1.0 - glass.absorptance_normal() - 0.04).abs() < 1e-12);
    }

    /// For a dielectric the p reflectance vanishes at Brewster's angle
    /// tan θ_B = n, and the s reflectance is the textbook value there.
    #[test]
    fn dielectric_has_no_p_reflection_at_brewster() {
        let glass = Metal { n: 1.5, k: 0.0 };
        let tb = 1.5f64.atan();
        assert!((1.0 - glass.absorptance_p(tb)).abs() < 1e-12);
        // R_s(θ_B) = cos²(2θ_B) for n = tan θ_B: ((n²−1)/(n²+1))².
        let rs = ((1.5f64.powi(2) - 1.0) / (1.5f64.powi(2) + 1.0)).powi(2);
        assert!(((1.0 - glass.absorptance_s(tb)) - rs).abs() < 1e-12);
    }

    /// A good conductor (|ñ| ≫ 1): A_s ≈ A(0) cos θ and A_p ≈ A(0)/cos θ
    /// away from grazing (Born & Wolf §14.2, to first order in 1/|ñ|), and
    /// both vanish at grazing incidence.
    #[test]
    fn good_conductor_limits() {
        let m = Metal { n: 30.0, k: 80.0 };
        let a0 = m.absorptance_normal();
        for deg in [20.0f64, 40.0, 60.0] {
            let t = deg.to_radians();
            let s = m.absorptance_s(t) / (a0 * t.cos());
            let p = m.absorptance_p(t) * t.cos() / a0;
            assert!((s - 1.0).abs() < 0.01, "{deg}: s {s}");
            assert!((p - 1.0).abs() < 0.02, "{deg}: p {p}");
        }
        assert!(m.absorptance_s(FRAC_PI_2) < 1e-9 && m.absorptance_p(FRAC_PI_2) < 1e-9);
    }

    /// Liquid tin at 800 nm: A(0) between the seed's fitted 0.125 and its
    /// quoted 20 %, and p light absorbed up to several times more than s
    /// light at oblique incidence (3.5 times at 60°, 10 at 75°), with the p maximum (the principal angle)
    /// between 70° and 85°.
    #[test]
    fn liquid_tin_is_a_drude_metal_with_strong_p_absorption() {
        let tin = Metal::liquid_tin_800nm();
        assert!(
            (2.0..3.5).contains(&tin.n) && (6.5..8.5).contains(&tin.k),
            "{tin:?}"
        );
        let a0 = tin.absorptance_normal();
        assert!((0.125..0.2).contains(&a0), "A(0) = {a0}");
        let t60 = 60f64.to_radians();
        assert!(tin.absorptance_p(t60) / tin.absorptance_s(t60) > 3.0);
        let t75 = 75f64.to_radians();
        assert!(tin.absorptance_p(t75) / tin.absorptance_s(t75) > 9.0);
        let best = (0..900)
            .map(|k| k as f64 * 0.1)
            .max_by(|a, b| {
                tin.absorptance_p(a.to_radians())
                    .total_cmp(&tin.absorptance_p(b.to_radians()))
            })
            .unwrap();
        assert!((70.0..85.0).contains(&best), "principal angle {best}°");
        // The mixed absorptance interpolates between the two.
        let mid = tin.absorptance(t60, 0.5);
        assert!((mid - 0.5 * (tin.absorptance_p(t60) + tin.absorptance_s(t60))).abs() < 1e-15);
    }
}
