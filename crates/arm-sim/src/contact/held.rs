//! Held forces on multibody links: the implicit midpoint step of one pair.
//!
//! rapier derives a link's velocity from its multibody's generalised velocities, so a link can
//! only take the contact as a force held over the step (an impulse on the rigid body would be
//! overwritten). Held at its start value the force lags the motion and pumps energy into a stiff
//! contact; at the explicit midpoint (the depth the present rate alone reaches) the hand on the
//! rubber pad still went unstable at 1 ms. So the law is taken at the middle of the step, at the
//! depths and rates the force itself and everything else will produce by then, with the pair's
//! points coupled through the multibody's mass matrix (`super::link_mass`, from the factor the SEA
//! drive uses, `sea_joint::rapier::MultibodyInverseMass`) and solved by
//! `super::implicit`. The derivation and its measured energy balance are in `docs/contact.md`.

use super::forces::{participation, rigid_coupling};
use super::hunt_crossley::ContactLaw;
use super::implicit::{midpoint_shifts, MAX_POINTS};
use super::link_mass::LinkInverseMass;
use super::pairs::{BodyRef, ContactPoint};
use rapier3d::dynamics::{MultibodyJointSet, RigidBodyHandle, RigidBodySet};
use rapier3d::glamx::DVec3;
use sea_joint::coupling::OtherForces;

/// Buffers of the implicit midpoint of held pairs, reused from pair to pair.
#[derive(Debug, Clone, Default)]
pub(super) struct HeldSolver {
    link_mass: LinkInverseMass,
    /// The points' positions and normals, their separation velocities (m/s), coupling,
    /// depths, rates and the solved rate lowerings.
    point_dirs: Vec<(DVec3, DVec3)>,
    normal_velocities: Vec<f64>,
    coupling: Vec<f64>,
    depths: Vec<f64>,
    rates: Vec<f64>,
    shares: Vec<f64>,
    shifts: Vec<f64>,
}

/// What [`HeldSolver::apply`] needs to know about a held pair's step.
pub(super) struct HeldStep<'a> {
    /// The number of the present [`CompliantContacts::apply_forces`](super::CompliantContacts::apply_forces) call.
    pub(super) call: u64,
    pub(super) law: &'a ContactLaw,
    pub(super) force_bodies: &'a [RigidBodyHandle],
    pub(super) band_m: f64,
    pub(super) dt: f64,
    /// rapier's sub-steps this step (`sea_joint::rapier::solver_substeps`).
    pub(super) substeps: usize,
    pub(super) multibody_joints: &'a MultibodyJointSet,
    pub(super) bodies: &'a RigidBodySet,
    pub(super) pair: [BodyRef<'a>; 2],
}

