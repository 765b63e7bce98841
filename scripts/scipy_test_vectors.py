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
    mean N w_1..w_N q_1..q_N m g    Rotation.mean(weights) of N rotations (each q as w x y z, its
                                    sign random), the mean m, and g, the gap between the top two
                                    eigenvalues of sum w_i q_i q_i^T over sum w_i (numpy's eigvalsh)
    align N w_1..w_N f_1..f_N t_1..t_N q g
                                    align_vectors(t, f, weights): the q whose rotation takes each
                                    from f_i (x y z) nearest to t_i, in the weighted least squares,
                                    and g, the gap between the top two eigenvalues of Davenport's
                                    K, 2 (s2 + d s3) from the singular values of B = sum w_i t_i f_i^T
                                    (d = det U V^T), over sum w_i |f_i| |t_i|
    slerp t p q r                   Slerp([0, 1], [p, q])(t)
"""
import os
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, Slerp

SEQUENCES = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]
SEQUENCES += [s.upper() for s in SEQUENCES]


def hx(values):
    return " ".join(float(v).hex() for v in values)


def wxyz(r):
    x, y, z, w = r.as_quat()
    return [w, x, y, z]


def wahba_gap(f, t, weights):
    """The gap between the top two eigenvalues of Davenport's K over sum w_i |f_i| |t_i| (Markley:
    the eigenvalues are s1 + s2 + d s3, s1 - s2 - d s3, ... for B's singular values s_i)."""
    b = sum(w * np.outer(ti, fi) for w, fi, ti in zip(weights, f, t))
    u, sv, vt = np.linalg.svd(b)
    d = np.sign(np.linalg.det(u @ vt))
    total = sum(w * np.linalg.norm(fi) * np.linalg.norm(ti) for w, fi, ti in zip(weights, f, t))
    return 2 * (sv[1] + d * sv[2]) / total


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
    # Appended after the vectors above, so that those stay as they were (the same random stream).
    for n, spread in ((2, 0.1), (3, 1e-3), (5, 0.1), (5, 1.0), (16, 0.3), (16, 1.0), (16, 3.0), (4, 1e-6)):
        for _ in range(3):
            center = Rotation.random(random_state=rng)
            rotations = [center * Rotation.from_rotvec(rng.normal(size=3) * spread) for _ in range(n)]
            weights = rng.uniform(0.1, 2.0, size=n) if rng.uniform() < 0.5 else np.ones(n)
            m = Rotation.from_quat([r.as_quat() for r in rotations]).mean(weights=weights)
            signed = [np.array(wxyz(r)) * (1 if rng.uniform() < 0.5 else -1) for r in rotations]
            qs = np.array([wxyz(r) for r in rotations])
            values = np.linalg.eigvalsh(sum(w * np.outer(q, q) for w, q in zip(weights, qs)))
            gap = (values[-1] - values[-2]) / weights.sum()
            lines.append(f"mean {n} {hx(weights)} {hx(np.concatenate(signed))} {hx(wxyz(m))} {hx([gap])}")
    for n, noise in ((2, 0.0), (2, 0.01), (3, 0.0), (3, 0.05), (4, 0.01), (8, 0.1), (8, 0.0), (16, 0.2)):
        for _ in range(3):
            r = Rotation.random(random_state=rng)
            f = rng.normal(size=(n, 3)) * (10.0 ** rng.uniform(-3, 3, size=(n, 1)))
            t = r.apply(f) + noise * np.linalg.norm(f, axis=1, keepdims=True) * rng.normal(size=(n, 3))
            weights = rng.uniform(0.1, 2.0, size=n) if rng.uniform() < 0.5 else np.ones(n)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                estimate, _ = Rotation.align_vectors(t, f, weights=weights)
            lines.append(f"align {n} {hx(weights)} {hx(f.reshape(-1))} {hx(t.reshape(-1))} {hx(wxyz(estimate))} {hx([wahba_gap(f, t, weights)])}")
    # The classic attitude fix: gravity and the magnetic field, in the world and in the body frame
    body = Rotation.random(random_state=rng)
    world = np.array([[0.0, 0.0, -9.81], [0.21, 0.0, -0.43]])
    estimate, _ = Rotation.align_vectors(body.apply(world), world, weights=[1.0, 0.1])
    lines.append(f"align 2 {hx([1.0, 0.1])} {hx(world.reshape(-1))} {hx(body.apply(world).reshape(-1))} {hx(wxyz(estimate))} "
                 f"{hx([wahba_gap(world, body.apply(world), np.array([1.0, 0.1]))])}")
    for _ in range(32):
        p, q = Rotation.random(2, random_state=rng)
        t = rng.uniform(0, 1)
        r = Slerp([0.0, 1.0], Rotation.from_quat([p.as_quat(), q.as_quat()]))([t])[0]
        lines.append(f"slerp {hx([t])} {hx(wxyz(p))} {hx(wxyz(q))} {hx(wxyz(r))}")
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "scipy_rotations.txt")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"{len(lines) - 1} vectors written to {os.path.normpath(path)}")


if __name__ == "__main__":
    main()
