//! Instrument settings as live ROS 2 parameters: every numeric or text
//! field of an instrument's settings struct (the laser's `polarization` is
//! text) is a parameter of its node, read from the running instrument; a
//! `ros2 param set` is checked against the instrument's ranges before it is
//! applied, and a refusal carries the field and the allowed range. Each
//! parameter is described (meaning, unit, range) from its setting's spec
//! (`rig::spec`), the one the settings' `validate` checks against.

use crate::field_error::FieldError;
use crate::rig::spec::{SettingSpec, Specified};
use ros2_client::ParameterValue;
use ros2_client::parameters::raw;
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::sync::{Arc, Mutex};

/// An instrument's settings as parameters, read and written under the
/// instrument's lock.
pub trait SettingsStore: Send {
    /// Every parameter with its current value.
    fn values(&self) -> Result<Vec<(String, ParameterValue)>, String>;
    /// Parameter `name`'s descriptor at the current settings, if it is one.
    fn describe(&self, name: &str) -> Option<raw::ParameterDescriptor>;
    /// Set every one of `changes`, checked together: all apply, or none
    /// and the refusal names the field and its range.
    fn set(&self, changes: &[(String, ParameterValue)]) -> Result<(), String>;
}

/// A node's parameters: an instrument's live settings, or none.
pub struct LiveParameters(pub(crate) Option<Box<dyn SettingsStore>>);

impl LiveParameters {
    /// A node without settings.
    pub fn none() -> Self {
        LiveParameters(None)
    }
}

/// The settings `S` of a running instrument `T`.
struct Live<T, S> {
    state: Arc<Mutex<T>>,
    get: fn(&T) -> &S,
    set: fn(&mut T, S) -> Result<(), FieldError>,
    validate: fn(&S) -> Result<(), FieldError>,
}

impl<T, S> SettingsStore for Live<T, S>
where
    T: Send + 'static,
    S: Specified + Serialize + DeserializeOwned,
{
    fn values(&self) -> Result<Vec<(String, ParameterValue)>, String> {
        let b = self.state.lock().map_err(|_| "instrument stopped")?;
        Ok(declared((self.get)(&b)))
    }

    fn describe(&self, name: &str) -> Option<raw::ParameterDescriptor> {
        let b = self.state.lock().ok()?;
        let settings = (self.get)(&b);
        let spec = S::SPECS.iter().find(|p| p.name == name)?;
        let (_, value) = declared(settings).into_iter().find(|(n, _)| n == name)?;
        Some(descriptor(spec, settings, &value))
    }

    fn set(&self, changes: &[(String, ParameterValue)]) -> Result<(), String> {
        let mut b = self.state.lock().map_err(|_| "instrument stopped")?;
        let mut new: Option<S> = None;
        for (name, value) in changes {
            let from = new.as_ref().unwrap_or_else(|| (self.get)(&b));
            new = Some(with_parameter(from, name, value, |_| Ok::<(), String>(()))?);
        }
        let Some(new) = new else {
            return Ok(());
        };
        (self.validate)(&new).map_err(|e| e.to_string())?;
        (self.set)(&mut b, new).map_err(|e| e.to_string())
    }
}

/// The descriptor of `spec`'s parameter, holding `value`, at `settings`:
/// its description with the unit, its range (numbers), and in words what
/// the range does not say.
pub fn descriptor<S>(
    spec: &SettingSpec<S>,
    settings: &S,
    value: &ParameterValue,
) -> raw::ParameterDescriptor {
    raw::ParameterDescriptor {
        name: spec.name.to_string(),
        r#type: ParameterValue::to_parameter_type_raw(value),
        description: spec.described(),
        additional_constraints: spec.constraints.to_string(),
        read_only: false,
        dynamic_typing: false,
        floating_point_range: spec
            .range(settings)
            .map(|(from_value, to_value)| raw::FloatingPointRange {
                from_value,
                to_value,
                step: 0.0,
            })
            .into_iter()
            .collect(),
        integer_range: Vec::new(),
    }
}

/// Every numeric and text field of the settings read from the running
/// instrument (`get`) as a live parameter. A `ros2 param set` is checked
/// with `validate` and, if it passes, applied with `set`; a refusal names
/// the field and the range.
pub fn live_parameters<T, S>(
    state: &Arc<Mutex<T>>,
    get: fn(&T) -> &S,
    set: fn(&mut T, S) -> Result<(), FieldError>,
    validate: fn(&S) -> Result<(), FieldError>,
) -> LiveParameters
where
    T: Send + 'static,
    S: Specified + Serialize + DeserializeOwned,
{
    LiveParameters(Some(Box::new(Live {
        state: state.clone(),
        get,
        set,
        validate,
    })))
}

/// The numeric (double) and text (string) fields of `settings` as
/// (name, value) parameters.
pub fn declared<S: Serialize>(settings: &S) -> Vec<(String, ParameterValue)> {
    let v = serde_json::to_value(settings).expect("settings serialise");
    v.as_object()
        .map(|m| {
            m.iter()
                .filter_map(|(k, v)| {
                    v.as_f64()
                        .map(ParameterValue::Double)
                        .or_else(|| v.as_str().map(|s| ParameterValue::String(s.to_string())))
                        .map(|p| (k.clone(), p))
                })
                .collect()
        })
        .unwrap_or_default()
}

