//! The steppable SEA joint: what a physics engine embeds.
//!
//! An engine calls [`SeaJoint::step`] once per physics step with the step length and the load's
//! angle and velocity; the joint returns the mean torque it applied to the load over that step.
//! Inside, time is split at the controller's own ticks (`k / rate_hz`), at the moment a delayed
//! output takes effect, and at `integrator.max_substep_s`; the engine's `dt` never moves a tick.
//! The load is taken to move linearly across the call.

mod command;
mod controller;
mod electrics;
mod energy;
mod events;
mod grid;
pub(crate) mod mechanics;
mod sensors;
pub(crate) mod state;

pub use command::Command;
pub use controller::ControllerTelemetry;
pub use energy::EnergyLedger;
pub use events::{JointEvents, JointStats, LimitMonitor};
pub use sensors::SensorReading;
pub use state::StateError;

use crate::coupling::CouplingMemory;
use crate::error::ParamError;
use crate::params::{ActuatorParams, DriveMode};
use controller::Controller;
use electrics::{drive_command, DriveCommand, DriveOutput, Winding};
use grid::SubstepGrid;
use mechanics::{MechState, Mechanics};
use sensors::Sensors;

/// Time closer than this to an event counts as at the event, s: far below any real step, far
/// above the round-off of summing a million engine steps.
const TIME_EPS: f64 = 1e-9;

/// A bad argument to [`SeaJoint::step`] or a command.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StepError {
    /// `dt` not finite or not positive.
    #[error("step length dt = {0} s must be finite and > 0")]
    BadStep(f64),
    /// A load angle or velocity that is not finite.
    #[error("load state is not finite: angle {angle_rad} rad, velocity {velocity_rad_s} rad/s")]
    BadLoadState {
        /// The angle given, rad.
        angle_rad: f64,
        /// The velocity given, rad/s.
        velocity_rad_s: f64,
    },
    /// A command with a non-finite number.
    #[error("command has a non-finite value: {0:?}")]
    BadCommand(Command),
    /// A reset value that is not finite.
    #[error("reset value {field} = {value} must be finite")]
    BadReset {
        /// The value's name (a field of [`JointReset`], or `torque_nm`).
        field: &'static str,
        /// The value given.
        value: f64,
    },
}

/// The drive's output before the controller's first tick: no current, or no voltage.
fn idle_drive(params: &ActuatorParams) -> DriveCommand {
    let idle = DriveCommand {
        output: DriveOutput::Current(0.0),
        voltage_saturated: false,
        duty: 0.0,
    };
    match params.motor.drive {
        DriveMode::IdealCurrent => idle,
        DriveMode::VoltageFeedforward { .. } => DriveCommand {
            output: DriveOutput::Voltage(0.0),
            ..idle
        },
    }
}

/// The state [`SeaJoint::reset_to`] puts a joint in.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct JointReset {
    /// Load angle, rad.
    pub load_angle_rad: f64,
    /// Load velocity, rad/s.
    pub load_velocity_rad_s: f64,
    /// Deflection `θ_m − θ_l`, backlash band included, rad.
    pub deflection_rad: f64,
    /// Motor-side velocity at the joint, rad/s.
    pub motor_velocity_rad_s: f64,
}

/// A series elastic actuator joint with its embedded controller.
///
/// `Clone + Send + Sync`: a host may copy a joint, step joints of a bank on several threads,
/// and save and restore one through its flat state ([`SeaJoint::write_state`]).
#[derive(Debug, Clone)]
pub struct SeaJoint {
    params: ActuatorParams,
    /// Seed of the sensor noise, re-applied by every reset.
    seed: u64,
    /// Digest of `params`, which a flat state carries so it is never read into another actuator.
    fingerprint: u64,
    mech: Mechanics,
    state: MechState,
    winding: Winding,
    sensors: Sensors,
    controller: Controller,
    command: Command,
    period: f64,
    /// Where the sub-steps of a controller period end.
    grid: SubstepGrid,
    ratio: f64,
    torque_per_amp: f64,
    time_s: f64,
    next_tick: u64,
    drive: DriveCommand,
    pending: Option<(f64, DriveCommand)>,
    desired_current: f64,
    load_angle: f64,
    load_velocity: f64,
    energy: EnergyLedger,
    initial_stored_j: f64,
    events: JointEvents,
    stats: JointStats,
    /// What the coupled step keeps between steps ([`crate::coupling`]).
    coupling: CouplingMemory,
    /// Set by a new command or a reset: the coupling's copy of the mechanics is taken afresh at
    /// the next coupled step. (This reproduces, bit for bit, the rapier adapter before the
    /// coupling became a module, which re-copied it whenever the joint was handed out mutably.)
    coupling_stale: bool,
}

