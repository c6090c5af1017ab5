#!/usr/bin/env python3
"""Runs postfx_bench and writes docs/generated/benchmarks.md: per backend, each
case's time as a multiple of the copy pass measured in the same run (the x_copy
counter: copy frames interleaved with the case's frames) and of its fetch floor
(x_floor), the chains (planned against naive, fusion, the 15-effect budget),
the budget chain's start-up (cold and warm), and an accuracy-vs-time table
joining gaussian_blur's variants with their errors.

Usage: tools/bench_table.py BUILD_DIR [OUT.md] [--size WxH] [--min-time S]
                            [--filter REGEX] [--json FILE] [--no-startup]
                            [--absolute] [--machine TEXT]
  --size      frame size (default 1920x1080; the run takes ~10 minutes on this
              project's 2 shared cores, a quarter of it canny's 256 hysteresis runs)
  --min-time  Google Benchmark's --benchmark_min_time per case, seconds (0.2)
  --filter    --benchmark_filter (default: every case)
  --json      read this postfx_bench JSON instead of running (a run writes
              BUILD_DIR/bench/benchmarks.json)
  --no-startup  skip the start-up runs (cold and warm, one process per backend)
  --absolute  also give milliseconds (tools/bench_gpu.sh on a real GPU)
  --machine   replaces the "CPU rasterisers" paragraph (tools/bench_gpu.sh)
Errors of the blur's downsample path come from tests/gpu/blur_downsample_test.cpp
(run from BUILD_DIR when built, else the figures its header records)."""
import argparse
import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

root = Path(__file__).resolve().parent.parent
ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("build")
ap.add_argument("out", nargs="?", default=str(root / "docs/generated/benchmarks.md"))
ap.add_argument("--size", default="1920x1080")
ap.add_argument("--min-time", default="0.2")
ap.add_argument("--filter", default="")
ap.add_argument("--json")
ap.add_argument("--no-startup", action="store_true")
ap.add_argument("--absolute", action="store_true")
ap.add_argument("--machine")
args = ap.parse_args()
build, out = Path(args.build), Path(args.out)

# --- run (or read) the benchmarks ---------------------------------------------
load_before = os.getloadavg()
errors = []
if args.json:
    data = json.loads(Path(args.json).read_text())
else:
    cmd = [str(build / "bench/postfx_bench"), f"--postfx_size={args.size}", "--benchmark_format=json",
           f"--benchmark_min_time={args.min_time}"]
    if args.filter:
        cmd.append(f"--benchmark_filter={args.filter}")
    print("running:", " ".join(cmd), file=sys.stderr, flush=True)
    run = subprocess.run(cmd, capture_output=True, text=True)
    if not run.stdout.strip():
        sys.exit(f"postfx_bench failed ({run.returncode}):\n{run.stderr}")
    (build / "bench").mkdir(parents=True, exist_ok=True)
    (build / "bench/benchmarks.json").write_text(run.stdout)
    data = json.loads(run.stdout)


def run_startup():
    """The budget15 chain's start-up per backend (bench_startup.cpp): cold with
    no postfx disk cache and the driver's shader cache off; warm from a disk
    cache (postfx's and the driver's) filled by a priming process. One process
    per backend and mode, so nothing is warm in memory."""
    import tempfile
    exe = str(build / "bench/postfx_bench")
    names = []
    for b in data["benchmarks"]:
        n = b["name"].split("/", 1)[0]
        if n not in names:
            names.append(n)
    results = []
    with tempfile.TemporaryDirectory(prefix="postfx_startup_") as tmp:
        for name in names:
            for mode in ("cold", "warm"):
                env = dict(os.environ)
                cache = Path(tmp) / name
                if mode == "cold":
                    env.update(MESA_SHADER_CACHE_DISABLE="true", __GL_SHADER_DISK_CACHE="0")
                else:
                    (cache / "driver").mkdir(parents=True, exist_ok=True)  # Mesa does not create parents
                    env.pop("MESA_SHADER_CACHE_DISABLE", None)
                    env.update(MESA_SHADER_CACHE_DIR=str(cache / "driver"), __GL_SHADER_DISK_CACHE="1",
                               __GL_SHADER_DISK_CACHE_PATH=str(cache / "driver"),
                               __GL_SHADER_DISK_CACHE_SKIP_CLEANUP="1")
                cmd = [exe, f"--postfx_startup={mode}", f"--postfx_backend={name}", f"--postfx_size={size}",
                       f"--postfx_cache={cache / 'postfx'}"]
                runs = 2 if mode == "warm" else 1  # warm: the first process fills the caches
                for i in range(runs):
                    print("running:", " ".join(cmd), file=sys.stderr, flush=True)
                    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
                    if r.returncode != 0:
                        errors.append(f"start-up {mode} on {name}: {r.stderr.strip()[-300:]}")
                        break
                    if i == runs - 1:
                        for line in r.stdout.splitlines():
                            if line.startswith("postfx_startup "):
                                results.append(json.loads(line.split(" ", 1)[1]))
    return results



