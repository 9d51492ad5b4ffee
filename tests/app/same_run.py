#!/usr/bin/python3
"""Exit 1 unless two `cdem run` folders hold the same results, bit for bit: every test's curve.csv,
monitor.csv and damage snapshots byte for byte, and summary.json equal in every number but the
wall-clock ones (keys `wall_seconds` and the `seconds` tables)."""
import json
import pathlib
import sys


def strip_clocks(x):
    if isinstance(x, dict):
        return {k: strip_clocks(v) for k, v in x.items() if k not in ("wall_seconds", "seconds")}
    if isinstance(x, list):
        return [strip_clocks(v) for v in x]
    return x


def main(a, b):
    a, b = pathlib.Path(a), pathlib.Path(b)
    bad = []
    files = sorted(p.relative_to(a) for p in a.glob("*/*") if p.suffix in (".csv", ".vtu") or p.name == "damage.pvd")
    if not files:
        bad.append(f"{a}: no test files")
    for f in files:
        if not (b / f).is_file() or (a / f).read_bytes() != (b / f).read_bytes():
            bad.append(str(f))
    sa, sb = (strip_clocks(json.loads((d / "summary.json").read_text())) for d in (a, b))
    if sa != sb:
        bad.append("summary.json")
    if bad:
        print(f"{a} and {b} differ in: {', '.join(bad)}")
        return 1
    print(f"{b}: the same as {a} ({len(files)} files and summary.json)")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