impl SeaJoint {
    /// Builds a joint at rest with zero spring twist and the load at angle 0; its sensor noise
    /// is seeded from `params.sensors.seed`.
    pub fn new(params: ActuatorParams) -> Result<Self, ParamError> {
        let seed = params.sensors.seed;
        Self::with_seed(params, seed)
    }

    /// [`SeaJoint::new`] with the sensor noise seeded from `seed` instead: give each joint of a
    /// bank its own seed, or they all see the same noise.
    pub fn with_seed(params: ActuatorParams, seed: u64) -> Result<Self, ParamError> {
        params.validate()?;
        let grid = SubstepGrid::new(&params);
        let mech = Mechanics::new(&params, grid.h);
        let winding = Winding::new(&params.motor, grid.h);
        let sensors = Sensors::new(
            &params.sensors,
            seed,
            params.gearbox.ratio,
            0.0,
            0.0,
            grid.h,
        );
        let controller = Controller::new(&params, 0.0);
        let idle = idle_drive(&params);
        Ok(Self {
            seed,
            fingerprint: state::fingerprint(&params),
            coupling: CouplingMemory::new(mech.clone()),
            coupling_stale: false,
            period: params.controller.period_s(),
            grid,
            ratio: params.gearbox.ratio,
            torque_per_amp: params.gearbox.ratio * params.motor.torque_constant_nm_per_a,
            mech,
            state: MechState {
                theta: 0.0,
                omega: 0.0,
                stuck: false,
            },
            winding,
            sensors,
            controller,
            command: Command::Off,
            time_s: 0.0,
            next_tick: 0,
            drive: idle,
            pending: None,
            desired_current: 0.0,
            load_angle: 0.0,
            load_velocity: 0.0,
            energy: EnergyLedger::default(),
            initial_stored_j: 0.0,
            events: JointEvents::default(),
            stats: JointStats::default(),
            params,
        })
    }

    /// Places the load at `load_angle_rad` moving at `load_velocity_rad_s`, and the motor side
    /// at `load_angle_rad + deflection_rad` moving at `motor_velocity_rad_s`. Resets the
    /// sensors' filters to the new torque and re-seeds their noise from [`SeaJoint::seed`], and
    /// resets the controller, the clock, the ledger and the events. The command is kept.
    pub fn reset(
        &mut self,
        load_angle_rad: f64,
        load_velocity_rad_s: f64,
        deflection_rad: f64,
        motor_velocity_rad_s: f64,
    ) -> Result<(), StepError> {
        self.reset_to(
            &JointReset {
                load_angle_rad,
                load_velocity_rad_s,
                deflection_rad,
                motor_velocity_rad_s,
            },
            None,
        )
    }

