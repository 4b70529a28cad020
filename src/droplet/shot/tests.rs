//! Tests of the shot (split out of `shot.rs`).

mod heating_depth_tests {
    use super::super::*;
    use crate::laser::two_temp::{TwoTempParams, run, table::DepthTable};

    /// Given, table and fresh depths at F_abs = A I τ = 0.125 × 4e16 W/m² ×
    /// 800 fs = 4000 J/m².
    #[test]
    fn two_temp_heating_depth_resolves_given_table_and_fresh() {
        let i = 4e16;
        let spec = ShotSpec::default();
        let (d, o) = resolve_heating_depth(&spec, i).unwrap();
        assert_eq!((d, o.source.as_str()), (70e-9, "given"));
        assert!((o.absorbed_fluence_j_m2 - 4000.0).abs() < 1e-9);
        let table = DepthTable::cached().depth_at(4000.0).unwrap();
        let spec = ShotSpec {
            heating_depth: HeatingDepth::Computed,
            ..ShotSpec::default()
        };
        assert_eq!(resolve_heating_depth(&spec, i).unwrap().0, table);
        let spec = ShotSpec {
            heating_depth: HeatingDepth::ComputedFresh,
            ..ShotSpec::default()
        };
        let (d, o) = resolve_heating_depth(&spec, i).unwrap();
        let fresh = run(&TwoTempParams {
            fluence_j_m2: 4000.0,
            ..Default::default()
        })
        .unwrap()
        .heating_depth_m;
        assert_eq!((d, o.source.as_str()), (fresh, "two_temp_run"));
        // Above the fits' range: refused, naming the field and the range.
        let e = resolve_heating_depth(&spec, 1e18).unwrap_err().to_string();
        assert!(
            e.contains("heating_depth") && e.contains("[1e-4, 0.8] J/cm^2"),
            "{e}"
        );
        let spec = ShotSpec {
            laser: LaserInput::SkinAmplitudeJKg(1e6),
            heating_depth: HeatingDepth::Computed,
            ..ShotSpec::default()
        };
        assert!(resolve_heating_depth(&spec, i).is_err());
    }

    #[test]
    fn two_temp_heating_depth_request_parses() {
        let p = |s: &str| s.parse::<HeatingDepthRequest>();
        assert_eq!(p("computed").unwrap().setting, HeatingDepth::Computed);
        assert_eq!(p("fresh").unwrap().setting, HeatingDepth::ComputedFresh);
        assert_eq!(p("1.2e-7").unwrap().depth_m, 1.2e-7);
        assert!(p("0").is_err() && p("x").is_err());
    }
}

mod polarization_tests {
    use super::super::*;
    use crate::laser::fresnel::Metal;
    use crate::laser::heating::AngularAbsorption;

