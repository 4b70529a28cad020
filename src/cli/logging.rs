//! Where the library's log lines go: the library reports through the `log`
//! facade (`log::info!`, `log::warn!`) and the binary prints them on
//! stderr as `droplet-rig: <message>`, the rig's own lines only (the DDS
//! and viewer crates log through the same facade and stay quiet).
//! `DROPLET_RIG_LOG` = `off`, `error`, `warn`, `info` (default) or `debug`
//! sets the level. A running rig or node also publishes each line on
//! `/rosout` (`droplet_rig::ros::rosout`).

use log::{LevelFilter, Metadata, Record};

struct Stderr;

impl log::Log for Stderr {
    fn enabled(&self, m: &Metadata) -> bool {
        m.target().starts_with("droplet_rig") && m.level() <= log::max_level()
    }
    fn log(&self, r: &Record) {
        if self.enabled(r.metadata()) {
            eprintln!("droplet-rig: {}", r.args());
            // And on /rosout once a ROS node is up (`ros::rosout`).
            droplet_rig::ros::rosout::publish(r);
        }
    }
    fn flush(&self) {}
}

/// The level `DROPLET_RIG_LOG` names (`info` when unset); an unknown
/// value is an error naming the variable and the levels.
fn level(value: Option<&str>) -> Result<LevelFilter, String> {
    Ok(match value.map(str::trim) {
        None | Some("") | Some("info") => LevelFilter::Info,
        Some("off") => LevelFilter::Off,
        Some("error") => LevelFilter::Error,
        Some("warn") => LevelFilter::Warn,
        Some("debug") => LevelFilter::Debug,
        Some("trace") => LevelFilter::Trace,
        Some(v) => {
            return Err(format!(
                "DROPLET_RIG_LOG={v} is not one of off, error, warn, info, debug, trace; using info"
            ));
        }
    })
}

/// Install the stderr logger (once, at start); an unknown
/// `DROPLET_RIG_LOG` is said on stderr and `info` is used.
pub fn init() {
    static LOGGER: Stderr = Stderr;
    if log::set_logger(&LOGGER).is_ok() {
        let level = level(std::env::var("DROPLET_RIG_LOG").ok().as_deref()).unwrap_or_else(|e| {
            eprintln!("droplet-rig: {e}");
            LevelFilter::Info
        });
        log::set_max_level(level);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_level_is_named_by_the_variable_and_defaults_to_info() {
        assert_eq!(level(None), Ok(LevelFilter::Info));
        assert_eq!(level(Some("warn")), Ok(LevelFilter::Warn));
        assert_eq!(level(Some("off")), Ok(LevelFilter::Off));
        let e = level(Some("loud")).unwrap_err();
        assert!(
            e.contains("DROPLET_RIG_LOG=loud") && e.contains("off, error, warn, info"),
            "{e}"
        );
    }
}