    /// [`SeaJoint::reset`] from a named state; `seed`, if given, becomes the joint's noise seed.
    /// The joint then continues exactly as a new one reset to the same state would, coupled
    /// steps included (the coupling's learnt slope is forgotten too).
    pub fn reset_to(&mut self, to: &JointReset, seed: Option<u64>) -> Result<(), StepError> {
        if !(to.load_angle_rad.is_finite() && to.load_velocity_rad_s.is_finite()) {
            return Err(StepError::BadLoadState {
                angle_rad: to.load_angle_rad,
                velocity_rad_s: to.load_velocity_rad_s,
            });
        }
        for (field, value) in [
            ("deflection_rad", to.deflection_rad),
            ("motor_velocity_rad_s", to.motor_velocity_rad_s),
        ] {
            if !value.is_finite() {
                return Err(StepError::BadReset { field, value });
            }
        }
        if let Some(seed) = seed {
            self.seed = seed;
        }
        let theta = to.load_angle_rad + to.deflection_rad;
        self.state = MechState {
            theta,
            omega: to.motor_velocity_rad_s,
            stuck: false,
        };
        self.load_angle = to.load_angle_rad;
        self.load_velocity = to.load_velocity_rad_s;
        let torque = self.load_torque_nm();
        let h = self.grid.h;
        self.sensors = Sensors::new(
            &self.params.sensors,
            self.seed,
            self.ratio,
            torque,
            theta,
            h,
        );
        self.controller = Controller::new(&self.params, theta);
        self.winding = Winding::new(&self.params.motor, h);
        // What a new joint starts with, so a reset joint replays a fresh one bit for bit.
        self.mech = Mechanics::new(&self.params, h);
        self.coupling = CouplingMemory::new(self.mech.clone());
        self.drive = idle_drive(&self.params);
        self.desired_current = 0.0;
        self.time_s = 0.0;
        self.next_tick = 0;
        self.pending = None;
        self.energy = EnergyLedger::default();
        self.events = JointEvents::default();
        self.stats = JointStats::default();
        self.initial_stored_j = self.stored_energy_j();
        self.coupling_stale = true;
        Ok(())
    }

    /// Resets the joint at rest with the load at `load_angle_rad` and the spring twisted to
    /// hold `torque_nm` on it (the twist of that torque's direction's stiffness, plus half the
    /// backlash band taken up on that side): the start of a joint that holds a load against
    /// gravity. The winding current is zero until the controller's first tick.
    pub fn reset_holding(&mut self, load_angle_rad: f64, torque_nm: f64) -> Result<(), StepError> {
        if !torque_nm.is_finite() {
            return Err(StepError::BadReset {
                field: "torque_nm",
                value: torque_nm,
            });
        }
        let p = &self.params;
        let k = if torque_nm >= 0.0 {
            p.spring.stiffness_positive_nm_per_rad
        } else {
            p.spring.stiffness_negative_nm_per_rad
        };
        let band = 0.5 * p.gearbox.backlash_rad * torque_nm.signum();
        let deflection = if torque_nm == 0.0 {
            0.0
        } else {
            torque_nm / k + band
        };
        self.reset(load_angle_rad, 0.0, deflection, 0.0)
    }

    /// The seed of the sensor noise (applied at construction and at every reset).
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Replaces the command; it takes effect at the next controller tick.
    ///
    /// A command different from the present one also has the next coupled step
    /// ([`crate::coupling`]) take a fresh copy of the joint's mechanics for its prediction (as a
    /// reset does); that copy's cache decides only the last bits of a coupled step. Setting the
    /// same command again changes nothing, so a host that sets it every step gets the same bits
    /// as one that sets it once.
    pub fn set_command(&mut self, command: Command) -> Result<(), StepError> {
        if !command.is_finite() {
            return Err(StepError::BadCommand(command));
        }
        if command != self.command {
            self.command = command;
            self.coupling_stale = true;
        }
        Ok(())
    }

