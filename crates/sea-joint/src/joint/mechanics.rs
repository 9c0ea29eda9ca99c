//! The motor side of the joint: inertia, backlash, spring and friction, integrated exactly.
//!
//! Between events the motor-side motion has a closed form: a harmonic oscillator while the spring
//! is engaged (either twist direction, each with its own stiffness), a parabola inside the backlash
//! band, and rest while stiction holds. The load moves linearly over a call (the engine gives its
//! angle and velocity), which keeps every solution closed-form. Events — the spring engaging or
//! leaving the band, the motor velocity reaching zero, stiction breaking — are located
//! analytically, so a stiff spring at a long step neither gains energy nor goes unstable, and with
//! the losses off the energy is conserved to round-off.
//!
//! Viscous friction, spring damping and hysteresis are applied as implicit half-step impulses
//! around the exact step (Strang splitting); each of them can only remove energy.

use crate::params::ActuatorParams;

/// Times shorter than this are treated as "now" when locating events, s.
const T_TINY: f64 = 1e-13;
/// Most events handled inside one sub-step before the integrator stops looking for more.
const MAX_EVENTS: usize = 64;

/// Motor-side mechanical constants, at the joint.
#[derive(Debug, Clone)]
pub(crate) struct Mechanics {
    /// Motor-side inertia, kg·m².
    j: f64,
    k_pos: f64,
    k_neg: f64,
    /// `√(k₊/J)` and `√(k₋/J)`, rad/s.
    w_pos: f64,
    w_neg: f64,
    /// Half the backlash band, rad.
    hb: f64,
    coulomb: f64,
    stiction: f64,
    stribeck_v: f64,
    viscous: f64,
    damping: f64,
    hysteresis: f64,
    friction_on: bool,
    /// `(h, sin(w₊h), cos(w₊h), sin(w₋h), cos(w₋h))` for the joint's regular sub-step `h`
    /// (`SubstepGrid`): a segment without events is one whole sub-step.
    grid_rotation: (f64, f64, f64, f64, f64),
    /// Last `(w, dt, sin, cos)` computed by [`Mechanics::rotation`] for another length. A plain field (not a
    /// `Cell`), so the joint is `Sync`; it is part of the joint's flat state, since whether a
    /// pair is reused decides the last bits of the next segment.
    pub(crate) rotation_cache: (f64, f64, f64, f64),
}

/// Motor-side state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct MechState {
    /// Gearbox output angle (motor side of the spring), rad.
    pub theta: f64,
    /// Its velocity, rad/s.
    pub omega: f64,
    /// Whether stiction holds the motor side at rest.
    pub stuck: bool,
}

/// What crossed the boundaries of the motor side during a sub-step.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Flows {
    /// ∫ torque on the load dt, N·m·s.
    pub load_impulse: f64,
    /// Work done by the applied (gear) torque on the motor side, J.
    pub applied_work: f64,
    /// Energy dissipated by motor-side friction, J.
    pub friction_loss: f64,
    /// Energy dissipated by spring damping and hysteresis, J.
    pub spring_loss: f64,
    /// Events the integrator gave up locating (should stay 0).
    pub unresolved_events: u32,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Spring {
    Positive,
    Negative,
    Free,
}

/// Why a segment ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Exit {
    End,
    Boundary,
    VelocityZero,
    BreakAway,
}

