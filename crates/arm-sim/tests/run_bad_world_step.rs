//! A step length handed to `ArmWorld::build` (a baseline's or a comparison's step, which the
//! scenario file's own checks never see) that is not finite and positive is an error about the
//! world, not about a surface: it used to read "surface `(world)`: `dt_s` = NaN".

use arm_sim::scenario::load_scenario;
use arm_sim::sim::{ArmWorld, SimError, Variant};
use std::path::Path;

#[test]
fn a_bad_step_is_a_world_error() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/strike_aluminium.toml");
    let scenario = load_scenario(&path).expect("shipped scenario");
    for dt in [f64::NAN, 0.0, -1e-3, f64::INFINITY] {
        let Err(e) = ArmWorld::build(&scenario, Variant::Sea, dt) else {
            panic!("dt = {dt} accepted");
        };
        assert!(matches!(e, SimError::World { .. }), "dt = {dt}: {e:?}");
        let text = e.to_string();
        assert!(
            text.starts_with("world: ") && text.contains("dt_s"),
            "{text}"
        );
        assert!(!text.contains("surface"), "{text}");
    }
}
