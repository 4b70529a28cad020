//! The target: runs the droplet physics for each pulse (`shot`), with the
//! fidelity a parameter. The droplet's pole receives I_L reduced by the
//! Gaussian focus at the beam–droplet offset; its diameter is the one the
//! generator drew.

use super::droplet_generator::DropletEvent;
use super::laser::PulseEvent;
use crate::droplet::shot::{Fidelity, LaserInput, ShotSpec};
use crate::laser::pulse::W_CM2;

/// The shot specification for a pulse on a droplet.
pub fn shot_spec(pulse: &PulseEvent, droplet: &DropletEvent, fidelity: Fidelity) -> ShotSpec {
    ShotSpec {
        laser: LaserInput::IntensityWCm2(pulse.intensity_on_droplet_w_m2 / W_CM2),
        droplet_diameter_m: droplet.diameter_m,
        fidelity,
        // The offset can lower the intensity below the range of an on-axis
        // pulse; the laser already enforced its energy range.
        allow_out_of_range: true,
        polarization: pulse.polarization,
        ..ShotSpec::default()
    }
    .with_simplest_symmetry()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::droplet::shot::Polarization;

    #[test]
    fn the_offset_and_droplet_enter_the_shot() {
        let d = DropletEvent::centred(3, 0.3, 50e-6);
        let p = PulseEvent {
            shot_id: 1,
            droplet_id: 3,
            time_s: 0.3,
            energy_j: 1e-3,
            intensity_w_m2: 4e17,
            fluence_on_droplet_j_m2: 0.0,
            pointing_offset_m: 30e-6,
            intensity_on_droplet_w_m2: 2e17,
            polarization: Polarization::Linear {
                e_field_angle_deg: 90.0,
            },
        };
        let s = shot_spec(&p, &d, Fidelity::Preview);
        assert_eq!(s.polarization, p.polarization);
        assert_eq!(s.laser, LaserInput::IntensityWCm2(2e13));
        assert_eq!(s.droplet_diameter_m, 50e-6);
        assert_eq!(s.fidelity, Fidelity::Preview);
    }
}
