"""Python overhead of the bindings: SeaJoint.step per call and SeaBank.step per joint.

    python crates/sea-joint-py/bench/bench_overhead.py [--repeats 7] [--calls 20000] [--joints 4096]

Prints medians over the repeats. The load swings as in the Rust criterion bench
(crates/sea-joint/benches/joint_step.rs: 0.05·sin(12 t) rad, williamson1995 preset, Torque(1.0),
1 ms steps), whose `joint_step_1ms/preset_noise_on` figure is the cost of the model itself:
SeaJoint.step's time per call minus that is what Python adds per call. A sequential SeaBank
amortises the call over all its joints, so its time per joint is close to the model's cost.
Build with optimisations (pip install / maturin develop --release) before timing.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np

import sea_joint as sj

DT = 1e-3


def load(n: int) -> tuple[list[float], list[float]]:
    t = np.arange(n) * DT
    return list(0.05 * np.sin(12 * t)), list(0.05 * 12 * np.cos(12 * t))


def bench_joint(calls: int, repeats: int, coupled: bool) -> float:
    """Median µs per SeaJoint.step (or step_coupled) call, Python loop included."""
    p = sj.ActuatorParams.preset("williamson1995")
    qs, qds = load(calls)
    samples = []
    for _ in range(repeats):
        j = sj.SeaJoint(p)
        j.set_command(sj.Torque(1.0))
        if coupled:
            step = j.step_coupled
            t0 = time.perf_counter()
            for q, qd in zip(qs, qds):
                step(DT, q, qd, 20.0)
            t1 = time.perf_counter()
        else:
            step = j.step
            t0 = time.perf_counter()
            for q, qd in zip(qs, qds):
                step(DT, q, qd)
            t1 = time.perf_counter()
        samples.append((t1 - t0) / calls * 1e6)
    return statistics.median(samples)


def bench_empty_loop(calls: int, repeats: int) -> float:
    """Median µs per iteration of the same loop calling a trivial builtin (the loop's own cost)."""
    qs, qds = load(calls)
    samples = []
    for _ in range(repeats):
        f = max
        t0 = time.perf_counter()
        for q, qd in zip(qs, qds):
            f(q, qd)
        t1 = time.perf_counter()
        samples.append((t1 - t0) / calls * 1e6)
    return statistics.median(samples)


def bench_bank(joints: int, steps: int, repeats: int, parallel: bool, coupled: bool) -> float:
    """Median ns per joint per 1 ms step of SeaBank.step (or step_coupled), shape (joints/64, 64)."""
    p = sj.ActuatorParams.preset("williamson1995")
    envs = max(joints // 64, 1)
    shape = (envs, joints // envs)
    n = shape[0] * shape[1]
    phase = np.linspace(0.0, 2 * np.pi, n).reshape(shape)
    qs = [np.ascontiguousarray(0.05 * np.sin(12 * k * DT + phase)) for k in range(steps)]
    qds = [np.ascontiguousarray(0.6 * np.cos(12 * k * DT + phase)) for k in range(steps)]
    out = np.empty(shape)
    samples = []
    for _ in range(repeats):
        bank = sj.SeaBank(p, shape, seed=0, parallel=parallel)
        bank.set_torque(1.0)
        t0 = time.perf_counter()
        if coupled:
            for q, qd in zip(qs, qds):
                bank.step_coupled(DT, q, qd, 20.0, out=out)
        else:
            for q, qd in zip(qs, qds):
                bank.step(DT, q, qd, out=out)
        t1 = time.perf_counter()
        samples.append((t1 - t0) / (steps * n) * 1e9)
    return statistics.median(samples)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--calls", type=int, default=20000, help="SeaJoint.step calls per repeat")
    ap.add_argument("--joints", type=int, default=4096, help="joints in the bank")
    ap.add_argument("--bank-steps", type=int, default=100, help="bank steps per repeat")
    a = ap.parse_args()
    print(f"sea_joint {sj.__version__}, {os.cpu_count()} CPUs, medians of {a.repeats} repeats")
    loop = bench_empty_loop(a.calls, a.repeats)
    step = bench_joint(a.calls, a.repeats, coupled=False)
    coupled = bench_joint(a.calls, a.repeats, coupled=True)
    print(f"Python loop with a trivial call:      {loop:8.3f} us per iteration")
    print(f"SeaJoint.step:                        {step:8.3f} us per call")
    print(f"SeaJoint.step_coupled:                {coupled:8.3f} us per call")
    for coupled_bank in (False, True):
        name = "step_coupled" if coupled_bank else "step"
        seq = bench_bank(a.joints, a.bank_steps, a.repeats, parallel=False, coupled=coupled_bank)
        par = bench_bank(a.joints, a.bank_steps, a.repeats, parallel=True, coupled=coupled_bank)
        print(f"SeaBank.{name:<13} {a.joints} joints:  {seq:8.1f} ns/joint sequential, "
              f"{par:8.1f} ns/joint parallel")
    print("Compare with the Rust criterion bench joint_step_1ms/preset_noise_on (~670 ns per step):")
    print("  cargo bench -p sea-joint --bench joint_step")


if __name__ == "__main__":
    main()
