//! Reading and checking the URDF: links with their mass properties, joints with their limits and
//! `<dynamics>` (which `rapier3d-urdf` drops), and the tree they form.
//!
//! Everything rapier would later trust is checked here, so that [`super::ArmModel::insert`] never
//! meets a value that makes it panic or build a singular body: finite numbers everywhere, a
//! positive mass on every moving link, a physically possible inertia tensor, primitive collision
//! shapes of positive size, one tree of links.

use super::error::ModelError;
use super::math::{norm, rotate_tensor, rpy_to_matrix, scale, M3, V3};
use super::LinkSpec;
use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use urdf_rs::{Geometry, JointType, Robot};

/// Relative slack of the inertia-tensor checks: a tensor written with 6 significant figures is
/// off by up to 5e-7 of its largest entry per entry, and the triangle inequality sums three
/// entries. 1e-5 leaves a factor of 6 over that and still rejects any real violation.
const INERTIA_REL_TOL: f64 = 1e-5;

/// What a joint is, as far as the model is concerned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    /// Driven by an actuator.
    Revolute,
    /// Rigid.
    Fixed,
}

/// A checked joint, in the URDF's order.
#[derive(Debug, Clone)]
pub(crate) struct ParsedJoint {
    pub name: String,
    pub kind: Kind,
    pub parent_link: String,
    pub child_link: String,
    pub origin_xyz: V3,
    pub origin_rpy: V3,
    /// Unit axis in the joint frame (revolute joints only; `[1, 0, 0]` for fixed ones).
    pub axis: V3,
    pub lower_rad: f64,
    pub upper_rad: f64,
    pub effort_nm: f64,
    pub velocity_rad_s: f64,
    pub damping: f64,
    pub friction: f64,
}

/// A checked URDF.
#[derive(Debug, Clone)]
pub(crate) struct ParsedUrdf {
    pub robot: Robot,
    pub base_link: String,
    pub links: Vec<LinkSpec>,
    pub joints: Vec<ParsedJoint>,
}

/// The URDF name of a joint type, for messages.
pub(crate) fn joint_type_name(t: &JointType) -> &'static str {
    match t {
        JointType::Revolute => "revolute",
        JointType::Continuous => "continuous",
        JointType::Prismatic => "prismatic",
        JointType::Fixed => "fixed",
        JointType::Floating => "floating",
        JointType::Planar => "planar",
        JointType::Spherical => "spherical",
    }
}

/// Reads, parses and checks the URDF at `path`.
pub(crate) fn read(path: &Path) -> Result<ParsedUrdf, ModelError> {
    let text = std::fs::read_to_string(path).map_err(|source| ModelError::Io {
        path: path.to_path_buf(),
        what: "URDF",
        source,
    })?;
    parse(path, &text)
}

/// Checks that `robot`'s links and joints form one tree (what `rapier3d-urdf` needs not to
/// panic); returns the root link's name. `path` is used in messages.
pub(crate) fn check_structure(path: &Path, robot: &Robot) -> Result<String, ModelError> {
    Ctx { path }.check_tree(robot)
}