impl HeldSolver {
    /// Moves a held pair's `points` to the middle of the coming step under their own force and
    /// everything else's, by the implicit midpoint rule (`super::implicit`), and updates the
    /// pair's `history`: the number of the call it last stepped in, and what it learnt there of
    /// the other forces (gravity, joint torques, other contacts) at the pair's centre.
    ///
    /// rapier's sub-steps are trapezoidal in the coordinate shifted back by half a sub-step at
    /// the current velocity (as in `sea_joint::rapier`), so the points' normal rates are taken
    /// current (a link's from the multibody's generalised velocities) and their depths in that
    /// coordinate. The velocity change due to other forces over the step is the last step's
    /// measured change less what the pair's own force was predicted to do
    /// ([`OtherForces`], as the SEA drive learns it), from the call just before only. Where the coupling
    /// cannot be had (a link's multibody whose bodies have no mass properties yet, more than
    /// [`MAX_POINTS`] points) the pair's own force stays at the explicit midpoint.
    pub(super) fn apply(
        &mut self,
        points: &mut [ContactPoint],
        history: &mut Option<(u64, OtherForces)>,
        step: &HeldStep<'_>,
    ) {
        let HeldStep {
            call,
            law,
            force_bodies,
            band_m,
            dt,
            substeps,
            multibody_joints,
            bodies,
            pair,
        } = *step;
        let [body_s, body_o] = pair;
        let h = dt / substeps as f64;
        // Each body's share of the points' separation velocities and, for up to MAX_POINTS
        // points, of their coupling; a link's rows are computed once for both.
        let n = points.len();
        let mut coupled = n <= MAX_POINTS;
        self.point_dirs.clear();
        self.point_dirs
            .extend(points.iter().map(|p| (p.point, p.normal)));
        self.normal_velocities.clear();
        self.normal_velocities.resize(n, 0.0);
        self.coupling.clear();
        self.coupling.resize(if coupled { n * n } else { 0 }, 0.0);
        for (body, sign) in [(body_s, -1.0), (body_o, 1.0)] {
            let Some((rb, handle)) = body else {
                continue;
            };
            let held = force_bodies.contains(&handle);
            let link = if held {
                self.link_mass.load(
                    (multibody_joints, bodies),
                    handle,
                    &self.point_dirs,
                    coupled,
                    call,
                )
            } else {
                None
            };
            if let Some(solved) = link {
                for (v, link_v) in self
                    .normal_velocities
                    .iter_mut()
                    .zip(self.link_mass.velocities())
                {
                    *v += sign * link_v;
                }
                coupled = coupled && solved && self.link_mass.add_coupling(&mut self.coupling);
                continue;
            }
            let com = rb.mass_properties().world_com;
            for (v, &(point, normal)) in self.normal_velocities.iter_mut().zip(&self.point_dirs) {
                *v += sign * (rb.linvel() + rb.angvel().cross(point - com)).dot(normal);
            }
            if held {
                // A held body that is not a usable link: no coupling for the pair.
                coupled = false;
            } else if coupled && rb.is_dynamic() {
                // A free body takes the pair's force as an impulse at the step's start, so its
                // mean velocity over the step moves by the whole `dt·W·F`, twice a held body's
                // share.
                for (i, &(pi, ni)) in self.point_dirs.iter().enumerate() {
                    for (j, &(pj, nj)) in self.point_dirs.iter().enumerate() {
                        self.coupling[i * n + j] += 2.0 * rigid_coupling(rb, pi, ni, pj, nj);
                    }
                }
            }
        }
        for (p, &v_n) in points.iter_mut().zip(&self.normal_velocities) {
            let old = p.relative_velocity.dot(p.normal);
            p.relative_velocity += (v_n - old) * p.normal;
            // Depth grows with the penetration rate −v_n.
            p.depth_m += 0.5 * h * v_n;
        }
        // The pair's centre, weighted by depth: where its normal velocity is remembered.
        let weight: f64 = points.iter().map(|p| p.depth_m.max(0.0)).sum();
        let centre = |values: &mut dyn Iterator<Item = f64>| -> f64 {
            if weight > 0.0 {
                points
                    .iter()
                    .zip(values)
                    .map(|(p, x)| p.depth_m.max(0.0) * x)
                    .sum::<f64>()
                    / weight
            } else {
                0.0
            }
        };
        let v_centre = centre(&mut points.iter().map(|p| p.relative_velocity.dot(p.normal)));
        let other_dv = history
            .filter(|&(last, _)| last + 1 == call)
            .map_or(0.0, |(_, learnt)| learnt.estimate(v_centre, dt));

        self.shifts.clear();
        self.shifts.resize(n, 0.0);
        // Mean penetration rates over the step without the pair's own force: the present ones
        // less half the velocity change everything else causes.
        self.rates.clear();
        self.rates.extend(
            points
                .iter()
                .map(|p| -p.relative_velocity.dot(p.normal) - 0.5 * other_dv),
        );
        // The solved rate lowerings are the pair's own share; the mean rates include the rest.
        if coupled {
            let mid = |p: &ContactPoint, rate: f64| p.depth_m + 0.5 * dt * rate;
            let n_eff: f64 = points
                .iter()
                .zip(&self.rates)
                .map(|(p, &r)| participation(mid(p, r), band_m))
                .sum();
            self.depths.clear();
            self.depths.extend(points.iter().map(|p| p.depth_m));
            // A lumped law's points share its stiffness; a Hertzian one's have their own.
            let share = if law.per_point() {
                1.0
            } else {
                1.0 / n_eff.max(1.0)
            };
            self.shares.clear();
            self.shares
                .extend(points.iter().map(|p| p.stiffness_factor * share));
            coupled = midpoint_shifts(
                law,
                &self.depths,
                &self.rates,
                &self.shares,
                dt,
                &self.coupling,
                &mut self.shifts,
            );
        }
        let own_shift = centre(&mut self.shifts.iter().copied());
        for ((p, s), rate) in points.iter_mut().zip(&self.shifts).zip(&self.rates) {
            let mean_rate = rate - s;
            p.depth_m += 0.5 * dt * mean_rate;
            let now = -p.relative_velocity.dot(p.normal);
            p.relative_velocity += (now - mean_rate) * p.normal;
        }
        // Without a solved own share (or a centre) the next step could not tell the pair's own
        // velocity change from the rest's: it learns nothing.
        let mut learnt = OtherForces::new();
        learnt.record(
            v_centre,
            dt,
            (coupled && weight > 0.0).then_some(2.0 * own_shift),
        );
        *history = Some((call, learnt));
    }
}
