//! What the joint's embedded controller is told to do: the tagged [`SeaCommand`] struct, and one
//! setter per mode for callers who prefer plain arguments.

use sea_core::Command;

use crate::error::{guard, FfiError, SeaStatus};
use crate::ffi;
use crate::joint::{read_joint, SeaJoint};

/// The mode of a `SeaCommand` (the value of its `kind` field).
#[repr(u32)]
#[allow(non_camel_case_types)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeaCommandKind {
    /// Motor unpowered (zero current command). No field is used.
    SEA_COMMAND_OFF = 0,
    /// Open-loop motor torque at the joint, bypassing the torque servo (the current limit and
    /// the drive still apply). Uses `torque_nm`.
    SEA_COMMAND_MOTOR_TORQUE = 1,
    /// Closed-loop torque on the load. Uses `torque_nm`.
    SEA_COMMAND_TORQUE = 2,
    /// Virtual spring and damper over the torque servo:
    /// `T = -K (q - equilibrium) - B qd + bias`. Uses `stiffness_nm_per_rad`,
    /// `damping_nm_s_per_rad`, `equilibrium_rad`, `bias_nm`.
    SEA_COMMAND_IMPEDANCE = 3,
    /// Load angle by the outer position loop over the servo. Uses `target_rad`,
    /// `velocity_rad_s`, `feedforward_nm`.
    SEA_COMMAND_POSITION = 4,
}

/// A command to the joint's controller, held until replaced; it takes effect at the next
/// controller tick. `kind` says which fields are used (see `SeaCommandKind`); the others are
/// ignored by `sea_joint_set_command` and zero in what `sea_joint_get_command` writes.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SeaCommand {
    /// The mode: one of the `SeaCommandKind` values.
    pub kind: u32,
    /// MOTOR_TORQUE: motor torque at the joint, N·m. TORQUE: desired torque on the load, N·m.
    pub torque_nm: f64,
    /// IMPEDANCE: virtual stiffness `K`, N·m/rad.
    pub stiffness_nm_per_rad: f64,
    /// IMPEDANCE: virtual damping `B`, N·m·s/rad.
    pub damping_nm_s_per_rad: f64,
    /// IMPEDANCE: equilibrium load angle, rad.
    pub equilibrium_rad: f64,
    /// IMPEDANCE: torque offset, N·m.
    pub bias_nm: f64,
    /// POSITION: target load angle, rad.
    pub target_rad: f64,
    /// POSITION: target load velocity, rad/s.
    pub velocity_rad_s: f64,
    /// POSITION: torque feed-forward (gravity compensation, say), N·m.
    pub feedforward_nm: f64,
}

impl SeaCommand {
    /// The Rust command this describes.
    pub fn to_command(&self) -> Result<Command, String> {
        const OFF: u32 = SeaCommandKind::SEA_COMMAND_OFF as u32;
        const MOTOR: u32 = SeaCommandKind::SEA_COMMAND_MOTOR_TORQUE as u32;
        const TORQUE: u32 = SeaCommandKind::SEA_COMMAND_TORQUE as u32;
        const IMPEDANCE: u32 = SeaCommandKind::SEA_COMMAND_IMPEDANCE as u32;
        const POSITION: u32 = SeaCommandKind::SEA_COMMAND_POSITION as u32;
        Ok(match self.kind {
            OFF => Command::Off,
            MOTOR => Command::MotorTorque {
                torque_nm: self.torque_nm,
            },
            TORQUE => Command::Torque {
                torque_nm: self.torque_nm,
            },
            IMPEDANCE => Command::Impedance {
                stiffness_nm_per_rad: self.stiffness_nm_per_rad,
                damping_nm_s_per_rad: self.damping_nm_s_per_rad,
                equilibrium_rad: self.equilibrium_rad,
                bias_nm: self.bias_nm,
            },
            POSITION => Command::Position {
                target_rad: self.target_rad,
                velocity_rad_s: self.velocity_rad_s,
                feedforward_nm: self.feedforward_nm,
            },
            other => {
                return Err(format!(
                    "unknown command kind {other} (expected 0..=4, see SeaCommandKind)"
                ))
            }
        })
    }

