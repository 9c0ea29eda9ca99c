//! Compiles the C shim `csrc/sea_plugin.c` against MuJoCo's headers and links it, with
//! libmujoco, into the plugin library.
//!
//! MuJoCo is found through `MUJOCO_DIR`: a folder holding `include/mujoco/mjplugin.h` and
//! `libmujoco.so.<version>` (itself or in `lib/`), e.g. the `mujoco` folder of the Python wheel
//! (`python -c "import mujoco, os; print(os.path.dirname(mujoco.__file__))"`). Its headers must
//! be of the pinned version (`PINNED_HEADER`): the plugin struct's layout is MuJoCo's ABI.
//! Without `MUJOCO_DIR` the library is built without the plugin (so `cargo build --workspace`
//! works on a machine without MuJoCo) and says so in a warning; a `MUJOCO_DIR` that is set but
//! wrong fails the build with the reason.

use std::env;
use std::fs;
use std::path::{Path, PathBuf};

/// `mjVERSION_HEADER` of the MuJoCo the plugin is built for (4.1.0), as pinned by the Python
/// package (crates/sea-joint-py/pyproject.toml).
const PINNED_HEADER: u32 = 4001000;
/// The shared library of that version, as the wheel names it (also its soname).
const PINNED_LIB: &str = "libmujoco.so.4.1.0";

fn main() {
    println!("cargo:rerun-if-env-changed=MUJOCO_DIR");
    println!("cargo:rerun-if-changed=csrc/sea_plugin.c");
    println!("cargo:rerun-if-changed=../sea-joint-capi/include/sea_joint.h");
    println!("cargo::rustc-check-cfg=cfg(sea_mujoco_plugin)");
    let Some(dir) = env::var_os("MUJOCO_DIR").map(PathBuf::from) else {
        println!(
            "cargo:warning=sea-joint-mujoco: MUJOCO_DIR is not set, so libsea_joint_mujoco has no \
             MuJoCo plugin in it (set MUJOCO_DIR to MuJoCo {}'s folder; see the crate's README)",
            version_text(PINNED_HEADER)
        );
        return;
    };
    if let Err(e) = build(&dir) {
        panic!("sea-joint-mujoco: MUJOCO_DIR={}: {e}", dir.display());
    }
}

fn build(dir: &Path) -> Result<(), String> {
    let include = dir.join("include");
    let header = include.join("mujoco").join("mujoco.h");
    let text = fs::read_to_string(&header)
        .map_err(|e| format!("cannot read {}: {e}", header.display()))?;
    let version = text
        .lines()
        .find_map(|l| l.strip_prefix("#define mjVERSION_HEADER"))
        .and_then(|v| v.trim().parse::<u32>().ok())
        .ok_or_else(|| format!("{} defines no mjVERSION_HEADER", header.display()))?;
    if version != PINNED_HEADER {
        return Err(format!(
            "MuJoCo {} found, the plugin is pinned to {} (its plugin ABI)",
            version_text(version),
            version_text(PINNED_HEADER)
        ));
    }
    let libdir = [dir.to_path_buf(), dir.join("lib")]
        .into_iter()
        .find(|d| d.join(PINNED_LIB).is_file())
        .ok_or_else(|| format!("no {PINNED_LIB} in it or in its lib/ folder"))?;
    cc::Build::new()
        .file("csrc/sea_plugin.c")
        .include(&include)
        .include("../sea-joint-capi/include")
        .std("c11")
        .warnings(true)
        .extra_warnings(true)
        .flag_if_supported("-fvisibility=hidden")
        .compile("sea_mujoco_plugin");
    println!("cargo:rustc-cfg=sea_mujoco_plugin");
    // The plugin library needs libmujoco by its soname, which the `mujoco` Python module has
    // already loaded when it calls mj_loadPluginLibrary; `--no-as-needed` keeps the entry.
    println!("cargo:rustc-link-arg-cdylib=-L{}", libdir.display());
    println!("cargo:rustc-link-arg-cdylib=-Wl,--no-as-needed");
    println!("cargo:rustc-link-arg-cdylib=-l:{PINNED_LIB}");
    Ok(())
}

fn version_text(v: u32) -> String {
    format!("{}.{}.{}", v / 1_000_000, v / 1000 % 1000, v % 1000)
}