    /// Text and YAML forms; bad words and angles are refused by name.
    #[test]
    fn polarization_parses_and_refuses_bad_input() {
        assert_eq!("ignored".parse(), Ok(Polarization::Ignored));
        assert_eq!("circular".parse(), Ok(Polarization::Circular));
        assert_eq!(
            "linear".parse(),
            Ok(Polarization::Linear {
                e_field_angle_deg: 0.0
            })
        );
        assert_eq!(
            "linear:90".parse(),
            Ok(Polarization::Linear {
                e_field_angle_deg: 90.0
            })
        );
        for bad in [
            "elliptic",
            "linear:",
            "linear:abc",
            "linear:180",
            "linear:-5",
        ] {
            let e = bad.parse::<Polarization>().unwrap_err();
            assert!(e.starts_with("polarization:"), "{bad}: {e}");
        }
        let y: Polarization = serde_norway::from_str("linear:90").unwrap();
        assert!((y.frame_rotation_rad() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert_eq!(Polarization::Circular.frame_rotation_rad(), 0.0);
    }

    /// Any E angle in [0, 180) runs (simulated along y, then turned); an
    /// angle outside it is refused by name; the text form reads back.
    #[test]
    fn any_e_angle_runs_and_the_droplet_refuses_a_skewed_quarter() {
        let spec = |deg: f64| {
            ShotSpec {
                polarization: Polarization::Linear {
                    e_field_angle_deg: deg,
                },
                ..ShotSpec::default()
            }
            .with_simplest_symmetry()
        };
        for deg in [0.0, 45.0, 90.0, 179.0] {
            assert!(spec(deg).validate().is_ok(), "{deg}");
            let p = spec(deg).polarization;
            assert_eq!(p.to_string().parse(), Ok(p));
            assert!((p.frame_rotation_rad() - deg.to_radians()).abs() < 1e-15);
            assert_eq!(
                p.simulated_absorption(),
                AngularAbsorption::Linear {
                    metal: Metal::liquid_tin_800nm(),
                    e_field: DVec3::Y
                }
            );
        }
        for deg in [-1.0, 180.0, f64::NAN] {
            let e = spec(deg).validate().unwrap_err();
            assert!(
                matches!(&e, ShotError::Input(f) if f.field == "polarization"),
                "{deg}: {e}"
            );
        }
        // The droplet itself refuses a skewed E field in the quarter domain.
        let d = DropletSpec {
            radius_m: 1e-6,
            spacing_m: 1e-7,
            heating_depth_m: 70e-9,
            heating: Heating::PerTotalMass(3e5),
            symmetry: Symmetry::Quarter,
            fracture: None,
            eos: MieGruneisen::tin(),
            absorption: AngularAbsorption::Linear {
                metal: Metal::liquid_tin_800nm(),
                e_field: DVec3::new(0.0, 1.0, 1.0).normalize(),
            },
        };
        assert_eq!(d.validate().unwrap_err().field, "absorption");
    }
}

mod fidelity_tests {
    use super::super::*;
    use crate::choice::parse;

    /// The levels are R/dx = 20, 64, 100 and 200 in r–z and 12, 20, 32
    /// and 48 in 3D as documented, a spec's explicit R/dx overrides them,
    /// and the names the CLI and a launch file use parse to them.
    #[test]
    fn fidelity_levels_refine_in_order_and_parse_by_name() {
        use crate::droplet::setup::Symmetry;
        let levels = |s: Symmetry| -> Vec<f64> {
            Fidelity::ALL
                .iter()
                .map(|f| f.particles_per_radius(s))
                .collect()
        };
        assert_eq!(
            levels(Symmetry::Axisymmetric),
            vec![20.0, 64.0, 100.0, 200.0]
        );
        assert_eq!(levels(Symmetry::Quarter), vec![12.0, 20.0, 32.0, 48.0]);
        assert_eq!(levels(Symmetry::Full), levels(Symmetry::Quarter));
        let spec = ShotSpec::default();
        assert_eq!(spec.resolution(), 64.0);
        let explicit = ShotSpec {
            particles_per_radius: Some(40.0),
            ..ShotSpec::default()
        };
        assert_eq!(explicit.resolution(), 40.0);
        let bad = ShotSpec {
            particles_per_radius: Some(3.0),
            ..ShotSpec::default()
        };
        assert!(
            matches!(bad.validate(), Err(ShotError::Input(f)) if f.field == "particles_per_radius")
        );
        for (name, want) in [("fine", Fidelity::Fine), ("extra", Fidelity::Extra)] {
            assert_eq!(parse::<Fidelity>(name), Ok(want));
            let yaml: Fidelity = serde_json::from_str(&format!("\"{name}\"")).unwrap();
            assert_eq!(yaml, want);
        }
        assert!(parse::<Fidelity>("ultra").is_err());
    }
}

mod strength_scale_tests {
    use super::super::*;

    /// Read at the experimental droplet's rates, the 1 µm droplet standing
    /// for a 24.5 µm one has at 2.45e9 1/s the default fit's strength at
    /// 1e8 1/s (0.877 GPa, docs/physics.md §3 table); read at its own rates it
    /// keeps the fit (2.32 GPa). Both names parse as a launch file and the
    /// CLI write them.
    #[test]
    fn the_experimental_scale_reads_the_strength_at_the_slower_rate() {
        let (r_sim, r_exp) = (1e-6, 24.5e-6);
        let fit = TensileStrength::default();
        let exp = StrengthScale::Experimental.strength(r_sim, r_exp);
        let sim = StrengthScale::Simulated.strength(r_sim, r_exp);
        assert!(
            (exp.at(2.45e9) / 1e9 - 0.877).abs() < 2e-3,
            "{}",
            exp.at(2.45e9)
        );
        assert_eq!(sim.at(2.45e9), fit.at(2.45e9));
        assert!((sim.at(2.45e9) / 1e9 - 2.32).abs() < 0.01);
        assert_eq!(StrengthScale::default(), ShotSpec::default().strength_scale);
        for (name, want) in [
            ("simulated", StrengthScale::Simulated),
            ("experimental", StrengthScale::Experimental),
        ] {
            let yaml: StrengthScale = serde_json::from_str(&format!("\"{name}\"")).unwrap();
            assert_eq!(yaml, want);
            assert_eq!(crate::choice::parse::<StrengthScale>(name), Ok(want));
        }
        assert!(serde_json::from_str::<StrengthScale>("\"real\"").is_err());
    }
}