impl Mechanics {
    /// The motor side of `p`, its rotations prepared for a regular sub-step of `grid_h` (s).
    pub(crate) fn new(p: &ActuatorParams, grid_h: f64) -> Self {
        let f = &p.friction;
        let j = p.reflected_inertia_kg_m2();
        let w_pos = (p.spring.stiffness_positive_nm_per_rad / j).sqrt();
        let w_neg = (p.spring.stiffness_negative_nm_per_rad / j).sqrt();
        let (sp, cp) = (w_pos * grid_h).sin_cos();
        let (sn, cn) = (w_neg * grid_h).sin_cos();
        Self {
            j,
            k_pos: p.spring.stiffness_positive_nm_per_rad,
            k_neg: p.spring.stiffness_negative_nm_per_rad,
            w_pos,
            w_neg,
            grid_rotation: (grid_h, sp, cp, sn, cn),
            hb: 0.5 * p.gearbox.backlash_rad,
            coulomb: f.coulomb_nm,
            stiction: f.stiction_nm,
            stribeck_v: f.stribeck_velocity_rad_s,
            viscous: f.viscous_nm_s_per_rad,
            damping: p.spring.damping_nm_s_per_rad,
            hysteresis: p.spring.hysteresis_nm,
            friction_on: f.stiction_nm > 0.0 || f.coulomb_nm > 0.0,
            rotation_cache: (0.0, 0.0, 0.0, 1.0),
        }
    }

    /// Motor-side inertia, kg·m².
    pub(crate) fn inertia(&self) -> f64 {
        self.j
    }

    /// Spring twist left after the backlash band, rad, for deflection `u = θ_m − θ_l`.
    pub(crate) fn twist(&self, u: f64) -> f64 {
        if u > self.hb {
            u - self.hb
        } else if u < -self.hb {
            u + self.hb
        } else {
            0.0
        }
    }

    /// Elastic torque the spring passes to the load at deflection `u`, N·m.
    pub(crate) fn spring_torque(&self, u: f64) -> f64 {
        let d = self.twist(u);
        if d > 0.0 {
            self.k_pos * d
        } else {
            self.k_neg * d
        }
    }

    /// Elastic energy at deflection `u`, J.
    pub(crate) fn spring_energy(&self, u: f64) -> f64 {
        let d = self.twist(u);
        let k = if d > 0.0 { self.k_pos } else { self.k_neg };
        0.5 * k * d * d
    }

    /// Torque the load feels at deflection `u` and relative velocity `v_rel`, including spring
    /// damping (hysteresis is an impulse of the integrator and is not part of this snapshot).
    pub(crate) fn transmitted_torque(&self, u: f64, v_rel: f64) -> f64 {
        let d = self.twist(u);
        let damp = if d != 0.0 { self.damping * v_rel } else { 0.0 };
        self.spring_torque(u) + damp
    }

    /// Rate of change of the elastic torque, N·m/s.
    pub(crate) fn spring_torque_rate(&self, u: f64, v_rel: f64) -> f64 {
        let d = self.twist(u);
        if d > 0.0 {
            self.k_pos * v_rel
        } else if d < 0.0 {
            self.k_neg * v_rel
        } else {
            0.0
        }
    }

    /// Advances the motor side by `h` under a constant applied torque `force` (N·m at the joint)
    /// while the load moves from `theta_l0` at constant `omega_l`.
    pub(crate) fn advance(
        &mut self,
        s: &mut MechState,
        h: f64,
        force: f64,
        theta_l0: f64,
        omega_l: f64,
    ) -> Flows {
        let mut flows = Flows::default();
        self.dissipate(s, 0.5 * h, s.theta - theta_l0, omega_l, &mut flows);
        self.exact(s, h, force, theta_l0, omega_l, &mut flows);
        let theta_l1 = theta_l0 + omega_l * h;
        self.dissipate(s, 0.5 * h, s.theta - theta_l1, omega_l, &mut flows);
        flows
    }