/// Parses and checks URDF `text`; `path` is used in messages.
pub(crate) fn parse(path: &Path, text: &str) -> Result<ParsedUrdf, ModelError> {
    let depth = element_depth(text, MAX_DEPTH);
    if depth > MAX_DEPTH {
        return Err(ModelError::MalformedUrdf {
            path: path.to_path_buf(),
            message: format!(
                "its elements nest more than {MAX_DEPTH} deep (at least {depth}); a URDF needs \
                 about five levels"
            ),
        });
    }
    let robot = urdf_rs::read_from_string(text).map_err(|e| ModelError::MalformedUrdf {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    let ctx = Ctx { path };
    let base_link = ctx.check_tree(&robot)?;
    // A link a revolute joint turns needs mass: a massless body on a moving joint makes the
    // multibody's mass matrix singular. The base and fixed-joint children may be massless frames.
    let turned: HashSet<&str> = robot
        .joints
        .iter()
        .filter(|j| j.joint_type != JointType::Fixed)
        .map(|j| j.child.link.as_str())
        .collect();
    let links = robot
        .links
        .iter()
        .map(|l| ctx.link(l, turned.contains(l.name.as_str())))
        .collect::<Result<Vec<_>, _>>()?;
    let joints = robot
        .joints
        .iter()
        .map(|j| ctx.joint(j))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(ParsedUrdf {
        robot,
        base_link,
        links,
        joints,
    })
}

/// The largest length a URDF may give (a size, a radius, an origin's offset), m: an arm is
/// metres across; far larger sizes (1e19 to 1e30 m) made parry's contact search panic.
pub const MAX_LENGTH_M: f64 = 1e3;
/// The largest mass a URDF link may have, kg.
pub const MAX_MASS_KG: f64 = 1e6;
/// The largest moment of inertia a URDF link may have, kg·m² (a 1e6 kg body 1e3 m across).
pub const MAX_INERTIA_KG_M2: f64 = 1e12;
/// The deepest element nesting a URDF may have: a URDF needs about five levels
/// (robot, link, collision, geometry, box); a file nested 30,000 deep overflowed the parser's
/// stack.
pub const MAX_DEPTH: usize = 64;

/// How deep the elements of XML `text` nest, counted without parsing it (so without recursion):
/// comments, processing instructions, declarations and CDATA are skipped, a quoted `>` inside a
/// tag is not its end. Returns the depth once it exceeds `limit`, or the deepest seen.
fn element_depth(text: &str, limit: usize) -> usize {
    let b = text.as_bytes();
    let (mut i, mut depth, mut deepest) = (0usize, 0usize, 0usize);
    let find = |from: usize, pat: &[u8]| -> Option<usize> {
        b.get(from..)?
            .windows(pat.len())
            .position(|w| w == pat)
            .map(|p| from + p + pat.len())
    };
    while let Some(p) = b.get(i..).and_then(|r| r.iter().position(|&c| c == b'<')) {
        i += p;
        let rest = &b[i..];
        if rest.starts_with(b"<!--") {
            i = find(i + 4, b"-->").unwrap_or(b.len());
        } else if rest.starts_with(b"<![CDATA[") {
            i = find(i + 9, b"]]>").unwrap_or(b.len());
        } else if rest.starts_with(b"<?") {
            i = find(i + 2, b"?>").unwrap_or(b.len());
        } else if rest.starts_with(b"<!") || rest.starts_with(b"</") {
            if rest.starts_with(b"</") {
                depth = depth.saturating_sub(1);
            }
            i = find(i + 2, b">").unwrap_or(b.len());
        } else {
            // An opening tag: to its `>`, past quoted attribute values.
            let mut j = i + 1;
            let mut quote = None;
            while j < b.len() {
                match (quote, b[j]) {
                    (None, b'"' | b'\'') => quote = Some(b[j]),
                    (Some(q), c) if c == q => quote = None,
                    (None, b'>') => break,
                    _ => {}
                }
                j += 1;
            }
            if b.get(j.wrapping_sub(1)) != Some(&b'/') {
                depth += 1;
                deepest = deepest.max(depth);
                if depth > limit {
                    return depth;
                }
            }
            i = j + 1;
        }
    }
    deepest
}

struct Ctx<'a> {
    path: &'a Path,
}

impl Ctx<'_> {
    fn path(&self) -> PathBuf {
        self.path.to_path_buf()
    }

    fn structure(&self, message: String) -> ModelError {
        ModelError::InvalidStructure {
            path: self.path(),
            message,
        }
    }

    fn bad_link(
        &self,
        link: &str,
        field: &str,
        value: impl std::fmt::Display,
        reason: &str,
    ) -> ModelError {
        ModelError::InvalidLink {
            path: self.path(),
            link: link.to_string(),
            field: field.to_string(),
            value: value.to_string(),
            reason: reason.to_string(),
        }
    }

    fn bad_joint(
        &self,
        joint: &str,
        field: &str,
        value: impl std::fmt::Display,
        reason: &str,
    ) -> ModelError {
        ModelError::InvalidJoint {
            path: self.path(),
            joint: joint.to_string(),
            field: field.to_string(),
            value: value.to_string(),
            reason: reason.to_string(),
        }
    }

    /// Checks that the links and joints form one tree; returns the root link's name.
    fn check_tree(&self, robot: &Robot) -> Result<String, ModelError> {
        if robot.links.is_empty() {
            return Err(self.structure("the robot has no <link>".to_string()));
        }
        let mut names = HashSet::new();
        for l in &robot.links {
            if !names.insert(l.name.as_str()) {
                return Err(self.structure(format!("two links are named `{}`", l.name)));
            }
        }
        let mut joint_names = HashSet::new();
        let mut parent_of: HashMap<&str, &str> = HashMap::new();
        for j in &robot.joints {
            if !joint_names.insert(j.name.as_str()) {
                return Err(self.structure(format!("two joints are named `{}`", j.name)));
            }
            for (role, link) in [("parent", &j.parent.link), ("child", &j.child.link)] {
                if !names.contains(link.as_str()) {
                    return Err(self.structure(format!(
                        "joint `{}`: {role}/@link = `{link}` names no <link>",
                        j.name
                    )));
                }
            }
            if j.parent.link == j.child.link {
                return Err(self.structure(format!(
                    "joint `{}` attaches link `{}` to itself",
                    j.name, j.parent.link
                )));
            }
            if let Some(other) = parent_of.insert(j.child.link.as_str(), j.name.as_str()) {
                return Err(self.structure(format!(
                    "link `{}` is the child of two joints, `{other}` and `{}`",
                    j.child.link, j.name
                )));
            }
        }
        let roots: Vec<&str> = robot
            .links
            .iter()
            .map(|l| l.name.as_str())
            .filter(|n| !parent_of.contains_key(n))
            .collect();
        let root = match roots.as_slice() {
            [root] => root.to_string(),
            [] => {
                return Err(self.structure(
                    "every link is a child of a joint: the joints form a loop and there is no \
                     base link"
                        .to_string(),
                ))
            }
            _ => {
                return Err(self.structure(format!(
                    "{} links have no parent joint ({}): the model must be one tree with one base \
                     link",
                    roots.len(),
                    roots.join(", ")
                )))
            }
        };
        // With one root and one parent per other link, the links form a tree exactly when every
        // link is reachable from the root.
        let mut reached = HashSet::from([root.as_str()]);
        let mut stack = vec![root.as_str()];
        while let Some(link) = stack.pop() {
            for j in robot.joints.iter().filter(|j| j.parent.link == link) {
                if reached.insert(j.child.link.as_str()) {
                    stack.push(j.child.link.as_str());
                }
            }
        }
        if let Some(l) = robot
            .links
            .iter()
            .find(|l| !reached.contains(l.name.as_str()))
        {
            return Err(self.structure(format!(
                "link `{}` cannot be reached from the base link `{root}`: its joints form a loop",
                l.name
            )));
        }
        Ok(root)
    }

    fn finite3(&self, link: &str, field: &str, v: &[f64; 3]) -> Result<(), ModelError> {
        if v.iter().all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(self.bad_link(link, field, fmt3(v), "every component must be finite"))
        }
    }

    /// An offset (an origin's `xyz`), m: finite and within [`MAX_LENGTH_M`] of the origin.
    fn offset3(&self, link: &str, field: &str, v: &[f64; 3]) -> Result<(), ModelError> {
        if v.iter().all(|x| x.is_finite() && x.abs() <= MAX_LENGTH_M) {
            Ok(())
        } else {
            Err(self.bad_link(
                link,
                field,
                fmt3(v),
                &format!("every component must be finite, in [-{MAX_LENGTH_M}, {MAX_LENGTH_M}] m"),
            ))
        }
    }

    fn link(&self, l: &urdf_rs::Link, moving: bool) -> Result<LinkSpec, ModelError> {
        let name = l.name.as_str();
        let m = l.inertial.mass.value;
        let mass_rule = if moving {
            "must be finite and > 0 (a joint turns the link)"
        } else {
            "must be finite and >= 0"
        };
        if !m.is_finite() || m < 0.0 || (moving && m <= 0.0) {
            return Err(self.bad_link(name, "inertial/mass/@value", m, mass_rule));
        }
        if m > MAX_MASS_KG {
            return Err(self.bad_link(
                name,
                "inertial/mass/@value",
                crate::input_error::number(m),
                &format!("must be at most {MAX_MASS_KG:e} kg"),
            ));
        }
        self.offset3(name, "inertial/origin/@xyz", &l.inertial.origin.xyz)?;
        self.finite3(name, "inertial/origin/@rpy", &l.inertial.origin.rpy)?;
        let i = &l.inertial.inertia;
        for (field, v) in [
            ("ixx", i.ixx),
            ("ixy", i.ixy),
            ("ixz", i.ixz),
            ("iyy", i.iyy),
            ("iyz", i.iyz),
            ("izz", i.izz),
        ] {
            if !(v.is_finite() && v.abs() <= MAX_INERTIA_KG_M2) {
                return Err(self.bad_link(
                    name,
                    &format!("inertial/inertia/@{field}"),
                    crate::input_error::number(v),
                    &format!(
                        "must be finite, in [-{MAX_INERTIA_KG_M2:e}, {MAX_INERTIA_KG_M2:e}] kg·m²"
                    ),
                ));
            }
        }
        for (field, v) in [("ixx", i.ixx), ("iyy", i.iyy), ("izz", i.izz)] {
            if v < 0.0 {
                return Err(self.bad_link(
                    name,
                    &format!("inertial/inertia/@{field}"),
                    v,
                    "a moment of inertia must be >= 0",
                ));
            }
        }
        let tensor: M3 = [
            [i.ixx, i.ixy, i.ixz],
            [i.ixy, i.iyy, i.iyz],
            [i.ixz, i.iyz, i.izz],
        ];
        if let Err(reason) = physical_inertia(&tensor) {
            return Err(self.bad_link(
                name,
                "inertial/inertia",
                format!(
                    "(ixx {}, ixy {}, ixz {}, iyy {}, iyz {}, izz {})",
                    i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz
                ),
                &reason,
            ));
        }
        // URDF gives the tensor in the <inertial><origin> frame; the model keeps it in the link
        // frame.
        let r = rpy_to_matrix(*l.inertial.origin.rpy);
        let inertia_kg_m2 = rotate_tensor(&r, &tensor);
        for (k, c) in l.collision.iter().enumerate() {
            let field = |f: &str| format!("collision[{k}]/{f}");
            self.offset3(name, &field("origin/@xyz"), &c.origin.xyz)?;
            self.finite3(name, &field("origin/@rpy"), &c.origin.rpy)?;
            let positive = |f: &str, v: f64| -> Result<(), ModelError> {
                if v.is_finite() && v > 0.0 && v <= MAX_LENGTH_M {
                    Ok(())
                } else {
                    Err(self.bad_link(
                        name,
                        &field(f),
                        crate::input_error::number(v),
                        &format!("must be in (0, {MAX_LENGTH_M}] m"),
                    ))
                }
            };
            match &c.geometry {
                Geometry::Box { size } => {
                    for (axis, v) in ["x", "y", "z"].iter().zip(size.iter()) {
                        positive(&format!("geometry/box/@size ({axis})"), *v)?;
                    }
                }
                Geometry::Cylinder { radius, length } => {
                    positive("geometry/cylinder/@radius", *radius)?;
                    positive("geometry/cylinder/@length", *length)?;
                }
                Geometry::Capsule { radius, length } => {
                    positive("geometry/capsule/@radius", *radius)?;
                    positive("geometry/capsule/@length", *length)?;
                }
                Geometry::Sphere { radius } => positive("geometry/sphere/@radius", *radius)?,
                Geometry::Mesh { filename, .. } => {
                    return Err(self.bad_link(
                        name,
                        &field("geometry/mesh/@filename"),
                        filename,
                        "mesh collision shapes are not supported (rapier3d-urdf is built without \
                         mesh loaders): use box, cylinder, capsule or sphere",
                    ))
                }
            }
        }
        Ok(LinkSpec {
            name: name.to_string(),
            mass_kg: m,
            inertia_kg_m2,
            com: *l.inertial.origin.xyz,
        })
    }

    fn joint(&self, j: &urdf_rs::Joint) -> Result<ParsedJoint, ModelError> {
        let name = j.name.as_str();
        let kind = match j.joint_type {
            JointType::Revolute => Kind::Revolute,
            JointType::Fixed => Kind::Fixed,
            ref other => {
                return Err(ModelError::UnsupportedJoint {
                    path: self.path(),
                    joint: name.to_string(),
                    joint_type: joint_type_name(other).to_string(),
                })
            }
        };
        for (field, v) in [
            ("origin/@xyz", &j.origin.xyz),
            ("origin/@rpy", &j.origin.rpy),
        ] {
            if !v.iter().all(|x| x.is_finite()) {
                return Err(self.bad_joint(name, field, fmt3(v), "every component must be finite"));
            }
        }
        if !j.origin.xyz.iter().all(|x| x.abs() <= MAX_LENGTH_M) {
            return Err(self.bad_joint(
                name,
                "origin/@xyz",
                fmt3(&j.origin.xyz),
                &format!("every component must be in [-{MAX_LENGTH_M}, {MAX_LENGTH_M}] m"),
            ));
        }
        let (dmp, fr) = j
            .dynamics
            .as_ref()
            .map_or((0.0, 0.0), |d| (d.damping, d.friction));
        for (field, v) in [("dynamics/@damping", dmp), ("dynamics/@friction", fr)] {
            if !v.is_finite() || v < 0.0 {
                return Err(self.bad_joint(name, field, v, "must be finite and >= 0"));
            }
        }
        let mut parsed = ParsedJoint {
            name: name.to_string(),
            kind,
            parent_link: j.parent.link.clone(),
            child_link: j.child.link.clone(),
            origin_xyz: *j.origin.xyz,
            origin_rpy: *j.origin.rpy,
            axis: [1.0, 0.0, 0.0],
            lower_rad: 0.0,
            upper_rad: 0.0,
            effort_nm: 0.0,
            velocity_rad_s: 0.0,
            damping: dmp,
            friction: fr,
        };
        if kind == Kind::Fixed {
            return Ok(parsed);
        }
        let axis = *j.axis.xyz;
        // The plain norm overflows to infinity for components near 1e308 (and the axis became
        // zero); then it is taken of the axis scaled to its largest component. Axes whose plain
        // norm is finite keep exactly the plain normalisation.
        let plain = norm(axis);
        let big = axis.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let n = if plain.is_finite() || !big.is_finite() {
            plain
        } else {
            big * norm(scale(axis, 1.0 / big))
        };
        if !axis.iter().all(|x| x.is_finite()) || n < 1e-9 {
            return Err(self.bad_joint(
                name,
                "axis/@xyz",
                fmt3(&axis),
                "must be finite and not zero",
            ));
        }
        parsed.axis = if plain.is_finite() {
            scale(axis, 1.0 / n)
        } else {
            scale(scale(axis, 1.0 / big), big / n)
        };
        let lim = &j.limit;
        let positive = |field: &str, v: f64| -> Result<(), ModelError> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(self.bad_joint(
                    name,
                    field,
                    v,
                    "must be finite and > 0 (a revolute joint needs <limit lower upper effort \
                     velocity>)",
                ))
            }
        };
        positive("limit/@effort", lim.effort)?;
        positive("limit/@velocity", lim.velocity)?;
        for (field, v) in [("limit/@lower", lim.lower), ("limit/@upper", lim.upper)] {
            if !v.is_finite() {
                return Err(self.bad_joint(name, field, v, "must be finite"));
            }
        }
        if lim.lower >= lim.upper {
            return Err(self.bad_joint(
                name,
                "limit/@lower",
                lim.lower,
                &format!("must be below limit/@upper ({})", lim.upper),
            ));
        }
        parsed.lower_rad = lim.lower;
        parsed.upper_rad = lim.upper;
        parsed.effort_nm = lim.effort;
        parsed.velocity_rad_s = lim.velocity;
        Ok(parsed)
    }
}