ctx = data["context"]
size = ctx.get("postfx_size", args.size)
to_ms = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
rows, backends, cases, labels = {}, [], [], {}
for b in data["benchmarks"]:
    if b.get("run_type", "iteration") != "iteration":
        continue
    backend, case = b["name"].removesuffix("/real_time").split("/", 1)
    if b.get("error_occurred"):
        errors.append(f"{b['name']}: {b.get('error_message', '?')}")
        continue
    b["ms"] = b["real_time"] * to_ms[b["time_unit"]]
    label = b.get("label", "")
    device, _, fetches = label.partition(" | fetches ")
    b["fetches"] = fetches or None
    rows[(backend, case)] = b
    labels[backend] = device
    if backend not in backends:
        backends.append(backend)
    if case not in cases:
        cases.append(case)


startup = []
if not args.no_startup and not args.json:
    startup = run_startup()
    (build / "bench/startup.json").write_text(json.dumps(startup, indent=1))
elif args.json and (Path(args.json).parent / "startup.json").exists() and not args.no_startup:
    startup = json.loads((Path(args.json).parent / "startup.json").read_text())
load_after = os.getloadavg()


def counter(backend, case, name):
    r = rows.get((backend, case))
    return None if r is None else r.get(name)


def cell(x, fmt="{:.2f}"):
    return "—" if x is None else fmt.format(x)


def split(case):
    """'group/effect:k=v,k=v@rgba16f' -> (group, effect, {k: v}, input format)"""
    group, rest = case.split("/", 1)
    fmt = "rgba8_srgb"
    if "@" in rest:
        rest, fmt = rest.split("@", 1)
    effect, _, params = rest.partition(":")
    kv = dict(p.split("=", 1) for p in params.split(",") if "=" in p)
    if params and not kv:
        kv = {"": params}
    return group, effect, kv, fmt


# --- errors of the blur variants -------------------------------------------------
# Downsample path against the full-resolution reference: σ -> factor -> (mean, max) LSB.
downsample_err, downsample_src = {}, None
tests = build / "tests/postfx_gpu_tests"
if tests.exists() and not args.json:
    t = subprocess.run([str(tests), "--gtest_filter=*BlurDownsample*/vulkan"], capture_output=True, text=True)
    pat = re.compile(r"\[downsample\] vulkan sigma (\S+) factor (\d+): mean (\S+) LSB, max (\S+) LSB")
    for line in t.stdout.splitlines():
        m = pat.search(line)
        if m:
            downsample_err.setdefault(float(m[1]), {})[m[2]] = (float(m[3]), float(m[4]))
    if downsample_err:
        downsample_src = "measured during this run by `tests/gpu/blur_downsample_test.cpp` (vulkan, photo-like 256×144)"
if not downsample_err:
    # The figures tests/gpu/blur_downsample_test.cpp records in its header (llvmpipe).
    downsample_err = {8.0: {"2": (0.10, 2.1), "4": (0.34, 5.5), "8": (1.1, 15)},
                      2.0: {"2": (0.36, 12), "4": (1.0, 33), "8": (2.6, 60)}}
    downsample_src = "as recorded in the header of `tests/gpu/blur_downsample_test.cpp` (and docs/effects.md)"


