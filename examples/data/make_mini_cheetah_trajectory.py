#!/usr/bin/env python3
"""Writes examples/data/mini_cheetah.csv: a trotting-like sample trajectory of the MIT Mini
Cheetah (examples/models/mini_cheetah.urdf) with a moving floating base.

Every coordinate is a sum of a constant, a linear term and sinusoids, so velocities and
accelerations are the exact analytic derivatives of the positions. Sampled at t = k / 100 s,
k = 0..200 (2 s at 100 Hz, 201 rows).

Columns, in this order (56):
  t,
  q:root_joint.x, .y, .z, .qx, .qy, .qz, .qw, then q:<joint> for the 12 joints in URDF order,
  dq:root_joint.vx, .vy, .vz, .wx, .wy, .wz, then dq:<joint> x 12,
  ddq:root_joint.vx, .vy, .vz, .wx, .wy, .wz, then ddq:<joint> x 12
(each root_joint column is written in full, e.g. dq:root_joint.vx).

Floating-base conventions (Pinocchio's free-flyer `root_joint`):
  q   position p of the trunk origin in the world, then the unit quaternion (x, y, z, w
      order) of the trunk-to-world rotation R;
  dq  twist of the trunk expressed in the TRUNK frame, linear part first: v = R^T dp/dt
      (velocity of the trunk origin), w = angular velocity in trunk coordinates;
  ddq the time derivative of that trunk-frame twist (not the classical acceleration):
      a_lin = R^T d2p/dt2 - w x v, a_ang = dw/dt.
  (Cheetah-Software's FBModelState stores the same quantities as quaternion (w, x, y, z)
  and twist [angular; linear], see docs/models.md.)

Base motion: forward drift x = 0.2 t, lateral sway, heave about z = 0.28 m (the trunk
height of Cheetah-Software's stand pose 0, -0.8, 1.6), and R = Rz(yaw) Ry(pitch) Rx(roll)
with small roll, pitch and yaw oscillations. Legs: a trot at 1.5 Hz about the stand pose,
diagonal pairs (FR, HL) and (FL, HR) half a period apart.

The script checks, and exits non-zero otherwise: the joint names and order against the URDF,
every sample against the URDF's position and velocity limits, |quaternion| = 1 to 1e-12,
the quaternion against Rz Ry Rx, and every velocity and acceleration against central finite
differences of the positions and velocities (h = 1e-5 s, to 1e-6). Numbers are written with
repr(float) (shortest round-trip form; -0.0 as 0.0). Python 3 standard library only.
Run: python3 examples/data/make_mini_cheetah_trajectory.py
"""
import math
import os
import sys

from trajectory_csv import limit_violation, moving_joints, write_csv

HERE = os.path.dirname(os.path.abspath(__file__))
URDF = os.path.join(HERE, os.pardir, "models", "mini_cheetah.urdf")
OUT = os.path.join(HERE, "mini_cheetah.csv")

RATE = 100     # samples per second
SAMPLES = 201  # 0 .. 2 s
GAIT = 2 * math.pi * 1.5  # trot frequency, rad/s (1.5 Hz)


class Signal:
    """c + r t + sum of a sin(w t + phi); value and exact first and second derivatives."""

    def __init__(self, c=0.0, rate=0.0, waves=()):
        self.c, self.rate, self.waves = c, rate, tuple(waves)  # waves: (a, w, phi)

    def __call__(self, t):
        value, d1, d2 = self.c + self.rate * t, self.rate, 0.0
        for a, w, phi in self.waves:
            s, c = math.sin(w * t + phi), math.cos(w * t + phi)
            value += a * s
            d1 += a * w * c
            d2 -= a * w * w * s
        return value, d1, d2


# Floating base: position of the trunk origin in the world (m) and Z-Y-X Euler angles (rad).
BASE_X = Signal(0.0, 0.2, [(0.005, 2 * GAIT, 0.3)])
BASE_Y = Signal(0.0, 0.0, [(0.01, GAIT, 0.0)])
BASE_Z = Signal(0.28, 0.0, [(0.01, 2 * GAIT, 0.5)])
ROLL = Signal(0.0, 0.0, [(0.04, GAIT, 0.2)])
PITCH = Signal(0.0, 0.0, [(0.03, 2 * GAIT, -0.4)])
YAW = Signal(0.05, 0.0, [(0.15, 0.5 * math.pi, 0.0)])

# Legs in Cheetah-Software's order FR, FL, HR, HL; trot phase 0 for FR and HL, pi for FL and HR.
LEG_PHASE = {"FR": 0.0, "FL": math.pi, "HR": math.pi, "HL": 0.0}


def leg_signals(phase):
    """(ab/ad, hip, knee) about the stand pose (0, -0.8, 1.6) of FSM_State_RecoveryStand."""
    return [
        Signal(0.0, 0.0, [(0.06, GAIT, phase + 0.3)]),
        Signal(-0.8, 0.0, [(0.35, GAIT, phase)]),
        Signal(1.6, 0.0, [(0.35, GAIT, phase + 0.5 * math.pi), (0.1, 2 * GAIT, 2 * phase)]),
    ]


JOINTS = []  # (name, Signal)
for leg in ("FR", "FL", "HR", "HL"):
    for part, signal in zip(("abad", "hip", "knee"), leg_signals(LEG_PHASE[leg])):
        JOINTS.append((f"{leg}_{part}_joint", signal))


# ---- small 3-vector / 3x3 helpers ----
def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def matvec(a, x):
    return [sum(a[i][k] * x[k] for k in range(3)) for i in range(3)]