    /// The C form of a Rust command.
    pub fn from_command(command: Command) -> Self {
        let kind = |k: SeaCommandKind| k as u32;
        match command {
            Command::Off => Self {
                kind: kind(SeaCommandKind::SEA_COMMAND_OFF),
                ..Self::default()
            },
            Command::MotorTorque { torque_nm } => Self {
                kind: kind(SeaCommandKind::SEA_COMMAND_MOTOR_TORQUE),
                torque_nm,
                ..Self::default()
            },
            Command::Torque { torque_nm } => Self {
                kind: kind(SeaCommandKind::SEA_COMMAND_TORQUE),
                torque_nm,
                ..Self::default()
            },
            Command::Impedance {
                stiffness_nm_per_rad,
                damping_nm_s_per_rad,
                equilibrium_rad,
                bias_nm,
            } => Self {
                kind: kind(SeaCommandKind::SEA_COMMAND_IMPEDANCE),
                stiffness_nm_per_rad,
                damping_nm_s_per_rad,
                equilibrium_rad,
                bias_nm,
                ..Self::default()
            },
            Command::Position {
                target_rad,
                velocity_rad_s,
                feedforward_nm,
            } => Self {
                kind: kind(SeaCommandKind::SEA_COMMAND_POSITION),
                target_rad,
                velocity_rad_s,
                feedforward_nm,
                ..Self::default()
            },
        }
    }
}

/// Sets `command` on `joint`.
///
/// # Safety
/// `joint` is NULL or a live handle not used elsewhere during the call.
unsafe fn set(joint: *mut SeaJoint, command: Command) -> Result<(), FfiError> {
    // SAFETY: the caller's contract.
    let j = unsafe { ffi::borrow_mut(joint, "joint")? };
    j.inner.set_command(command)?;
    Ok(())
}

/// Replaces the command of `joint` with `*command`.
///
/// Returns `SEA_ERR_INVALID_ARGUMENT` for an unknown `kind` or a non-finite value in a used
/// field; the joint keeps its old command then.
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle not used by another thread during the call;
/// `command` must be NULL or point to a readable `SeaCommand`.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_set_command(
    joint: *mut SeaJoint,
    command: *const SeaCommand,
) -> SeaStatus {
    guard("sea_joint_set_command", || {
        // SAFETY: `command` is NULL or readable (contract).
        let c = unsafe { ffi::read(command, "command")? };
        let c = c.to_command().map_err(FfiError::invalid)?;
        // SAFETY: `joint` per the contract.
        unsafe { set(joint, c) }
    })
}

