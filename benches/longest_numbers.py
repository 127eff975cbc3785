#!/usr/bin/env python3
"""Models whose every number has the longest text the input limits accept
(40 significant digits with an exponent: NumberLimits::INPUT, docs/model-format.md "Model
files"), for timing `verify` on the worst accepted inputs.

    python3 benches/longest_numbers.py quad  > /tmp/quad-long.json   # quad-x geometry, 7 conditions
    python3 benches/longest_numbers.py octo  > /tmp/octo-long.json   # octo NNPPNNPP, 7 conditions
    python3 benches/longest_numbers.py 16    > /tmp/16-long.json     # 16 rotors, explicit r/deg frame
    time target/release/rotorproof verify /tmp/quad-long.json
    time target/release/rotorproof verify /tmp/16-long.json --max-failures 1

The digits are pseudo-random with a fixed seed (so the files are reproducible)
and differ per field and per arm length, so nothing cancels. `--digits D`
shortens them, to see how the time grows with D.
"""
import json
import random
import sys

DIGITS = 40


def number(exponent):
    """A positive decimal of DIGITS significant digits, about 10^exponent."""
    d = str(random.randint(10 ** (DIGITS - 1), 10 ** DIGITS - 1))
    return f"{d[0]}.{d[1:]}e{exponent}"


def physical(model):
    """Every physical number of `model` replaced by a longest one; expectations dropped."""
    for key, e in [("c_m", -3), ("mass", 0), ("g", 0)]:
        model[key] = number(e)
    model["inertia"] = {"J_x": number(-3), "J_y": number(-3), "J_z": number(-3)}
    model["drag"] = {"c_t": number(-1), "c_r": number(-3)}
    model.pop("expect", None)
    model.get("envelope", {}).pop("expect", None)
    return model


def shipped(name):
    with open(f"models/{name}.json") as f:
        model = physical(json.load(f))
    model["frame"]["regular"]["arm_length"] = number(-1)
    return model


def sixteen():
    slots = random.sample(range(24), 16)
    model = {
        "name": "16 rotors, longest numbers",
        "frame": {"explicit": [{"r": number(-1), "deg": 15 * k} for k in slots]},
        "spins": "".join(random.choice("NP") for _ in slots),
        "f_max": number(1),
    }
    return physical(model)


def main():
    global DIGITS
    args = sys.argv[1:]
    if "--digits" in args:
        i = args.index("--digits")
        DIGITS = int(args[i + 1])
        del args[i : i + 2]
    random.seed(3)
    kind = args[0] if args else "quad"
    model = {"quad": lambda: shipped("quad-x"), "octo": lambda: shipped("octo-nnppnnpp"), "16": sixteen}[kind]()
    print(json.dumps(model, indent=1))


if __name__ == "__main__":
    main()
