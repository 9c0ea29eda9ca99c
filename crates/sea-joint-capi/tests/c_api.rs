//! Compiles `tests/c/test_sea_joint.c` with the system C compiler (`$CC`, default `cc`) against
//! the checked-in header and the library cargo built for this test, once against the shared
//! library and once against the static one, runs it, and requires exit status 0. The C program
//! prints the torques of fixed runs as IEEE-754 bits; this test repeats the runs with the Rust
//! `SeaJoint` and requires the same bits.
#![cfg(target_os = "linux")]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use sea_core::coupling::{Coupler, DofInput, DofOutput, StepSpec};
use sea_core::{williamson1995, Command as JointCommand, JointReset, SeaJoint};

const DT: f64 = 1e-3;
const RUN_STEPS: usize = 2000;
const COUPLED_STEPS: usize = 500;

/// The directory holding the `libsea_joint_c.so` / `.a` built together with this test: the
/// test binary lives in `target/<profile>/deps`, where cargo also writes the crate's cdylib and
/// staticlib when it builds the lib for the integration tests (it does because the crate is
/// also an rlib). `target/<profile>/` itself is not searched: what a `cargo build` left there
/// may be older than this test.
fn library_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    let deps = exe
        .parent()
        .expect("test binary has a directory")
        .to_path_buf();
    assert!(
        deps.join("libsea_joint_c.so").exists() && deps.join("libsea_joint_c.a").exists(),
        "libsea_joint_c.so / libsea_joint_c.a not found in {} (cargo builds them with the lib)",
        deps.display()
    );
    deps
}

/// Where the C executables go: a folder per profile, so debug and release runs do not collide.
fn exe_path(lib: &Path, name: &str) -> PathBuf {
    let profile = lib
        .ancestors()
        .find(|d| d.file_name().is_some_and(|n| n != "deps"))
        .and_then(|d| d.file_name())
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("sea-joint-capi-{profile}"));
    std::fs::create_dir_all(&dir).expect("create the C test folder");
    dir.join(name)
}

fn compiler() -> String {
    std::env::var("CC").unwrap_or_else(|_| "cc".to_string())
}

/// Compiles the C test; `link` are the arguments that name the library.
fn compile(out: &Path, link: &[String]) {
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let status = Command::new(compiler())
        .args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-pedantic"])
        // IEEE arithmetic exactly as written, as Rust does it: no fused multiply-add.
        .arg("-ffp-contract=off")
        .arg("-I")
        .arg(crate_dir.join("include"))
        .arg(crate_dir.join("tests/c/test_sea_joint.c"))
        .arg("-o")
        .arg(out)
        .args(link)
        .arg("-lm")
        .status()
        .unwrap_or_else(|e| panic!("cannot run the C compiler `{}`: {e}", compiler()));
    assert!(status.success(), "compiling the C test failed: {status}");
}

/// Runs the C program with the loader pointed at `lib` only (cargo's own `LD_LIBRARY_PATH`
/// also names `target/<profile>`, which may hold an older `libsea_joint_c.so` from a `cargo
/// build`); returns its stdout after checking it exited 0.
fn run(exe: &Path, lib: &Path) -> String {
    let output = Command::new(exe)
        .env("LD_LIBRARY_PATH", lib)
        .output()
        .expect("run the C test");
    let stderr = String::from_utf8_lossy(&output.stderr);
    eprintln!("{stderr}");
    assert!(
        output.status.success(),
        "the C test failed ({}):\n{stderr}",
        output.status
    );
    assert!(stderr.contains(" checks, 0 failed"), "{stderr}");
    String::from_utf8(output.stdout).expect("utf8 output")
}

/// The printed runs: name → torque bits per step; and the coupled run's bit pairs.
type Printed = (BTreeMap<String, Vec<u64>>, Vec<[u64; 2]>);

fn parse(stdout: &str) -> Printed {
    let hex = |s: &str| u64::from_str_radix(s, 16).expect("hex bits");
    let mut runs: BTreeMap<String, Vec<u64>> = BTreeMap::new();
    let mut coupled = Vec::new();
    for line in stdout.lines() {
        let f: Vec<&str> = line.split_whitespace().collect();
        match f.as_slice() {
            ["torque", name, i, bits] => {
                let v = runs.entry((*name).to_string()).or_default();
                assert_eq!(v.len(), i.parse::<usize>().expect("index"), "{line}");
                v.push(hex(bits));
            }
            ["coupled", i, a, b] => {
                assert_eq!(coupled.len(), i.parse::<usize>().expect("index"), "{line}");
                coupled.push([hex(a), hex(b)]);
            }
            _ => panic!("unexpected line from the C test: {line}"),
        }
    }
    (runs, coupled)
}

