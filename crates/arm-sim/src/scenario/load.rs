//! Reading a scenario file and checking every number in it before anything runs.

use super::schema::{Action, BodySpec, MaterialSpec, Scenario, ShapeSpec};
use crate::input_error::number;
use std::path::{Path, PathBuf};

/// Something wrong with a scenario file.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("cannot read scenario `{path}`: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is not valid TOML for a scenario.
    #[error("cannot parse scenario `{path}`: {message}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// The parser's message (it names the field and line).
        message: String,
    },
    /// A value is out of range.
    #[error("in scenario `{path}`: `{field}` = {value}: {reason}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// Dotted path of the field.
        field: String,
        /// The value, formatted.
        value: String,
        /// The rule it broke.
        reason: String,
    },
}

/// Every scenario error is the scenario file's fault.
impl crate::input_error::InputError for ScenarioError {
    fn is_input_error(&self) -> bool {
        true
    }
}

/// A scenario with its file's location, so relative paths can be resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedScenario {
    /// The scenario.
    pub scenario: Scenario,
    /// The file it came from.
    pub path: PathBuf,
}

impl LoadedScenario {
    /// The URDF path, resolved against the scenario file's folder.
    pub fn urdf_path(&self) -> PathBuf {
        let base = self.path.parent().unwrap_or(Path::new("."));
        base.join(&self.scenario.arm.urdf)
    }
}

