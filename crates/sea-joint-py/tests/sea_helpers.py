"""Helpers shared by the sea_joint Python tests (a uniquely named module, not conftest, so that
`from sea_helpers import ...` cannot pick up another test folder's conftest)."""

from __future__ import annotations

import numpy as np

import sea_joint as sj

DT = 1e-3


def load_path(k: int) -> tuple[float, float]:
    """A triangle-wave load (±0.05 rad at ±0.25 rad/s): only +, -, * so that every
    language computes identical inputs."""
    phase = k % 400
    if phase < 200:
        return (-0.025 + 0.25 * DT * float(phase), 0.25)
    return (0.025 - 0.25 * DT * float(phase - 200), -0.25)


def run_explicit(joint: sj.SeaJoint, steps: int, start: int = 0) -> list[float]:
    out = []
    for k in range(start, start + steps):
        q, qd = load_path(k)
        out.append(joint.step(DT, q, qd))
    return out


def bits(xs) -> list[str]:
    """IEEE-754 bit patterns (hex) of float64 values."""
    return [f"{v:016x}" for v in np.asarray(xs, dtype=np.float64).view(np.uint64)]


def same_bits(a, b) -> bool:
    """Whether two float64 arrays are equal bit for bit (NaN payloads included)."""
    a = np.ascontiguousarray(a, dtype=np.float64)
    b = np.ascontiguousarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))
