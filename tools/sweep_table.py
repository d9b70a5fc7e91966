#!/usr/bin/env python3
"""The Markdown table of docs/sweeps.md from a `--sweep-csv` file: one row per point with its
Pareto-front membership (performance against area, and against energy: no other point is at
least as fast for at most the area, or energy, and better in one), as the `--sweep-svg` plot
marks it.

Usage: python3 tools/sweep_table.py cornell-sweep.csv
"""
import csv, sys


def front(rows, cost):
    """Indices of the points no other point dominates in (rays/s up, cost down)."""
    out = set()
    for i, a in enumerate(rows):
        dominated = any(
            b["mrays"] >= a["mrays"] and b[cost] <= a[cost] and (b["mrays"] > a["mrays"] or b[cost] < a[cost])
            for j, b in enumerate(rows) if j != i
        )
        if not dominated:
            out.add(i)
    return out


def main():
    with open(sys.argv[1], newline="") as f:
        raw = [r for r in csv.DictReader(f) if r["status"] == "ok"]
    rows = [
        {
            "point": int(r["point"]), "tms": int(r["num-TMs"]), "tpt": int(r["num-thread-procs"]),
            "cycles": int(r["cycles"]), "mrays": float(r["mrays_per_second"]), "area": float(r["area_mm2"]),
            "energy": float(r["energy_j"]) * 1e3, "per_mm2": float(r["rays_per_second_per_mm2"]) / 1e6,
            "per_j": float(r["rays_per_joule"]) / 1e6, "ipc": float(r["ipc"]),
            "l1": float(r["l1_hit_rate"]), "l2": float(r["l2_hit_rate"]),
        }
        for r in raw
    ]
    by_area, by_energy = front(rows, "area"), front(rows, "energy")
    print("| point | TMs | threads/TM | cycles | M rays/s | area mm² | energy mJ | M rays/s per mm² | M rays/J | IPC | L1 hit | L2 hit | front |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|:---|")
    for i, r in enumerate(rows):
        fr = ", ".join(n for n, s in (("area", by_area), ("energy", by_energy)) if i in s)
        print(f"| {r['point']} | {r['tms']} | {r['tpt']} | {r['cycles']:,} | {r['mrays']:.3f} | {r['area']:.2f} | {r['energy']:.2f} | "
              f"{r['per_mm2']:.3f} | {r['per_j']:.3f} | {r['ipc']:.2f} | {r['l1']:.3f} | {r['l2']:.3f} | {fr} |")


if __name__ == "__main__":
    main()
