#!/usr/bin/env python3
"""Whole-process figures of issue #14 (items 5 and 6): rotorproof against the
numpy ACAI baseline (benches/acai_numpy.py) on the same patterns, and how
rotorproof's cost grows with the rotor count n and the depth K.

    cargo build --release && pip install numpy
    python3 benches/scale.py --label before            # measure, save, print the tables
    python3 benches/scale.py --label after --readme    # … and rewrite docs/benchmarks.md's tables
    python3 benches/scale.py --render --readme         # only re-render the saved results

Each measurement is a whole process under `/usr/bin/time -f "%e %M"` (wall
seconds, peak RSS): `target/release/rotorproof verify MODEL --max-failures K
--json` (or `search FRAME --max-failures K --json -q`) and `python3
benches/acai_numpy.py …` of the same patterns, alternated `--repeat` times;
the tables give medians and the ratio numpy/rotorproof (above 1: rotorproof
is faster). The verdict counts of both are compared (for a search: every
class rotorproof puts on its Pareto front is on numpy's, and the front sizes
agree once rotorproof's orbits are counted).

Growth: `verify models/bench/ring-N.json` (benches/ring_frames.py) for N = 4…16
and K = 1, 2, 3 and the default n − 4, once each (`--growth-repeat`), with a
`--timeout`; a cell is not run when the same frame timed out at a smaller K
(its patterns are a superset). Cost is not monotone in N across these frames
(ring-12's 30° steps are cheaper than ring-11's), so N is not used to skip. The exponent a of time ≈ c·(patterns·C(n,3))^a, the work of deciding
every pattern against the table of C(n,3) facets, is fitted by least squares
on log–log over the cells that took at least 0.5 s.

Results are saved to benches/results/scale-LABEL.json; the tables show one
column per saved label ("before" = main's code before issue #14's filtered
analysis, "after" once it lands), so a rerun with a new label adds a column.
`--readme` replaces docs/benchmarks.md's text between the markers
<!-- scale:begin --> and <!-- scale:end -->.
"""
import argparse
import datetime
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benches" / "results"
BIN = ROOT / "target" / "release" / "rotorproof"
NUMPY = [sys.executable, str(ROOT / "benches" / "acai_numpy.py")]
BEGIN, END = "<!-- scale:begin -->", "<!-- scale:end -->"
LABELS = ["before", "after"]

# (name, rotorproof arguments, acai_numpy arguments, kind)
CASES = [
    ("octo NNPPNNPP, K = 4", ["verify", "models/bench/octo-nnppnnpp.json", "--max-failures", "4"],
     ["models/bench/octo-nnppnnpp.json", "--max-failures", "4"], "verify"),
    ("irregular-10, K = 3", ["verify", "models/bench/irregular-10.json", "--max-failures", "3"],
     ["models/bench/irregular-10.json", "--max-failures", "3"], "verify"),
    ("irregular-16, K = n − 4 = 12", ["verify", "models/bench/irregular-16.json"],
     ["models/bench/irregular-16.json"], "verify"),
    ("search hexa, K = 2", ["search", "hexa", "--max-failures", "2", "-q"],
     ["hexa", "--search", "--max-failures", "2"], "search"),
    ("search octo, K = 2", ["search", "octo", "--max-failures", "2", "-q"],
     ["octo", "--search", "--max-failures", "2"], "search"),
    ("search octo, K = 4", ["search", "octo", "--max-failures", "4", "-q"],
     ["octo", "--search", "--max-failures", "4"], "search"),
]
GROWTH_N = range(4, 17)
GROWTH_K = ["1", "2", "3", "default"]


