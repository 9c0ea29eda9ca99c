//! A `[random]` sweep draws the same rows for the same seed (so shards and resumed runs agree on
//! every row's parameters), other rows for another seed, every value inside its range or list,
//! and the same draws for each variant (paired SEA-versus-stiff comparisons).

use arm_sim::sweep::{load_sweep, plan};
use std::path::Path;

fn write(dir: &Path, seed: u64) -> std::path::PathBuf {
    let scenario =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/sweeps/strike_link_body.toml");
    let text = format!(
        "name = \"random\"\nscenario = \"{}\"\nvariants = [\"sea\", \"stiff\"]\n\n[random]\n\
         samples = 20\nseed = {seed}\n\
         \"timeline[0].action.speed_rad_s\" = {{ uniform = [0.5, 3.0] }}\n\
         \"surfaces[0].material\" = {{ choice = [\"body:chest\", \"body:neck\", \"body:face\"] }}\n",
        scenario.display()
    );
    let path = dir.join(format!("random{seed}.toml"));
    std::fs::write(&path, text).expect("write");
    path
}

#[test]
fn random_rows_are_seeded_in_range_and_paired_across_variants() {
    let dir = tempfile::tempdir().expect("temp dir");
    let a = plan(&load_sweep(&write(dir.path(), 7)).expect("loads"));
    let again = plan(&load_sweep(&write(dir.path(), 7)).expect("loads"));
    let other = plan(&load_sweep(&write(dir.path(), 8)).expect("loads"));
    assert_eq!(a.len(), 40);
    assert_eq!(a, again, "same seed, same rows");
    assert_ne!(a, other, "another seed, other rows");
    let mut regions = std::collections::BTreeSet::new();
    for pair in a.chunks(2) {
        assert_eq!(
            pair[0].params, pair[1].params,
            "both variants get the same draw"
        );
        for (p, v) in &pair[0].params {
            match p.as_str() {
                "timeline[0].action.speed_rad_s" => {
                    let x = v.as_float().expect("float");
                    assert!((0.5..=3.0).contains(&x), "{x}");
                }
                _ => {
                    regions.insert(v.as_str().expect("string").to_string());
                }
            }
        }
    }
    assert_eq!(
        regions.len(),
        3,
        "20 draws over 3 choices reach each: {regions:?}"
    );
}