def truncation_lsb(sigma, k):
    """Worst case over inputs in [0,1], in 8-bit LSB, of the 2-D kernel with
    radius ceil(k·σ) (core/src/effects/generators.cpp) against the same
    Gaussian untruncated: half the L1 distance of the kernels, times 255."""
    if sigma < 1e-3:
        return 0.0

    def taps(radius):
        g = [math.exp(-i * i / (2 * sigma * sigma)) for i in range(-radius, radius + 1)]
        s = sum(g)
        return [x / s for x in g]

    full_r = max(int(math.ceil(12 * sigma)), 1)
    full, r = taps(full_r), int(math.ceil(k * sigma))
    trunc = [0.0] * (full_r - r) + taps(r) + [0.0] * (full_r - r)
    n = len(full)
    l1 = sum(abs(trunc[i] * trunc[j] - full[i] * full[j]) for i in range(n) for j in range(n))
    return 0.5 * l1 * 255


# --- the page ---------------------------------------------------------------------
cache = os.environ.get("MESA_SHADER_CACHE_DISABLE", "")
L = ["# Benchmarks", "",
     f"Generated by `tools/bench_table.py` from `postfx_bench` at **{size}**; do not edit. "
     "How to run it and what the numbers mean: [docs/benchmarks.md](../benchmarks.md).", "",
     (args.machine or
      "**These are CPU rasterisers** (Mesa 22.3 lavapipe and llvmpipe on "
      f"{ctx.get('num_cpus', '?')} CPU cores at {ctx.get('mhz_per_cpu', '?')} MHz): only the ratios "
      "mean something. `×copy` is a case's median frame time over the copy pass's, both measured on the "
      "same backend over the same seconds (copy frames interleaved with the case's); absolute "
      "milliseconds belong to a GPU."), "",
     f"Host load average (1 min) {load_before[0]:.1f} before the run and {load_after[0]:.1f} after (the "
     "machine is shared); Google Benchmark min time "
     f"{args.min_time} s per case; wall-clock time per frame; Mesa shader cache "
     f"{'disabled' if cache.lower() in ('1', 'true', 'yes') else 'enabled'}.", ""]
if errors:
    L += ["**Failed cases:**", ""] + [f"- `{e}`" for e in errors] + [""]

L += ["## The unit", "",
      "| backend | device | copy pass, ms | copy at the end / copy at the start | copy as a case, ×copy | sync probe alone, ×copy | copy of the RGBA16F input, ×copy |",
      "|---|---|---|---|---|---|---|"]
for b in backends:
    start, end = counter(b, "unit/copy", "copy_ms"), counter(b, "unit/copy-end", "copy_ms")
    drift = end / start if start and end else None
    L.append(f"| {b} | {labels.get(b, '')} | {cell(start)} | {cell(drift)} | "
             f"{cell(counter(b, 'unit/copy', 'x_copy'))} | {cell(counter(b, 'unit/sync_probe', 'x_copy'))} | "
             f"{cell(counter(b, 'unit/copy@rgba16f', 'x_copy'))} |")
L += ["", "The copy pass: `tests/effects/copy.pfx`, one `Load` per pixel, RGBA8 sRGB in and out; its "
      "median frame on this loaded CPU (no GPU figure). "
      "\"At the end / at the start\" is how far the machine's speed moved during a backend's cases (why "
      "every case interleaves its own copy frames); \"copy as a case\" should be 1 and shows the method's "
      "noise. Every time includes the sync probe: a 1×1 draw and a 4-byte read-back that waits for the "
      "frame.", ""]


def floor_ratio(b, c):
    e, f = counter(b, c, "x_copy"), counter(b, "floor-" + c, "x_copy")
    return e / f if e and f else None


def ms(b, c):
    """The case's median frame in milliseconds (x_copy × the copy's median)."""
    x, u = counter(b, c, "x_copy"), counter(b, c, "copy_ms")
    return x * u if x and u else None