/// The prescribed load motion of the C program's `load_motion`.
fn load_motion(i: usize) -> (f64, f64) {
    let t = i as f64 * DT;
    (0.2 * t * (1.0 - 0.5 * t), 0.2 * (1.0 - t))
}

fn torque_run(j: &mut SeaJoint) -> Vec<u64> {
    (0..RUN_STEPS)
        .map(|i| {
            let (q, qd) = load_motion(i);
            j.step(DT, q, qd).expect("step").to_bits()
        })
        .collect()
}

/// The Rust side of every printed run.
fn expected() -> Printed {
    let torque = JointCommand::Torque { torque_nm: 0.5 };
    let mut a = SeaJoint::with_seed(williamson1995(), 7).expect("valid");
    let mut b = SeaJoint::with_seed(williamson1995(), 8).expect("valid");
    a.set_command(torque).expect("finite");
    b.set_command(torque).expect("finite");
    let mut runs = BTreeMap::new();
    runs.insert("seed7".to_string(), torque_run(&mut a));
    runs.insert("seed8".to_string(), torque_run(&mut b));
    b.reset_to(&JointReset::default(), Some(7)).expect("reset");
    runs.insert("reset7".to_string(), torque_run(&mut b));

    let mut j0 = SeaJoint::with_seed(williamson1995(), 11).expect("valid");
    let mut j1 = SeaJoint::with_seed(williamson1995(), 12).expect("valid");
    j0.set_command(JointCommand::Torque { torque_nm: 0.3 })
        .expect("finite");
    j1.set_command(JointCommand::Impedance {
        stiffness_nm_per_rad: 5.0,
        damping_nm_s_per_rad: 0.1,
        equilibrium_rad: 0.05,
        bias_nm: 0.0,
    })
    .expect("finite");
    let w = [2.0, 0.5, 0.5, 3.0];
    let dv = [1e-4, -2e-4];
    let mut coupler = Coupler::new();
    let spec = StepSpec {
        dt_s: DT,
        substeps: 1,
    };
    let coupled = (0..COUPLED_STEPS)
        .map(|i| {
            let t = i as f64 * DT;
            let q = [0.1 * t, -0.2 * t];
            let qd = [0.1, -0.2];
            let dofs: Vec<DofInput> = (0..2)
                .map(|k| DofInput {
                    angle_rad: q[k],
                    velocity_rad_s: qd[k],
                    other_dv_rad_s: dv[k],
                })
                .collect();
            let mut out = [DofOutput::default(); 2];
            let mut joints = [&mut j0, &mut j1];
            coupler
                .step(spec, &mut joints[..], &dofs, Some(&w), &mut out)
                .expect("coupled step");
            [out[0].torque_nm.to_bits(), out[1].torque_nm.to_bits()]
        })
        .collect();
    (runs, coupled)
}

fn check_against_rust(stdout: &str) {
    let (runs, coupled) = parse(stdout);
    let (want_runs, want_coupled) = expected();
    assert_eq!(
        runs.keys().collect::<Vec<_>>(),
        want_runs.keys().collect::<Vec<_>>()
    );
    for (name, want) in &want_runs {
        let got = &runs[name];
        assert_eq!(got.len(), want.len(), "run {name}");
        if let Some(i) = (0..want.len()).find(|&i| got[i] != want[i]) {
            panic!(
                "run {name}: C and Rust torques differ first at step {i}: {} vs {}",
                f64::from_bits(got[i]),
                f64::from_bits(want[i])
            );
        }
    }
    assert_ne!(
        runs["seed7"], runs["seed8"],
        "another seed gave the same torques"
    );
    assert_eq!(coupled.len(), want_coupled.len());
    if let Some(i) = (0..coupled.len()).find(|&i| coupled[i] != want_coupled[i]) {
        panic!("coupled run: C and Rust torques differ first at step {i}");
    }
}

#[test]
fn c_program_against_the_shared_library() {
    let lib = library_dir();
    let exe = exe_path(&lib, "test_sea_joint_shared");
    // By path, so the executable needs exactly this library; the rpath (DT_RPATH, searched
    // before LD_LIBRARY_PATH) is a second guard.
    let link = vec![
        lib.join("libsea_joint_c.so").display().to_string(),
        format!("-Wl,--disable-new-dtags,-rpath,{}", lib.display()),
    ];
    compile(&exe, &link);
    check_against_rust(&run(&exe, &lib));
}

#[test]
fn c_program_against_the_static_library() {
    let lib = library_dir();
    let exe = exe_path(&lib, "test_sea_joint_static");
    // What Rust's std needs from the system when linked statically (`--print
    // native-static-libs` on linux-gnu).
    let mut link = vec![lib.join("libsea_joint_c.a").display().to_string()];
    link.extend(["-lgcc_s", "-lutil", "-lrt", "-lpthread", "-ldl", "-lc"].map(String::from));
    compile(&exe, &link);
    check_against_rust(&run(&exe, &lib));
}
