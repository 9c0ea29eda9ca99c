//! Dotted-path overrides of TOML values: the one engine behind an actuator table's `override`
//! and a scenario's `arm.actuator_override` ([`merge`]: a table laid over a table, field by
//! field) and behind a sweep's parameters ([`lookup`] and [`set`]: one value named by its path,
//! `timeline[0].action.speed_rad_s`).
//!
//! Both walk the same way and refuse the same way: a key the base lacks, an index past an array's
//! end or a step into something that is not a table or an array is an [`OverrideError`] naming
//! the dotted path where the walk stopped (and, for a missing key, the keys that are there), so a
//! misspelt override is an error and never a silently ignored field. Both let an integer stand
//! for a float (`kp = 6` where the base has `kp = 5.961`), as TOML readers expect; the value is
//! then exactly `i as f64`, what the parameters' own reader would have made of it.

/// Why an override could not be applied; each names the dotted path at fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OverrideError {
    /// Not of the form `a.b[0].c`.
    #[error("`{path}` is not a parameter path (a.b[0].c)")]
    NotAPath {
        /// The path given.
        path: String,
    },
    /// A `[` without its `]`.
    #[error("`{path}`: unclosed `[`")]
    Unclosed {
        /// The path given.
        path: String,
    },
    /// Something between `[` and `]` that is not a whole number.
    #[error("`{path}`: `{index}` is not an index")]
    NotAnIndex {
        /// The path given.
        path: String,
        /// What stands in the brackets.
        index: String,
    },
    /// A key the base does not have.
    #[error("`{at}`: no such field (fields here: {known})")]
    NoSuchField {
        /// The path up to and including the missing key.
        at: String,
        /// The keys the base has at that level, comma separated.
        known: String,
    },
    /// A key looked up in a value that is not a table.
    #[error("`{at}`: `{parent}` is not a table")]
    NotATable {
        /// The path up to and including the key.
        at: String,
        /// The path of the value that was expected to be a table.
        parent: String,
    },
    /// An index past the end of an array.
    #[error("`{at}`: no such entry, the array has {len} entries")]
    NoSuchEntry {
        /// The path up to and including the index.
        at: String,
        /// The array's length.
        len: usize,
    },
    /// An index into a value that is not an array.
    #[error("`{at}`: `{parent}` is not an array")]
    NotAnArray {
        /// The path up to and including the index.
        at: String,
        /// The path of the value that was expected to be an array.
        parent: String,
    },
    /// [`merge`]: a table of fields given a single value.
    #[error("`{at}` is a table of fields; it cannot be replaced by the value {value}")]
    TableByValue {
        /// The table's path.
        at: String,
        /// The value given, as TOML.
        value: String,
    },
    /// [`merge`]: a single value given a table.
    #[error("`{at}` is a single value; it cannot be replaced by a table")]
    ValueByTable {
        /// The value's path.
        at: String,
    },
}

/// `prefix.key`, or `key` alone at the top.
fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_string()
    } else {
        format!("{prefix}.{key}")
    }
}

/// The segments of `path`: each a table key, then any array indices (`a.b[2][0].c`).
fn segments(path: &str) -> Result<Vec<(&str, Vec<usize>)>, OverrideError> {
    let not_a_path = || OverrideError::NotAPath {
        path: path.to_string(),
    };
    let mut out = Vec::new();
    for part in path.split('.') {
        let (key, mut rest) = part.split_at(part.find('[').unwrap_or(part.len()));
        if key.is_empty() {
            return Err(not_a_path());
        }
        let mut indices = Vec::new();
        while let Some(r) = rest.strip_prefix('[') {
            let Some(end) = r.find(']') else {
                return Err(OverrideError::Unclosed {
                    path: path.to_string(),
                });
            };
            indices.push(r[..end].parse().map_err(|_| OverrideError::NotAnIndex {
                path: path.to_string(),
                index: r[..end].to_string(),
            })?);
            rest = &r[end + 1..];
        }
        if !rest.is_empty() {
            return Err(not_a_path());
        }
        out.push((key, indices));
    }
    Ok(out)
}

/// The value at `key` of `table`, whose own path is `at`.
fn field<'a>(
    table: &'a mut toml::Table,
    key: &str,
    at: &str,
) -> Result<&'a mut toml::Value, OverrideError> {
    let known = table
        .keys()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .join(", ");
    table
        .get_mut(key)
        .ok_or_else(|| OverrideError::NoSuchField {
            at: join(at, key),
            known,
        })
}

/// The value `path` names inside `root`.
fn walk<'a>(root: &'a mut toml::Value, path: &str) -> Result<&'a mut toml::Value, OverrideError> {
    let mut v = root;
    let mut at = String::new();
    for (key, indices) in segments(path)? {
        v = match v {
            toml::Value::Table(t) => field(t, key, &at)?,
            _ => {
                return Err(OverrideError::NotATable {
                    at: join(&at, key),
                    parent: at,
                })
            }
        };
        at = join(&at, key);
        for i in indices {
            let here = format!("{at}[{i}]");
            v = match v {
                toml::Value::Array(a) => {
                    let len = a.len();
                    a.get_mut(i).ok_or(OverrideError::NoSuchEntry {
                        at: here.clone(),
                        len,
                    })?
                }
                _ => {
                    return Err(OverrideError::NotAnArray {
                        at: here,
                        parent: at,
                    })
                }
            };
            at = here;
        }
    }
    Ok(v)
}