def effect_table(groups, title, note=None):
    sel = [c for c in cases if split(c)[0] in groups]
    if not sel:
        return
    floors = any(("floor-" + c) in cases for c in sel)
    L.extend([f"## {title}", ""] + ([note, ""] if note else []))
    head = "| case | input | passes | "
    if floors:
        head += "fetches per pass (floor) | "
    head += " | ".join(f"{b} ×copy" for b in backends)
    if floors:
        head += " | " + " | ".join(f"{b} ×floor" for b in backends)
    if args.absolute:
        head += " | " + " | ".join(f"{b} ms" for b in backends)
    head += " | notes |"
    ncols = 3 + (1 if floors else 0) + len(backends) * (1 + (1 if floors else 0) + (1 if args.absolute else 0)) + 1
    L.extend([head, "|" + "---|" * ncols])
    for c in sel:
        _, effect, kv, fmt = split(c)
        name = effect + (" " + ", ".join(f"{k}={v}" if k else v for k, v in kv.items()) if kv else "")
        present = [b for b in backends if (b, c) in rows]
        first = rows[(present[0], c)] if present else {}
        notes = []
        if "runs" in first:
            runs = "/".join(str(int(rows[(b, c)]["runs"])) for b in present)
            conv = all(rows[(b, c)].get("converged") for b in present)
            notes.append(f"hysteresis runs {runs} of {int(first['bound'])}"
                         + ("" if conv else " (stopped at the bound, not converged)"))
        if "fps" in first:
            notes.append("CPU frames/s " + " / ".join(f"{rows[(b, c)]['fps']:.2g}" for b in present))
        line = f"| {name} | {fmt} | {int(first.get('passes', 0))} | "
        if floors:
            fl = [rows[(b, 'floor-' + c)] for b in backends if (b, 'floor-' + c) in rows]
            line += (fl[0]["fetches"] or "—") if fl else "—"
            if fl and int(fl[0].get("passes", 0)) != int(first.get("passes", 0)):
                notes.append(f"floor has {int(fl[0].get('passes', 0))} passes")
            line += " | "
        line += " | ".join(cell(counter(b, c, "x_copy")) for b in backends)
        if floors:
            line += " | " + " | ".join(cell(floor_ratio(b, c)) for b in backends)
        if args.absolute:
            line += " | " + " | ".join(cell(ms(b, c), "{:.3f}") for b in backends)
        L.append(line + f" | {'; '.join(notes)} |")
    L.append("")


effect_table({"effect"}, "Every built-in effect, default parameters",
             "Single effects write the input's format. HDR effects get the RGBA16F input (its copy costs "
             "the ratio in the unit table's last column). `×floor` is the effect's time over its fetch "
             "floor's, measured right after it on the same backend: as many passes, each with the plan's "
             "output size and format and the effect pass's texture reads per pixel (the column before; "
             "`9x16`: a repeated pass, 9 reads, run as often as the effect ran it) in one straight-line "
             "pass with constant weights (bench/bench_floor.hpp; the counting rule per effect: "
             "docs/benchmarks.md). 1 means the effect costs what its reads cost.")
effect_table({"variant"}, "Variants")
chain_names = []
for c in cases:
    g, effect, kv, fmt = split(c)
    if g == "chain" and effect not in chain_names:
        chain_names.append(effect)


def chain_case(name, mode):
    for c in cases:
        g, effect, kv, fmt = split(c)
        if g == "chain" and effect == name and "" in kv and kv[""] == mode:
            return c
    return None


def mb(b, c, k):
    return counter(b, c, k) if c else None


