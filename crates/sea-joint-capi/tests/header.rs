//! The checked-in `include/sea_joint.h` must equal what cbindgen generates from the sources now
//! (build.rs writes that into `OUT_DIR`), so it cannot go stale.
//!
//! After changing the C API, refresh it with
//! `SEA_JOINT_BLESS_HEADER=1 cargo test -p sea-joint-capi --test header`.

use std::path::Path;

#[test]
fn checked_in_header_is_current() {
    let fresh = include_str!(concat!(env!("OUT_DIR"), "/sea_joint.h"));
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("include/sea_joint.h");
    if std::env::var_os("SEA_JOINT_BLESS_HEADER").is_some() {
        std::fs::write(&path, fresh).expect("write include/sea_joint.h");
        return;
    }
    let checked_in = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        checked_in == fresh,
        "{} is stale (or missing): it differs from the header cbindgen generates from src/. \
         Run `SEA_JOINT_BLESS_HEADER=1 cargo test -p sea-joint-capi --test header` and commit \
         the result.",
        path.display()
    );
}

#[test]
fn header_declares_every_exported_function() {
    let header = include_str!(concat!(env!("OUT_DIR"), "/sea_joint.h"));
    let sources = [
        include_str!("../src/lib.rs"),
        include_str!("../src/error.rs"),
        include_str!("../src/params.rs"),
        include_str!("../src/joint.rs"),
        include_str!("../src/command.rs"),
        include_str!("../src/coupled.rs"),
        include_str!("../src/coupler.rs"),
        include_str!("../src/state.rs"),
        include_str!("../src/telemetry.rs"),
    ];
    let mut count = 0;
    for src in sources {
        for line in src.lines() {
            let Some(rest) = line.split("extern \"C\" fn ").nth(1) else {
                continue;
            };
            let name = rest.split('(').next().unwrap_or_default();
            count += 1;
            assert!(
                header.contains(&format!(" {name}(")) || header.contains(&format!("*{name}(")),
                "`{name}` is not declared in the header"
            );
        }
    }
    assert!(count >= 30, "only {count} exported functions found");
}