/// Writes the command in force on `joint` into `*out`.
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle; `out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_get_command(
    joint: *const SeaJoint,
    out: *mut SeaCommand,
) -> SeaStatus {
    guard("sea_joint_get_command", || {
        // SAFETY: the function's contract is `read_joint`'s.
        unsafe { read_joint(joint, out, "out", |j| SeaCommand::from_command(j.command())) }
    })
}

/// Commands the motor off (zero current).
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle not used by another thread during the call.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_command_off(joint: *mut SeaJoint) -> SeaStatus {
    // SAFETY: `joint` per the contract.
    guard("sea_joint_command_off", || unsafe {
        set(joint, Command::Off)
    })
}

/// Commands an open-loop motor torque at the joint, `torque_nm` N·m (finite).
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle not used by another thread during the call.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_command_motor_torque(
    joint: *mut SeaJoint,
    torque_nm: f64,
) -> SeaStatus {
    guard("sea_joint_command_motor_torque", || {
        // SAFETY: `joint` per the contract.
        unsafe { set(joint, Command::MotorTorque { torque_nm }) }
    })
}

/// Commands a closed-loop torque on the load, `torque_nm` N·m (finite).
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle not used by another thread during the call.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_command_torque(
    joint: *mut SeaJoint,
    torque_nm: f64,
) -> SeaStatus {
    guard("sea_joint_command_torque", || {
        // SAFETY: `joint` per the contract.
        unsafe { set(joint, Command::Torque { torque_nm }) }
    })
}

/// Commands a virtual spring and damper: `T = -stiffness (q - equilibrium) - damping qd + bias`;
/// stiffness in N·m/rad, damping in N·m·s/rad, equilibrium in rad, bias in N·m (all finite).
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle not used by another thread during the call.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_command_impedance(
    joint: *mut SeaJoint,
    stiffness_nm_per_rad: f64,
    damping_nm_s_per_rad: f64,
    equilibrium_rad: f64,
    bias_nm: f64,
) -> SeaStatus {
    let command = Command::Impedance {
        stiffness_nm_per_rad,
        damping_nm_s_per_rad,
        equilibrium_rad,
        bias_nm,
    };
    // SAFETY: `joint` per the contract.
    guard("sea_joint_command_impedance", || unsafe {
        set(joint, command)
    })
}

/// Commands a load angle: target in rad, target velocity in rad/s, torque feed-forward in N·m
/// (all finite).
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle not used by another thread during the call.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_command_position(
    joint: *mut SeaJoint,
    target_rad: f64,
    velocity_rad_s: f64,
    feedforward_nm: f64,
) -> SeaStatus {
    let command = Command::Position {
        target_rad,
        velocity_rad_s,
        feedforward_nm,
    };
    // SAFETY: `joint` per the contract.
    guard("sea_joint_command_position", || unsafe {
        set(joint, command)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::joint::sea_joint_free;
    use crate::joint::tests::preset_joint;

    #[test]
    fn every_command_round_trips() {
        let commands = [
            Command::Off,
            Command::MotorTorque { torque_nm: 0.3 },
            Command::Torque { torque_nm: -1.5 },
            Command::Impedance {
                stiffness_nm_per_rad: 10.0,
                damping_nm_s_per_rad: 0.5,
                equilibrium_rad: 0.2,
                bias_nm: 0.1,
            },
            Command::Position {
                target_rad: 1.0,
                velocity_rad_s: -0.5,
                feedforward_nm: 0.25,
            },
        ];
        let j = preset_joint(1);
        for c in commands {
            let sc = SeaCommand::from_command(c);
            let mut back = SeaCommand::default();
            // SAFETY: live handle, readable and writable commands.
            unsafe {
                assert_eq!(sea_joint_set_command(j, &sc), SeaStatus::SEA_OK);
                assert_eq!(sea_joint_get_command(j, &mut back), SeaStatus::SEA_OK);
            }
            assert_eq!(back, sc);
            assert_eq!(back.to_command(), Ok(c));
        }
        // SAFETY: live handle, freed once.
        unsafe { sea_joint_free(j) };
    }

    #[test]
    fn per_mode_setters_match_the_struct() {
        let j = preset_joint(1);
        let mut got = SeaCommand::default();
        // SAFETY: live handle, writable out; freed once.
        unsafe {
            assert_eq!(sea_joint_command_torque(j, 0.7), SeaStatus::SEA_OK);
            sea_joint_get_command(j, &mut got);
            assert_eq!(got.to_command(), Ok(Command::Torque { torque_nm: 0.7 }));
            assert_eq!(
                sea_joint_command_impedance(j, 1.0, 2.0, 3.0, 4.0),
                SeaStatus::SEA_OK
            );
            sea_joint_get_command(j, &mut got);
            assert_eq!(got.kind, SeaCommandKind::SEA_COMMAND_IMPEDANCE as u32);
            assert_eq!(
                sea_joint_command_position(j, 1.0, 0.0, 0.5),
                SeaStatus::SEA_OK
            );
            assert_eq!(sea_joint_command_motor_torque(j, 0.1), SeaStatus::SEA_OK);
            assert_eq!(sea_joint_command_off(j), SeaStatus::SEA_OK);
            sea_joint_get_command(j, &mut got);
            assert_eq!(got.to_command(), Ok(Command::Off));
            sea_joint_free(j);
        }
    }

    #[test]
    fn bad_commands_are_refused_and_keep_the_old_one() {
        let j = preset_joint(1);
        let mut got = SeaCommand::default();
        // SAFETY: live handle, valid pointers (NULL ones are part of the contract); freed once.
        unsafe {
            sea_joint_command_torque(j, 0.5);
            let bad_kind = SeaCommand {
                kind: 99,
                ..SeaCommand::default()
            };
            assert_eq!(
                sea_joint_set_command(j, &bad_kind),
                SeaStatus::SEA_ERR_INVALID_ARGUMENT
            );
            assert_eq!(
                sea_joint_command_torque(j, f64::NAN),
                SeaStatus::SEA_ERR_INVALID_ARGUMENT
            );
            assert_eq!(
                sea_joint_set_command(j, std::ptr::null()),
                SeaStatus::SEA_ERR_NULL
            );
            assert_eq!(
                sea_joint_command_off(std::ptr::null_mut()),
                SeaStatus::SEA_ERR_NULL
            );
            sea_joint_get_command(j, &mut got);
            assert_eq!(got.to_command(), Ok(Command::Torque { torque_nm: 0.5 }));
            sea_joint_free(j);
        }
    }
}