pairs = [(n, chain_case(n, "planned"), chain_case(n, "naive")) for n in chain_names]
pairs = [p for p in pairs if p[1] and p[2]]
if pairs:
    L += ["## Chains: planned against naive", "",
          "Naive (`ChainOptions::naive`, `postfx plan --naive`; defined in docs/benchmarks.md): the same "
          "effects, parameters and shaders, each effect on its own as a library that does not plan would "
          "run it: every effect's full-resolution RGBA16F output written and read by the next, nothing "
          "fused, culled or shared, every pass output its own target. Planned: the default options. "
          "Traffic is the plan's (`Plan::bytesWritten/bytesRead`: each pass's output once, each texture "
          "a pass reads once, a repeated pass once). Speedup = naive ×copy / planned ×copy, per backend.", "",
          "| chain | input | passes planned / naive | fused away | culled | targets MB planned / naive | written MB planned / naive | read MB planned / naive | "
          + " | ".join(f"{b} planned ×copy | {b} naive ×copy | {b} speedup" for b in backends) + " |",
          "|" + "---|" * (8 + 3 * len(backends))]
    for name, p, n in pairs:
        b0 = next((b for b in backends if (b, p) in rows), None)
        if b0 is None:
            continue
        fmt = split(p)[3]

        def pn(k, f="{:.1f}"):
            return f"{cell(mb(b0, p, k), f)} / {cell(mb(b0, n, k), f)}"

        cells = []
        for b in backends:
            xp, xn = counter(b, p, "x_copy"), counter(b, n, "x_copy")
            cells += [cell(xp), cell(xn), cell(xn / xp if xp and xn else None, "{:.2f}×")]
        pp, np_, fu = mb(b0, p, "passes"), mb(b0, n, "passes"), mb(b0, p, "fused")
        culled = np_ - pp - fu if None not in (pp, np_, fu) else None
        L.append(f"| {name} | {fmt} | {pn('passes', '{:.0f}')} | {cell(fu, '{:.0f}')} | {cell(culled, '{:.0f}')} | "
                 f"{pn('targets_mb')} | {pn('written_mb')} | {pn('read_mb')} | " + " | ".join(cells) + " |")
    L += ["", "Where the saving comes from: fusion removes passes (fused away: each one a full-screen write "
          "and read of an RGBA16F intermediate, the written/read columns); culling removes passes of "
          "identity effects and passes nothing reads (culled = naive − planned − fused away); target "
          "sharing lowers memory (targets column), not the work.", ""]
    if args.absolute:
        L += ["| chain | " + " | ".join(f"{b} planned ms | {b} naive ms" for b in backends) + " |",
              "|" + "---|" * (1 + 2 * len(backends))]
        for name, p, n in pairs:
            L.append(f"| {name} | " + " | ".join(f"{cell(ms(b, p), '{:.3f}')} | {cell(ms(b, n), '{:.3f}')}"
                                                   for b in backends) + " |")
        L.append("")

effect_table({"chain"}, "Chains: every case",
             "`sepia+monochrome`: two per-pixel effects, fused into one generated pass (planned) or run as two "
             "(`no-fuse`, `ChainOptions::fuse = false`). `budget15`: the thesis's budget, 15 full-screen effects "
             "(listed in bench/bench_chain.cpp), RGBA16F in, RGBA8 sRGB out. CPU frames/s are this "
             "machine's, per backend in column order.")

budget = [c for c in cases if c.startswith("chain/budget15:planned")]
if budget:
    c = budget[0]
    L += ["### The 15-effect budget", "",
          "30 FPS leaves 33.3 ms a frame. The chain costs `×copy` copy passes, so it fits on a device "
          "whose copy pass at this size takes at most 33.3 ms / ×copy. Measured on a CPU, this is an "
          "estimate; on a GPU (tools/bench_gpu.sh) the frame time itself answers it:", "",
          "| backend | ×copy | frames/s here | fits 30 FPS if the copy pass takes ≤ (ms) |",
          "|---|---|---|---|"]
    for b in backends:
        r, fps = counter(b, c, "x_copy"), counter(b, c, "fps")
        L.append(f"| {b} | {cell(r)} | {cell(fps, '{:.2f}')} | "
                 f"{cell(None if not r else 1000 / 30 / r, '{:.2f}')} |")
    L.append("")

