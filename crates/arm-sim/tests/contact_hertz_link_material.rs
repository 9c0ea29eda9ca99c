//! The arm's link material (`[arm] link_material`): a scenario that names one of the registered
//! materials is built with every link collider carrying exactly that material as the partner of
//! the Hertzian surfaces (the default is aluminium); an unknown name is refused before anything
//! runs (exit 2) with the file, the field, the value and the known names. Exact comparisons: no
//! tolerance.

mod common;

use arm_sim::contact::{material, MATERIAL_NAMES};
use arm_sim::scenario::load_scenario;
use arm_sim::sim::{ArmWorld, Variant};
use common::{arm_sim, assert_bad_input, shipped_scenario, write};

fn with_link_material(dir: &std::path::Path, value: &str) -> std::path::PathBuf {
    let text = shipped_scenario("strike_aluminium")
        .replace("[arm]\n", &format!("[arm]\nlink_material = {value:?}\n"));
    write(dir, &format!("links_{value}.toml"), &text)
}

#[test]
fn every_link_collider_carries_the_link_material() {
    let dir = tempfile::tempdir().expect("tempdir");
    for name in ["steel", "nylon", "aluminium_rigid"] {
        let path = with_link_material(dir.path(), name);
        let scenario = load_scenario(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(scenario.scenario.arm.link_material, name);
        let world = ArmWorld::build(&scenario, Variant::Sea, scenario.scenario.world.dt_s)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut links = 0;
        for (_, body) in &world.links {
            for &c in world.physics.bodies[*body].colliders() {
                assert_eq!(
                    world.physics.contacts.partner_material(c),
                    material(name).as_ref()
                );
                links += 1;
            }
        }
        assert!(links >= 6, "{links} link colliders");
    }
    // The default is aluminium.
    let text = shipped_scenario("strike_aluminium");
    let path = write(dir.path(), "default.toml", &text);
    let scenario = load_scenario(&path).expect("shipped scenario");
    assert_eq!(scenario.scenario.arm.link_material, "aluminium");
}

#[test]
fn an_unknown_link_material_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = with_link_material(dir.path(), "balsa");
    let mut needles = vec!["links_balsa.toml", "arm.link_material", "balsa"];
    needles.extend(MATERIAL_NAMES);
    let o = arm_sim(&["run", path.to_str().expect("utf8")]);
    assert_bad_input(&o, &needles);
}
