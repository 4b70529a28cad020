//! How a shot gets its heating depth δR: given, from the cached
//! two-temperature table, or from a fresh two-temperature run at the
//! absorbed fluence ([`crate::laser::two_temp`]); and the record of where
//! the depth came from.

use serde::Serialize;

/// How a shot gets its heating depth δR (scene `heating_depth:`, `shot
/// --heating-depth`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HeatingDepth {
    /// `heating_depth_m` as given (the seed's fixed 70 nm by default).
    #[default]
    Given,
    /// δR(F_abs) from the cached 2T table
    /// (`laser::two_temp::table`), F_abs the fluence the laser absorbs at
    /// the droplet's pole.
    Computed,
    /// δR(F_abs) from a fresh 2T run (`laser::two_temp::run`).
    ComputedFresh,
}

/// A heating-depth request as a scene or the command line gives it: a
/// number (m), `computed` (the cached 2T table) or `computed_fresh` (also
/// `fresh`: a new 2T run). Parsed from text or YAML (number or word).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, serde::Deserialize)]
#[serde(try_from = "HeatingDepthYaml")]
pub struct HeatingDepthRequest {
    /// The setting.
    pub setting: HeatingDepth,
    /// The depth when given (m).
    pub depth_m: f64,
}

impl Default for HeatingDepthRequest {
    /// The seed's fixed 70 nm.
    fn default() -> Self {
        HeatingDepthRequest {
            setting: HeatingDepth::Given,
            depth_m: 70e-9,
        }
    }
}

impl std::str::FromStr for HeatingDepthRequest {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let setting = match s.trim() {
            "computed" => HeatingDepth::Computed,
            "computed_fresh" | "fresh" => HeatingDepth::ComputedFresh,
            t => {
                let d: f64 = t.parse().map_err(|_| {
                    format!("heating_depth: `{t}` is neither a depth in m (e.g. 7e-8) nor `computed` / `fresh` (also `computed_fresh`)")
                })?;
                if !(d > 0.0 && d < 1e-5) {
                    return Err(format!("heating_depth: must be in (0, 1e-5) m (got {d:e})"));
                }
                return Ok(HeatingDepthRequest {
                    setting: HeatingDepth::Given,
                    depth_m: d,
                });
            }
        };
        Ok(HeatingDepthRequest {
            setting,
            ..Default::default()
        })
    }
}

/// YAML form of [`HeatingDepthRequest`]: a number or a word.
#[derive(serde::Deserialize)]
#[serde(untagged)]
enum HeatingDepthYaml {
    Number(f64),
    Word(String),
}

impl TryFrom<HeatingDepthYaml> for HeatingDepthRequest {
    type Error = String;
    fn try_from(v: HeatingDepthYaml) -> Result<Self, String> {
        match v {
            HeatingDepthYaml::Number(d) => d.to_string().parse(),
            HeatingDepthYaml::Word(w) => w.parse(),
        }
    }
}

/// The heating depth a shot used and where it came from (`shot.json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct HeatingDepthOrigin {
    /// The setting.
    pub setting: HeatingDepth,
    /// Absorbed fluence at the pole, F_abs = A·I_L·τ_L (J/m²).
    pub absorbed_fluence_j_m2: f64,
    /// δR used (m), before the lattice widening.
    pub depth_m: f64,
    /// `given`, `table` (with the table's fluence range) or `two_temp_run`.
    pub source: String,
}

/// The absorbed fluence at the droplet's pole, F_abs = A·I_L·τ_L (J/m²):
/// the fluence behind the seed's E = A·3I_Lτ_L/(4ρR) (the absorbed energy
/// A·I_L·τ_L·πR² over the droplet mass), I_L = 4E/(τπD²) the seed's peak
/// intensity.
pub fn absorbed_fluence_j_m2(intensity_w_m2: f64, duration_s: f64, absorption: f64) -> f64 {
    absorption * intensity_w_m2 * duration_s
}