if startup:
    L += ["## Start-up of the budget15 chain", "",
          "From a device the host already has to the first finished frame (bench/bench_startup.cpp), one "
          "process per backend and mode. **cold**: a fresh registry, no postfx disk cache, the driver's "
          "shader cache off (`MESA_SHADER_CACHE_DISABLE=true`, `__GL_SHADER_DISK_CACHE=0`); **warm**: the "
          "postfx disk cache (`Registry::setDiskCache`) and the driver's cache filled by an earlier "
          "process. Milliseconds of this machine (start-up is host CPU work: compiling, creating "
          "pipelines, the driver's JIT); insert includes compiling the user effect file's shader, plan "
          "the fused passes' (compilations / disk hits column), first frame the pipelines (the driver "
          "compiles them there) and the frame itself; pipelines and JIT = first frame − steady frame.", "",
          "| backend | mode | to first frame, ms | registry | insert | plan | first frame | of which pipelines + JIT | steady frame | postfx compilations / disk hits |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for r in startup:
        L.append(f"| {r['backend']} | {r['mode']} | {r['to_first_frame_ms']:.1f} | {r['registry_ms']:.2f} | "
                 f"{r['insert_ms']:.1f} | {r['plan_ms']:.1f} | {r['first_frame_ms']:.1f} | "
                 f"{r['pipelines_jit_ms']:.1f} | {r['steady_frame_ms']:.1f} | {r['compilations']} / {r['disk_hits']} |")
    L.append("")

acc = [c for c in cases if split(c)[0] == "accuracy"]
if acc:
    L += ["## Accuracy against time: gaussian_blur", "",
          "Cost per backend (×copy) beside the error each knob adds, in 8-bit LSB. Three separate "
          "sources, not summed:", "",
          f"- **downsample**: box down, blur at σ/factor, bilinear up, against the full-resolution "
          f"reference (mean / max over the photo-like image), {downsample_src}; factor 1 is the "
          "full-resolution path (≤ 1 LSB rounding, tests/gpu/blur_test.cpp);",
          "- **sampling**: `linear` fetches tap pairs with one bilinear sample; the sampler's 8-bit "
          "sub-texel fraction bounds the error at 2/512 of the image's range (1 LSB on RGBA8; measured "
          "1 LSB, 0.27 LSB before the final rounding: tests/gpu/blur_test.cpp); `discrete` measured 0 LSB;",
          "- **truncation**: the kernel ends at radius ⌈k·σ'⌉ (σ' = σ/factor); worst case over inputs "
          "in [0, 1] against the untruncated Gaussian, computed by this script from the tap formula "
          "(core/src/effects/generators.cpp).", "",
          "| σ | sampling | quality | downsample | " + " | ".join(f"{b} ×copy" for b in backends)
          + " | fetches per pass (floor) | " + " | ".join(f"{b} ×floor" for b in backends)
          + " | downsample error mean / max | sampling bound | truncation, worst case |",
          "|---|---|---|---|" + "---|" * (2 * len(backends) + 1) + "---|---|---|"]
    for c in acc:
        _, _, kv, _ = split(c)
        sigma, f = float(kv["sigma"]), kv["downsample"]
        k = 3.0 if kv["quality"] == "3sigma" else 4.0
        de = downsample_err.get(sigma, {}).get(f)
        dcell = "full resolution" if f == "1" else (f"{de[0]:.2g} / {de[1]:.2g}" if de else "not measured")
        scell = "≤ 1" if kv["sampling"] == "linear" else "0"
        fl = [rows[(b, 'floor-' + c)] for b in backends if (b, 'floor-' + c) in rows]
        L.append(f"| {kv['sigma']} | {kv['sampling']} | {kv['quality']} | {f} | "
                 + " | ".join(cell(counter(b, c, "x_copy")) for b in backends)
                 + f" | {(fl[0]['fetches'] or '—') if fl else '—'} | "
                 + " | ".join(cell(floor_ratio(b, c)) for b in backends)
                 + f" | {dcell} | {scell} | {truncation_lsb(sigma / float(f), k):.2g} |")
    L.append("")

out.parent.mkdir(parents=True, exist_ok=True)
out.write_text("\n".join(L) + "\n")
print(f"wrote {out}: {len(cases)} cases on {len(backends)} backends at {size}"
      + (f", {len(errors)} failed" if errors else ""), file=sys.stderr)
sys.exit(1 if errors else 0)