    /// Advances the joint by `dt` while the load moves from `load_angle_rad` at
    /// `load_velocity_rad_s`. Returns the mean torque the actuator applied to the load over the
    /// step, N·m (positive along the joint axis).
    pub fn step(
        &mut self,
        dt: f64,
        load_angle_rad: f64,
        load_velocity_rad_s: f64,
    ) -> Result<f64, StepError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(StepError::BadStep(dt));
        }
        if !(load_angle_rad.is_finite() && load_velocity_rad_s.is_finite()) {
            return Err(StepError::BadLoadState {
                angle_rad: load_angle_rad,
                velocity_rad_s: load_velocity_rad_s,
            });
        }
        // The engine's load angle rarely equals the linear prediction of the last call; the jump
        // moves the spring's end, and the energy it stores or frees is work the load did.
        if load_angle_rad - self.load_angle != 0.0 {
            let before = self.mech.spring_energy(self.state.theta - self.load_angle);
            let after = self.mech.spring_energy(self.state.theta - load_angle_rad);
            self.energy.load_work_j -= after - before;
            self.load_angle = load_angle_rad;
        }
        let t_start = self.time_s;
        let t_end = t_start + dt;
        let mut impulse = 0.0;
        loop {
            // A tick on the boundary between two calls belongs to the later call, which brings
            // the engine's newer load state; deciding this the same way for every dt is what
            // keeps runs with different engine steps identical.
            if self.time_s >= t_end - TIME_EPS {
                break;
            }
            let tick_time = self.next_tick as f64 * self.period;
            if tick_time <= self.time_s + TIME_EPS {
                self.time_s = self.time_s.max(tick_time);
                let local = self.time_s - t_start;
                self.run_tick(
                    load_angle_rad + load_velocity_rad_s * local,
                    load_velocity_rad_s,
                );
                continue;
            }
            if let Some((at, cmd)) = self.pending {
                if at <= self.time_s + TIME_EPS {
                    self.drive = cmd;
                    self.pending = None;
                    continue;
                }
            }
            // The end of the grid cell we are in (`SubstepGrid`); the first tick runs at t = 0,
            // so there is always a last tick here.
            let last_tick = tick_time - self.period;
            let (cell_end, on_grid) =
                self.grid
                    .cell_end(self.time_s - last_tick, self.period, TIME_EPS);
            let mut target = if cell_end >= self.period {
                tick_time
            } else {
                last_tick + cell_end
            };
            let mut whole_cell = on_grid;
            if let Some((at, _)) = self.pending {
                if at < target - TIME_EPS {
                    target = at;
                    whole_cell = false;
                }
            }
            // Land exactly on the step's end, never a hair short of it; within `TIME_EPS` of
            // the cell's end it still is the whole cell.
            if t_end <= target + TIME_EPS {
                if t_end < target - TIME_EPS {
                    whole_cell = false;
                }
                target = t_end;
            }
            let h = if whole_cell {
                self.grid.h
            } else {
                target - self.time_s
            };
            let local = self.time_s - t_start;
            impulse += self.substep(
                h,
                load_angle_rad + load_velocity_rad_s * local,
                load_velocity_rad_s,
            );
            self.time_s = target;
        }
        self.time_s = t_end;
        self.load_angle = load_angle_rad + load_velocity_rad_s * (self.time_s - t_start);
        self.load_velocity = load_velocity_rad_s;
        Ok(impulse / dt)
    }

    fn run_tick(&mut self, load_angle: f64, load_velocity: f64) {
        let t = self.next_tick as f64 * self.period;
        let u = self.state.theta - load_angle;
        let v_rel = self.state.omega - load_velocity;
        let true_torque = self.mech.transmitted_torque(u, v_rel);
        let true_rate = self.mech.spring_torque_rate(u, v_rel);
        let reading = self.sensors.read(true_torque, true_rate, self.state.theta);
        let (i_des, request_ratio) =
            self.controller
                .tick(self.next_tick, t, &reading, &self.command);
        self.desired_current = i_des;
        let omega_rotor_est = self.controller.telemetry.motor_velocity_estimate_rad_s * self.ratio;
        let (cmd, feedforward_v) = drive_command(&self.params.motor, i_des, omega_rotor_est);
        self.controller.telemetry.pwm_duty = cmd.duty;
        // The request is held until the next tick: its crossing is read from the telemetry at
        // each sub-step, its peak (the same all the while) is noted now (see `JointEvents`).
        self.events.current_saturation.note_peak(request_ratio, t);
        let supply = self.params.motor.supply_voltage_v;
        let (v_demanded, v_sat) = match feedforward_v {
            Some(v) => (v, cmd.voltage_saturated),
            None => {
                let v = self
                    .winding
                    .voltage_for(i_des, self.state.omega * self.ratio);
                (v, v.abs() > supply)
            }
        };
        self.events.voltage_saturation.observe_crossing(
            v_demanded.abs() / supply,
            v_sat,
            t,
            self.period,
        );
        let delay = self.params.controller.computation_delay_s;
        if delay > 0.0 {
            self.pending = Some((t + delay, cmd));
        } else {
            self.drive = cmd;
        }
        self.next_tick += 1;
    }

    /// Gear-mesh factor on the electromagnetic torque for power `p` (W) flowing from the motor
    /// into the joint: `η_fwd` when motoring, `1/η_back` when back-driven, blended through 1.
    fn efficiency_factor(&self, p: f64) -> f64 {
        let g = &self.params.gearbox;
        let x = p.abs() / g.efficiency_blend_power_w;
        // tanh(20) = 1 − 8e-18: the blend is complete.
        let sigma = if x > 20.0 { 1.0 } else { x.tanh() };
        if p >= 0.0 {
            1.0 - (1.0 - g.forward_efficiency) * sigma
        } else {
            1.0 + (1.0 / g.backdrive_efficiency - 1.0) * sigma
        }
    }

    fn substep(&mut self, h: f64, theta_l0: f64, omega_l: f64) -> f64 {
        let omega_rotor = self.state.omega * self.ratio;
        let wstep = match self.drive.output {
            DriveOutput::Current(i) => self.winding.drive_current(i, omega_rotor, h),
            DriveOutput::Voltage(v) => self.winding.drive_voltage(v, omega_rotor, h),
        };
        let t_em = self.torque_per_amp * wstep.mean_current_a;
        let before = self.state;
        let mut g = self.efficiency_factor(t_em * self.state.omega);
        let mut flows = self
            .mech
            .advance(&mut self.state, h, t_em * g, theta_l0, omega_l);
        let mut dtheta = self.state.theta - before.theta;
        if t_em * (1.0 - g) * dtheta < 0.0 {
            // The motion reversed within the sub-step against the assumed power direction: no
            // mesh loss can be attributed consistently, so take none rather than a negative one.
            self.state = before;
            g = 1.0;
            flows = self
                .mech
                .advance(&mut self.state, h, t_em, theta_l0, omega_l);
            dtheta = self.state.theta - before.theta;
        }
        let e = &mut self.energy;
        e.electrical_input_j += wstep.electrical_input_j;
        e.winding_loss_j += wstep.winding_loss_j;
        e.motor_work_j += t_em * dtheta;
        e.gearbox_loss_j += t_em * (1.0 - g) * dtheta;
        e.friction_loss_j += flows.friction_loss;
        e.spring_loss_j += flows.spring_loss;
        e.load_work_j += omega_l * flows.load_impulse;

        let t_end = self.time_s + h;
        let u = self.state.theta - (theta_l0 + omega_l * h);
        let transmitted = self.mech.transmitted_torque(u, self.state.omega - omega_l);
        self.sensors.advance(transmitted, h);
        let twist = self.mech.twist(u);
        let p = &self.params;
        self.events
            .spring_yield
            .observe(twist.abs() / p.spring.yield_angle_rad, t_end, h);
        self.events.gearbox_overload.observe(
            transmitted.abs() / p.gearbox.intermittent_torque_nm,
            t_end,
            h,
        );
        self.events.gearbox_continuous.observe(
            transmitted.abs() / p.gearbox.continuous_torque_nm,
            t_end,
            h,
        );
        // The winding current only with a voltage drive: a current drive's is the clamped
        // request, whose ratio the last tick noted.
        let winding_ratio = match self.drive.output {
            DriveOutput::Voltage(_) => self.winding.current_a.abs() / p.motor.current_limit_a,
            DriveOutput::Current(_) => 0.0,
        };
        self.events.current_saturation.observe_crossing(
            winding_ratio,
            self.controller.telemetry.current_limited || winding_ratio > 1.0,
            t_end,
            h,
        );
        let s = &mut self.stats;
        s.peak_spring_twist_rad = s.peak_spring_twist_rad.max(twist.abs());
        s.peak_gearbox_torque_nm = s.peak_gearbox_torque_nm.max(transmitted.abs());
        s.peak_current_a = s.peak_current_a.max(self.winding.current_a.abs());
        s.gearbox_torque_sq_integral += transmitted * transmitted * h;
        s.time_s += h;
        s.unresolved_events += u64::from(flows.unresolved_events);
        flows.load_impulse
    }

    /// The motor side's state now.
    pub(crate) fn mech_state(&self) -> MechState {
        self.state
    }

    /// The coupled step's memory of this joint.
    pub(crate) fn coupling_memory(&self) -> &CouplingMemory {
        &self.coupling
    }

    /// The coupled step's memory of this joint, mutably.
    pub(crate) fn coupling_memory_mut(&mut self) -> &mut CouplingMemory {
        &mut self.coupling
    }

    /// Takes the coupling's copy of the mechanics afresh if a command or reset came since the
    /// last coupled step (see the `coupling_stale` field).
    pub(crate) fn sync_coupling_model(&mut self) {
        if self.coupling_stale {
            self.coupling.mech = self.mech.clone();
            self.coupling_stale = false;
        }
    }

    /// Forgets the slope the coupled step learnt at the last step ([`crate::coupling`]); the
    /// next coupled step estimates it afresh by a finite difference. Only the cost of that step
    /// and the last bits of its result depend on it.
    pub fn forget_coupling_history(&mut self) {
        self.coupling.slope = None;
    }

    /// Torque the gear train puts on the motor side at the joint with the present winding
    /// current, after the mesh efficiency for the present direction of power, N·m.
    pub(crate) fn gear_torque_nm(&self) -> f64 {
        let t_em = self.torque_per_amp * self.winding.current_a;
        t_em * self.efficiency_factor(t_em * self.state.omega)
    }

    /// The parameters this joint was built with.
    pub fn params(&self) -> &ActuatorParams {
        &self.params
    }

    /// The command in force.
    pub fn command(&self) -> Command {
        self.command
    }

    /// Time since the last reset, s.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Number of controller ticks run since the last reset.
    pub fn ticks(&self) -> u64 {
        self.next_tick
    }

    /// Motor-side angle at the joint (gearbox output), rad.
    pub fn motor_angle_rad(&self) -> f64 {
        self.state.theta
    }

    /// Motor-side velocity at the joint, rad/s.
    pub fn motor_velocity_rad_s(&self) -> f64 {
        self.state.omega
    }

    /// Whether stiction holds the motor side.
    pub fn is_stuck(&self) -> bool {
        self.state.stuck
    }

    /// Deflection `θ_m − θ_l` including the backlash band, rad.
    pub fn deflection_rad(&self) -> f64 {
        self.state.theta - self.load_angle
    }

    /// Spring twist (deflection less the backlash band), rad.
    pub fn spring_twist_rad(&self) -> f64 {
        self.mech.twist(self.deflection_rad())
    }

    /// Torque the actuator applies to the load now (spring and its damping), N·m.
    pub fn load_torque_nm(&self) -> f64 {
        self.mech
            .transmitted_torque(self.deflection_rad(), self.state.omega - self.load_velocity)
    }

    /// Winding current, A.
    pub fn current_a(&self) -> f64 {
        self.winding.current_a
    }

    /// Motor-side kinetic energy, J.
    pub fn kinetic_energy_j(&self) -> f64 {
        0.5 * self.mech.inertia() * self.state.omega * self.state.omega
    }

    /// Elastic energy in the spring, J.
    pub fn spring_energy_j(&self) -> f64 {
        self.mech.spring_energy(self.deflection_rad())
    }

    /// Magnetic energy in the winding, J.
    pub fn magnetic_energy_j(&self) -> f64 {
        self.winding.magnetic_energy_j()
    }

    /// Kinetic plus spring energy, J.
    pub fn stored_energy_j(&self) -> f64 {
        self.kinetic_energy_j() + self.spring_energy_j()
    }

    /// Cumulative energy flows since the last reset.
    pub fn energy(&self) -> &EnergyLedger {
        &self.energy
    }

    /// Mechanical balance `motor_work − Δstored − losses − load_work`, J; zero up to round-off
    /// (see [`EnergyLedger`]).
    pub fn mechanical_residual_j(&self) -> f64 {
        let e = &self.energy;
        e.motor_work_j
            - (self.stored_energy_j() - self.initial_stored_j)
            - e.gearbox_loss_j
            - e.friction_loss_j
            - e.spring_loss_j
            - e.load_work_j
    }

    /// Limit monitors.
    pub fn events(&self) -> &JointEvents {
        &self.events
    }

    /// Running statistics.
    pub fn stats(&self) -> &JointStats {
        &self.stats
    }

    /// What the controller computed at its last tick.
    pub fn telemetry(&self) -> &ControllerTelemetry {
        &self.controller.telemetry
    }

    /// The current the controller last asked for, A.
    pub fn desired_current_a(&self) -> f64 {
        self.desired_current
    }
}
