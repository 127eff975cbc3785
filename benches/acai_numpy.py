#!/usr/bin/env python3
"""Float baseline of issue #14: Du, Quan & Cai's ACAI in vectorised numpy.

For every failure pattern of up to K failed rotors of a model file (or of a
built-in frame: quad, hexa, octo, dodeca with Table 6.1 parameters), with the
working columns A of C_a (rows F_z, T_x, T_y, T_z, built the way
crates/airframe/src/effectiveness.rs builds it, in floats):

- for every triple of working columns, the normal xi by 3x3 cofactors
  (xi . v = det[v a b c]), normalised;
- its dots d_j = xi . a_j with every working column, U = sum max(d_j lo_j,
  d_j hi_j), L = -sum min(d_j lo_j, d_j hi_j) over the thrust ranges
  [lo_j, hi_j] (the unit range [0, 1] scaled without bound when the model has
  no f_max: the cone);
- the margins U - xi.w and xi.w + L (the cone: the supporting facets' xi.w),
  their minimum = the ACAI; compensable = rank 4 and ACAI > 0;
- the threshold: the least scale s* of the ranges with w interior
  (max of xi.w/U, -xi.w/L), as n max_j hi_j s*/(m g).

It prints the compensable counts per k (to compare with rotorproof's verdict
counts) and the survival thresholds. Floats decide with a tolerance (EPS,
relative to m g): a value within it counts as zero, as every float
implementation must do on regular frames whose exact zeros come out as 1e-17.

    pip install numpy        # if it is not installed
    python3 benches/acai_numpy.py models/bench/irregular-10.json --max-failures 3
    python3 benches/acai_numpy.py octo NNPPNNPP --max-failures 4 --json
    python3 benches/acai_numpy.py hexa --search --max-failures 2

`--search` decides every one of the 2^n spin strings of the frame (no
symmetry reduction) and prints the best arrangements. The Rust twin is the
plain-f64 ACAI in benches/scale.rs; whole-process figures: benches/scale.py.
"""
import argparse
import itertools
import json
import math
import re
import sys
import time
from fractions import Fraction

import numpy as np

EPS = 1e-9
TABLE_6_1 = {"c_m": 0.0025, "d": 0.2, "g": 9.8, "mass": 2.0}
FAMILIES = {"quad": 4, "hexa": 6, "octo": 8, "dodeca": 12}


def num(v):
    """A model-file number: JSON number, decimal or fraction text, or an
    element of Q(sqrt2, sqrt3) as rotorproof prints it ("5√2/8")."""
    if isinstance(v, (int, float)):
        return float(v)
    s = v.strip()
    try:
        return float(Fraction(s))
    except ValueError:
        pass
    expr = re.sub(r"(\d*)√(\d+)", lambda m: f"{m.group(1) or 1}*{math.sqrt(int(m.group(2)))!r}", s)
    if not re.fullmatch(r"[0-9.eE+\-*/() ]+", expr):
        raise SystemExit(f"error: cannot read the number {s!r}")
    return float(eval(expr, {"__builtins__": {}}))  # digits and operators only


def per_rotor(v, n):
    if v is None:
        return None
    if isinstance(v, list):
        if len(v) != n:
            raise SystemExit(f"error: {len(v)} values but 'spins' has {n} letters")
        return [num(x) for x in v]
    return [num(v)] * n


class Frame:
    """Geometry and motors; C_a for any spin string."""

    def __init__(self, positions, dirs, spins, c_m, f_max, f_min, weight, name):
        self.n = len(spins)
        self.name = name
        p = np.array(positions, dtype=float)  # n x 3
        d = np.array(dirs, dtype=float)  # n x 3
        self.force = d
        self.cross = np.cross(p, d)  # p x n
        self.c_m = np.array(c_m, dtype=float)
        self.spins = spins
        self.weight = weight
        if f_max is None:
            self.lo, self.hi, self.limited = np.zeros(self.n), np.ones(self.n), False
        else:
            self.hi = np.array(f_max, dtype=float)
            self.lo = np.array(f_min if f_min is not None else [0.0] * self.n, dtype=float)
            self.limited = True

    def effectiveness(self, spins=None):
        """C_a (4 x n): F_z, T_x, T_y, T_z per unit thrust; yaw sign -1 for P."""
        spins = spins or self.spins
        kappa = np.array([-1.0 if s == "P" else 1.0 for s in spins]) * self.c_m
        torque = self.cross + kappa[:, None] * self.force
        return np.vstack([self.force[:, 2], torque[:, 0], torque[:, 1], torque[:, 2]])