    /// Implicit impulses of viscous friction, spring damping and hysteresis over `tau`, at
    /// deflection `u`.
    fn dissipate(&self, s: &mut MechState, tau: f64, u: f64, omega_l: f64, flows: &mut Flows) {
        if s.stuck {
            // Stiction holds the motor: the damper and hysteresis act against the moving load
            // only, and all the work the load puts into them is lost.
            let damping = if self.twist(u) != 0.0 {
                self.damping
            } else {
                0.0
            };
            if (damping > 0.0 || self.hysteresis > 0.0) && omega_l != 0.0 {
                let torque = -(damping * omega_l + self.hysteresis * omega_l.signum());
                flows.load_impulse += torque * tau;
                flows.spring_loss += -torque * omega_l * tau;
            }
            return;
        }
        let j = self.j;
        if self.viscous > 0.0 {
            let v0 = s.omega;
            let v1 = v0 / (1.0 + tau * self.viscous / j);
            s.omega = v1;
            flows.friction_loss += 0.5 * j * (v0 * v0 - v1 * v1);
        }
        // Spring damping only acts while the spring is engaged; inside the backlash band the
        // spring's input end is free.
        let engaged = self.damping > 0.0 && self.twist(u) != 0.0;
        if engaged || self.hysteresis > 0.0 {
            let v0 = s.omega;
            let mut v = v0;
            if engaged {
                let rel = (v - omega_l) / (1.0 + tau * self.damping / j);
                v = omega_l + rel;
            }
            if self.hysteresis > 0.0 {
                let dv = tau * self.hysteresis / j;
                let rel = v - omega_l;
                v = if rel.abs() <= dv {
                    omega_l
                } else {
                    v - rel.signum() * dv
                };
            }
            // The impulse on the motor, J·Δv, is returned to the load with opposite sign.
            let impulse_motor = j * (v - v0);
            flows.load_impulse -= impulse_motor;
            flows.spring_loss += -impulse_motor * (0.5 * (v + v0) - omega_l);
            s.omega = v;
        }
    }

    /// Which spring regime the state is in, breaking ties on the band edges by the direction of
    /// motion (then of acceleration) so an event is never found again at its own start.
    fn regime(&self, u: f64, u_dot: f64, accel_free: f64) -> Spring {
        let tol = 1e-14 * (1.0 + u.abs());
        let dir = if u_dot != 0.0 { u_dot } else { accel_free };
        if u > self.hb + tol {
            Spring::Positive
        } else if u < -self.hb - tol {
            Spring::Negative
        } else if u >= self.hb - tol && self.hb - tol > -self.hb + tol {
            if dir > 0.0 {
                Spring::Positive
            } else {
                Spring::Free
            }
        } else if u <= -self.hb + tol && self.hb - tol > -self.hb + tol {
            if dir < 0.0 {
                Spring::Negative
            } else {
                Spring::Free
            }
        } else if self.hb <= tol {
            // No band: choose the side the motion goes to.
            if dir >= 0.0 {
                Spring::Positive
            } else {
                Spring::Negative
            }
        } else {
            Spring::Free
        }
    }

    /// Stiffness, band offset and natural frequency of a regime.
    fn stiffness_offset(&self, r: Spring) -> (f64, f64, f64) {
        match r {
            Spring::Positive => (self.k_pos, self.hb, self.w_pos),
            Spring::Negative => (self.k_neg, -self.hb, self.w_neg),
            Spring::Free => (0.0, 0.0, 0.0),
        }
    }

    /// The exact conservative step with Coulomb friction and stiction as regimes.
    fn exact(
        &mut self,
        s: &mut MechState,
        h: f64,
        force: f64,
        theta_l0: f64,
        omega_l: f64,
        flows: &mut Flows,
    ) {
        let mut t = 0.0;
        let mut events = 0usize;
        // Set when stiction has just let go, so the threshold torque is not taken for sticking.
        let mut broke_away = false;
        while t < h {
            let rem = h - t;
            let th_l = theta_l0 + omega_l * t;
            let u = s.theta - th_l;
            if events >= MAX_EVENTS {
                // Zeno-like chatter: finish the step without looking for further events.
                flows.unresolved_events += 1;
                let r = self.regime(u, s.omega - omega_l, force);
                let fk = if self.friction_on && !s.stuck {
                    s.omega.signum() * self.kinetic(s.omega)
                } else {
                    0.0
                };
                self.segment(
                    s,
                    r,
                    rem,
                    force,
                    fk,
                    s.omega.signum(),
                    th_l,
                    omega_l,
                    false,
                    flows,
                );
                if s.stuck {
                    s.stuck = false;
                }
                break;
            }
            events += 1;

            if self.friction_on {
                if s.stuck {
                    let (dt, exit) = self.stuck_segment(s, rem, force, th_l, omega_l, flows);
                    t += dt;
                    if exit == Exit::BreakAway {
                        s.stuck = false;
                        broke_away = true;
                    }
                    continue;
                }
                if s.omega == 0.0 && !broke_away {
                    let net = force - self.spring_torque(u);
                    if net.abs() <= self.stiction {
                        s.stuck = true;
                        continue;
                    }
                }
            }
            let dir = if s.omega != 0.0 {
                s.omega.signum()
            } else {
                (force - self.spring_torque(u)).signum()
            };
            let fk = if self.friction_on {
                dir * self.kinetic(s.omega)
            } else {
                0.0
            };
            let r = self.regime(u, s.omega - omega_l, force - fk - self.spring_torque(u));
            let (dt, _exit) = self.segment(
                s,
                r,
                rem,
                force,
                fk,
                dir,
                th_l,
                omega_l,
                self.friction_on,
                flows,
            );
            broke_away = false;
            t += dt;
        }
    }