def run(cmd, timeout):
    """(wall s, peak RSS KiB, stdout) of one process, or None on timeout; the
    wall time by perf_counter around /usr/bin/time (finer than its %e)."""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as t:
        full = ["/usr/bin/time", "-f", "%e %M", "-o", t.name] + [str(c) for c in cmd]
        start = time.perf_counter()
        try:
            p = subprocess.run(full, cwd=ROOT, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return None
        wall = time.perf_counter() - start
        if p.returncode != 0:
            raise SystemExit(f"error: {' '.join(map(str, cmd))} exited {p.returncode}: {p.stderr.strip()[-500:]}")
        rss = t.read().split()[-1]
        return wall, int(rss), p.stdout


def rotorproof_counts(out):
    r = json.loads(out)
    return {k: int(v) for k, v in r["failures"]["counts"].items()}, len(r["failures"]["patterns"])


def agree_search(rp, npy):
    """rotorproof's front ⊆ numpy's front, and numpy's front = the front's orbits."""
    r, f = json.loads(rp), json.loads(npy)
    rows = next(v for v in (r.get("rows"), r.get("classes"), r.get("front")) if isinstance(v, list))
    front = [c for c in rows if c.get("front", True)]
    size = lambda o: int(o["size"]) if isinstance(o, dict) else int(o)
    fl = {x["spins"] for x in f["front"]}
    agree = {c["spins"] for c in front} <= fl and sum(size(c["orbit"]) for c in front) == len(fl)
    return agree, r.get("strings", f["strings"])


def measure_case(case, repeat, timeout):
    name, rp_args, np_args, kind = case
    rp_runs, np_runs = [], []
    rp_out = np_out = None
    for _ in range(repeat):
        a = run([BIN] + rp_args + ["--json"], timeout)
        b = run(NUMPY + np_args + ["--json"], timeout)
        if a is None or b is None:
            return {"case": name, "status": "timeout", "timeout": timeout}
        rp_runs.append(a[:2])
        np_runs.append(b[:2])
        rp_out, np_out = a[2], b[2]
    if kind == "verify":
        counts, patterns = rotorproof_counts(rp_out)
        agree = counts == {k: int(v) for k, v in json.loads(np_out)["counts"].items()}
        size = f"{patterns} patterns"
    else:
        agree, strings = agree_search(rp_out, np_out)
        size = f"{strings} strings"
    med = lambda runs, i: statistics.median(r[i] for r in runs)
    return {
        "case": name,
        "status": "ok",
        "size": size,
        "agree": agree,
        "rotorproof": {"time": med(rp_runs, 0), "rss_kib": med(rp_runs, 1), "runs": rp_runs},
        "numpy": {"time": med(np_runs, 0), "rss_kib": med(np_runs, 1), "runs": np_runs},
    }


def patterns(n, k):
    return sum(math.comb(n, j) for j in range(k + 1))


def measure_growth(repeat, timeout, log, max_n):
    cells = []
    timed_out = set()  # (n, k) that timed out
    for n in [n for n in GROWTH_N if n <= max_n]:
        done = {}
        for ks in GROWTH_K:
            k = n - 4 if ks == "default" else int(ks)
            if k > n:
                continue
            if k in done:
                cells.append(dict(done[k], K=ks))
                continue
            cell = {"n": n, "K": ks, "k": k, "patterns": patterns(n, k), "work": patterns(n, k) * math.comb(n, 3)}
            if any((n, j) in timed_out for j in range(k)):
                cell["status"] = "skipped"
                timed_out.add((n, k))
            else:
                runs = []
                for _ in range(repeat):
                    r = run([BIN, "verify", f"models/bench/ring-{n}.json", "--max-failures", str(k), "--json"], timeout)
                    if r is None:
                        break
                    runs.append(r[:2])
                if len(runs) < repeat:
                    cell["status"] = "timeout"
                    timed_out.add((n, k))
                else:
                    cell.update(status="ok", time=statistics.median(r[0] for r in runs), rss_kib=statistics.median(r[1] for r in runs))
            cell["timeout"] = timeout
            log(f"growth n={n} K={k}: {cell.get('status')} {cell.get('time', '')}")
            done[k] = cell
            cells.append(cell)
    return cells


def fit(cells, key="time", floor=0.5):
    pts = [(math.log(c["work"]), math.log(c[key])) for c in cells if c.get("status") == "ok" and c[key] >= floor]
    pts = list({p for p in pts})
    if len(pts) < 3:
        return None
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    sxy = sum((x - mx) * (y - my) for x, y in pts)
    a = sxy / sxx
    c = my - a * mx
    ss = sum((y - my) ** 2 for _, y in pts)
    res = sum((y - (c + a * x)) ** 2 for x, y in pts)
    return {"exponent": a, "coefficient": math.exp(c), "r2": 1 - res / ss if ss else 1.0, "points": len(pts)}


def machine():
    cpu = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    mem = ""
    try:
        kb = int(next(l for l in open("/proc/meminfo") if l.startswith("MemTotal")).split()[1])
        mem = f", {kb / 2**20:.0f} GiB"
    except (OSError, StopIteration):
        pass
    return f"{os.cpu_count()} cores ({cpu}){mem}, {platform.system()} {platform.release()}, Python {platform.python_version()}"


def load_saved():
    saved = {}
    for label in LABELS + sorted(p.stem[6:] for p in RESULTS.glob("scale-*.json")):
        p = RESULTS / f"scale-{label}.json"
        if p.exists() and label not in saved:
            saved[label] = json.loads(p.read_text())
    return saved


def secs(t):
    return f"{t:.2f} s" if t >= 0.1 else f"{t * 1000:.0f} ms"


def mb(kib):
    return f"{kib / 1024:.0f} MB"


def render(saved):
    labels = list(saved)
    out = []
    first = saved[labels[0]]
    for label in labels:
        r = saved[label]
        out.append(f"- **{label}**: {r['date']}, commit `{r['commit']}`, {r['machine']}; {r['note']}")
    out.append("")
    head = ["case", "size"]
    for label in labels:
        head += [f"rotorproof ({label})", f"numpy ({label})", f"numpy / rotorproof ({label})"]
    head.append("verdicts agree")
    out.append("| " + " | ".join(head) + " |")
    out.append("|" + " --- |" * len(head))
    for i, case in enumerate(first["cases"]):
        row = [case["case"], case.get("size", "")]
        agree = []
        for label in labels:
            c = saved[label]["cases"][i] if i < len(saved[label]["cases"]) else {"status": "missing"}
            if c["status"] != "ok":
                row += [f"> {c.get('timeout', 0):.0f} s" if c["status"] == "timeout" else "—", "—", "—"]
                continue
            rp, npy = c["rotorproof"], c["numpy"]
            row += [f"{secs(rp['time'])}, {mb(rp['rss_kib'])}", f"{secs(npy['time'])}, {mb(npy['rss_kib'])}",
                    f"{npy['time'] / rp['time']:.2f}×"]
            agree.append("yes" if c["agree"] else "**no**")
        row.append(", ".join(sorted(set(agree))) or "—")
        out.append("| " + " | ".join(row) + " |")
    for label in labels:
        r = saved[label]
        if not r.get("growth"):
            continue
        out.append("")
        out.append(f"Growth ({label}): `verify models/bench/ring-N.json --max-failures K --json`, time and peak RSS "
                   f"(patterns in parentheses; > T: timed out after T s; not run: the same frame timed out at a smaller K, or, in "
                   f"the before run, a frame with fewer rotors at no larger K did).")
        out.append("")
        out.append("| n | " + " | ".join(f"K = {k}" if k != "default" else "K = n − 4" for k in GROWTH_K) + " |")
        out.append("| --- |" + " --- |" * len(GROWTH_K))
        by = {(c["n"], c["K"]): c for c in r["growth"]}
        for n in GROWTH_N:
            row = [str(n)]
            for ks in GROWTH_K:
                c = by.get((n, ks))
                if c is None:
                    row.append("—")
                elif c["status"] == "ok":
                    row.append(f"{secs(c['time'])}, {mb(c['rss_kib'])} ({c['patterns']})")
                elif c["status"] == "timeout":
                    row.append(f"> {c['timeout']:.0f} s ({c['patterns']})")
                else:
                    row.append(f"not run ({c['patterns']})")
            out.append("| " + " | ".join(row) + " |")
        f, m = r.get("fit"), r.get("fit_rss")
        if f:
            out.append("")
            out.append(f"Fitted ({label}, {f['points']} cells ≥ 0.5 s): time ≈ {f['coefficient']:.3g} s · "
                       f"(patterns · C(n,3))^{f['exponent']:.2f}, R² = {f['r2']:.3f}"
                       + (f"; peak RSS ≈ {m['coefficient'] / 1024:.3g} MB · (patterns · C(n,3))^{m['exponent']:.2f}, "
                          f"R² = {m['r2']:.3f}." if m else "."))
    return "\n".join(out) + "\n"


def splice_readme(text):
    p = ROOT / "docs" / "benchmarks.md"
    s = p.read_text()
    if BEGIN not in s or END not in s:
        raise SystemExit(f"error: docs/benchmarks.md has no {BEGIN} … {END} markers")
    head, rest = s.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    p.write_text(head + BEGIN + "\n" + text + END + tail)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--label", default="before", help="column name of this run (before, after, …)")
    ap.add_argument("--repeat", type=int, default=3, help="runs of each case (median)")
    ap.add_argument("--growth-repeat", type=int, default=1, help="runs of each growth cell (median)")
    ap.add_argument("--timeout", type=float, default=300, help="seconds per process")
    ap.add_argument("--only", choices=["cases", "growth"], help="measure only these (keep the saved rest)")
    ap.add_argument("--max-n", type=int, default=16, help="growth rows up to this n")
    ap.add_argument("--cases", help="only the cases whose name contains this text")
    ap.add_argument("--note", default="", help="conditions of the run, printed with the label")
    ap.add_argument("--render", action="store_true", help="measure nothing, render the saved results")
    ap.add_argument("--readme", action="store_true", help="rewrite docs/benchmarks.md between the markers")
    args = ap.parse_args()
    log = lambda s: print(s, file=sys.stderr, flush=True)
    if not args.render:
        if not BIN.exists():
            raise SystemExit(f"error: {BIN} missing: cargo build --release first")
        path = RESULTS / f"scale-{args.label}.json"
        r = json.loads(path.read_text()) if path.exists() else {}
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
        r.update(
            date=datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            commit=commit,
            machine=machine(),
            note=args.note or f"load average {os.getloadavg()[0]:.1f} at the start",
        )
        if args.only != "growth":
            r["cases"] = []
            for case in [c for c in CASES if args.cases is None or args.cases in c[0]]:
                c = measure_case(case, args.repeat, args.timeout)
                log(f"{c['case']}: {c['status']} {c.get('rotorproof', {}).get('time', '')} {c.get('numpy', {}).get('time', '')}")
                r["cases"].append(c)
        if args.only != "cases":
            r["growth"] = measure_growth(args.growth_repeat, args.timeout, log, args.max_n)
            r["fit"] = fit(r["growth"], "time", 0.5)
            ok = [c for c in r["growth"] if c.get("status") == "ok" and c.get("time", 0) >= 0.5]
            r["fit_rss"] = fit(ok, "rss_kib", 0) if ok else None
        RESULTS.mkdir(exist_ok=True)
        path.write_text(json.dumps(r, indent=1) + "\n")
    saved = load_saved()
    if not saved:
        raise SystemExit("error: no saved results in benches/results/")
    text = render(saved)
    print(text, end="")
    if args.readme:
        splice_readme(text)


if __name__ == "__main__":
    sys.exit(main())