def regular(n, arm, first_15, ccw):
    step = (24 // n) * (1 if ccw else -1)
    out = []
    for i in range(n):
        a = math.radians(15 * (first_15 + step * i))
        out.append(((arm * math.cos(a), arm * math.sin(a), 0.0), 15 * (first_15 + step * i)))
    return out


def load(path, arrangement=None):
    if path in FAMILIES:
        n = FAMILIES[path]
        spins = arrangement or "N" * n
        if len(spins) != n or set(spins) - {"N", "P"}:
            raise SystemExit(f"error: arrangement {spins!r}: expected {n} letters N/P")
        first = 6 if path == "hexa" else 0
        pos = [p for p, _ in regular(n, TABLE_6_1["d"], first, True)]
        t = TABLE_6_1
        return Frame(pos, [(0, 0, 1)] * n, spins, [t["c_m"]] * n, None, None, t["mass"] * t["g"], f"{path} {spins}")
    with open(path) as fh:
        m = json.load(fh)
    spins = m["spins"]
    n = len(spins)
    frame = m["frame"]
    if "regular" in frame:
        r = frame["regular"]
        placed = regular(n, num(r["arm_length"]), int(num(r.get("first_arm_deg", 0))) // 15, r.get("numbering", "ccw") == "ccw")
    else:
        placed = []
        for e in frame["explicit"]:
            z = num(e.get("z", 0))
            if "r" in e:
                a = num(e["deg"])
                placed.append(((num(e["r"]) * math.cos(math.radians(a)), num(e["r"]) * math.sin(math.radians(a)), z), a))
            else:
                placed.append(((num(e["x"]), num(e["y"]), z), None))
    tilts = m.get("tilt_deg", [0] * n)
    dirs = []
    for (_, alpha), beta in zip(placed, tilts):
        b = math.radians(num(beta))
        if b == 0:
            dirs.append((0.0, 0.0, 1.0))
        else:
            a = math.radians(alpha)
            dirs.append((math.sin(b) * math.sin(a), -math.sin(b) * math.cos(a), math.cos(b)))
    return Frame(
        [p for p, _ in placed],
        dirs,
        spins,
        per_rotor(m["c_m"], n),
        per_rotor(m.get("f_max"), n),
        per_rotor(m.get("f_min"), n),
        num(m["mass"]) * num(m["g"]),
        m.get("name", path),
    )


TRIPLES = {}


def triples(k):
    if k not in TRIPLES:
        TRIPLES[k] = np.array(list(itertools.combinations(range(k), 3)), dtype=np.intp).reshape(-1, 3)
    return TRIPLES[k]


def normals(A, t):
    """Cofactor normals of the column triples t of A (4 x k): T x 4."""
    a, b, c = A[:, t[:, 0]], A[:, t[:, 1]], A[:, t[:, 2]]  # 4 x T each

    def det(i, j, l):
        return (a[i] * (b[j] * c[l] - b[l] * c[j]) - a[j] * (b[i] * c[l] - b[l] * c[i]) + a[l] * (b[i] * c[j] - b[j] * c[i]))

    return np.stack([det(1, 2, 3), -det(0, 2, 3), det(0, 1, 3), -det(0, 1, 2)], axis=1)


def pattern(Ca, frame, failed):
    """(rank4, compensable, compensable_unlimited, acai, threshold or None)."""
    working = np.ones(frame.n, dtype=bool)
    working[list(failed)] = False
    A = Ca[:, working]
    k = A.shape[1]
    if k < 3:
        return False, False, False, 0.0, None
    xi = normals(A, triples(k))
    norm = np.linalg.norm(xi, axis=1)
    scale = np.prod(np.linalg.norm(A, axis=0)[triples(k)], axis=1)
    keep = norm > EPS * scale
    xi = xi[keep] / norm[keep, None]
    d = xi @ A  # T x k
    d[np.abs(d) < EPS] = 0.0
    if not np.any(d):
        return False, False, False, 0.0, None
    b = xi[:, 0] * frame.weight
    b[np.abs(b) < EPS * frame.weight] = 0.0
    lo, hi = frame.lo[working], frame.hi[working]
    reverses = lo < 0
    up = np.maximum(d * lo, d * hi).sum(axis=1)
    down = -np.minimum(d * lo, d * hi).sum(axis=1)
    pos = np.any((d > 0) | ((d < 0) & reverses), axis=1)
    neg = np.any((d < 0) | ((d > 0) & reverses), axis=1)
    unlimited = bool(np.all(np.where(b > 0, pos, np.where(b < 0, neg, pos & neg))))
    if frame.limited:
        acai = float(np.minimum(up - b, b + down).min())
    else:
        support = np.concatenate([b[pos & ~neg], -b[neg & ~pos]])
        acai = float(support.min()) if support.size else 0.0
    compensable = acai > EPS * frame.weight and (unlimited or frame.limited)
    threshold = None
    if unlimited:
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(b > 0, b / up, np.where(b < 0, -b / down, 0.0))
        s = float(ratio.max()) if ratio.size else 0.0
        threshold = s * frame.n * float(frame.hi.max()) / frame.weight
    return True, compensable, unlimited, acai, threshold


def analyze(frame, max_failures, spins=None):
    Ca = frame.effectiveness(spins)
    out = []
    for k in range(max_failures + 1):
        for failed in itertools.combinations(range(frame.n), k):
            out.append((failed, pattern(Ca, frame, failed)))
    return out


def summary(frame, verdicts, max_failures):
    counts = [[0, 0] for _ in range(max_failures + 1)]
    thresholds, worst = [], 0.0
    for k in range(max_failures + 1):
        for failed, (rank4, comp, unlim, acai, t) in verdicts:
            if len(failed) != k:
                continue
            counts[k][0] += comp
            counts[k][1] += 1
            worst = max(worst, t) if (worst is not None and unlim) else None
        thresholds.append(worst)
    return counts, thresholds


def fmt_t(t):
    return "never" if t is None else f"{t:.6f}"


def close_le(x, y):
    """x <= y for thresholds (None = infinity), with the tolerance."""
    if y is None:
        return True
    if x is None:
        return False
    return x <= y + EPS * max(1.0, abs(y))


def search(frame, max_failures):
    n = frame.n
    rows = []
    for key in range(1 << n):
        spins = "".join("P" if key >> (n - 1 - i) & 1 else "N" for i in range(n))
        counts, thresholds = summary(frame, analyze(frame, max_failures, spins), max_failures)
        rows.append((spins, [c[0] for c in counts], thresholds))

    def dominates(a, b):
        ge = all(x >= y for x, y in zip(a[1], b[1])) and all(close_le(x, y) for x, y in zip(a[2], b[2]))
        strict = any(x > y for x, y in zip(a[1], b[1])) or any(
            not close_le(y, x) for x, y in zip(a[2], b[2])
        )
        return ge and strict

    front = [r for r in rows if not any(dominates(o, r) for o in rows)]
    return rows, front


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("model", help="a model file, or quad/hexa/octo/dodeca")
    ap.add_argument("arrangement", nargs="?", help="spins of a built-in frame")
    ap.add_argument("--max-failures", type=int, help="K (default n - 4)")
    ap.add_argument("--search", action="store_true", help="every spin string of the frame")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    frame = load(args.model, args.arrangement)
    k = args.max_failures if args.max_failures is not None else max(frame.n - 4, 0)
    if not 0 <= k <= frame.n:
        raise SystemExit(f"error: --max-failures {k}: not in 0..={frame.n}")
    start = time.perf_counter()
    if args.search:
        rows, front = search(frame, k)
        secs = time.perf_counter() - start
        report = {
            "frame": frame.name,
            "strings": len(rows),
            "max_failures": k,
            "front": [{"spins": s, "counts": c, "thresholds": t} for s, c, t in front],
            "seconds": secs,
        }
        if args.json:
            print(json.dumps(report))
        else:
            print(f"{frame.name}: {len(rows)} spin strings to {k} failures in {secs:.3f} s; front {len(front)} strings")
            for s, c, t in front[:20]:
                print(f"  {s}  counts {c}  thresholds {' '.join(fmt_t(x) for x in t)}")
        return
    verdicts = analyze(frame, k)
    secs = time.perf_counter() - start
    counts, thresholds = summary(frame, verdicts, k)
    if args.json:
        print(json.dumps({
            "frame": frame.name,
            "max_failures": k,
            "patterns": len(verdicts),
            "counts": {str(i): c[0] for i, c in enumerate(counts)},
            "analysed": {str(i): c[1] for i, c in enumerate(counts)},
            "thresholds": thresholds,
            "seconds": secs,
        }))
    else:
        print(f"{frame.name}: {len(verdicts)} patterns to {k} failures in {secs:.3f} s")
        print("k  compensable/analysed  threshold (n f_max/(m g))")
        for i, (c, t) in enumerate(zip(counts, thresholds)):
            print(f"{i}  {c[0]}/{c[1]}  {fmt_t(t)}")


if __name__ == "__main__":
    sys.exit(main())
