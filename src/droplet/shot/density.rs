//! Which density model a shot's solver uses (`ShotSpec::density`,
//! `shot --density`): the droplet's two usable forms of
//! `numerics.density` (docs/numerics.md, "Density").

use crate::choice::Choice;
use crate::sph::density::DensityModel;
use serde::Serialize;

/// The density model of a shot. Pure summation is not offered: it misses
/// the vacuum's share of the kernel at the droplet's free surface, a
/// spurious tension of GPa.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShotDensity {
    /// Summation where the kernel support is whole, continuity at free
    /// surfaces, cracks and guarded EOS states: converges on strong shocks.
    #[default]
    InteriorSummation,
    /// The continuity form everywhere (the default before 2026-12-24):
    /// no summation pass (the 3D R/dx = 20 shot took 12.7 s against 15.9,
    /// docs/numerics.md), but inside strong shocks it under-compresses by
    /// an amount that does not fall with resolution.
    Continuity,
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
    const ALL: &'static [Self] = &[ShotDensity::InteriorSummation, ShotDensity::Continuity];
    fn name(self) -> &'static str {
        match self {
            ShotDensity::InteriorSummation => "interior_summation",
            ShotDensity::Continuity => "continuity",
        }
    }
    fn help(self) -> &'static str {
        match self {
            ShotDensity::InteriorSummation => {
                "summation inside, continuity at free surfaces and cracks (converges on strong shocks)"
            }
            ShotDensity::Continuity => {
                "continuity everywhere: cheaper, under-compresses strong shocks at every resolution"
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shot's default is the solver's default, and each name is the
    /// serde name of its variant.
    #[test]
    fn the_default_is_the_solvers_and_names_are_serdes() {
        assert_eq!(
            ShotDensity::default().model(),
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
