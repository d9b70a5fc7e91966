#!/usr/bin/env python3
"""traxsim against simtrax on the ray-tracing runs of `traxsim --bench` (issue 13), side by
side in one run: the same kernels/*.s, scene files, image size and chip on both, one after the
other, so that each row's ratio is measured under the same machine load (printed with the
table). For each run: simtrax's wall time (one run), traxsim's (best of --reps), the ratio,
both cycle counts and whether the images are byte-identical (both write simtrax's PPM).

simtrax is the oracle, never a test: this is a tool, run by hand (docs/PERFORMANCE.md).

Usage:
    python3 tools/simtrax_side_by_side.py SIMTRAX TRAXSIM [--quick] [--reps N] [--only SUBSTR]

SIMTRAX is a simtrax binary built from github.com/dkoptacs/simtrax (sim/; it needs
`--num-regs 128`, given here); its sample configs are looked for at
SIMTRAX/../../samples/configs (default.config, dcacheparams.txt, icacheparams.txt,
usimm_configs/). The built-in Cornell box of traxsim's bench is the Cornell OBJ of
../shared/scenes here, which simtrax can load; --quick skips dragon-871k (about 100 s of
simtrax per run).
"""
import argparse, filecmp, os, re, subprocess, sys, tempfile, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENES = os.environ.get("TRAX_SCENES", os.path.join(ROOT, "..", "shared", "scenes"))
if not os.path.isdir(SCENES):
    SCENES = "/work/shared/scenes"

# (kernel, scene folder, obj name, image size, samples, depth)
RUNS = [
    ("bvh.s", "cornell", "CornellBox", 64, 1, 1),
    ("pathtracer.s", "cornell", "CornellBox", 32, 2, 2),
    ("bvh.s", "dragon-871k", "dragon-871k", 64, 1, 1),
    ("pathtracer.s", "dragon-871k", "dragon-871k", 32, 2, 2),
]
# (label, TMs, threads per TM, icaches, banks)
CHIPS = [
    ("4 x 32, default.config", 4, 32, 1, 1),
    ("4 x 32, 4 icaches x 16 banks", 4, 32, 4, 16),
    ("32 x 32, default.config", 32, 32, 1, 1),
]


def scene_args(folder, obj):
    d = os.path.join(SCENES, folder)
    view = [f for f in os.listdir(d) if f.endswith(".view")]
    light = [f for f in os.listdir(d) if f.endswith(".light")]
    args = ["--model", os.path.join(d, obj + ".obj")]
    if view:
        args += ["--view-file", os.path.join(d, view[0])]
    if light:
        args += ["--light-file", os.path.join(d, light[0])]
    return args


