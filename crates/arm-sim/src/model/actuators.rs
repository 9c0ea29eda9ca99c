//! The actuator table: a TOML file beside the URDF, keyed by joint name, that gives every revolute
//! joint its series elastic actuator.
//!
//! ```toml
//! [joints.shoulder_pitch]
//! preset = "williamson1995"              # a sea_joint preset ...
//! override.sensors.seed = 1              # ... with fields replaced by their dotted path
//!
//! [joints.wrist_roll.params]             # or a full ActuatorParams table
//! name = "my_actuator"
//! # ... every field of ActuatorParams, as ActuatorParams::to_toml_string writes it
//! ```
//!
//! Overrides are merged into the preset's own TOML form, table by table
//! ([`crate::overrides::merge`]), so an override can replace a single number or a whole block;
//! the merged table must still be an `ActuatorParams` (an unknown or misspelt field is an error)
//! and must pass `ActuatorParams::validate`. A scenario's `arm.actuator_override` is laid over
//! every joint's parameters the same way ([`apply_override`]).

use super::error::ModelError;
use crate::overrides::merge;
use sea_joint::{preset, ActuatorParams, SeaError};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The table's file format.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct TableFile {
    /// One entry per joint, keyed by the joint's name.
    #[serde(default)]
    joints: BTreeMap<String, Entry>,
}

/// One joint's entry.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    /// A sea_joint preset name.
    preset: Option<String>,
    /// Fields replacing the preset's, as a (nested) table.
    #[serde(rename = "override")]
    overrides: Option<toml::Table>,
    /// A full `ActuatorParams` table.
    params: Option<toml::Table>,
}

/// The path of the actuator table that belongs to `urdf_path`: the URDF's file name with its
/// `.urdf` extension replaced by `.actuators.toml`, in the same folder
/// (`models/cog_arm.urdf` → `models/cog_arm.actuators.toml`).
pub fn actuator_table_path(urdf_path: &Path) -> PathBuf {
    let stem = urdf_path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    urdf_path.with_file_name(format!("{stem}.actuators.toml"))
}

/// Reads the table at `path`: every entry resolved to validated parameters, keyed by joint name.
pub(crate) fn read(path: &Path) -> Result<BTreeMap<String, ActuatorParams>, ModelError> {
    let text = std::fs::read_to_string(path).map_err(|source| ModelError::Io {
        path: path.to_path_buf(),
        what: "actuator table",
        source,
    })?;
    parse(path, &text)
}

/// Parses table `text`; `path` is used in messages.
pub(crate) fn parse(
    path: &Path,
    text: &str,
) -> Result<BTreeMap<String, ActuatorParams>, ModelError> {
    let file: TableFile = toml::from_str(text).map_err(|e| ModelError::MalformedActuatorTable {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    file.joints
        .into_iter()
        .map(|(joint, entry)| {
            let params = resolve(path, &joint, entry)?;
            Ok((joint, params))
        })
        .collect()
}

fn resolve(path: &Path, joint: &str, entry: Entry) -> Result<ActuatorParams, ModelError> {
    let bad_entry = |message: String| ModelError::InvalidActuatorEntry {
        path: path.to_path_buf(),
        joint: joint.to_string(),
        message,
    };
    let table = match (entry.preset, entry.params) {
        (Some(_), Some(_)) => {
            return Err(bad_entry(
                "give either `preset` (with optional `override`) or `params`, not both".to_string(),
            ))
        }
        (None, None) => {
            return Err(bad_entry(
                "needs `preset = \"NAME\"` (with optional `override`) or a full `params` table"
                    .to_string(),
            ))
        }
        (None, Some(params)) => {
            if entry.overrides.is_some() {
                return Err(bad_entry(
                    "`override` applies to a `preset`; write the values into `params` instead"
                        .to_string(),
                ));
            }
            params
        }
        (Some(name), None) => {
            let base = preset(&name).map_err(|e| match e {
                SeaError::UnknownPreset { name, known } => ModelError::UnknownPreset {
                    path: path.to_path_buf(),
                    joint: joint.to_string(),
                    name,
                    known,
                },
                other => bad_entry(other.to_string()),
            })?;
            let mut table = toml::Table::try_from(&base).map_err(|e| {
                bad_entry(format!("preset `{name}` cannot be written as TOML: {e}"))
            })?;
            if let Some(overrides) = entry.overrides {
                merge(&mut table, overrides, "override").map_err(|e| bad_entry(e.to_string()))?;
            }
            table
        }
    };
    let params = from_table(table).map_err(bad_entry)?;
    params
        .validate()
        .map_err(|source| ModelError::InvalidActuator {
            path: path.to_path_buf(),
            joint: joint.to_string(),
            source,
        })?;
    Ok(params)
}

/// `params` with the fields of `overrides` replaced (nested tables by their dotted paths, as an
/// actuator table's `override`), validated. The error says which field and why.
pub fn apply_override(
    params: &ActuatorParams,
    overrides: &toml::Table,
    prefix: &str,
) -> Result<ActuatorParams, String> {
    let mut table = toml::Table::try_from(params).map_err(|e| e.to_string())?;
    merge(&mut table, overrides.clone(), prefix).map_err(|e| e.to_string())?;
    let p = from_table(table)?;
    p.validate().map_err(|e| format!("{prefix}.{e}"))?;
    Ok(p)
}

/// Reads merged parameters back; the error says the table is not an `ActuatorParams`.
fn from_table(table: toml::Table) -> Result<ActuatorParams, String> {
    table
        .try_into()
        .map_err(|e: toml::de::Error| format!("not an actuator description: {e}"))
}
