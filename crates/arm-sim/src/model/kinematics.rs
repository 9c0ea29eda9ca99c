//! Forward kinematics and statics of an [`ArmModel`], in f64, with the base link's frame as the
//! world frame: link poses, joint axes and origins, the gravity torque at every joint in a pose,
//! its worst case over all poses, and the inertia each joint moves.
//!
//! A configuration `q` holds one angle per revolute joint, in the order of [`ArmModel::joints`]
//! (rad, the URDF's sign: right-hand rule about the joint's axis). Fixed joints have no angle.

use super::error::ModelError;
use super::math::{
    add, axis_angle, cross, dot, mat_vec, norm, rotate_tensor, scale, sub, Frame, V3,
};
use super::ArmModel;

/// A link frame's pose in the base frame: `(rotation, translation)`, `rotation` a row-major
/// matrix, so that a point `p` of the link lies at `rotation·p + translation`.
pub type LinkPose = ([[f64; 3]; 3], [f64; 3]);

/// One joint of the tree, resolved to link indices.
struct TreeJoint {
    parent: usize,
    child: usize,
    origin: Frame,
    /// `Some((index in ArmModel::joints, unit axis))` for a revolute joint.
    revolute: Option<(usize, V3)>,
}

/// The model's joints, ordered so that a joint comes after the joint of its parent link.
struct Tree {
    root: usize,
    joints: Vec<TreeJoint>,
}

impl ArmModel {
    fn tree(&self) -> Result<Tree, ModelError> {
        let index = |name: &str| {
            self.links
                .iter()
                .position(|l| l.name == name)
                .ok_or_else(|| ModelError::InvalidStructure {
                    path: self.urdf_path.clone(),
                    message: format!("a joint names link `{name}`, which the model does not have"),
                })
        };
        let root = index(&self.base_link)?;
        let mut unordered = Vec::with_capacity(self.joints.len() + self.fixed_joints.len());
        for (k, j) in self.joints.iter().enumerate() {
            unordered.push(TreeJoint {
                parent: index(&j.parent_link)?,
                child: index(&j.child_link)?,
                origin: Frame::from_xyz_rpy(j.origin_xyz, j.origin_rpy),
                revolute: Some((k, scale(j.axis, 1.0 / norm(j.axis)))),
            });
        }
        for j in &self.fixed_joints {
            unordered.push(TreeJoint {
                parent: index(&j.parent_link)?,
                child: index(&j.child_link)?,
                origin: Frame::from_xyz_rpy(j.origin_xyz, j.origin_rpy),
                revolute: None,
            });
        }
        let mut placed = vec![false; self.links.len()];
        placed[root] = true;
        let mut joints = Vec::with_capacity(unordered.len());
        while !unordered.is_empty() {
            let before = unordered.len();
            let mut rest = Vec::with_capacity(before);
            for j in unordered {
                if placed[j.parent] && !placed[j.child] {
                    placed[j.child] = true;
                    joints.push(j);
                } else {
                    rest.push(j);
                }
            }
            if rest.len() == before {
                return Err(ModelError::InvalidStructure {
                    path: self.urdf_path.clone(),
                    message: "the joints do not form a tree from the base link".to_string(),
                });
            }
            unordered = rest;
        }
        Ok(Tree { root, joints })
    }

    fn check_configuration(&self, q: &[f64]) -> Result<(), ModelError> {
        if q.len() != self.joints.len() {
            return Err(ModelError::InvalidConfiguration {
                message: format!(
                    "{} angles given for {} revolute joints",
                    q.len(),
                    self.joints.len()
                ),
            });
        }
        if let Some((k, a)) = q.iter().enumerate().find(|(_, a)| !a.is_finite()) {
            return Err(ModelError::InvalidConfiguration {
                message: format!(
                    "angle of joint `{}` = {a}: must be finite",
                    self.joints[k].name
                ),
            });
        }
        Ok(())
    }

    /// Frames of every link (index as in `links`) and, per tree joint, the joint's world origin
    /// and world unit axis.
    fn poses(&self, tree: &Tree, q: &[f64]) -> (Vec<Frame>, Vec<(V3, V3)>) {
        let mut link_frames = vec![Frame::IDENTITY; self.links.len()];
        let mut joint_frames = Vec::with_capacity(tree.joints.len());
        link_frames[tree.root] = Frame::IDENTITY;
        for j in &tree.joints {
            let at_joint = link_frames[j.parent].compose(&j.origin);
            let (child, axis_world) = match j.revolute {
                Some((k, axis)) => {
                    let turn = Frame {
                        rotation: axis_angle(axis, q[k]),
                        translation: [0.0; 3],
                    };
                    (at_joint.compose(&turn), at_joint.vector(axis))
                }
                None => (at_joint, at_joint.vector([1.0, 0.0, 0.0])),
            };
            link_frames[j.child] = child;
            joint_frames.push((at_joint.translation, axis_world));
        }
        (link_frames, joint_frames)
    }

