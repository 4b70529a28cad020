//! Subcommand implementations (I/O and printing live here, not in the library).
pub mod bag;
pub mod bench;
pub mod contact_sheet;
pub mod late_time;
pub mod launch;
pub mod shot;
pub mod sim;
pub mod two_temp;
pub mod validate;
pub mod verify;
