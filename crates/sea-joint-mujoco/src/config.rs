//! The MJCF configuration attributes of `sea_joint.sea` that describe the actuator, resolved
//! into validated [`ActuatorParams`]: a base (a preset or a TOML file), overrides, and the
//! lossless / passive switches. (The attributes `seed` and `command` are read by the C shim.)

use std::path::Path;

use sea_core::ActuatorParams;
use toml::{Table, Value};

/// The named overrides: attribute, the parameters it sets (dotted TOML paths), what it is.
pub const NAMED_OVERRIDES: &[(&str, &[&str], &str)] = &[
    ("gear_ratio", &["gearbox.ratio"], "gearbox ratio"),
    (
        "spring_stiffness_nm_per_rad",
        &[
            "spring.stiffness_positive_nm_per_rad",
            "spring.stiffness_negative_nm_per_rad",
        ],
        "spring stiffness both ways, N·m/rad",
    ),
    (
        "current_limit_a",
        &["motor.current_limit_a"],
        "winding current limit, A",
    ),
];

/// A configuration the plugin refuses; the message names the attribute.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// `preset` and `toml` were both given.
    #[error("sea_joint.sea: give attribute 'preset' or 'toml', not both")]
    PresetAndToml,
    /// An attribute's value is not what it must be.
    #[error("sea_joint.sea: attribute '{attribute}' = '{value}': {reason}")]
    Bad {
        /// The attribute.
        attribute: String,
        /// Its value as written.
        value: String,
        /// Why it is refused (the allowed values or the parameter's range).
        reason: String,
    },
}

fn bad(attribute: &str, value: &str, reason: impl Into<String>) -> ConfigError {
    ConfigError::Bad {
        attribute: attribute.to_string(),
        value: value.to_string(),
        reason: reason.into(),
    }
}

/// Resolves `attributes` (name, value; an empty value is "not given") into parameters.
///
/// Order: the base (`preset`, default `williamson1995`, or `toml`, a file path), the named
/// overrides ([`NAMED_OVERRIDES`]), then `set` (`"section.key=value; ..."`, TOML values, any
/// parameter), the result validated, then `lossless` and `passive` (`true`/`false`).
pub fn resolve(attributes: &[(String, String)]) -> Result<ActuatorParams, ConfigError> {
    let get = |name: &str| {
        attributes
            .iter()
            .rev()
            .find(|(k, v)| k == name && !v.trim().is_empty())
            .map(|(_, v)| v.trim())
    };
    let base = match (get("preset"), get("toml")) {
        (Some(_), Some(_)) => return Err(ConfigError::PresetAndToml),
        (Some(name), None) => {
            sea_core::preset(name).map_err(|e| bad("preset", name, e.to_string()))?
        }
        (None, Some(path)) => ActuatorParams::from_toml_file(Path::new(path))
            .map_err(|e| bad("toml", path, e.to_string()))?,
        (None, None) => sea_core::williamson1995(),
    };
    let mut table = Table::try_from(&base).map_err(|e| bad("preset", "", e.to_string()))?;
    // Which attribute set each value last, to name it when validation refuses the result.
    let mut blame: Vec<(String, String, String)> = Vec::new();
    for (attribute, paths, _) in NAMED_OVERRIDES {
        if let Some(text) = get(attribute) {
            let x: f64 = text
                .parse()
                .ok()
                .filter(|x: &f64| x.is_finite())
                .ok_or_else(|| bad(attribute, text, "not a finite number"))?;
            for path in *paths {
                set_path(&mut table, path, Value::Float(x)).map_err(|r| bad(attribute, text, r))?;
                blame.push((path.to_string(), attribute.to_string(), text.to_string()));
            }
        }
    }
    if let Some(list) = get("set") {
        for item in list.split(';').map(str::trim).filter(|s| !s.is_empty()) {
            let (path, value) = item
                .split_once('=')
                .ok_or_else(|| bad("set", item, "expected 'section.key = value'"))?;
            let (path, value) = (path.trim(), value.trim());
            let parsed: Table = toml::from_str(&format!("v = {value}"))
                .map_err(|_| bad("set", item, "the value is not a TOML value"))?;
            let v = parsed.get("v").cloned().unwrap_or(Value::Boolean(false));
            set_path(&mut table, path, v).map_err(|r| bad("set", item, r))?;
            blame.push((path.to_string(), "set".to_string(), item.to_string()));
        }
    }
    let text = toml::to_string(&table)
        .map_err(|e| bad("set", list_or_empty(get("set")), e.to_string()))?;
    let mut params = ActuatorParams::from_toml_str(&text).map_err(|e| {
        let message = e.to_string();
        // Name the attribute that set the refused field (the message names the field).
        let culprit = blame
            .iter()
            .rev()
            .find(|(path, ..)| message.contains(path.as_str()));
        match culprit {
            Some((_, attribute, value)) => bad(attribute, value, message),
            None => bad(
                if get("toml").is_some() {
                    "toml"
                } else {
                    "preset"
                },
                get("toml").or(get("preset")).unwrap_or("williamson1995"),
                message,
            ),
        }
    })?;
    if flag(get("lossless"), "lossless")? {
        params = params.without_losses();
    }
    if flag(get("passive"), "passive")? {
        params = params.passive();
    }
    Ok(params)
}

fn list_or_empty(v: Option<&str>) -> &str {
    v.unwrap_or("")
}

fn flag(value: Option<&str>, attribute: &str) -> Result<bool, ConfigError> {
    match value {
        None | Some("false") => Ok(false),
        Some("true") => Ok(true),
        Some(other) => Err(bad(attribute, other, "expected 'true' or 'false'")),
    }
}

/// Replaces the existing parameter at the dotted `path` by `value` (an integer where a float is
/// expected is taken as the float); refuses unknown paths and values of another type.
fn set_path(table: &mut Table, path: &str, value: Value) -> Result<(), String> {
    let mut parts: Vec<&str> = path.split('.').map(str::trim).collect();
    let last = parts.pop().unwrap_or_default();
    let mut here = table;
    let mut walked = String::new();
    for part in parts {
        let keys = keys_of(here);
        here = match here.get_mut(part) {
            Some(Value::Table(t)) => t,
            _ => return Err(format!("no section '{walked}{part}' (there: {keys})")),
        };
        walked.push_str(part);
        walked.push('.');
    }
    let keys = keys_of(here);
    let slot = here
        .get_mut(last)
        .ok_or_else(|| format!("no parameter '{walked}{last}' (there: {keys})"))?;
    let value = match (&*slot, value) {
        (Value::Float(_), Value::Integer(i)) => Value::Float(i as f64),
        (Value::Table(_), _) => return Err(format!("'{walked}{last}' is a section, not a value")),
        (old, new) if old.type_str() == new.type_str() => new,
        (old, new) => {
            return Err(format!(
                "'{walked}{last}' takes a {}, not a {}",
                old.type_str(),
                new.type_str()
            ))
        }
    };
    *slot = value;
    Ok(())
}

fn keys_of(t: &Table) -> String {
    t.keys().map(String::as_str).collect::<Vec<_>>().join(", ")
}
