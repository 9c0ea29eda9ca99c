//! Bad parameters, files and step arguments give errors that name the field and the value; none
//! panics.

use sea_joint::{preset, williamson1995, ActuatorParams, SeaError, SeaJoint, StepError};
use std::io::Write;

fn message(p: ActuatorParams) -> String {
    match SeaJoint::new(p) {
        Err(e) => e.to_string(),
        Ok(_) => String::from("accepted"),
    }
}

#[test]
fn zero_and_negative_inertia_name_the_field() {
    let mut p = williamson1995();
    p.motor.rotor_inertia_kg_m2 = 0.0;
    let m = message(p.clone());
    assert!(
        m.contains("motor.rotor_inertia_kg_m2") && m.contains('0'),
        "{m}"
    );
    p.motor.rotor_inertia_kg_m2 = -1e-6;
    assert!(message(p).contains("-0.000001"));
}

#[test]
fn nan_is_rejected_with_its_field() {
    let mut p = williamson1995();
    p.spring.stiffness_positive_nm_per_rad = f64::NAN;
    let m = message(p);
    assert!(
        m.contains("spring.stiffness_positive_nm_per_rad") && m.contains("NaN"),
        "{m}"
    );
}

#[test]
fn yield_angle_below_the_backlash_is_rejected() {
    let mut p = williamson1995();
    p.gearbox.backlash_rad = 0.3;
    let m = message(p);
    assert!(
        m.contains("spring.yield_angle_rad") && m.contains("backlash"),
        "{m}"
    );
}

#[test]
fn unknown_preset_lists_the_known_ones() {
    let e = preset("cog2000")
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(e.contains("cog2000") && e.contains("williamson1995"), "{e}");
}

#[test]
fn malformed_and_invalid_toml_files_name_the_file_and_field() {
    let dir = std::env::temp_dir().join(format!("sea-joint-bad-input-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let bad = dir.join("bad.toml");
    std::fs::File::create(&bad)
        .and_then(|mut f| f.write_all(b"name = \"x\"\n[motor\n"))
        .expect("write");
    match ActuatorParams::from_toml_file(&bad) {
        Err(SeaError::Parse { path, .. }) => assert_eq!(path, bad),
        other => panic!("expected a parse error, got {other:?}"),
    }
    let invalid = dir.join("invalid.toml");
    let text = williamson1995()
        .to_toml_string()
        .replace("ratio = 66.0", "ratio = -66.0");
    std::fs::write(&invalid, text).expect("write");
    let m = ActuatorParams::from_toml_file(&invalid)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(
        m.contains("invalid.toml") && m.contains("gearbox.ratio") && m.contains("-66"),
        "{m}"
    );
    let missing = dir.join("missing.toml");
    let m = ActuatorParams::from_toml_file(&missing)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(m.contains("missing.toml"), "{m}");
    // A round trip through TOML gives back the same actuator.
    let good = dir.join("good.toml");
    std::fs::write(&good, williamson1995().to_toml_string()).expect("write");
    assert_eq!(
        ActuatorParams::from_toml_file(&good).ok(),
        Some(williamson1995())
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_step_arguments_are_errors() {
    let mut j = SeaJoint::new(williamson1995()).expect("valid params");
    assert_eq!(j.step(0.0, 0.0, 0.0), Err(StepError::BadStep(0.0)));
    assert!(j.step(1e-3, f64::NAN, 0.0).is_err());
    assert!(j.step(1e-3, 0.0, f64::INFINITY).is_err());
    assert!(j
        .set_command(sea_joint::Command::Torque {
            torque_nm: f64::NAN
        })
        .is_err());
    assert!(j.reset(0.0, 0.0, f64::NAN, 0.0).is_err());
}

/// A change to the preset.
type Change = fn(&mut ActuatorParams);

/// Rates and sub-steps that would make the first step run for ever (a tick every 1e20 s, a
/// velocity sample every 1e-308 s, a billion sub-steps per millisecond) are refused when the
/// joint is built, naming the field, the value and the accepted range.
#[test]
fn rates_and_substeps_that_would_hang_are_refused_with_their_range() {
    let cases: [(&str, Change); 4] = [
        ("controller.rate_hz", |p| p.controller.rate_hz = 1e-20),
        ("controller.rate_hz", |p| p.controller.rate_hz = 1e300),
        ("sensors.encoder.velocity_rate_hz", |p| {
            p.sensors.encoder.velocity_rate_hz = 1e308
        }),
        ("integrator.max_substep_s", |p| {
            p.integrator.max_substep_s = 1e-12
        }),
    ];
    for (field, set) in cases {
        let mut p = williamson1995();
        set(&mut p);
        let m = message(p);
        assert!(
            m.contains(field) && m.contains("must lie in ["),
            "{field}: {m}"
        );
    }
    // The limits themselves are accepted.
    let mut p = williamson1995();
    p.sensors.encoder.velocity_rate_hz = 1.0;
    p.integrator.max_substep_s = 1e-7;
    assert_eq!(message(p), "accepted");
}