    /// `sin(w·dt), cos(w·dt)`, reusing the last pair while the segment length repeats (it
    /// almost always does). Any pair from one angle keeps the rotation exact, so reusing it for
    /// a length that differs by 1e-12 only moves the segment's end by as much.
    fn rotation(&mut self, w: f64, dt: f64) -> (f64, f64) {
        let g = self.grid_rotation;
        if dt == g.0 {
            // The same arithmetic as below, done once: the bits do not depend on the cache.
            if w.to_bits() == self.w_pos.to_bits() {
                return (g.1, g.2);
            }
            if w.to_bits() == self.w_neg.to_bits() {
                return (g.3, g.4);
            }
        }
        let c = self.rotation_cache;
        if c.0.to_bits() == w.to_bits() && (c.1 - dt).abs() <= 1e-12 * dt {
            return (c.2, c.3);
        }
        let (sn, cs) = (w * dt).sin_cos();
        self.rotation_cache = (w, dt, sn, cs);
        (sn, cs)
    }

    fn kinetic(&self, omega: f64) -> f64 {
        let r = omega / self.stribeck_v;
        // Past 6 Stribeck velocities the bump is below 1e-15 of itself: skip the exponential.
        if r.abs() > 6.0 {
            return self.coulomb;
        }
        self.coulomb + (self.stiction - self.coulomb) * (-r * r).exp()
    }

