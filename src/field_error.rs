//! One error for a value outside what is allowed: which field holds it,
//! what is allowed and what was given. Scenes, instruments, the shot, the
//! two-temperature model and the message checks all refuse bad input with
//! it, so a caller (the CLI, a ROS service, a launch-file loader) can name
//! the field to the user the same way wherever the value came from.

use std::fmt;

/// A value outside what is allowed.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldError {
    /// What was being checked: `scene field`, `shot`, `droplet`,
    /// `two-temp`, or empty (an instrument setting, a message field).
    pub context: &'static str,
    /// The field: a setting, a message field, or a dotted path
    /// (`regions[1].spacing_m`, `/rig/laser.ros__parameters.energy_j`).
    pub field: String,
    /// What is allowed, and what was given.
    pub message: String,
}

impl fmt::Display for FieldError {
    /// `` <context> `<field>`: <message> `` (the context left out when empty).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if !self.context.is_empty() {
            write!(f, "{} ", self.context)?;
        }
        write!(f, "`{}`: {}", self.field, self.message)
    }
}

impl std::error::Error for FieldError {}

impl FieldError {
    /// `field` refused with `message` (what is allowed, what was given).
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        FieldError {
            context: "",
            field: field.into(),
            message: message.into(),
        }
    }

    /// `value` outside [min, max] in `unit` (NaN included).
    pub fn out_of_range(
        field: impl Into<String>,
        value: f64,
        min: f64,
        max: f64,
        unit: &str,
    ) -> Self {
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        FieldError::new(
            field,
            format!("must be in [{min:e}, {max:e}]{unit} (got {value:e})"),
        )
    }

    /// The same error, said of `context` (`scene field`, `shot`, ...).
    pub fn in_context(self, context: &'static str) -> Self {
        FieldError { context, ..self }
    }

    /// The same error with its field under `prefix` (`prefix.field`).
    pub fn under(self, prefix: &str) -> Self {
        FieldError {
            field: format!("{prefix}.{}", self.field),
            ..self
        }
    }
}

/// `value` if it lies in [min, max] (NaN fails), else the error naming
/// `field`, the range in `unit` and the value.
pub fn in_range(
    field: &str,
    value: f64,
    min: f64,
    max: f64,
    unit: &str,
) -> Result<f64, FieldError> {
    if value >= min && value <= max {
        Ok(value)
    } else {
        Err(FieldError::out_of_range(field, value, min, max, unit))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The message names the field, the range with its unit and the value;
    /// NaN is out of every range; a context and a prefix are added in front.
    #[test]
    fn a_refusal_names_the_field_the_range_and_the_value() {
        assert_eq!(in_range("energy_j", 1e-3, 8e-5, 1.66e-3, "J"), Ok(1e-3));
        let e = in_range("energy_j", 5e-3, 8e-5, 1.66e-3, "J").unwrap_err();
        assert_eq!(e.field, "energy_j");
        assert_eq!(
            e.to_string(),
            "`energy_j`: must be in [8e-5, 1.66e-3] J (got 5e-3)"
        );
        assert!(in_range("x", f64::NAN, 0.0, 1.0, "").is_err());
        let e = FieldError::new("spacing_m", "must be > 0")
            .in_context("scene field")
            .under("regions[1]");
        assert_eq!(
            e.to_string(),
            "scene field `regions[1].spacing_m`: must be > 0"
        );
    }
}