/// Puts `value` in `slot`, an integer given for a float read as that float.
fn replace(slot: &mut toml::Value, value: toml::Value) {
    *slot = match (&*slot, value) {
        (toml::Value::Float(_), toml::Value::Integer(i)) => toml::Value::Float(i as f64),
        (_, v) => v,
    };
}

/// Checks `path` names a value of `root`.
pub fn lookup(root: &toml::Value, path: &str) -> Result<(), OverrideError> {
    walk(&mut root.clone(), path).map(|_| ())
}

/// Replaces the value `path` names in `root` by `value`, whatever it was (a sweep may turn a
/// material's name into a table of numbers).
pub fn set(root: &mut toml::Value, path: &str, value: toml::Value) -> Result<(), OverrideError> {
    replace(walk(root, path)?, value);
    Ok(())
}

/// Lays `overrides` over `base`, table by table: each value of `overrides` replaces the one at
/// its path in `base`, so an override can replace a single number or a whole block. `prefix` is
/// the path of `base` itself, for the messages (`override` gives `override.sensors.seed`).
///
/// A key `base` lacks is an error, as is replacing a table by a value or a value by a table,
/// except that a tagged enum (a table with a `kind`, such as the motor's `drive`) is replaced
/// whole when its `kind` changes, since its fields change with it.
pub fn merge(
    base: &mut toml::Table,
    overrides: toml::Table,
    prefix: &str,
) -> Result<(), OverrideError> {
    for (key, value) in overrides {
        let slot = field(base, &key, prefix)?;
        let at = join(prefix, &key);
        match (slot, value) {
            (toml::Value::Table(inner), toml::Value::Table(sub)) => {
                if sub.contains_key("kind") && inner.get("kind") != sub.get("kind") {
                    *inner = sub;
                } else {
                    merge(inner, sub, &at)?;
                }
            }
            (toml::Value::Table(_), v) => {
                return Err(OverrideError::TableByValue {
                    at,
                    value: v.to_string(),
                })
            }
            (_, toml::Value::Table(_)) => return Err(OverrideError::ValueByTable { at }),
            (slot, v) => replace(slot, v),
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc() -> toml::Value {
        toml::from_str(
            "[world]\ndt_s = 0.001\n[[timeline]]\nat_s = 0.5\n\
             action = { kind = \"move\", speed_rad_s = 1.5 }\n",
        )
        .expect("valid TOML")
    }

    #[test]
    fn set_replaces_the_named_value() {
        let mut d = doc();
        set(
            &mut d,
            "timeline[0].action.speed_rad_s",
            toml::Value::Integer(2),
        )
        .expect("set");
        assert_eq!(
            d["timeline"][0]["action"]["speed_rad_s"],
            toml::Value::Float(2.0)
        );
        set(&mut d, "world", toml::Value::String("x".into())).expect("any type");
        assert_eq!(d["world"], toml::Value::String("x".into()));
    }

    #[test]
    fn walk_errors_name_where_they_stopped() {
        let d = doc();
        let e = |p: &str| lookup(&d, p).expect_err(p).to_string();
        assert_eq!(
            e("timeline[0].action.sped_rad_s"),
            "`timeline[0].action.sped_rad_s`: no such field (fields here: kind, speed_rad_s)"
        );
        assert_eq!(
            e("timeline[3].at_s"),
            "`timeline[3]`: no such entry, the array has 1 entries"
        );
        assert_eq!(e("world[0]"), "`world[0]`: `world` is not an array");
        assert_eq!(
            e("world.dt_s.x"),
            "`world.dt_s.x`: `world.dt_s` is not a table"
        );
        assert_eq!(
            e("world..dt_s"),
            "`world..dt_s` is not a parameter path (a.b[0].c)"
        );
        assert_eq!(e("timeline[0"), "`timeline[0`: unclosed `[`");
        assert_eq!(e("timeline[a]"), "`timeline[a]`: `a` is not an index");
        assert_eq!(lookup(&d, "timeline[0].at_s"), Ok(()));
    }

    #[test]
    fn merge_lays_a_table_over_a_table() {
        let mut base: toml::Table =
            toml::from_str("[pid]\nkp = 5.961\nki = 0.0\n[drive]\nkind = \"a\"\nx = 1\n")
                .expect("valid TOML");
        let over: toml::Table =
            toml::from_str("pid.kp = 6\ndrive = { kind = \"b\", y = 2 }\n").expect("valid TOML");
        merge(&mut base, over, "override").expect("merge");
        assert_eq!(base["pid"]["kp"], toml::Value::Float(6.0));
        assert_eq!(base["pid"]["ki"], toml::Value::Float(0.0));
        assert_eq!(
            base["drive"].get("x"),
            None,
            "a new kind replaces the enum whole"
        );

        let fail = |text: &str| {
            let over: toml::Table = toml::from_str(text).expect("valid TOML");
            merge(&mut base.clone(), over, "override")
                .expect_err(text)
                .to_string()
        };
        assert_eq!(
            fail("pid.kd = 1.0"),
            "`override.pid.kd`: no such field (fields here: ki, kp)"
        );
        assert_eq!(
            fail("pid = 1.0"),
            "`override.pid` is a table of fields; it cannot be replaced by the value 1.0"
        );
        assert_eq!(
            fail("pid.kp = { a = 1 }"),
            "`override.pid.kp` is a single value; it cannot be replaced by a table"
        );
    }
}