    /// One closed-form segment in spring regime `r`, sliding in direction `dir` with friction
    /// torque `fk` (signed, opposing the motion). Returns its duration and why it ended.
    #[allow(clippy::too_many_arguments)]
    fn segment(
        &mut self,
        s: &mut MechState,
        r: Spring,
        rem: f64,
        force: f64,
        fk: f64,
        dir: f64,
        th_l: f64,
        omega_l: f64,
        stop_at_rest: bool,
        flows: &mut Flows,
    ) -> (f64, Exit) {
        let f_eff = force - fk;
        let u0 = s.theta - th_l;
        let ud0 = s.omega - omega_l;
        let (k, c, w) = self.stiffness_offset(r);
        let mut exit = Exit::End;
        let mut dt = rem;
        let theta0 = s.theta;
        let (u1, ud1, impulse);
        if r == Spring::Free {
            let a = f_eff / self.j;
            if self.hb > 0.0 {
                if let Some(tb) = quadratic_crossing(u0, ud0, a, self.hb, 1.0, dt) {
                    dt = tb;
                    exit = Exit::Boundary;
                }
                if let Some(tb) = quadratic_crossing(u0, ud0, a, -self.hb, -1.0, dt) {
                    dt = tb;
                    exit = Exit::Boundary;
                }
            }
            if stop_at_rest && a * dir < 0.0 {
                let tv = -s.omega / a;
                if tv > T_TINY && tv < dt {
                    dt = tv;
                    exit = Exit::VelocityZero;
                }
            }
            u1 = u0 + ud0 * dt + 0.5 * a * dt * dt;
            ud1 = ud0 + a * dt;
            impulse = 0.0;
        } else {
            let u_eq = c + f_eff / k;
            let e0 = u0 - u_eq;
            // Leaving the engaged side: u returns to c, moving outward.
            let out_dir = if r == Spring::Positive { -1.0 } else { 1.0 };
            if let Some(tb) = sinusoid_crossing(e0, ud0 / w, w, c - u_eq, out_dir, dt) {
                dt = tb;
                exit = Exit::Boundary;
            }
            if stop_at_rest {
                // v = ω_l + ė = 0 with ė = ud0·cos − e0·w·sin, crossing against the motion.
                if let Some(tv) = sinusoid_crossing(ud0, -e0 * w, w, -omega_l, -dir, dt) {
                    dt = tv;
                    exit = Exit::VelocityZero;
                }
            }
            let (sn, cs) = self.rotation(w, dt);
            let e1 = e0 * cs + ud0 / w * sn;
            u1 = u_eq + e1;
            ud1 = ud0 * cs - e0 * w * sn;
            // ∫ k(u − c) dt = k ∫ e dt + (f_eff) t.
            let int_e = e0 * sn / w + ud0 * (1.0 - cs) / (w * w);
            impulse = k * int_e + f_eff * dt;
        }
        let th_l1 = th_l + omega_l * dt;
        s.theta = th_l1 + u1;
        s.omega = omega_l + ud1;
        match exit {
            Exit::Boundary => {
                // Land exactly on the band edge so the next regime starts clean.
                let edge = if u1 > 0.0 { self.hb } else { -self.hb };
                s.theta = th_l1 + edge;
            }
            Exit::VelocityZero => s.omega = 0.0,
            _ => {}
        }
        let dtheta = s.theta - theta0;
        flows.load_impulse += impulse;
        flows.applied_work += force * dtheta;
        flows.friction_loss += fk * dtheta;
        (dt, exit)
    }

    /// Rest under stiction while the load moves; ends when the net torque exceeds `Fs`.
    fn stuck_segment(
        &self,
        s: &mut MechState,
        rem: f64,
        force: f64,
        th_l: f64,
        omega_l: f64,
        flows: &mut Flows,
    ) -> (f64, Exit) {
        s.omega = 0.0;
        let u0 = s.theta - th_l;
        let r = self.regime(u0, -omega_l, 0.0);
        let (k, c, _) = self.stiffness_offset(r);
        // u(t) = u0 − ω_l t; spring torque k(u − c); net torque on the motor force − k(u − c).
        let mut dt = rem;
        let mut exit = Exit::End;
        if r == Spring::Free {
            if force.abs() > self.stiction {
                return (0.0, Exit::BreakAway);
            }
            if omega_l != 0.0 {
                let edge = if omega_l < 0.0 { self.hb } else { -self.hb };
                let tb = (u0 - edge) / omega_l;
                if tb >= 0.0 && tb < dt {
                    dt = tb.max(0.0);
                    exit = Exit::Boundary;
                }
            }
        } else {
            let net0 = force - k * (u0 - c);
            if net0.abs() > self.stiction {
                return (0.0, Exit::BreakAway);
            }
            let slope = k * omega_l;
            if slope != 0.0 {
                let target = if slope > 0.0 {
                    self.stiction
                } else {
                    -self.stiction
                };
                let tb = (target - net0) / slope;
                if tb < dt {
                    dt = tb.max(0.0);
                    exit = Exit::BreakAway;
                }
            }
            if omega_l != 0.0 {
                // Leaving the engaged side towards the band.
                let toward_band = (r == Spring::Positive && omega_l > 0.0)
                    || (r == Spring::Negative && omega_l < 0.0);
                if toward_band {
                    let tb = (u0 - c) / omega_l;
                    if tb >= 0.0 && tb < dt {
                        dt = tb;
                        exit = Exit::Boundary;
                    }
                }
            }
            flows.load_impulse += k * ((u0 - c) * dt - 0.5 * omega_l * dt * dt);
        }
        (dt, exit)
    }
}

