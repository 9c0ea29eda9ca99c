//! The arm's mechanical energy, shared by the coupling tests that audit it: the kinetic energy
//! of every link from the multibody's generalised velocities and body jacobians (mass times the
//! centre of mass's speed, and the principal inertias on the angular velocity in their frame),
//! and the potential energy in gravity.

use arm_sim::sim::ArmWorld;
use rapier3d::math::Vector;

/// `(kinetic, potential)` energy of the arm of `world`, J.
pub fn arm_energy(world: &ArmWorld) -> (f64, f64) {
    let p = &world.physics;
    let g = p.gravity_m_s2;
    let (mb, _) = p
        .multibody_joints
        .get(world.joints[0].handle)
        .expect("multibody");
    let qd = mb.generalized_velocity();
    let (mut ke, mut pe) = (0.0, 0.0);
    for link in mb.links() {
        let rb = &p.bodies[link.rigid_body_handle()];
        let v = mb.body_jacobian(link.link_id()) * qd;
        let m = rb.mass();
        let props = rb.mass_properties().local_mprops;
        let frame = link.local_to_world().rotation * props.principal_inertia_local_frame;
        let w = frame.inverse() * Vector::new(v[3], v[4], v[5]);
        let pi = props.principal_inertia();
        ke += 0.5 * m * (0..3).map(|k| v[k].powi(2)).sum::<f64>();
        ke += 0.5 * (pi.x * w.x.powi(2) + pi.y * w.y.powi(2) + pi.z * w.z.powi(2));
        let c = rb.center_of_mass();
        pe -= m * (g[0] * c.x + g[1] * c.y + g[2] * c.z);
    }
    (ke, pe)
}