def timed(cmd, cwd):
    t0 = time.monotonic()
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return time.monotonic() - t0, p


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("simtrax")
    ap.add_argument("traxsim")
    ap.add_argument("--quick", action="store_true", help="skip dragon-871k")
    ap.add_argument("--reps", type=int, default=3, help="traxsim runs per row (best taken)")
    ap.add_argument("--only", default="", help="only rows whose description contains this")
    a = ap.parse_args()
    simtrax, traxsim = os.path.abspath(a.simtrax), os.path.abspath(a.traxsim)
    configs = os.path.join(os.path.dirname(simtrax), "..", "..", "samples", "configs")
    cfg = lambda f: os.path.join(configs, f)
    common_simtrax = [
        "--num-regs", "128", "--config-file", cfg("default.config"), "--dcacheparams", cfg("dcacheparams.txt"),
        "--icacheparams", cfg("icacheparams.txt"), "--usimm-config", cfg("usimm_configs/gddr5_8ch.cfg"),
        "--vi-file", cfg("usimm_configs/1Gb_x16_amd2GHz.vi"),
    ]
    load = os.getloadavg()
    print(f"simtrax side by side: load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} at the start, {os.cpu_count()} CPUs\n")
    print("| kernel | scene | image | chip | simtrax s | traxsim s | ratio | cycles simtrax / traxsim (diff) | L1 / L2 hit rate simtrax | traxsim | energy mJ simtrax / traxsim | image |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    failed = False
    with tempfile.TemporaryDirectory() as tmp:
        for kernel, folder, obj, size, spp, depth in RUNS:
            if not os.path.exists(os.path.join(SCENES, folder, obj + ".obj")) or (a.quick and folder == "dragon-871k"):
                continue
            for label, tms, tpt, icaches, banks in CHIPS:
                desc = f"{kernel} {folder} {label}"
                if a.only not in desc:
                    continue
                asm = os.path.join(ROOT, "kernels", kernel)
                shape = ["--num-TMs", str(tms), "--num-thread-procs", str(tpt), "--num-icaches", str(icaches), "--num-icache-banks", str(banks),
                         "--width", str(size), "--height", str(size), "--num-samples", str(spp), "--ray-depth", str(depth)]
                scene = scene_args(folder, obj)
                st_dir, tx_dir = os.path.join(tmp, "s"), os.path.join(tmp, "t")
                os.makedirs(st_dir, exist_ok=True)
                os.makedirs(tx_dir, exist_ok=True)
                s_secs, s = timed([simtrax, "--load-assembly", asm] + scene + shape + common_simtrax + ["--output-prefix", "out"], st_dir)
                m = re.search(r"Total clock cycles:\s*(\d+)", s.stdout)
                if s.returncode != 0 or not m:
                    print(f"simtrax failed on {desc}:\n{s.stdout[-2000:]}", file=sys.stderr)
                    failed = True
                    continue
                s_cycles = int(m.group(1))
                grab = lambda pat, text: (lambda x: float(x.group(1)) if x else float("nan"))(re.search(pat, text, re.M))
                s_l1, s_l2 = grab(r"^L1 hit rate:\s*([0-9.]+)", s.stdout), grab(r"^L2 hit rate:\s*([0-9.]+)", s.stdout)
                s_energy = grab(r"^Energy consumption \(Joules\):(?:\n.*)*?\n\s*Total:\s*([0-9.]+)", s.stdout) * 1e3
                best, t_cycles = None, None
                for _ in range(a.reps):
                    t_secs, t = timed([traxsim, asm] + scene + shape + ["-o", "out.ppm"], tx_dir)
                    m = re.search(r"^cycles:\s*(\d+)", t.stdout, re.M)
                    if t.returncode != 0 or not m:
                        print(f"traxsim failed on {desc}:\n{t.stdout[-2000:]}", file=sys.stderr)
                        sys.exit(1)
                    t_cycles = int(m.group(1))
                    best = t_secs if best is None else min(best, t_secs)
                t_l1, t_l2 = grab(r"^L1: .*hit rate ([0-9.]+)", t.stdout), grab(r"^L2: .*hit rate ([0-9.]+)", t.stdout)
                t_energy = grab(r"^energy per frame:\s*([0-9.]+) mJ", t.stdout)
                same = filecmp.cmp(os.path.join(st_dir, "out.ppm"), os.path.join(tx_dir, "out.ppm"), shallow=False)
                diff = (t_cycles - s_cycles) / s_cycles * 100
                img = f"{size}x{size}" + (f", {spp} spp, depth {depth}" if spp > 1 else "")
                print(f"| {kernel} | {folder} | {img} | {label} | {s_secs:.2f} | {best:.2f} | {s_secs / best:.0f}x | {s_cycles} / {t_cycles} ({diff:+.2f}%) | {s_l1:.4f} / {s_l2:.4f} | {t_l1:.4f} / {t_l2:.4f} | {s_energy:.3f} / {t_energy:.3f} | {'identical' if same else 'DIFFERENT'} |", flush=True)
    load = os.getloadavg()
    print(f"\nload average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} at the end")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