    /// For each tree joint, the links it moves (its child and everything below).
    fn distal_links(&self, tree: &Tree) -> Vec<Vec<usize>> {
        tree.joints
            .iter()
            .map(|j| {
                let mut out = vec![j.child];
                let mut k = 0;
                while k < out.len() {
                    let link = out[k];
                    out.extend(
                        tree.joints
                            .iter()
                            .filter(|t| t.parent == link)
                            .map(|t| t.child),
                    );
                    k += 1;
                }
                out
            })
            .collect()
    }

    /// The zero configuration (every revolute joint at 0 rad).
    pub fn zero_configuration(&self) -> Vec<f64> {
        vec![0.0; self.joints.len()]
    }

    /// World pose of every link's frame at configuration `q`, in the order of
    /// [`ArmModel::links`].
    pub fn link_poses(&self, q: &[f64]) -> Result<Vec<LinkPose>, ModelError> {
        self.check_configuration(q)?;
        let tree = self.tree()?;
        let (frames, _) = self.poses(&tree, q);
        Ok(frames
            .into_iter()
            .map(|f| (f.rotation, f.translation))
            .collect())
    }

    /// Unit axis of every revolute joint in the base frame at configuration `q`, in the order of
    /// [`ArmModel::joints`].
    pub fn joint_axes_world(&self, q: &[f64]) -> Result<Vec<[f64; 3]>, ModelError> {
        Ok(self
            .revolute_frames(q)?
            .into_iter()
            .map(|(_, a)| a)
            .collect())
    }

    /// Origin of every revolute joint in the base frame at configuration `q`, m, in the order of
    /// [`ArmModel::joints`].
    pub fn joint_origins_world(&self, q: &[f64]) -> Result<Vec<[f64; 3]>, ModelError> {
        Ok(self
            .revolute_frames(q)?
            .into_iter()
            .map(|(o, _)| o)
            .collect())
    }

    fn revolute_frames(&self, q: &[f64]) -> Result<Vec<(V3, V3)>, ModelError> {
        self.check_configuration(q)?;
        let tree = self.tree()?;
        let (_, joint_frames) = self.poses(&tree, q);
        let mut out = vec![([0.0; 3], [0.0; 3]); self.joints.len()];
        for (j, frame) in tree.joints.iter().zip(joint_frames) {
            if let Some((k, _)) = j.revolute {
                out[k] = frame;
            }
        }
        Ok(out)
    }

    /// The torque gravity exerts about each revolute joint's axis at configuration `q`, N·m, in
    /// the order of [`ArmModel::joints`]: `aⱼ · Σᵢ (cᵢ − oⱼ) × (mᵢ·g)` over the links the joint
    /// moves. The actuator must supply the opposite torque to hold the pose. `gravity_m_s2` is
    /// the gravity vector in the base frame, e.g. `[0, 0, -9.81]`.
    pub fn gravity_torques_nm(
        &self,
        q: &[f64],
        gravity_m_s2: [f64; 3],
    ) -> Result<Vec<f64>, ModelError> {
        self.per_revolute_joint(q, |frames, origin, axis, links| {
            let moment = links.iter().fold([0.0; 3], |acc, &i| {
                let com = frames[i].point(self.links[i].com);
                let force = scale(gravity_m_s2, self.links[i].mass_kg);
                add(acc, cross(sub(com, origin), force))
            });
            dot(axis, moment)
        })
    }

    /// `per_joint(frames, origin, axis, links)` for each revolute joint at configuration `q`,
    /// in the order of [`ArmModel::joints`]: the link frames, the joint's world origin and unit
    /// axis, and the links it moves.
    fn per_revolute_joint(
        &self,
        q: &[f64],
        per_joint: impl Fn(&[Frame], V3, V3, &[usize]) -> f64,
    ) -> Result<Vec<f64>, ModelError> {
        self.check_configuration(q)?;
        let tree = self.tree()?;
        let (frames, joint_frames) = self.poses(&tree, q);
        let distal = self.distal_links(&tree);
        let mut out = vec![0.0; self.joints.len()];
        for ((j, (origin, axis)), links) in tree.joints.iter().zip(joint_frames).zip(distal) {
            let Some((k, _)) = j.revolute else { continue };
            out[k] = per_joint(&frames, origin, axis, &links);
        }
        Ok(out)
    }

