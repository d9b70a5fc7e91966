#!/usr/bin/env python3
"""Cross-check traxsim's LDR-FLIP (accuracy/src/flip.rs) against NVIDIA's own
implementation, the `flip-evaluator` package on PyPI.

    pip install flip-evaluator numpy pillow
    cargo build --release -p traxsim
    python3 tools/flip_crosscheck.py [--traxsim target/release/traxsim] [--write-expected]

For each image pair of simulator/tests/data/flip/ and each pixels-per-degree setting, it runs
NVIDIA's evaluator and `traxsim --compare REF TEST --ppd P --flip-map X.pfm`, and prints the
means and the largest per-pixel difference of the two error maps. With --write-expected it
writes NVIDIA's figures (the mean and every 7th pixel of the map) to
simulator/tests/data/flip/expected.json, which simulator/tests/reference_flip_nvidia.rs checks
traxsim against, so that test needs neither Python nor NVIDIA's package.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import flip_evaluator
import numpy as np
from PIL import Image

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "simulator", "tests", "data", "flip")
PAPER_PPD = 0.7 * (3840 / 0.7) * np.pi / 180  # the FLIP paper's default viewing condition
PAIRS = [
    ("pattern.png", "pattern-noisy.png", [PAPER_PPD, 30.0, 10.0]),
    ("cornell-reference.png", "cornell-naive.png", [PAPER_PPD]),
    ("cornell-reference.png", "cornell-approx.png", [PAPER_PPD]),
]
STRIDE = 7


def load(name):
    return np.asarray(Image.open(os.path.join(DATA, name)).convert("RGB"), dtype=np.float32) / 255.0


def read_pfm_channel0(path):
    with open(path, "rb") as f:
        data = f.read()
    magic, dims, scale, rest = data.split(b"\n", 3)
    w, h = map(int, dims.split())
    dtype = "<f4" if float(scale) < 0 else ">f4"
    a = np.frombuffer(rest[: 12 * w * h], dtype=dtype).reshape(h, w, 3)
    return a[::-1, :, 0].reshape(-1)  # PFM is bottom row first


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--traxsim", default=os.path.join(ROOT, "target", "release", "traxsim"))
    ap.add_argument("--write-expected", action="store_true")
    args = ap.parse_args()
    expected = []
    print("| reference | test | ppd | NVIDIA mean | traxsim mean | largest per-pixel difference |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for ref, test, ppds in PAIRS:
            for ppd in ppds:
                nv_map, nv_mean, _ = flip_evaluator.evaluate(
                    load(ref), load(test), "LDR", applyMagma=False, parameters={"ppd": float(ppd)}
                )
                nv_map = np.asarray(nv_map, dtype=np.float64).reshape(-1)
                out = os.path.join(tmp, "map.pfm")
                subprocess.run(
                    [args.traxsim, "--compare", os.path.join(DATA, ref), os.path.join(DATA, test),
                     "--ppd", repr(float(ppd)), "--flip-map", out],
                    check=True, stdout=subprocess.DEVNULL,
                )
                ours = read_pfm_channel0(out).astype(np.float64)
                print(f"| {ref} | {test} | {ppd:.2f} | {nv_mean:.7f} | {ours.mean():.7f} | "
                      f"{np.abs(ours - nv_map).max():.1e} |")
                expected.append({
                    "reference": ref,
                    "test": test,
                    "ppd": float(ppd),
                    "mean": float(nv_mean),
                    "stride": STRIDE,
                    "samples": [round(float(v), 7) for v in nv_map[::STRIDE]],
                })
    if args.write_expected:
        info = {
            "generated_by": "tools/flip_crosscheck.py --write-expected",
            "nvidia_package": "flip-evaluator " + getattr(flip_evaluator, "__version__", "1.7"),
            "pairs": expected,
        }
        with open(os.path.join(DATA, "expected.json"), "w") as f:
            # one line per pair, so a re-generation diffs pair by pair
            f.write('{"generated_by": %s, "nvidia_package": %s, "pairs": [\n' % (
                json.dumps(info["generated_by"]), json.dumps(info["nvidia_package"])))
            f.write(",\n".join(json.dumps(p) for p in info["pairs"]))
            f.write("\n]}\n")
        print("wrote", os.path.join(DATA, "expected.json"), file=sys.stderr)


if __name__ == "__main__":
    main()
