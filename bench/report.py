#!/usr/bin/env python3
"""bench/run's table: the medians of raw.txt ("scene config value check"
lines) as Markdown, with the machine, the date and the memory bandwidth.
Usage: report.py RESULTS_DIR RUNS CPU CORES DATE WINE_VERSION MESA_VERSION"""
import re
import statistics
import sys

results, runs, cpu, cores, date, wine, mesa = sys.argv[1:8]
SCENES = ["fill_blend", "fill_texture", "geometry_lit", "shader_ps20", "draw_calls", "scene"]
UNITS = {"fill_blend": "Mpixels/s", "fill_texture": "Mpixels/s", "geometry_lit": "Mtriangles/s",
         "shader_ps20": "Mpixels/s", "draw_calls": "draws/s", "scene": "frames/s"}
# Frame buffer bytes per pixel of the fill scenes: fill_blend reads and
# writes the 32-bit colour (blending, no depth); fill_texture only writes
# it (opaque, no depth; its two textures, 341 KiB and 43 KiB with their
# mip levels, are assumed to stay in the caches and are not counted).
BYTES_PER_PIXEL = {"fill_blend": 8, "fill_texture": 4}
# A per-pixel instruction bound of the fill scenes: the fewest instructions
# a four-lane SSE2 pixel path needs, counted for one 2x2 quad and divided by
# its four pixels:
# fill_blend: colour planes stepped along the row (4 adds), the blend's
# 1 - As and 3 x (2 multiplies + add), the target's load and unpack (4
# channels x shift, and, convert, scale), pack and store (4 x scale, round,
# convert, shift, or): about 48 per quad, 12 per pixel. fill_texture: per
# stage, the quad's LOD (~10), per mip level the address arithmetic (~16),
# 16 texel loads and their assembly (~32), unpacking 4 taps x 4 channels
# (~32) and three lerps per channel (~24), then the mip blend (8): ~224 per
# quad and stage; two stages, MODULATE, the diffuse planes and the store:
# ~480 per quad, 120 per pixel.
BOUND_INSTRUCTIONS_PER_PIXEL = {"fill_blend": 12, "fill_texture": 120}
# The bound's rate: every core issuing its peak of 4 instructions a cycle
# at the clock /proc/cpuinfo reports.
PEAK_INSTRUCTIONS_PER_CYCLE = 4
CONFIGS = [("soft9_1", "soft9 (1 thread)"), ("soft9_2", "soft9 (2 threads)"), ("peer", "peer (Wine + llvmpipe)")]

samples = {}
for line in open(f"{results}/raw.txt"):
    scene, config, value, check = line.split()
    samples.setdefault((scene, config), []).append((float(value), check))


def median(scene, config):
    """The median over the runs, or None when a run failed its check or gave no result."""
    runs_ = samples.get((scene, config), [])
    if not runs_ or any(check != "ok" or value != value for value, check in runs_):
        return None
    return statistics.median(value for value, _ in runs_)


def fmt(value):
    if value is None:
        return "FAIL"
    return f"{value:,.0f}" if value >= 1000 else f"{value:.2f}"


def ratio(a, b):
    return "-" if a is None or b is None or b == 0 else f"{a / b:.2f}"


def bandwidth(name):
    match = re.search(r"GB/s=([0-9.]+)", open(f"{results}/{name}").read())
    return float(match.group(1)) if match else None


stream = [b for b in (bandwidth("stream_before.txt"), bandwidth("stream_after.txt")) if b]
best = max(stream) if stream else None

print(f"Run of {date} on {cores} cores, {cpu}; medians of {runs} runs per cell,")
print(f"soft9 and the peer alternating. Peer: Wine {wine} (wine64, WineD3D) on Mesa {mesa} llvmpipe")
load = ""
try:
    load = open(f"{results}/load_before.txt").read().split()[0]
except (OSError, IndexError):
    pass
print("(LP_NUM_THREADS=2) under Xvfb." + (f" Load average when the run began: {load} (2 cores: above ~0.5 means "
      "other jobs shared the CPU and the numbers are noisy)." if load else ""))
print("FAIL: a run failed its image check (or gave no result).")
print()
print("| scene | unit | " + " | ".join(title for _, title in CONFIGS) +
      " | soft9/peer (1 thread) | soft9/peer (2 threads) |")
print("|---|---|" + "---:|" * (len(CONFIGS) + 2))
for scene in SCENES:
    m = {config: median(scene, config) for config, _ in CONFIGS}
    cells = [fmt(m[c]) if (scene, c) in samples else "-" for c, _ in CONFIGS]
    print(f"| {scene} | {UNITS[scene]} | " + " | ".join(cells) +
          f" | {ratio(m['soft9_1'], m['peer'])} | {ratio(m['soft9_2'], m['peer'])} |")
print()
if best:
    print(f"Memory: STREAM-style copy (bench/stream_copy.c, one thread, 64 MiB arrays, read + write bytes) "
          f"{' and '.join(f'{b:.2f}' for b in stream)} GB/s before and after the scenes; the fractions use "
          f"the best, {best:.2f} GB/s.")
    print()
    print("| fill scene | frame buffer bytes/pixel | " + " | ".join(title for _, title in CONFIGS) + " |")
    print("|---|---:|" + "---:|" * len(CONFIGS))
    for scene, bpp in BYTES_PER_PIXEL.items():
        cells = []
        for config, _ in CONFIGS:
            value = median(scene, config)
            cells.append("-" if value is None else f"{100 * value * 1e6 * bpp / (best * 1e9):.2f} %")
        print(f"| {scene} | {bpp} | " + " | ".join(cells) + " |")
    print()
    print("Bytes per pixel: fill_blend reads and writes the 32-bit colour (8); fill_texture writes it (4);")
    print("texture reads are left out (both textures fit in the caches).")
print()
mhz = None
try:
    match = re.search(r"^cpu MHz\s*:\s*([0-9.]+)", open("/proc/cpuinfo").read(), re.M)
    mhz = float(match.group(1)) if match else None
except OSError:
    pass
if mhz:
    print(f"Instruction bound: {PEAK_INSTRUCTIONS_PER_CYCLE} instructions per cycle at {mhz:.0f} MHz on every "
          f"thread the configuration uses (1 or 2; the peer's llvmpipe uses 2), divided by the scene's bound in "
          f"instructions per pixel (bench/report.py explains the counts); the table gives the fraction of that "
          f"rate reached.")
    print()
    print("| fill scene | bound, instructions/pixel | " + " | ".join(title for _, title in CONFIGS) + " |")
    print("|---|---:|" + "---:|" * len(CONFIGS))
    threads = {"soft9_1": 1, "soft9_2": 2, "peer": 2}
    for scene, instructions in BOUND_INSTRUCTIONS_PER_PIXEL.items():
        cells = []
        for config, _ in CONFIGS:
            value = median(scene, config)
            bound = threads[config] * mhz * PEAK_INSTRUCTIONS_PER_CYCLE / instructions  # Mpixels/s
            cells.append("-" if value is None else f"{100 * value / bound:.2f} %")
        print(f"| {scene} | {instructions} | " + " | ".join(cells) + " |")
    print()
print("Every run (value, check):")
print()
for scene in SCENES:
    parts = []
    for config, _ in CONFIGS:
        runs_ = samples.get((scene, config), [])
        parts.append(f"{config}: " + ", ".join(f"{fmt(v) if c == 'ok' else 'FAIL'}" for v, c in runs_))
    print(f"- {scene}: " + "; ".join(parts))