/// Reads and checks a scenario file.
pub fn load_scenario(path: &Path) -> Result<LoadedScenario, ScenarioError> {
    let text = std::fs::read_to_string(path).map_err(|source| ScenarioError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_scenario(path, &text)
}

/// [`load_scenario`] from the file's text (`path` names it in messages and is where its relative
/// paths start): for tools, and for fuzzing the reader (`fuzz/`).
pub fn parse_scenario(path: &Path, text: &str) -> Result<LoadedScenario, ScenarioError> {
    let scenario: Scenario = toml::from_str(text).map_err(|e| ScenarioError::Parse {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    validate(&scenario, path)?;
    Ok(LoadedScenario {
        scenario,
        path: path.to_path_buf(),
    })
}

/// The most physics steps a run may take: beyond it the time series of one run alone take
/// gigabytes.
pub const MAX_STEPS: f64 = 1e8;

/// The longest physics step, s, at which contact still resolves.
pub const MAX_DT_S: f64 = 0.01;

/// What is wrong with stepping a run of `duration_s` (s) at `dt_s` (s) instead of the
/// scenario's own step (a baseline's or a sweep's stiff step), or `None`: the step must be
/// finite, in (0, [`MAX_DT_S`]], and give between one and [`MAX_STEPS`] steps.
pub fn step_problem(dt_s: f64, duration_s: f64) -> Option<String> {
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Some("must be finite and > 0".into());
    }
    if dt_s > MAX_DT_S {
        return Some(format!(
            "must be at most {MAX_DT_S} s for contact to resolve"
        ));
    }
    let steps = duration_s / dt_s;
    if steps < 1.0 {
        return Some(format!(
            "is longer than the run ({duration_s} s): it would take no step"
        ));
    }
    if steps > MAX_STEPS {
        return Some(format!(
            "gives {steps:.3e} steps over the run's {duration_s} s, more than {MAX_STEPS:e}; \
             allowed: [{:e}, {MAX_DT_S}] s",
            duration_s / MAX_STEPS
        ));
    }
    None
}

/// The largest gravity a scenario may give, m/s² (about 100 g): absurd values (1e308) ended as
/// "load state is not finite" with no file or field.
pub const MAX_GRAVITY_M_S2: f64 = 1e3;
/// The largest size or distance from the origin a scenario may give, m: sizes around 1e19 to
/// 1e30 m made parry's contact search panic.
pub const MAX_LENGTH_M: f64 = 1e3;
/// The largest mass of a free surface body, kg.
pub const MAX_MASS_KG: f64 = 1e6;
/// The largest speed of a free surface body, m/s.
pub const MAX_SPEED_M_S: f64 = 1e3;

/// Checks every number of a scenario; `path` is used in the messages.
pub fn validate(s: &Scenario, path: &Path) -> Result<(), ScenarioError> {
    let bad = |field: String, value: String, reason: &str| ScenarioError::Invalid {
        path: path.to_path_buf(),
        field,
        value,
        reason: reason.to_string(),
    };
    let finite = |field: &str, v: f64| {
        if v.is_finite() {
            Ok(())
        } else {
            Err(bad(field.to_string(), v.to_string(), "must be finite"))
        }
    };
    let positive = |field: &str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(bad(
                field.to_string(),
                v.to_string(),
                "must be finite and > 0",
            ))
        }
    };
    if let Some(reason) = crate::output::file_name_problem(&s.name) {
        return Err(bad(
            "name".into(),
            format!("{:?}", s.name),
            &format!("{reason}; {}", crate::output::FILE_NAME_RULE),
        ));
    }
    for (i, g) in s.world.gravity_m_s2.iter().enumerate() {
        finite(&format!("world.gravity_m_s2[{i}]"), *g)?;
    }
    let g = &s.world.gravity_m_s2;
    // Scaled first, so that the magnitude of huge components does not overflow.
    let big = g.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if big > MAX_GRAVITY_M_S2
        || (big > 0.0
            && big * g.iter().map(|x| (x / big).powi(2)).sum::<f64>().sqrt() > MAX_GRAVITY_M_S2)
    {
        return Err(bad(
            "world.gravity_m_s2".into(),
            format!("[{}, {}, {}]", number(g[0]), number(g[1]), number(g[2])),
            &format!("its magnitude must be at most {MAX_GRAVITY_M_S2} m/s² (about 100 g)"),
        ));
    }
    // A length: finite and within MAX_LENGTH_M of zero (`lo` = 0 excluded for sizes).
    let length = |field: &str, v: f64, size: bool| {
        let ok = v.is_finite() && v.abs() <= MAX_LENGTH_M && (!size || v > 0.0);
        if ok {
            Ok(())
        } else if size {
            Err(bad(
                field.to_string(),
                v.to_string(),
                &format!("must be in (0, {MAX_LENGTH_M}] m"),
            ))
        } else {
            Err(bad(
                field.to_string(),
                v.to_string(),
                &format!("must be in [-{MAX_LENGTH_M}, {MAX_LENGTH_M}] m"),
            ))
        }
    };
    positive("world.dt_s", s.world.dt_s)?;
    positive("world.duration_s", s.world.duration_s)?;
    let steps = s.world.duration_s / s.world.dt_s;
    if steps < 1.0 {
        return Err(bad(
            "world.duration_s".into(),
            s.world.duration_s.to_string(),
            "must be at least one step (world.dt_s)",
        ));
    }
    if steps > MAX_STEPS {
        return Err(bad(
            "world.duration_s".into(),
            s.world.duration_s.to_string(),
            "gives more than 1e8 steps of world.dt_s; shorten the run or lengthen the step",
        ));
    }
    if !(1..=64).contains(&s.world.substeps) {
        return Err(bad(
            "world.substeps".into(),
            s.world.substeps.to_string(),
            "must be between 1 and 64",
        ));
    }
    if s.world.dt_s > MAX_DT_S {
        return Err(bad(
            "world.dt_s".into(),
            s.world.dt_s.to_string(),
            "must be at most 0.01 s for contact to resolve",
        ));
    }
    for (i, v) in s
        .arm
        .base_position_m
        .iter()
        .chain(&s.arm.base_rpy_rad)
        .enumerate()
    {
        if i < 3 {
            length(&format!("arm.base_position_m[{i}]"), *v, false)?;
        } else {
            finite(&format!("arm.base_rpy_rad[{}]", i - 3), *v)?;
        }
    }
    for (name, v) in &s.arm.initial_pose_rad {
        finite(&format!("arm.initial_pose_rad.{name}"), *v)?;
    }
    if crate::contact::material(&s.arm.link_material).is_none() {
        return Err(bad(
            "arm.link_material".into(),
            format!("{:?}", s.arm.link_material),
            &format!(
                "unknown material (known: {})",
                crate::contact::MATERIAL_NAMES.join(", ")
            ),
        ));
    }
    let speeds = |field: &str, v: &[f64; 3]| {
        for (k, x) in v.iter().enumerate() {
            if !(x.is_finite() && x.abs() <= MAX_SPEED_M_S) {
                return Err(bad(
                    format!("{field}[{k}]"),
                    number(*x),
                    &format!("must be in [-{MAX_SPEED_M_S}, {MAX_SPEED_M_S}] m/s"),
                ));
            }
        }
        Ok(())
    };
    let mut names = std::collections::BTreeSet::new();
    for (i, surf) in s.surfaces.iter().enumerate() {
        let f = |n: &str| format!("surfaces[{i}] ({}).{n}", surf.name);
        if !names.insert(surf.name.as_str()) {
            return Err(bad(
                f("name"),
                surf.name.clone(),
                "surface names must be unique",
            ));
        }
        for (k, v) in surf.position_m.iter().enumerate() {
            length(&f(&format!("position_m[{k}]")), *v, false)?;
        }
        for (k, v) in surf.rpy_rad.iter().enumerate() {
            finite(&f(&format!("rpy_rad[{k}]")), *v)?;
        }
        match surf.shape {
            ShapeSpec::Box { half_extents_m } => {
                for (k, v) in half_extents_m.iter().enumerate() {
                    length(&f(&format!("shape.half_extents_m[{k}]")), *v, true)?;
                }
            }
            ShapeSpec::Sphere { radius_m } => length(&f("shape.radius_m"), radius_m, true)?,
            ShapeSpec::Cylinder {
                radius_m,
                half_height_m,
            } => {
                length(&f("shape.radius_m"), radius_m, true)?;
                length(&f("shape.half_height_m"), half_height_m, true)?;
            }
        }
        match &surf.material {
            MaterialSpec::Named(n) => {
                if let Err(reason) = surf.material.resolve() {
                    return Err(bad(f("material"), n.clone(), &reason));
                }
            }
            MaterialSpec::Custom(m) => {
                positive(&f("material.stiffness_n_per_m"), m.stiffness_n_per_m)?;
                if !(m.damping.is_finite() && m.damping >= 0.0) {
                    return Err(bad(
                        f("material.damping"),
                        m.damping.to_string(),
                        "must be finite and >= 0",
                    ));
                }
                if !(m.friction.is_finite() && m.friction >= 0.0) {
                    return Err(bad(
                        f("material.friction"),
                        m.friction.to_string(),
                        "must be finite and >= 0",
                    ));
                }
            }
        }
        match surf.body {
            BodySpec::Free {
                mass_kg,
                velocity_m_s,
            } => {
                positive(&f("body.mass_kg"), mass_kg)?;
                if mass_kg > MAX_MASS_KG {
                    return Err(bad(
                        f("body.mass_kg"),
                        number(mass_kg),
                        &format!("must be in (0, {MAX_MASS_KG:e}] kg"),
                    ));
                }
                speeds(&f("body.velocity_m_s"), &velocity_m_s)?;
            }
            BodySpec::EffectiveMass { velocity_m_s } => {
                let is_region =
                    matches!(&surf.material, MaterialSpec::Named(n) if n.starts_with("body:"));
                if !is_region {
                    return Err(bad(
                        f("body"),
                        "effective_mass".to_string(),
                        "needs a `body:<region>` material, whose effective mass it takes",
                    ));
                }
                speeds(&f("body.velocity_m_s"), &velocity_m_s)?;
            }
            BodySpec::Fixed => {}
        }
    }
    for (i, ev) in s.timeline.iter().enumerate() {
        let f = |n: &str| format!("timeline[{i}].{n}");
        if !(ev.at_s.is_finite() && ev.at_s >= 0.0) {
            return Err(bad(
                f("at_s"),
                ev.at_s.to_string(),
                "must be finite and >= 0",
            ));
        }
        let nums: &[(&str, f64)] = match &ev.action {
            Action::Off | Action::Hold => &[],
            Action::Torque { torque_nm } => &[("torque_nm", *torque_nm)],
            Action::TorqueSquareWave {
                low_nm,
                high_nm,
                period_s,
            } => {
                positive(&f("action.period_s"), *period_s)?;
                &[("low_nm", *low_nm), ("high_nm", *high_nm)]
            }
            Action::Impedance {
                stiffness_nm_per_rad,
                damping_nm_s_per_rad,
                equilibrium_rad,
            } => &[
                ("stiffness_nm_per_rad", *stiffness_nm_per_rad),
                ("damping_nm_s_per_rad", *damping_nm_s_per_rad),
                ("equilibrium_rad", *equilibrium_rad),
            ],
            Action::Position { target_rad } => &[("target_rad", *target_rad)],
            Action::Move {
                target_rad,
                speed_rad_s,
            } => {
                positive(&f("action.speed_rad_s"), *speed_rad_s)?;
                &[("target_rad", *target_rad)]
            }
        };
        for (n, v) in nums {
            finite(&f(&format!("action.{n}")), *v)?;
        }
    }
    if let Some(v) = s.limits.max_contact_force_n {
        positive("limits.max_contact_force_n", v)?;
    }
    positive("limits.max_yield_ratio", s.limits.max_yield_ratio)?;
    if let Some(v) = s.limits.max_gearbox_rating_ratio {
        positive("limits.max_gearbox_rating_ratio", v)?;
    }
    Ok(())
}
