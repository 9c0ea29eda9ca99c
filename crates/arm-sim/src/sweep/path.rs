//! Dotted parameter paths into a scenario's TOML (`"timeline[0].action.speed_rad_s"`): the
//! one place that reads and replaces them, for the sweep file's checks and for its rows.

/// One segment of a parameter path: a table key, then any array indices.
fn segments(path: &str) -> Result<Vec<(String, Vec<usize>)>, String> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (key, rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if key.is_empty() {
            return Err(format!("`{path}` is not a parameter path (a.b[0].c)"));
        }
        let mut idx = Vec::new();
        let mut rest = rest;
        while let Some(r) = rest.strip_prefix('[') {
            let Some(end) = r.find(']') else {
                return Err(format!("`{path}`: unclosed `[`"));
            };
            let n: usize = r[..end]
                .parse()
                .map_err(|_| format!("`{path}`: `{}` is not an index", &r[..end]))?;
            idx.push(n);
            rest = &r[end + 1..];
        }
        if !rest.is_empty() {
            return Err(format!("`{path}` is not a parameter path (a.b[0].c)"));
        }
        out.push((key.to_string(), idx));
    }
    Ok(out)
}

fn walk<'a>(root: &'a mut toml::Value, path: &str) -> Result<&'a mut toml::Value, String> {
    let mut v = root;
    for (key, idx) in segments(path)? {
        v = match v {
            toml::Value::Table(t) => t.get_mut(&key).ok_or_else(|| {
                format!(
                    "unknown parameter: the base scenario has no `{key}` on the way to `{path}`"
                )
            })?,
            _ => {
                return Err(format!(
                    "unknown parameter: `{key}` in `{path}` is not in a table"
                ))
            }
        };
        for i in idx {
            v = match v {
                toml::Value::Array(a) => {
                    let len = a.len();
                    a.get_mut(i).ok_or_else(|| {
                        format!("unknown parameter: `{key}[{i}]` in `{path}`: the array has {len} entries")
                    })?
                }
                _ => {
                    return Err(format!(
                        "unknown parameter: `{key}` in `{path}` is not an array"
                    ))
                }
            };
        }
    }
    Ok(v)
}

/// Checks `path` names a value of `scenario` (an error says why not).
pub fn lookup(scenario: &toml::Value, path: &str) -> Result<(), String> {
    let mut copy = scenario.clone();
    walk(&mut copy, path).map(|_| ())
}

/// `scenario` with the value at `path` replaced by `value`.
pub fn set(scenario: &mut toml::Value, path: &str, value: toml::Value) -> Result<(), String> {
    *walk(scenario, path)? = value;
    Ok(())
}
