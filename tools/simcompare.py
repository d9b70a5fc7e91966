#!/usr/bin/env python3
"""Bit-identity check between two traxsim binaries: runs a matrix of kernels x scenes x chip
shapes x configs x modes on both and compares everything a run produces that does not depend
on the host: cycles and the whole --stats-json (minus its "host" timing section), the
--profile file, the image bytes, global memory after the run (--dump-memory), the memory
image before it (--write-mem-file: the BVH's node arrays and the layout), and the text
report with its host-time figures masked. It also prints each run's CPU seconds on both
binaries, side by side (a ratio, not a speed claim: the machine may be shared).

Usage:
    python3 tools/simcompare.py BASELINE NEW [--quick | --full] [--keep DIR] [--only SUBSTR]

--quick (default) uses the built-in Cornell box, the Cornell OBJ and the bunny; --full adds
dragon-48k and dragon-871k from ../shared/scenes (skipped with a note if absent). The kernels
are the worktree's kernels/*.s, the same files for both binaries. Exit code 1 on any
difference. Written for simspeed (issue 13): run it after every optimisation.
"""
import argparse, json, os, re, resource, shutil, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENES = os.environ.get("TRAX_SCENES", os.path.join(os.path.dirname(ROOT), "..", "shared", "scenes"))
if not os.path.isdir(SCENES):
    SCENES = "/work/shared/scenes"


def scene(name):
    """Options that load a scene from ../shared/scenes, or None when it is absent."""
    if name == "builtin":
        return []
    d = os.path.join(SCENES, name)
    obj = {"cornell": "CornellBox.obj"}.get(name, name + ".obj")
    view, light = ("cornell.view", "cornell.light") if name == "cornell" else (name + ".view", name + ".light")
    if not os.path.exists(os.path.join(d, obj)):
        return None
    return ["--model", os.path.join(d, obj), "--view-file", os.path.join(d, view), "--light-file", os.path.join(d, light)]


CHIPS = {"4x32": ["--num-TMs", "4", "--num-thread-procs", "32"], "32x32": ["--num-TMs", "32", "--num-thread-procs", "32"],
         "1x8": ["--num-TMs", "1", "--num-thread-procs", "8"]}
CONFIGS = {"default": [], "ic4x16": ["--num-icaches", "4", "--num-icache-banks", "16"], "fixed-dram": ["--disable-usimm"]}
KERNELS = {"bvh": [], "pathtracer": ["--num-samples", "2", "--ray-depth", "2"], "triangles": [], "box": []}


def matrix(full):
    """(name, options) of every run."""
    scenes = ["builtin", "cornell", "bunny"] + (["dragon-48k", "dragon-871k"] if full else [])
    runs = []
    for sc in scenes:
        sopts = scene(sc)
        if sopts is None:
            print(f"note: scene {sc} not found under {SCENES}; skipped")
            continue
        big = sc.startswith("dragon")
        size = ["--width", "32", "--height", "32"] if not big else ["--width", "48", "--height", "48"]
        for k in ["bvh", "pathtracer"]:
            for chip in ["4x32", "32x32"]:
                for cfg in ["default", "ic4x16"]:
                    if big and sc == "dragon-871k" and cfg != "default" and chip != "32x32":
                        continue  # keep the 871k rows few: its load dominates
                    base = [f"kernels/{k}.s"] + sopts + size + KERNELS[k] + CHIPS[chip] + CONFIGS[cfg]
                    runs.append((f"{k} {sc} {chip} {cfg} timing", base + ["--sim-threads", "1"]))
                runs.append((f"{k} {sc} {chip} functional", [f"kernels/{k}.s"] + sopts + size + KERNELS[k] + CHIPS[chip] + ["--functional"]))
        runs.append((f"memory image {sc}", ["kernels/bvh.s"] + sopts + size + ["--write-mem-file"]))
        runs.append((f"memory image {sc} simtrax layout", ["kernels/bvh.s"] + sopts + size + ["--layout", "simtrax", "--write-mem-file"]))
    # the other kernels, small chips, fixed DRAM, host threads, the issue trace
    for k in ["triangles", "box"]:
        runs.append((f"{k} builtin 1x8 default timing", [f"kernels/{k}.s", "--width", "32", "--height", "32"] + CHIPS["1x8"]))
    runs.append(("bvh builtin 4x32 fixed-dram timing", ["kernels/bvh.s", "--width", "32", "--height", "32"] + CHIPS["4x32"] + CONFIGS["fixed-dram"]))
    runs.append(("bvh builtin 32x32 ic4x16 2 host threads", ["kernels/bvh.s", "--width", "32", "--height", "32"] + CHIPS["32x32"] + CONFIGS["ic4x16"] + ["--sim-threads", "2"]))
    runs.append(("bvh builtin 4x32 2 host threads", ["kernels/bvh.s", "--width", "8", "--height", "8"] + CHIPS["4x32"] + ["--sim-threads", "2"]))
    runs.append(("bvh builtin 1x8 issue trace", ["kernels/bvh.s", "--width", "8", "--height", "8"] + CHIPS["1x8"] + ["--issue-verbosity", "1", "--trace-cycles", "2000..2100"]))
    runs.append(("bvh builtin 4x32 stop-cycle", ["kernels/bvh.s", "--width", "32", "--height", "32"] + CHIPS["4x32"] + ["--stop-cycle", "100000"]))
    return runs


