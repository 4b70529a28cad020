//! Named choices: the enums a user picks by name on the command line, in a
//! launch file or as a ROS 2 parameter (`Fidelity`, `StrengthScale`). The
//! physics packages define them without depending on a CLI crate; the CLI
//! turns [`Choice::ALL`] into its possible values.

/// An enum chosen by a lowercase name.
pub trait Choice: Copy + PartialEq + Send + Sync + 'static {
    /// Every variant, in the order help lists them.
    const ALL: &'static [Self];
    /// The name a user writes (as serde writes it).
    fn name(self) -> &'static str;
    /// One line of help for the variant.
    fn help(self) -> &'static str;
}

/// The variant of `T` named `s`; the error lists the allowed names.
pub fn parse<T: Choice>(s: &str) -> Result<T, String> {
    T::ALL
        .iter()
        .copied()
        .find(|v| v.name() == s)
        .ok_or_else(|| {
            let names: Vec<&str> = T::ALL.iter().map(|v| v.name()).collect();
            format!("'{s}' is not one of {}", names.join(", "))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Clone, Copy, Debug, PartialEq)]
    enum Speed {
        Slow,
        Fast,
    }

    impl Choice for Speed {
        const ALL: &'static [Self] = &[Speed::Slow, Speed::Fast];
        fn name(self) -> &'static str {
            match self {
                Speed::Slow => "slow",
                Speed::Fast => "fast",
            }
        }
        fn help(self) -> &'static str {
            "a test choice"
        }
    }

    /// Every variant's name parses back to it, and an unknown name is
    /// refused with the allowed names.
    #[test]
    fn every_name_parses_back_and_unknown_names_list_the_choices() {
        for &s in Speed::ALL {
            assert_eq!(parse::<Speed>(s.name()), Ok(s));
        }
        let e = parse::<Speed>("ultra").unwrap_err();
        assert_eq!(e, "'ultra' is not one of slow, fast");
    }
}