def transpose(a):
    return [list(row) for row in zip(*a)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def rot_y(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def rotation(roll, pitch, yaw):
    """Trunk-to-world rotation R = Rz(yaw) Ry(pitch) Rx(roll)."""
    return matmul(rot_z(yaw), matmul(rot_y(pitch), rot_x(roll)))


def quat_mul(a, b):  # (x, y, z, w)
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz)


def quaternion(roll, pitch, yaw):
    """Unit quaternion (x, y, z, w) of Rz(yaw) Ry(pitch) Rx(roll)."""
    qz = (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
    qy = (0.0, math.sin(pitch / 2), 0.0, math.cos(pitch / 2))
    qx = (math.sin(roll / 2), 0.0, 0.0, math.cos(roll / 2))
    return quat_mul(qz, quat_mul(qy, qx))


def quat_to_matrix(q):
    x, y, z, w = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def base_state(t):
    """(p, quaternion xyzw, R, v_body, w_body, a_lin, a_ang) at time t, all exact."""
    (x, dx, ddx), (y, dy, ddy), (z, dz, ddz) = BASE_X(t), BASE_Y(t), BASE_Z(t)
    (r, dr, ddr), (p, dp, ddp), (h, dh, ddh) = ROLL(t), PITCH(t), YAW(t)
    R = rotation(r, p, h)
    sr, cr, sp, cp = math.sin(r), math.cos(r), math.sin(p), math.cos(p)
    # Body angular velocity of R = Rz(h) Ry(p) Rx(r): w = dr e_x + dp Rx^T e_y + dh Rx^T Ry^T e_z.
    w = [dr - dh * sp,
         dp * cr + dh * sr * cp,
         -dp * sr + dh * cr * cp]
    dw = [ddr - ddh * sp - dh * dp * cp,
          ddp * cr - dp * dr * sr + ddh * sr * cp + dh * dr * cr * cp - dh * dp * sr * sp,
          -ddp * sr - dp * dr * cr + ddh * cr * cp - dh * dr * sr * cp - dh * dp * cr * sp]
    Rt = transpose(R)
    v = matvec(Rt, [dx, dy, dz])
    a_lin = [u - c for u, c in zip(matvec(Rt, [ddx, ddy, ddz]), cross(w, v))]
    return [x, y, z], quaternion(r, p, h), R, v, w, a_lin, dw


def check(condition, message):
    if not condition:
        sys.exit("make_mini_cheetah_trajectory: " + message)


def verify(t, h=1e-5, tol=1e-6):
    """Exact derivatives against central finite differences at time t."""
    p0, q0, R0, v0, w0, al0, aa0 = base_state(t)
    pm, _, Rm, vm, wm, _, _ = base_state(t - h)
    pp, _, Rp, vp, wp, _, _ = base_state(t + h)
    check(abs(math.sqrt(sum(c * c for c in q0)) - 1) < 1e-12, f"quaternion not unit at t = {t}")
    Rq = quat_to_matrix(q0)
    check(max(abs(Rq[i][j] - R0[i][j]) for i in range(3) for j in range(3)) < 1e-14,
          f"quaternion differs from Rz Ry Rx at t = {t}")
    v_fd = matvec(transpose(R0), [(b - a) / (2 * h) for a, b in zip(pm, pp)])
    dR = [[(Rp[i][j] - Rm[i][j]) / (2 * h) for j in range(3)] for i in range(3)]
    W = matmul(transpose(R0), dR)  # [w]x = R^T dR/dt
    w_fd = [(W[2][1] - W[1][2]) / 2, (W[0][2] - W[2][0]) / 2, (W[1][0] - W[0][1]) / 2]
    a_fd = [(b - a) / (2 * h) for a, b in zip(vm + wm, vp + wp)]
    pairs = [("v", v0, v_fd), ("w", w0, w_fd), ("a", al0 + aa0, a_fd)]
    for name, signal in JOINTS:
        (_, dq, ddq), (qm, dqm, _), (qp, dqp, _) = signal(t), signal(t - h), signal(t + h)
        pairs.append((name, [dq, ddq], [(qp - qm) / (2 * h), (dqp - dqm) / (2 * h)]))
    for name, exact, fd in pairs:
        err = max(abs(a - b) for a, b in zip(exact, fd))
        check(err < tol, f"{name}: exact derivative differs from finite differences by {err} at t = {t}")


def main():
    joints = moving_joints(URDF)
    names = [name for name, _ in JOINTS]
    check(names == [j[0] for j in joints], f"trajectory joints {names} differ from the URDF's {[j[0] for j in joints]}")
    base_q = [f"q:root_joint.{c}" for c in ("x", "y", "z", "qx", "qy", "qz", "qw")]
    base_v = ("vx", "vy", "vz", "wx", "wy", "wz")
    header = (["t"] + base_q + [f"q:{n}" for n in names]
              + [f"dq:root_joint.{c}" for c in base_v] + [f"dq:{n}" for n in names]
              + [f"ddq:root_joint.{c}" for c in base_v] + [f"ddq:{n}" for n in names])
    rows = []
    for k in range(SAMPLES):
        t = k / RATE
        verify(t)
        p, quat, _, v, w, a_lin, a_ang = base_state(t)
        values = [signal(t) for _, signal in JOINTS]
        for joint, (q, dq, _) in zip(joints, values):
            violation = limit_violation(joint, q, dq, t)
            check(violation is None, str(violation))
        rows.append([t] + p + list(quat) + [x[0] for x in values]
                    + v + w + [x[1] for x in values]
                    + a_lin + a_ang + [x[2] for x in values])
    write_csv(OUT, header, rows)


if __name__ == "__main__":
    main()
