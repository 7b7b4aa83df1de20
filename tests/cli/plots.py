#!/usr/bin/env python3
"""plots.py QUADSIM REPO WORK: what can be checked of the figures without eyes.

- A flight's time plots (collision/pole.yaml; a run that diverges): the x range is the
  span of the data and the marks, the legend is outside, the references come after the responses, and the
  vertical marks are the contacts of summary.json (a pair again only a second after its
  last mark, at most 8) and a run's early end.
- A sweep's pass_fail.png (gap_dispersion, offsets): each axis is labelled with a column
  of samples.csv and holds exactly that column's values; histograms carry units.
- `quadsim gallery`: every image its page shows is written, of a sane size, and the page
  and the image list are the repository's docs/gallery.md and docs/gallery/.
"""
import csv
import json
import os
import re
import shutil
import struct
import subprocess
import sys

quadsim, repo, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
MAX_MARKED_CONTACTS = 8  # apps/flight_plots.hpp kMaxMarkedContacts
REMARK_AFTER_S = 1.0


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def run(*args, expect=0):
    r = subprocess.run([quadsim, *args], capture_output=True, text=True)
    if r.returncode != expect:
        fail(f"quadsim {' '.join(args)}: exit {r.returncode}, expected {expect}: {r.stderr}")
    return r


def blocks(gp):
    """The inline data blocks: name -> [(x, y)]."""
    out = {}
    for m in re.finditer(r"^\$(\w+) << EOD\n(.*?)^EOD$", gp, re.S | re.M):
        out[m.group(1)] = [tuple(float(v) for v in line.split()) for line in m.group(2).splitlines()]
    return out


def check_time_plot(gp_file, expected_marks):
    gp = open(gp_file).read()
    data = blocks(gp)
    xs = [x for rows in data.values() for x, _ in rows] + [t for t, _ in expected_marks]
    xrange = re.findall(r"^set xrange \[(\S+):(\S+)\]$", gp, re.M)
    if xrange != [(repr_number(min(xs)), repr_number(max(xs)))]:
        fail(f"{gp_file}: xrange {xrange}, the data span {min(xs)}..{max(xs)}")
    if "set key outside" not in gp:
        fail(f"{gp_file}: the legend is not outside")
    for line in re.findall(r"^plot .*$", gp, re.M):
        titles = re.findall(r"(lc rgb '[^']+' dt \([\d,]+\) )?title '([^']*)'", line)
        dashed = [bool(style) for style, _ in titles]
        if dashed != sorted(dashed):
            fail(f"{gp_file}: a reference is drawn before a response: {line}")
    marks = [(float(t), label) for t, label in
             zip(re.findall(r"^set arrow from first (\S+),", gp, re.M),
                 re.findall(r"^set label '([^']*)' at first", gp, re.M))]
    if marks != expected_marks:
        fail(f"{gp_file}: marks {marks}, expected {expected_marks}")


def repr_number(v):
    """As the script writes numbers (shortest round trip; integers without a point)."""
    return str(int(v)) if v == int(v) else repr(v)


def contact_marks(summary):
    marks, last = [], {}
    for c in summary["collisions"]:
        if len(marks) == MAX_MARKED_CONTACTS:
            break
        if c["phase"] != "begin":
            continue
        label = c["part"] + " / " + c["other"]
        if label in last and c["t_s"] - last[label] < REMARK_AFTER_S:
            continue
        last[label] = c["t_s"]
        marks.append((c["t_s"], label))
    return marks


# A flight with a contact.
pole = os.path.join(work, "pole")
run("run", os.path.join(repo, "assets/scenarios/collision/pole.yaml"), "-o", pole, "-q")
summary = json.load(open(os.path.join(pole, "summary.json")))
marks = contact_marks(summary)
if not marks:
    fail("collision/pole.yaml touched nothing")
for name in ("tracking.gp", "rotors.gp"):
    check_time_plot(os.path.join(pole, name), marks)
print(f"ok: pole's time plots span their data, references on top, marks {marks}")

# A run cut short: its end is marked.
diverge = os.path.join(work, "diverge")
run("run", os.path.join(repo, "tests/data/cli/diverge.yaml"), "-o", diverge, "-q", expect=3)
summary = json.load(open(os.path.join(diverge, "summary.json")))
end = (summary["sim_time_s"], "diverged")
check_time_plot(os.path.join(diverge, "tracking.gp"), contact_marks(summary) + [end])
print(f"ok: a diverged run's plots mark its end at t = {end[0]} s")

# A sweep of offsets: the axes hold samples.csv's values under its names.
sweep = os.path.join(work, "sweep")
run("sweep", os.path.join(repo, "assets/sweeps/gap_dispersion.yaml"), "--samples", "24", "-o", sweep, "-q")
rows = list(csv.DictReader(open(os.path.join(sweep, "samples.csv"))))
gp = open(os.path.join(sweep, "plots", "pass_fail.gp")).read()
x_label = re.search(r"^set xlabel '([^']*)'$", gp, re.M).group(1)
y_label = re.findall(r"^set ylabel '([^']*)'$", gp, re.M)[-1]
data = blocks(gp)
for axis, label in ((0, x_label), (1, y_label)):
    if label not in rows[0]:
        fail(f"pass_fail: the axis label {label!r} is not a column of samples.csv {list(rows[0])}")
    plotted = sorted(p[axis] for rows_ in data.values() for p in rows_)
    held = sorted(float(r[label]) for r in rows)
    if len(plotted) != len(held) or any(abs(a - b) > 1e-9 * max(1, abs(b)) for a, b in zip(plotted, held)):
        fail(f"pass_fail: the {label} axis holds {plotted[:3]}..., samples.csv {held[:3]}...")
hist = open(os.path.join(sweep, "plots", "hist_z_rms_error.gp")).read()
if "set xlabel 'z.rms_error [m]'" not in hist or "set ylabel 'samples per bin'" not in hist:
    fail("hist_z_rms_error: its axes do not say their units")
print(f"ok: pass_fail's axes are samples.csv's {x_label} and {y_label}, with its values; histograms name units")

# The gallery: its page, its images, and the repository's copy.
run("gallery", work)
page = open(os.path.join(work, "gallery.md")).read()
images = re.findall(r"!\[[^\]]*\]\(gallery/([^)]+)\)", page)
if len(images) < 15:
    fail(f"gallery.md shows {len(images)} images")
for name in images:
    path = os.path.join(work, "gallery", name)
    head = open(path, "rb").read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        fail(f"gallery/{name} is not a PNG")
    width, height = struct.unpack(">II", head[16:24])
    small = name == "frame_sensor_64x48.png"
    if (width, height) != ((64, 48) if small else (width, height)) or not (small or 600 <= width <= 1000):
        fail(f"gallery/{name} is {width}x{height}")
    if os.path.getsize(path) < (1000 if small else 10000):
        fail(f"gallery/{name} has {os.path.getsize(path)} bytes")
if open(os.path.join(repo, "docs", "gallery.md")).read() != page:
    fail("docs/gallery.md is not what `quadsim gallery docs` writes: regenerate it")
committed = sorted(f for f in os.listdir(os.path.join(repo, "docs", "gallery")) if f.endswith(".png"))
if committed != sorted(images):
    fail(f"docs/gallery/ holds {committed}, the page shows {sorted(images)}")
print(f"ok: the gallery writes its {len(images)} images; docs/gallery.md is its page")
