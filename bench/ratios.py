#!/usr/bin/python3
"""Ratio table of nusselt_bench: ns/sample and strategy/cone per class and type.

    nusselt_bench --benchmark_format=json --benchmark_repetitions=3 > bench.json
    /usr/bin/python3 bench/ratios.py bench.json        # or: ... | bench/ratios.py -

With repetitions, the median aggregate is used; otherwise the single run. Standard
library only. --markdown prints a Markdown table (docs/performance.md uses it).
"""
import argparse
import json
import sys

STRATEGIES = ["cone", "parallel", "radial", "hybrid"]
CLASSES = ["ellipse", "ellipse_lune", "lune", "sun_full", "sun_horizon", "large", "mix"]
TYPES = ["float", "double"]

_SCALE = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def load(stream):
    data = json.load(stream)
    times, medians = {}, {}
    for b in data.get("benchmarks", []):
        if b.get("error_occurred"):
            continue
        name = b.get("run_name", b["name"])
        t = b["real_time"] * _SCALE.get(b.get("time_unit", "ns"), 1.0)
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[name] = t
        else:
            times.setdefault(name, []).append(t)
    out = {}
    for name, ts in times.items():
        out[name] = sorted(ts)[len(ts) // 2]
    out.update(medians)
    return data.get("context", {}), out


def table(times, prefix, markdown):
    rows = []
    for typ in TYPES:
        for cls in CLASSES:
            cone = times.get(f"{prefix}/cone/{cls}/{typ}")
            row = [cls, typ]
            for s in STRATEGIES:
                t = times.get(f"{prefix}/{s}/{cls}/{typ}")
                if t is None:
                    row.append("-")
                elif s == "cone" or cone is None:
                    row.append(f"{t:.1f}")
                else:
                    row.append(f"{t:.1f} ({t / cone:.2f}x)")
            if any(c != "-" for c in row[2:]):
                rows.append(row)
    if not rows:
        return ""
    head = ["class", "type", "cone ns", "parallel ns (ratio)", "radial ns (ratio)", "hybrid ns (ratio)"]
    if markdown:
        lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        lines += ["| " + " | ".join(r) + " |" for r in rows]
    else:
        w = [max(len(x) for x in col) for col in zip(head, *rows)]
        fmt = "  ".join("{:<%d}" % n for n in w)
        lines = [fmt.format(*head)] + [fmt.format(*r) for r in rows]
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json", nargs="?", default="-", help="nusselt_bench JSON output ('-': stdin)")
    ap.add_argument("--markdown", action="store_true", help="print Markdown tables")
    args = ap.parse_args()
    if args.json == "-":
        ctx, times = load(sys.stdin)
    else:
        with open(args.json) as f:
            ctx, times = load(f)
    if not times:
        sys.exit("ratios.py: no benchmark results in the input")
    if ctx:
        print(f"# {ctx.get('host_name', '?')}, {ctx.get('num_cpus', '?')} CPUs at "
              f"{ctx.get('mhz_per_cpu', '?')} MHz, {ctx.get('date', '')}")
    for prefix, title in [("Sample", "Sample: set-up + one sample (ns/sample, ratio to cone)"),
                          ("Map", "Map: sampling only, set-up excluded"),
                          ("Setup", "Setup: set-up only")]:
        if prefix == "Setup":
            rows = []
            for typ in TYPES:
                for cls in CLASSES:
                    c = times.get(f"Setup/cone/{cls}/{typ}")
                    p = times.get(f"Setup/projected/{cls}/{typ}")
                    if c is not None or p is not None:
                        rows.append((cls, typ, c, p))
            if rows:
                print(f"\n{title}")
                if args.markdown:
                    print("| class | type | cone ns | projected ns |\n|---|---|---|---|")
                for cls, typ, c, p in rows:
                    cs = "-" if c is None else f"{c:.1f}"
                    ps = "-" if p is None else f"{p:.1f}"
                    if args.markdown:
                        print(f"| {cls} | {typ} | {cs} | {ps} |")
                    else:
                        print(f"{cls:<13} {typ:<7} cone {cs:>8}  projected {ps:>8}")
            continue
        t = table(times, prefix, args.markdown)
        if t:
            print(f"\n{title}\n{t}")


if __name__ == "__main__":
    main()
