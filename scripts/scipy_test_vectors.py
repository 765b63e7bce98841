#!/usr/bin/python3
"""Writes tests/data/scipy_rotations.txt: test vectors from SciPy's Rotation (Debian's python3-scipy)
for what Eigen lacks or spells differently, read by tests/scipy.cpp. The tests install nothing: run
this once where SciPy is installed, commit its output, and run it again to regenerate.

    /usr/bin/python3 scripts/scipy_test_vectors.py   # writes tests/data/scipy_rotations.txt (Debian's python3)

Every number is written as a hexadecimal double (float.hex), so that the file holds SciPy's bits.
Lines (w, x, y, z: hamilton's order; SciPy's quaternions are x, y, z, w):
    euler SEQ w x y z a b c         as_euler(SEQ) of the rotation q (random, and at gimbal lock)
    from_euler SEQ a b c w x y z    from_euler(SEQ, angles).as_quat()
    matrix m00 m01 ... m22 w x y z  from_matrix(m).as_quat() (orthogonal m: random, 180 degree
                                    turns, near the identity)
    rotvec w x y z rx ry rz         as_rotvec() of q
"""
import os
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

SEQUENCES = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]
SEQUENCES += [s.upper() for s in SEQUENCES]


def hx(values):
    return " ".join(float(v).hex() for v in values)


def wxyz(r):
    x, y, z, w = r.as_quat()
    return [w, x, y, z]


def main():
    rng = np.random.default_rng(20261216)
    lines = [f"# SciPy {scipy.__version__} Rotation test vectors, written by scripts/scipy_test_vectors.py"]
    for seq in SEQUENCES:
        proper = seq[0].lower() == seq[2].lower()
        rotations = list(Rotation.random(24, random_state=rng))
        for k in range(4):  # at gimbal lock: the middle angle at an end of its range
            middle = (0.0 if k % 2 == 0 else np.pi) if proper else (np.pi / 2 if k % 2 == 0 else -np.pi / 2)
            rotations.append(Rotation.from_euler(seq, [rng.uniform(-3, 3), middle, rng.uniform(-3, 3)]))
        for r in rotations:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # SciPy warns at gimbal lock
                angles = r.as_euler(seq)
            lines.append(f"euler {seq} {hx(wxyz(r))} {hx(angles)}")
        for _ in range(8):
            angles = [rng.uniform(-np.pi, np.pi), rng.uniform(0, np.pi) if proper else rng.uniform(-np.pi / 2, np.pi / 2),
                      rng.uniform(-np.pi, np.pi)]
            lines.append(f"from_euler {seq} {hx(angles)} {hx(wxyz(Rotation.from_euler(seq, angles)))}")
    matrices = [r.as_matrix() for r in Rotation.random(64, random_state=rng)]
    for axis in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, -2, 3]):  # half turns: trace -1
        a = np.array(axis, dtype=float)
        matrices.append(Rotation.from_rotvec(np.pi * a / np.linalg.norm(a)).as_matrix())
    for e in (1e-9, 1e-6, 1e-3):  # near the identity
        matrices.append(Rotation.from_rotvec(rng.normal(size=3) * e).as_matrix())
    for m in matrices:
        lines.append(f"matrix {hx(m.reshape(9))} {hx(wxyz(Rotation.from_matrix(m)))}")
    for r in list(Rotation.random(64, random_state=rng)) + [Rotation.from_rotvec(rng.normal(size=3) * e) for e in (1e-12, 1e-8, 1e-4)]:
        lines.append(f"rotvec {hx(wxyz(r))} {hx(r.as_rotvec())}")
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "scipy_rotations.txt")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"{len(lines) - 1} vectors written to {os.path.normpath(path)}")


if __name__ == "__main__":
    main()
