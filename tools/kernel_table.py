#!/usr/bin/env python3
"""Run every kernel of kernels/ on traxsim at two chip sizes and print the Markdown table of
docs/PERFORMANCE.md ("Kernels"). Usage: python3 tools/kernel_table.py [traxsim binary]"""
import json, os, subprocess, sys, tempfile

traxsim = sys.argv[1] if len(sys.argv) > 1 else "target/release/traxsim"
chips = [("1 TM x 8", ["--num-TMs", "1", "--num-thread-procs", "8"]),
         ("8 TMs x 32", ["--num-TMs", "8", "--num-thread-procs", "32"])]
runs = [
    ("gradient", "128x128, no scene", ["--no-scene"]),
    ("box", "Cornell 128x128", []),
    ("triangles", "Cornell 128x128", []),
    ("bvh", "Cornell 128x128", []),
    ("pathtracer", "Cornell 64x64, 4 spp, depth 3", ["--width", "64", "--height", "64", "--num-samples", "4", "--ray-depth", "3"]),
]
print("| kernel | scene | chip | cycles | primary rays/s at 1 GHz | IPC per TM | host s |")
print("|---|---|---|---|---|---|---|")
for name, scene, extra in runs:
    for chip, copts in chips:
        with tempfile.NamedTemporaryFile(suffix=".json") as js:
            cmd = [traxsim, f"kernels/{name}.s", "--no-png", "--no-cpi", "--stats-json", js.name] + extra + copts
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            r = json.load(open(js.name))
        ipc = sum(t["ipc"] for t in r["tms"]) / len(r["tms"])
        rays = "-" if name == "gradient" else f"{r['mrays_per_second']:.2f} M"
        print(f"| {name} | {scene} | {chip} | {r['cycles']:,} | {rays} | {ipc:.2f} | {r['host']['seconds']:.1f} |")