# figures that are host times, not results
MASK = [re.compile(r"(loaded|built|read|laid out|written|took) in [0-9.]+ ?m?s"), re.compile(r"[0-9.]+ ?m?s CPU"), re.compile(r"^host( time)?:.*$", re.M),
        re.compile(r"[0-9.]+ (s|ms)\b(?=.*(load|bvh|image|simulation))")]


def masked(text):
    for m in MASK:
        text = m.sub("<time>", text)
    # per-phase timing lines ("time: ...") are host figures too
    return "\n".join(l for l in text.splitlines() if not l.startswith("time") and not l.lstrip().startswith("phases"))


def run(binary, opts, d):
    os.makedirs(d, exist_ok=True)
    extra = []
    if "--write-mem-file" in opts:
        extra = ["--mem-file", os.path.join(d, "image.mem")]
    else:
        extra = ["-o", os.path.join(d, "out.ppm"), "--stats-json", os.path.join(d, "stats.json"),
                 "--dump-memory", os.path.join(d, "after.mem")]
        if "--issue-verbosity" not in opts:
            extra += ["--profile", os.path.join(d, "profile.txt")]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run([binary] + opts + extra, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return p, cpu


def outputs(d):
    """Everything a run wrote, host figures removed."""
    got = {}
    for f in sorted(os.listdir(d)):
        path = os.path.join(d, f)
        if f == "stats.json":
            j = json.load(open(path))
            j.pop("host", None)
            j.pop("phases", None)
            j.pop("phases_s", None)
            # the command line names the binary and the output files, which differ by design
            j.get("inputs", {}).pop("command_line", None)
            # the two binaries are two builds: their version strings name their commits
            j.pop("traxsim_version", None)
            got[f] = json.dumps(j, sort_keys=True, indent=1)
        elif f == "profile.txt":
            got[f] = masked(open(path).read())
        else:
            got[f] = open(path, "rb").read()
    return got


def first_diff(a, b):
    if isinstance(a, str) and isinstance(b, str):
        la, lb = a.splitlines(), b.splitlines()
        for i, (x, y) in enumerate(zip(la, lb)):
            if x != y:
                return f"line {i + 1}: `{x.strip()[:120]}` vs `{y.strip()[:120]}`"
        return f"{len(la)} vs {len(lb)} lines"
    for i, (x, y) in enumerate(zip(a, b)):
        if x != y:
            return f"byte {i}"
    return f"{len(a)} vs {len(b)} bytes"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("baseline")
    ap.add_argument("new")
    ap.add_argument("--full", action="store_true")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--keep")
    ap.add_argument("--only")
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="simcompare-")
    bad = 0
    tot = [0.0, 0.0]
    runs = [r for r in matrix(a.full) if not a.only or a.only in r[0]]
    print(f"{'run':58} {'baseline s':>10} {'new s':>8} {'ratio':>6}  result")
    for i, (name, opts) in enumerate(runs):
        res = []
        for j, b in enumerate([a.baseline, a.new]):
            d = os.path.join(work, f"{i:03}", "ab"[j])
            shutil.rmtree(d, ignore_errors=True)
            p, cpu = run(os.path.abspath(b), opts, d)
            o = outputs(d)
            o["exit"] = str(p.returncode)
            o["stdout"] = masked(p.stdout.replace(d, "<dir>"))
            o["stderr"] = masked(p.stderr.replace(d, "<dir>"))
            res.append((o, cpu))
        (oa, ca), (ob, cb) = res
        tot[0] += ca
        tot[1] += cb
        diffs = [k for k in sorted(set(oa) | set(ob)) if oa.get(k) != ob.get(k)]
        verdict = "same" if not diffs else "DIFFERENT: " + "; ".join(f"{k} ({first_diff(oa.get(k, b''), ob.get(k, b''))})" for k in diffs)
        if oa["exit"] != "0" and not diffs:
            verdict += f" (both exit {oa['exit']})"
        bad += bool(diffs)
        print(f"{name:58} {ca:10.2f} {cb:8.2f} {ca / max(cb, 1e-3):6.2f}  {verdict}", flush=True)
    print(f"{'total':58} {tot[0]:10.2f} {tot[1]:8.2f} {tot[0] / max(tot[1], 1e-3):6.2f}")
    print(f"{len(runs) - bad} of {len(runs)} runs identical" + ("" if a.keep else f" (outputs in {work})"))
    if not a.keep and not bad:
        shutil.rmtree(work, ignore_errors=True)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
