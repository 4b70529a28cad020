//! Subcommand implementations (I/O and printing live here, not in the library).
pub mod bag;
pub mod bench;
pub mod contact_sheet;
pub mod late_time;
pub mod launch;
pub mod logging;
pub mod out_path;
pub mod plan;
pub mod shot;
pub mod sim;
pub mod study;
pub mod two_temp;
pub mod validate;
pub mod verify;

/// A clap value parser for a library [`Choice`]: its names are the
/// possible values (with their help), parsed back to the variant.
///
/// [`Choice`]: droplet_rig::choice::Choice
pub fn choice<T: droplet_rig::choice::Choice>() -> impl clap::builder::TypedValueParser<Value = T> {
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
    PossibleValuesParser::new(
        T::ALL
            .iter()
            .map(|v| PossibleValue::new(v.name()).help(v.help())),
    )
    .map(|s| droplet_rig::choice::parse::<T>(&s).expect("clap checked the name"))
}