    /// An upper bound on the static gravity torque at each revolute joint over every pose the
    /// joints allow (ignoring their limits), N·m, in the order of [`ArmModel::joints`]:
    /// `g · Σᵢ mᵢ · Rᵢⱼ` over the links joint `j` moves, where `Rᵢⱼ` bounds the distance of link
    /// `i`'s centre of mass from the joint's axis in any pose. For the joint's child link (and the
    /// first joint origins on it), which turn rigidly about the axis, it is their exact distance
    /// from the axis; beyond those it adds the length of every joint offset and COM offset along
    /// the chain (triangle inequality). The bound is reached when the chain beyond the joint can
    /// be straightened at right angles to a level axis with every offset in line, as it can for
    /// `cog_arm` (see `tests/model_gravity_torque.rs`).
    pub fn worst_case_gravity_torques_nm(&self, g_m_s2: f64) -> Result<Vec<f64>, ModelError> {
        let tree = self.tree()?;
        let mut out = vec![0.0; self.joints.len()];
        for (jj, j) in tree.joints.iter().enumerate() {
            let Some((k, axis)) = j.revolute else {
                continue;
            };
            // In the child's frame the axis is `axis` and passes through the origin.
            let off_axis = |v: V3| norm(sub(v, scale(axis, dot(v, axis))));
            // reach[i]: bound on the distance of link i's frame origin from the axis. The child
            // turns rigidly about the axis, so its COM and the joint origins on it keep their
            // exact distances; further out, every offset's length is added.
            let mut reach = vec![0.0; self.links.len()];
            let mut total = 0.0;
            let mut stack = vec![j.child];
            while let Some(link) = stack.pop() {
                let bound = |v: V3| {
                    if link == j.child {
                        off_axis(v)
                    } else {
                        reach[link] + norm(v)
                    }
                };
                total += self.links[link].mass_kg * bound(self.links[link].com);
                let children: Vec<(usize, f64)> = tree.joints[jj..]
                    .iter()
                    .filter(|t| t.parent == link)
                    .map(|t| (t.child, bound(t.origin.translation)))
                    .collect();
                for (child, r) in children {
                    reach[child] = r;
                    stack.push(child);
                }
            }
            out[k] = g_m_s2 * total;
        }
        Ok(out)
    }

    /// Moment of inertia of everything each revolute joint moves, about the joint's axis, with
    /// the joints beyond it held rigid, at configuration `q`, kg·m², in the order of
    /// [`ArmModel::joints`]. This is the load-side inertia the joint's spring works against:
    /// `√(k / J)` is the load-side natural frequency of the joint with its actuator's motor held.
    pub fn load_inertias_kg_m2(&self, q: &[f64]) -> Result<Vec<f64>, ModelError> {
        self.per_revolute_joint(q, |frames, origin, axis, links| {
            links
                .iter()
                .map(|&i| {
                    let link = &self.links[i];
                    let world_inertia = rotate_tensor(&frames[i].rotation, &link.inertia_kg_m2);
                    let about_com = dot(axis, mat_vec(&world_inertia, axis));
                    let r = sub(frames[i].point(link.com), origin);
                    let off_axis = sub(r, scale(axis, dot(r, axis)));
                    about_com + link.mass_kg * dot(off_axis, off_axis)
                })
                .sum()
        })
    }
}

/// Gravity torques evaluated every step without allocating: the tree and the links each joint
/// moves are resolved once, and the frames are kept between calls.
pub struct GravityTorques {
    tree: Tree,
    distal: Vec<Vec<usize>>,
    frames: Vec<Frame>,
    joint_frames: Vec<(V3, V3)>,
}

impl std::fmt::Debug for GravityTorques {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GravityTorques")
            .field("joints", &self.tree.joints.len())
            .finish_non_exhaustive()
    }
}

impl GravityTorques {
    /// Resolves `model`'s tree once.
    pub fn new(model: &ArmModel) -> Result<Self, ModelError> {
        let tree = model.tree()?;
        let distal = model.distal_links(&tree);
        let n = tree.joints.len();
        Ok(Self {
            tree,
            distal,
            frames: vec![Frame::IDENTITY; model.links.len()],
            joint_frames: vec![([0.0; 3], [0.0; 3]); n],
        })
    }

    /// [`ArmModel::gravity_torques_nm`] into `out` (one per revolute joint), with no allocation.
    /// `q` and `out` must have one entry per revolute joint of the model this was built from.
    pub fn evaluate(
        &mut self,
        model: &ArmModel,
        q: &[f64],
        gravity_m_s2: [f64; 3],
        out: &mut [f64],
    ) {
        self.frames[self.tree.root] = Frame::IDENTITY;
        for (i, j) in self.tree.joints.iter().enumerate() {
            let at_joint = self.frames[j.parent].compose(&j.origin);
            let (child, axis_world) = match j.revolute {
                Some((k, axis)) => {
                    let turn = Frame {
                        rotation: axis_angle(axis, q.get(k).copied().unwrap_or(0.0)),
                        translation: [0.0; 3],
                    };
                    (at_joint.compose(&turn), at_joint.vector(axis))
                }
                None => (at_joint, at_joint.vector([1.0, 0.0, 0.0])),
            };
            self.frames[j.child] = child;
            self.joint_frames[i] = (at_joint.translation, axis_world);
        }
        for ((j, (origin, axis)), links) in self
            .tree
            .joints
            .iter()
            .zip(&self.joint_frames)
            .zip(&self.distal)
        {
            let Some((k, _)) = j.revolute else { continue };
            let moment = links.iter().fold([0.0; 3], |acc, &i| {
                let com = self.frames[i].point(model.links[i].com);
                add(
                    acc,
                    cross(
                        sub(com, *origin),
                        scale(gravity_m_s2, model.links[i].mass_kg),
                    ),
                )
            });
            if let Some(o) = out.get_mut(k) {
                *o = dot(*axis, moment);
            }
        }
    }
}