/// Smallest `t` in `(T_TINY, t_max)` with `a·cos(wt) + b·sin(wt) = c` crossed in direction
/// `dir` (+1 rising, −1 falling).
fn sinusoid_crossing(a: f64, b: f64, w: f64, c: f64, dir: f64, t_max: f64) -> Option<f64> {
    let r2 = a * a + b * b;
    if r2 == 0.0 || c * c >= r2 {
        return None;
    }
    // |f'| ≤ r·w, so f cannot reach c within t_max if it starts further away than r·w·t_max.
    // This rejects almost every call without any trigonometry.
    let r = r2.sqrt();
    if (a - c).abs() > r * w * t_max {
        return None;
    }
    let phi = b.atan2(a);
    let alpha = (c / r).acos();
    // f = r·cos(wt − φ); f' = −r·w·sin(wt − φ): falling where wt − φ = +α, rising at −α.
    let target = if dir < 0.0 { phi + alpha } else { phi - alpha };
    let period = std::f64::consts::TAU / w;
    let mut t = target.rem_euclid(std::f64::consts::TAU) / w;
    if t <= T_TINY {
        t += period;
    }
    (t < t_max).then_some(t)
}

/// Smallest `t` in `(T_TINY, t_max)` where `u0 + v·t + a·t²/2` reaches `target` moving in
/// direction `dir`.
fn quadratic_crossing(u0: f64, v: f64, a: f64, target: f64, dir: f64, t_max: f64) -> Option<f64> {
    let c = u0 - target;
    let mut best: Option<f64> = None;
    let mut consider = |t: f64| {
        if t > T_TINY && t < t_max && (v + a * t) * dir > 0.0 && best.is_none_or(|b| t < b) {
            best = Some(t);
        }
    };
    if a == 0.0 {
        if v != 0.0 {
            consider(-c / v);
        }
    } else {
        let disc = v * v - 2.0 * a * c;
        if disc >= 0.0 {
            let sq = disc.sqrt();
            // Numerically stable pair of roots of (a/2)t² + v t + c = 0.
            let q = -0.5 * (v + v.signum() * sq) * 2.0;
            if q != 0.0 {
                consider(q / a);
                consider(2.0 * c / q);
            } else {
                consider((-v + sq) / a);
                consider((-v - sq) / a);
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sinusoid_root_directions() {
        // cos(t) = 0.5 falls at t = π/3 and rises at t = 5π/3.
        let f = sinusoid_crossing(1.0, 0.0, 1.0, 0.5, -1.0, 10.0).unwrap_or(f64::NAN);
        assert!((f - std::f64::consts::FRAC_PI_3).abs() < 1e-12);
        let r = sinusoid_crossing(1.0, 0.0, 1.0, 0.5, 1.0, 10.0).unwrap_or(f64::NAN);
        assert!((r - 5.0 * std::f64::consts::FRAC_PI_3).abs() < 1e-12);
        assert!(sinusoid_crossing(1.0, 0.0, 1.0, 1.5, 1.0, 10.0).is_none());
    }

    #[test]
    fn quadratic_root_directions() {
        // u = t² − 1 reaches 0 rising at t = 1.
        let t = quadratic_crossing(-1.0, 0.0, 2.0, 0.0, 1.0, 10.0).unwrap_or(f64::NAN);
        assert!((t - 1.0).abs() < 1e-12);
        assert!(quadratic_crossing(-1.0, 0.0, 2.0, 0.0, -1.0, 10.0).is_none());
        // Linear: u = 2 − t reaches 0 falling at t = 2.
        let t = quadratic_crossing(2.0, -1.0, 0.0, 0.0, -1.0, 10.0).unwrap_or(f64::NAN);
        assert!((t - 2.0).abs() < 1e-12);
    }
}
