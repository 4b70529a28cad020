//! The default layout when a recording opens: the droplet in 3D on the
//! left; the pressure slice and the axial profiles in the middle; the shell
//! velocities, the energy drift and the two cameras on the right.

use rerun::RecordingStream;
use rerun::blueprint::{
    Blueprint, BlueprintActivation, Horizontal, Spatial2DView, Spatial3DView, TextLogView,
    TimeSeriesView, Vertical,
};

/// Send the default blueprint (active and default for `droplet_rig`).
pub fn send(rec: &RecordingStream) -> anyhow::Result<()> {
    let layout = Horizontal::new([
        Spatial3DView::new("Droplet (µm), colour: pressure")
            .with_origin("/droplet")
            .into(),
        Vertical::new([
            Spatial2DView::new("Pressure through the axis (seed Fig. 5)")
                .with_origin("/droplet/pressure_slice")
                .into(),
            Spatial2DView::new("Axial profiles vs x/R (seed Fig. 6)")
                .with_origin("/profiles")
                .into(),
        ])
        .into(),
        Vertical::new([
            TimeSeriesView::new("Shell velocities (m/s)")
                .with_origin("/shells")
                .into(),
            TimeSeriesView::new("Energy drift")
                .with_origin("/energy")
                .into(),
            Horizontal::new([
                Spatial2DView::new("Side camera")
                    .with_origin("/camera/side")
                    .into(),
                Spatial2DView::new("Rear camera")
                    .with_origin("/camera/rear")
                    .into(),
            ])
            .into(),
            TextLogView::new("Rig events").with_origin("/rig").into(),
        ])
        .into(),
    ]);
    Blueprint::new(layout).send(
        rec,
        BlueprintActivation {
            make_active: true,
            make_default: true,
        },
    )?;
    Ok(())
}
