//! The arm's mass properties survive loading into rapier: the total mass, and every link's mass,
//! centre of mass and inertia tensor read back from the rigid bodies' mass properties, equal the
//! URDF's `<inertial>` values. Also with an `<inertial>` frame that is rotated, which
//! `rapier3d-urdf` on its own would get wrong (it drops the rotation).
//!
//! Tolerances, from `f64` round-off (rapier's `Real` is `f64`, machine epsilon ε = 2.2e-16, the
//! URDF's numbers parsed to `f64` as well, so nothing is rounded on the way in):
//! - mass: inverted to `inv_mass` (½ε) and inverted back by `mass()` (½ε): at most ε relative;
//!   allowed 2ε (measured: exact). The total, a sum of seven such masses, is allowed 4ε
//!   (measured: exact).
//! - centre of mass: copied, not computed; allowed ε of the link's largest COM component
//!   (measured: exact).
//! - inertia tensor: diagonalised (`MassProperties::with_inertia_matrix`), each principal moment
//!   inverted and inverted back, then rebuilt as `R·diag·Rᵀ` from the principal frame (a
//!   quaternion): each step errs by a few ε of the largest moment, so allowed 32ε × the tensor's
//!   largest entry, per entry (measured: 1.06ε).
//!
//! With rapier's `f32` build the mass and the COM were also rounded to `f32` on the way in and
//! the bounds were these multiples of `f32`'s ε (1.19e-7), the COM's plus 1e-12 m.
//!
//! The URDF side is read with `urdf-rs` directly (not through the model), so the check is against
//! the file, not against the loader's own copy.

use arm_sim::model::ArmModel;
use rapier3d::prelude::*;
use std::path::{Path, PathBuf};

/// Machine epsilon of rapier's `Real` (`f64`).
const EPS: f64 = f64::EPSILON;

fn cog_arm() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/cog_arm.urdf")
}

fn rpy_matrix(rpy: [f64; 3]) -> [[f64; 3]; 3] {
    let (sr, cr) = rpy[0].sin_cos();
    let (sp, cp) = rpy[1].sin_cos();
    let (sy, cy) = rpy[2].sin_cos();
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

/// The URDF's inertia tensor of `link`, turned into the link frame by its `<origin rpy>`.
fn urdf_tensor(link: &urdf_rs::Link) -> [[f64; 3]; 3] {
    let i = &link.inertial.inertia;
    let t = [
        [i.ixx, i.ixy, i.ixz],
        [i.ixy, i.iyy, i.iyz],
        [i.ixz, i.iyz, i.izz],
    ];
    let r = rpy_matrix(*link.inertial.origin.rpy);
    let mut out = [[0.0; 3]; 3];
    for (a, row) in out.iter_mut().enumerate() {
        for (b, cell) in row.iter_mut().enumerate() {
            *cell = (0..3)
                .flat_map(|k| (0..3).map(move |l| (k, l)))
                .map(|(k, l)| r[a][k] * t[k][l] * r[b][l])
                .sum();
        }
    }
    out
}

/// Inserts the model at `urdf` and checks every link against the file.
fn check(urdf: &Path) {
    let text = std::fs::read_to_string(urdf).expect("read the URDF");
    let file = urdf_rs::read_from_string(&text).expect("parse the URDF");
    let arm = ArmModel::load(urdf).expect("load the model");

    let file_total: f64 = file.links.iter().map(|l| l.inertial.mass.value).sum();
    assert!(
        (arm.total_mass_kg() - file_total).abs() <= 1e-12 * file_total,
        "total mass {} vs the file's {file_total}",
        arm.total_mass_kg()
    );

    let mut bodies = RigidBodySet::new();
    let mut colliders = ColliderSet::new();
    let mut multibody_joints = MultibodyJointSet::new();
    let handles = arm
        .insert(
            &mut bodies,
            &mut colliders,
            &mut multibody_joints,
            Pose::IDENTITY,
        )
        .expect("insert");
    assert_eq!(handles.links.len(), file.links.len(), "one body per link");

    let mut rapier_total = 0.0;
    for link in &file.links {
        let name = &link.name;
        let h = handles.link(name).expect("a body for every link");
        let mp = &bodies[h].mass_properties().local_mprops;

        let m = link.inertial.mass.value;
        let m_rapier = mp.mass();
        rapier_total += m_rapier;
        assert!(
            (m_rapier - m).abs() <= 2.0 * EPS * m,
            "{name}: mass {m_rapier} in rapier vs {m} in the URDF"
        );

        let com = *link.inertial.origin.xyz;
        let com_scale = com.iter().fold(0.0_f64, |a, c| a.max(c.abs()));
        let c = mp.local_com;
        for (k, (got, want)) in [c.x, c.y, c.z].iter().zip(com).enumerate() {
            let err = ((*got) - want).abs();
            assert!(
                err <= EPS * com_scale,
                "{name}: COM[{k}] {got} in rapier vs {want} in the URDF"
            );
        }

        let want = urdf_tensor(link);
        let got = mp.reconstruct_inertia_matrix();
        let cols = got.to_cols_array_2d(); // cols[col][row]
        let scale = want.iter().flatten().fold(0.0_f64, |a, v| a.max(v.abs()));
        for (r, row) in want.iter().enumerate() {
            for (c, w) in row.iter().enumerate() {
                let g = cols[c][r];
                assert!(
                    (g - w).abs() <= 32.0 * EPS * scale,
                    "{name}: inertia[{r}][{c}] {g:e} in rapier vs {w:e} in the URDF \
                     (err {:e}, allowed {:e})",
                    (g - w).abs(),
                    32.0 * EPS * scale
                );
            }
        }
    }
    assert!(
        (rapier_total - file_total).abs() <= 4.0 * EPS * file_total,
        "total mass in rapier {rapier_total} vs {file_total} in the URDF"
    );
}

#[test]
fn cog_arm_masses_survive_insertion() {
    check(&cog_arm());
    let arm = ArmModel::load(&cog_arm()).expect("load");
    // The numbers of models/cog_arm.urdf: 3.0 kg base plus 0.528489 kg of moving links.
    assert!((arm.total_mass_kg() - 3.528489).abs() < 1e-9);
    assert!((arm.moving_mass_kg() - 0.528489).abs() < 1e-9);
}

#[test]
fn a_rotated_inertial_frame_is_kept() {
    // cog_arm with the hand's tensor written in a frame turned by rpy = (0.3, -0.5, 1.1): the
    // same body, so the link-frame tensor rapier ends up with must be the original one, turned.
    let dir = tempfile::tempdir().expect("temp dir");
    let text = std::fs::read_to_string(cog_arm()).expect("read");
    let hand = r#"<origin xyz="0.08 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>"#;
    assert!(
        text.contains(hand),
        "the hand's inertial block is where the test expects it"
    );
    let text = text.replace(
        hand,
        r#"<origin xyz="0.08 0 0" rpy="0.3 -0.5 1.1"/>
      <mass value="0.08"/>"#,
    );
    let urdf = dir.path().join("rotated.urdf");
    std::fs::write(&urdf, text).expect("write");
    std::fs::copy(
        cog_arm().with_file_name("cog_arm.actuators.toml"),
        dir.path().join("rotated.actuators.toml"),
    )
    .expect("copy the actuator table");
    check(&urdf);
}
