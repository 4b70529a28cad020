//! What each instrument setting is: its name, meaning, unit and allowed
//! values. A settings struct's `validate` checks its numbers against these
//! specs, and the ROS 2 parameter services describe each parameter (its
//! description, unit and range) from the same specs.

use super::{FieldError, in_range};

/// The values a setting may take.
pub enum Allowed<S: 'static> {
    /// A number: `value` reads it off the settings, `range` gives the
    /// closed interval it must lie in for those settings (a range that
    /// depends on another setting says how in the spec's `constraints`).
    Number {
        /// The setting's value.
        value: fn(&S) -> f64,
        /// Its allowed interval, [lo, hi].
        range: fn(&S) -> (f64, f64),
    },
    /// A text in one of the forms the spec's `constraints` names (checked
    /// when it is parsed and by `validate`).
    Text,
}

/// One setting of a settings struct `S`.
pub struct SettingSpec<S: 'static> {
    /// The field (and ROS 2 parameter) name.
    pub name: &'static str,
    /// What the setting is, without its unit.
    pub description: &'static str,
    /// The SI unit of a number (`m`, `s`, `J`); empty for a ratio or a text.
    pub unit: &'static str,
    /// The values it may take.
    pub allowed: Allowed<S>,
    /// In words, what the range alone does not say: what it depends on, or
    /// a text's accepted forms; empty if nothing.
    pub constraints: &'static str,
}

impl<S> SettingSpec<S> {
    /// A number in `range` (of the settings), in `unit`.
    pub const fn number(
        name: &'static str,
        description: &'static str,
        unit: &'static str,
        value: fn(&S) -> f64,
        range: fn(&S) -> (f64, f64),
    ) -> Self {
        SettingSpec {
            name,
            description,
            unit,
            allowed: Allowed::Number { value, range },
            constraints: "",
        }
    }

    /// A text in the forms that `constraints` names.
    pub const fn text(
        name: &'static str,
        description: &'static str,
        constraints: &'static str,
    ) -> Self {
        SettingSpec {
            name,
            description,
            unit: "",
            allowed: Allowed::Text,
            constraints,
        }
    }

    /// The same spec, with `constraints` said in words.
    pub const fn constrained(self, constraints: &'static str) -> Self {
        SettingSpec {
            constraints,
            ..self
        }
    }

    /// The allowed interval of a number for `settings`; None for a text.
    pub fn range(&self, settings: &S) -> Option<(f64, f64)> {
        match self.allowed {
            Allowed::Number { range, .. } => Some(range(settings)),
            Allowed::Text => None,
        }
    }

    /// The description with its unit: `Wavelength (m)`.
    pub fn described(&self) -> String {
        if self.unit.is_empty() {
            self.description.to_string()
        } else {
            format!("{} ({})", self.description, self.unit)
        }
    }
}

/// The specs of a settings struct's fields.
pub trait Specified: Sized + 'static {
    /// One spec per field, in the order `validate` checks them.
    const SPECS: &'static [SettingSpec<Self>];
}

/// Check every number of `settings` against its spec, in the specs' order:
/// the first outside its range is the error, naming the field, the range
/// in its unit and the value.
pub fn check_ranges<S>(specs: &[SettingSpec<S>], settings: &S) -> Result<(), FieldError> {
    for spec in specs {
        if let Allowed::Number { value, range } = spec.allowed {
            let (lo, hi) = range(settings);
            in_range(spec.name, value(settings), lo, hi, spec.unit)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rig::camera::CameraTimings;
    use crate::rig::droplet_generator::DropletGeneratorSettings;
    use crate::rig::laser::LaserSettings;
    use serde::Serialize;
    use serde::de::DeserializeOwned;

    /// The fields of `s` that are numbers or texts, by name.
    fn fields<S: Serialize>(s: &S) -> serde_json::Map<String, serde_json::Value> {
        serde_json::to_value(s)
            .unwrap()
            .as_object()
            .unwrap()
            .iter()
            .filter(|(_, v)| v.is_number() || v.is_string())
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect()
    }

    /// `s` with number field `name` set to `x`.
    fn with<S: Serialize + DeserializeOwned>(s: &S, name: &str, x: f64) -> S {
        let mut v = serde_json::to_value(s).unwrap();
        v[name] = serde_json::json!(x);
        serde_json::from_value(v).unwrap()
    }

    /// Every number or text field has exactly one spec with a description;
    /// each number's range is what `validate` enforces: at either edge the
    /// field passes, just outside it is refused naming the field and the
    /// range.
    fn specs_are_what_validate_enforces<S>(s: &S, validate: fn(&S) -> Result<(), FieldError>)
    where
        S: Specified + Serialize + DeserializeOwned,
    {
        let mut names: Vec<&str> = S::SPECS.iter().map(|p| p.name).collect();
        names.sort();
        let declared = fields(s);
        let declared: Vec<&str> = declared.keys().map(String::as_str).collect();
        assert_eq!(names, declared, "one spec per field");
        for spec in S::SPECS {
            assert!(!spec.description.is_empty(), "{}", spec.name);
            let Some((lo, hi)) = spec.range(s) else {
                assert!(!spec.constraints.is_empty(), "text {}", spec.name);
                continue;
            };
            assert!(lo < hi, "{}: [{lo}, {hi}]", spec.name);
            let eps = 1e-9 * lo.abs().max(hi.abs());
            for edge in [lo, hi] {
                // An edge may break a setting that depends on this one
                // (velocity_std_m_s ≤ 0.5 velocity_m_s): never this one.
                if let Err(e) = validate(&with(s, spec.name, edge)) {
                    assert_ne!(e.field, spec.name, "{} at {edge}: {e}", spec.name);
                }
            }
            for out in [lo - eps, hi + eps] {
                let e = validate(&with(s, spec.name, out)).unwrap_err();
                assert_eq!(e.field, spec.name, "{e}");
                assert!(
                    e.message.contains(&format!("[{lo:e}, {hi:e}]")),
                    "{}: {e}",
                    spec.name
                );
            }
        }
    }

    #[test]
    fn the_laser_specs_are_what_validate_enforces() {
        specs_are_what_validate_enforces(&LaserSettings::default(), LaserSettings::validate);
    }

    #[test]
    fn the_droplet_generator_specs_are_what_validate_enforces() {
        specs_are_what_validate_enforces(
            &DropletGeneratorSettings::default(),
            DropletGeneratorSettings::validate,
        );
    }

    #[test]
    fn the_camera_specs_are_what_validate_enforces() {
        specs_are_what_validate_enforces(&CameraTimings::default(), CameraTimings::validate);
    }

    /// A range that depends on another setting follows it, and says so.
    #[test]
    fn a_dependent_range_follows_its_setting() {
        let s = DropletGeneratorSettings {
            frequency_hz: 20.0,
            ..Default::default()
        };
        let phase = DropletGeneratorSettings::SPECS
            .iter()
            .find(|p| p.name == "phase_s")
            .unwrap();
        assert_eq!(phase.range(&s), Some((0.0, 0.05)));
        assert!(phase.constraints.contains("frequency_hz"));
        assert_eq!(phase.described(), "Arrival time of droplet 0 (s)");
    }
}
