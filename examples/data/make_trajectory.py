#!/usr/bin/env python3
"""Writes the sample trajectories examples/data/elbow.csv, puma560.csv, wam7.csv and
panda_fingers.csv.

Each joint follows q_i(t) = c_i + A_i sin(w_i t + phi_i), with the analytic derivatives
dq_i = A_i w_i cos(w_i t + phi_i) and ddq_i = -A_i w_i^2 sin(w_i t + phi_i), sampled at
t = k / 100 s, k = 0..200 (2 s at 100 Hz). Columns: t, then q:<joint> for every moving
joint but the mimic joints (which follow their source), then dq:<joint>, then ddq:<joint>,
joints in the URDF's order. Numbers are written with repr(float) (shortest round-trip form,
at most 17 significant digits; -0.0 is written as 0.0).

The script checks every sample against the position and velocity limits read from the
URDF in ../models and exits non-zero if one is violated. Python 3 standard library only.
Run: python3 examples/data/make_trajectory.py
"""
import math
import os
import sys

from trajectory_csv import limit_violation, moving_joints, write_csv

HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = os.path.join(HERE, os.pardir, "models")

RATE = 100    # samples per second
SAMPLES = 201  # 0 .. 2 s

# (joint, c [rad], A [rad], w [rad/s], phi [rad]); peak speed A w, peak acceleration A w^2.
TRAJECTORIES = {
    "elbow": [
        ("shoulder_yaw", 0.0, 1.2, 2.0, 0.0),
        ("shoulder_pitch", 0.6, 0.8, 3.0, 0.5),
        ("elbow", -0.9, 1.0, 2.5, 1.0),
    ],
    "puma560": [
        ("joint1", 0.0, 1.0, 2.0, 0.0),
        ("joint2", 0.8, 0.7, 2.5, 0.4),
        ("joint3", -1.6, 0.9, 2.2, 1.1),
        ("joint4", 0.3, 1.0, 2.8, 0.7),
        ("joint5", 0.5, 0.8, 3.0, 2.0),
        ("joint6", 0.0, 1.2, 2.4, -0.5),
    ],
    "wam7": [
        ("joint1", 0.0, 1.0, 2.0, 0.0),
        ("joint2", 0.5, 0.8, 2.5, 0.4),
        ("joint3", 0.0, 1.0, 2.2, 1.1),
        ("joint4", 1.2, 0.9, 2.8, 0.7),
        ("joint5", -1.5, 1.2, 3.0, 2.0),
        ("joint6", 0.0, 1.0, 3.5, -0.5),
        ("joint7", 0.0, 1.5, 4.0, 0.3),
    ],
    # The mimic finger panda_finger_joint2 follows panda_finger_joint1: no columns.
    "panda_fingers": [
        ("panda_joint1", 0.0, 0.8, 2.0, 0.0),
        ("panda_joint2", 0.3, 0.6, 2.5, 0.4),
        ("panda_joint3", 0.0, 0.8, 2.2, 1.1),
        ("panda_joint4", -1.8, 0.7, 2.8, 0.7),
        ("panda_joint5", 0.0, 0.8, 3.0, 2.0),
        ("panda_joint6", 1.6, 0.8, 3.0, -0.5),
        ("panda_joint7", 0.0, 1.0, 2.5, 0.3),
        ("panda_finger_joint1", 0.02, 0.015, 4.0, 0.0),
    ],
}


def sample(c, amplitude, w, phi, t):
    phase = w * t + phi
    return (c + amplitude * math.sin(phase),
            amplitude * w * math.cos(phase),
            -amplitude * w * w * math.sin(phase))


def write(model):
    params = TRAJECTORIES[model]
    joints = moving_joints(os.path.join(MODELS, model + ".urdf"))
    names = [name for name, *_ in params]
    if names != [name for name, *_ in joints]:
        sys.exit(f"{model}: trajectory joints {names} differ from the URDF's {[j[0] for j in joints]}")
    header = ["t"] + [f"{kind}:{name}" for kind in ("q", "dq", "ddq") for name in names]
    rows = []
    for k in range(SAMPLES):
        t = k / RATE
        values = [sample(c, a, w, phi, t) for _, c, a, w, phi in params]
        for joint, (q, dq, _) in zip(joints, values):
            violation = limit_violation(joint, q, dq, t)
            if violation:
                sys.exit(f"{model}: {violation}")
        rows.append([t] + [v[kind] for kind in range(3) for v in values])
    write_csv(os.path.join(HERE, model + ".csv"), header, rows)


if __name__ == "__main__":
    for model in TRAJECTORIES:
        write(model)
