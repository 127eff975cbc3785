#!/usr/bin/env python3
"""Writes models/bench/ring-N.json (N = 4..16), the frames of the growth table
of issue #14 (benches/scale.py): N rotors at 15° steps spread round the circle
(rotor i at 15°·round(24 i / N)), radii with three significant digits in
[0.250, 0.350] m (a fixed irregular sequence, so no symmetry and long exact
coefficients), f_max = 4·m·g/N to three significant digits (thrust-to-weight
about 4), alternating spins NPNP…, Table 6.1 parameters.

    python3 benches/ring_frames.py [--check]

--check: exit 1 if a committed file differs from what this script writes.
"""
import json
import sys
from decimal import Decimal
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "models" / "bench"
MASS, G = Decimal("2"), Decimal("9.8")


def sig3(x):
    """x (a positive Decimal) rounded to three significant digits, as text."""
    return format(Decimal(format(x, ".3g")), "f")


def radius(i):
    # 0.250 … 0.350 m, three significant digits, no period shorter than 101.
    return f"0.{250 + (37 * i * i + 11 * i + 7) % 101:03d}"


def frame(n):
    return {
        "name": f"ring {n}",
        "description": (
            f"Growth-table frame of issue #14 (benches/ring_frames.py): {n} rotors at 15° steps, "
            "radii with three significant digits, f_max = 4·m·g/n to three digits, "
            "alternating spins; Table 6.1 parameters."
        ),
        "frame": {
            "explicit": [
                {"r": radius(i), "deg": 15 * ((48 * i + n) // (2 * n))} for i in range(n)
            ]
        },
        "spins": ("NP" * n)[:n],
        "c_m": "0.0025",
        "f_max": sig3(4 * MASS * G / n),
        "mass": "2",
        "inertia": {"J_x": "0.005", "J_y": "0.005", "J_z": "0.009"},
        "drag": {"c_t": "0.25", "c_r": "0.001"},
        "g": "9.8",
    }


def main():
    check = "--check" in sys.argv[1:]
    stale = []
    for n in range(4, 17):
        path = OUT / f"ring-{n}.json"
        text = json.dumps(frame(n), indent=2, ensure_ascii=False) + "\n"
        if check:
            if not path.exists() or path.read_text() != text:
                stale.append(path.name)
        else:
            path.write_text(text)
    if stale:
        print("stale: " + ", ".join(stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
