//! Which density model a shot's solver uses (`ShotSpec::density`,
//! `shot --density`): the droplet's two usable forms of
//! `numerics.density` (docs/numerics.md, "Density").

use crate::choice::Choice;
use crate::sph::density::DensityModel;
use serde::Serialize;

/// The density model of a shot. Pure summation is not offered: it misses
/// the vacuum's share of the kernel at the droplet's free surface, a
/// spurious tension of GPa.
///
/// A shot defaults to continuity although the solver's default
/// (`Numerics::default`, every scene) is interior summation: with interior
/// summation the default shot and the D = 4 µm shot at R/dx = 192 stop on
/// the energy floor (t* = 3.08 and 2.59, a ring in the cavitating
/// interior cooled to 0 K), and the r–z rear shell at R/dx = 32 runs 21 %
/// faster than the 3D quarter's (docs/numerics.md, "Density").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShotDensity {
    /// The continuity form everywhere: no summation pass (the 3D R/dx = 20
    /// shot took 12.7 s against 15.9, docs/numerics.md), but inside strong
    /// shocks it under-compresses by an amount that does not fall with
    /// resolution.
    #[default]
    Continuity,
    /// Summation where the kernel support is whole, continuity at free
    /// surfaces, cracks and guarded EOS states: converges on strong shocks.
    InteriorSummation,
}

impl ShotDensity {
    /// The solver's density model.
    pub fn model(self) -> DensityModel {
        match self {
            ShotDensity::InteriorSummation => DensityModel::InteriorSummation,
            ShotDensity::Continuity => DensityModel::Continuity,
        }
    }
}

impl Choice for ShotDensity {
    const ALL: &'static [Self] = &[ShotDensity::Continuity, ShotDensity::InteriorSummation];
    fn name(self) -> &'static str {
        match self {
            ShotDensity::InteriorSummation => "interior_summation",
            ShotDensity::Continuity => "continuity",
        }
    }
    fn help(self) -> &'static str {
        match self {
            ShotDensity::Continuity => {
                "continuity everywhere: cheaper, under-compresses strong shocks at every resolution"
            }
            ShotDensity::InteriorSummation => {
                "summation inside, continuity at free surfaces and cracks (converges on strong shocks)"
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A shot runs on continuity unless asked (the solver's own default is
    /// interior summation), and each name is the serde name of its variant.
    #[test]
    fn a_shot_defaults_to_continuity_and_names_are_serdes() {
        assert_eq!(ShotDensity::default().model(), DensityModel::Continuity);
        assert_eq!(
            ShotDensity::InteriorSummation.model(),
            crate::sph::numerics::Numerics::default().density
        );
        for d in ShotDensity::ALL {
            assert_eq!(
                serde_json::to_string(d).unwrap(),
                format!("\"{}\"", d.name())
            );
            assert_eq!(crate::choice::parse::<ShotDensity>(d.name()), Ok(*d));
        }
    }
}
