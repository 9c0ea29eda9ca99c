"""The Python bindings give the Rust model's torques bit for bit.

The golden file is the one the Rust test `crates/sea-joint/tests/golden_torques.rs` checks
the Rust joint against (and the C ABI's test runs the same joints), so Python, a `SeaBank`
column and Rust agree bit for bit or a test fails. Its protocol uses only + - * (no libm),
so Python computes exactly the inputs Rust does: step k = 0..400, x = (k mod 200)*0.01 - 1,
q = 0.05*x, qd = 0.45*(1 - x^2), command Torque(0.8); "explicit" is step(1e-3, q, qd),
"coupled" is step_coupled(1e-3, q, qd, inv_inertia=20, dv_other=-0.4e-3, substeps=2).
If the model changes on purpose: SEA_BLESS=1 cargo test -p sea-joint --test golden_torques.
"""

import json
from pathlib import Path

import numpy as np
import pytest

import sea_joint as sj

GOLDEN_PATH = Path(__file__).resolve().parents[2] / "sea-joint" / "tests" / "data" / "golden_torques.json"
GOLDEN = json.loads(GOLDEN_PATH.read_text())
HINT = f"the torques differ from {GOLDEN_PATH} (regenerate it from Rust if the model changed on purpose)"


def inputs(k):
    x = (k % 200) * 0.01 - 1.0
    return 0.05 * x, 0.45 * (1.0 - x * x)


def hexbits(values):
    return [format(int(np.float64(v).view(np.uint64)), "016x") for v in values]


def run(joint, coupled):
    joint.set_command(sj.Torque(0.8))
    out = []
    for k in range(GOLDEN["steps"]):
        q, qd = inputs(k)
        if coupled:
            out.append(joint.step_coupled(1e-3, q, qd, 20.0, -0.4e-3, substeps=2))
        else:
            out.append(joint.step(1e-3, q, qd))
    return hexbits(out)


@pytest.mark.parametrize("seed", [5, 6])
@pytest.mark.parametrize("mode", ["explicit", "coupled"])
def test_joint_matches_rust(seed, mode):
    preset = sj.ActuatorParams.preset(GOLDEN["preset"])
    got = run(sj.SeaJoint(preset, seed=seed), mode == "coupled")
    assert got == GOLDEN["seeds"][str(seed)][mode], HINT


def test_seeds_differ():
    preset = sj.ActuatorParams.preset(GOLDEN["preset"])
    assert run(sj.SeaJoint(preset, seed=5), False) != run(sj.SeaJoint(preset, seed=6), False)


@pytest.mark.parametrize("mode", ["explicit", "coupled"])
def test_bank_column_matches_rust(mode):
    preset = sj.ActuatorParams.preset(GOLDEN["preset"])
    # Joint (1, 2) of a (2, 3) bank with base seed 0 has seed 0 + 1*3 + 2 = 5.
    bank = sj.SeaBank(preset, (2, 3), seed=0)
    bank.set_torque(np.full((2, 3), 0.8))
    shape = (2, 3)
    got = []
    for k in range(GOLDEN["steps"]):
        q, qd = inputs(k)
        qa, qda = np.full(shape, q), np.full(shape, qd)
        if mode == "coupled":
            tau = bank.step_coupled(1e-3, qa, qda, np.full(shape, 20.0), np.full(shape, -0.4e-3), substeps=2)
        else:
            tau = bank.step(1e-3, qa, qda)
        got.append(tau[1, 2])
    assert hexbits(got) == GOLDEN["seeds"]["5"][mode], HINT