/// `settings` with parameter `name` set to `value`, validated by `validate`.
pub fn with_parameter<S, E>(
    settings: &S,
    name: &str,
    value: &ParameterValue,
    validate: impl Fn(&S) -> Result<(), E>,
) -> Result<S, String>
where
    S: Serialize + DeserializeOwned,
    E: std::fmt::Display,
{
    let mut v = serde_json::to_value(settings).map_err(|e| e.to_string())?;
    let obj = v.as_object_mut().ok_or("settings are not a struct")?;
    let new_value = match (obj.get(name), value) {
        (Some(old), ParameterValue::String(t)) if old.is_string() => {
            serde_json::Value::String(t.clone())
        }
        (Some(old), other) if old.is_string() => {
            return Err(format!(
                "parameter `{name}` must be a string (got {other:?})"
            ));
        }
        (Some(old), _) if old.is_number() => {
            let x = match value {
                ParameterValue::Double(x) => *x,
                ParameterValue::Integer(i) => *i as f64,
                other => {
                    return Err(format!(
                        "parameter `{name}` must be a number (got {other:?})"
                    ));
                }
            };
            serde_json::Number::from_f64(x)
                .map(serde_json::Value::Number)
                .ok_or_else(|| format!("parameter `{name}` must be finite (got {x})"))?
        }
        _ => {
            return Err(format!(
                "unknown parameter `{name}`; known: {}",
                obj.keys().cloned().collect::<Vec<_>>().join(", ")
            ));
        }
    };
    obj.insert(name.to_string(), new_value);
    let new: S = serde_json::from_value(v).map_err(|e| format!("parameter `{name}`: {e}"))?;
    validate(&new).map_err(|e| e.to_string())?;
    Ok(new)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rig::droplet_generator::DropletGeneratorSettings;
    use crate::rig::laser::LaserSettings;

    #[test]
    fn laser_parameters_are_declared_and_range_checked() {
        let s = LaserSettings::default();
        let names: Vec<String> = declared(&s).into_iter().map(|(n, _)| n).collect();
        assert!(
            names.contains(&"wavelength_m".to_string())
                && names.contains(&"energy_jitter_rel".to_string())
        );
        let ok = with_parameter(
            &s,
            "energy_jitter_rel",
            &ParameterValue::Double(0.05),
            LaserSettings::validate,
        )
        .unwrap();
        assert_eq!(ok.energy_jitter_rel, 0.05);
        let e = with_parameter(
            &s,
            "wavelength_m",
            &ParameterValue::Double(1.064e-6),
            LaserSettings::validate,
        )
        .unwrap_err();
        assert!(
            e.contains("wavelength_m") && e.contains("[7.8e-7, 8.2e-7]"),
            "{e}"
        );
        let e = with_parameter(
            &s,
            "colour",
            &ParameterValue::Double(1.0),
            LaserSettings::validate,
        )
        .unwrap_err();
        assert!(
            e.contains("unknown parameter") && e.contains("wavelength_m"),
            "{e}"
        );
        let e = with_parameter(
            &s,
            "wavelength_m",
            &ParameterValue::String("red".into()),
            LaserSettings::validate,
        )
        .unwrap_err();
        assert!(e.contains("must be a number"), "{e}");
    }

    /// The laser's polarisation is a string parameter: declared as one,
    /// set by its text form, a bad word or a number refused by name.
    #[test]
    fn the_laser_polarisation_is_a_string_parameter() {
        let s = LaserSettings::default();
        assert!(declared(&s).contains(&(
            "polarization".to_string(),
            ParameterValue::String("ignored".into())
        )));
        let set =
            |v: ParameterValue| with_parameter(&s, "polarization", &v, LaserSettings::validate);
        let ok = set(ParameterValue::String("linear:90".into())).unwrap();
        assert_eq!(
            ok.polarization,
            crate::droplet::shot::Polarization::Linear {
                e_field_angle_deg: 90.0
            }
        );
        let e = set(ParameterValue::String("elliptic".into())).unwrap_err();
        assert!(e.contains("polarization") && e.contains("elliptic"), "{e}");
        let e = set(ParameterValue::Double(1.0)).unwrap_err();
        assert!(e.contains("must be a string"), "{e}");
    }

    #[test]
    fn generator_integer_parameters_are_accepted() {
        let s = DropletGeneratorSettings::default();
        let ok = with_parameter(
            &s,
            "frequency_hz",
            &ParameterValue::Integer(20),
            DropletGeneratorSettings::validate,
        )
        .unwrap();
        assert_eq!(ok.frequency_hz, 20.0);
        assert!(
            with_parameter(
                &s,
                "frequency_hz",
                &ParameterValue::Double(0.0),
                DropletGeneratorSettings::validate
            )
            .is_err()
        );
    }

    #[test]
    fn camera_delays_and_exposures_are_live_and_range_checked() {
        use crate::rig::camera::CameraTimings;
        let t = CameraTimings::default();
        let names: Vec<String> = declared(&t).into_iter().map(|(n, _)| n).collect();
        assert_eq!(
            names,
            [
                "rear_delay_s",
                "rear_exposure_s",
                "side_delay_s",
                "side_exposure_s"
            ]
        );
        let ok = with_parameter(
            &t,
            "side_delay_s",
            &ParameterValue::Double(5e-6),
            CameraTimings::validate,
        )
        .unwrap();
        assert_eq!(ok.cameras()[0].delay_s, 5e-6);
        assert_eq!(ok.cameras()[1].delay_s, t.rear_delay_s);
        let e = with_parameter(
            &t,
            "rear_delay_s",
            &ParameterValue::Double(1.0),
            CameraTimings::validate,
        )
        .unwrap_err();
        assert!(
            e.contains("rear_delay_s") && e.contains("[0e0, 1e-4]"),
            "{e}"
        );
    }
}