fn fmt3(v: &[f64; 3]) -> String {
    let n = crate::input_error::number;
    format!("\"{} {} {}\"", n(v[0]), n(v[1]), n(v[2]))
}

/// Whether `i` can be the inertia tensor of a body: `i = tr(S)·1 − S` for a second-moment
/// matrix `S = ∫ r rᵀ dm` that is positive semi-definite. Equivalently the principal moments are
/// non-negative and each is at most the sum of the other two. Checked through the principal
/// minors of `S = (tr(i)/2)·1 − i`, with [`INERTIA_REL_TOL`] of slack.
fn physical_inertia(i: &M3) -> Result<(), String> {
    let scale = i.iter().flatten().fold(0.0_f64, |acc, v| acc.max(v.abs()));
    if scale == 0.0 {
        return Ok(()); // a point mass
    }
    let half_trace = 0.5 * (i[0][0] + i[1][1] + i[2][2]);
    let mut s = [[0.0; 3]; 3];
    for (r, row) in s.iter_mut().enumerate() {
        for (c, cell) in row.iter_mut().enumerate() {
            *cell = if r == c { half_trace } else { 0.0 } - i[r][c];
        }
    }
    let tol = INERTIA_REL_TOL;
    for (k, row) in s.iter().enumerate() {
        if row[k] < -tol * scale {
            return Err(
                "not a physical inertia tensor: a moment exceeds the sum of the other two \
                 (triangle inequality)"
                    .to_string(),
            );
        }
    }
    for (a, b) in [(0, 1), (0, 2), (1, 2)] {
        let minor = s[a][a] * s[b][b] - s[a][b] * s[a][b];
        if minor < -tol * scale * scale {
            return Err(
                "not a physical inertia tensor: it is not positive semi-definite with the \
                 products of inertia given"
                    .to_string(),
            );
        }
    }
    let det = s[0][0] * (s[1][1] * s[2][2] - s[1][2] * s[1][2])
        - s[0][1] * (s[0][1] * s[2][2] - s[1][2] * s[0][2])
        + s[0][2] * (s[0][1] * s[1][2] - s[1][1] * s[0][2]);
    if det < -tol * scale * scale * scale {
        return Err(
            "not a physical inertia tensor: it is not positive semi-definite with the products \
             of inertia given"
                .to_string(),
        );
    }
    Ok(())
}
