#!/usr/bin/env python3
"""Turns a 'sixdof check' summary.csv into the markdown tables of docs/results.md.

usage: scripts/results_table.py out/summary.csv > docs/results.md
"""
import csv
import sys
from collections import OrderedDict


def main(path):
    rows = [r for r in csv.DictReader(open(path)) if r["signal"]]
    cases = list(OrderedDict.fromkeys(r["case"] for r in rows))
    signals = list(OrderedDict.fromkeys(r["signal"] for r in rows))
    cell = {}
    for r in rows:  # one row per (case, signal, sim); the signal-level fields repeat
        cell[(r["case"], r["signal"])] = r
    out = sys.stdout
    out.write("| signal | " + " | ".join(cases) + " |\n|---|" + "---:|" * len(cases) + "\n")
    for s in signals:
        line = [s]
        for c in cases:
            r = cell.get((c, s))
            if r is None:
                line.append(".")
                continue
            if r["nearest_dev"] in ("", "nan"):
                line.append(r["verdict"])
                continue
            dev, tol = float(r["nearest_dev"]), r["tolerance"]
            mark = "" if r["verdict"] == "inside" else " **" + r["verdict"] + "**"
            if tol in ("", "nan"):
                line.append(f"{dev:.2g} (S{r['nearest_sim']}){mark}")
            else:
                line.append(f"{dev:.2g} / {float(tol):.2g} (S{r['nearest_sim']}){mark}")
        out.write("| " + " | ".join(line) + " |\n")


if __name__ == "__main__":
    main(sys.argv[1])
