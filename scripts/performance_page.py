#!/usr/bin/python3
"""Regenerate the user-facing part of docs/performance.md: how long each
command takes on its bundled examples, and how the wall time grows with the
size of the problem (LEM circles and slices, seepage DOFs, FE DOFs, SPH
particles), as a table and a log-log figure.

Every figure is a whole-process wall time of the command line as a user
runs it (start-up, meshing, every output file and figure included), measured
with OMP_NUM_THREADS=2 on the machine the script runs on. The size studies
run variants of committed cases with one key changed, written to a scratch
folder.

Usage:
  scripts/performance_page.py [--build build] [--docs docs] [--quick]
                              [--only examples|scaling]

  --quick      the smallest sizes of each study and only the short examples
               (a check that the script works, not figures for the page)
  --from-data  measure nothing: rewrite the page and the figure from
               docs/figures/performance-data.json

It rewrites the blocks between `<!-- performance-page NAME -->` and
`<!-- /performance-page -->` in docs/performance.md, writes
docs/figures/performance-scaling.png and docs/figures/performance-data.json
(the raw measurements), and prints what it measures. Exit status 0, or 1
when a command fails (its log is printed).
"""

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

import toml

REPOSITORY = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class Runner:
    """Runs slopelab commands as a user would and measures them."""

    def __init__(self, build, scratch, threads):
        self.lean = os.path.join(build, "app", "slopelab")
        self.scratch = scratch
        self.environment = dict(os.environ, OMP_NUM_THREADS=str(threads))
        self.count = 0

    def run(self, arguments, case, figures=True):
        """Wall time (s), peak resident memory (MB) and the summary.json of one command.

        figures=False: no matplotlib figure (the size studies time the analysis,
        not Python's start-up)."""
        self.count += 1
        output = os.path.join(self.scratch, f"run-{self.count:03d}")
        command = [self.lean] + arguments + [case, "-o", output, "-q"]
        log_path = output + ".log"
        with open(log_path, "w") as log:
            start = time.perf_counter()
            environment = dict(self.environment)
            if not figures:
                environment["SLOPELAB_PYTHON"] = "/nonexistent"
            process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT,
                                       env=environment, cwd=REPOSITORY)
            # wait4 gives this child's own peak memory (getrusage would give the largest so far)
            _, status, usage = os.wait4(process.pid, 0)
            wall = time.perf_counter() - start
        process.returncode = os.waitstatus_to_exitcode(status)
        if process.returncode != 0:
            with open(log_path) as log:
                tail = log.read()[-3000:]
            sys.exit(f"performance_page: `{' '.join(command)}` exited with {process.returncode}:\n{tail}")
        summary = {}
        summary_path = os.path.join(output, "summary.json")
        if os.path.exists(summary_path):
            with open(summary_path) as file:
                summary = json.load(file)
        shutil.rmtree(output, ignore_errors=True)
        return {"wall_s": wall, "max_rss_mb": usage.ru_maxrss / 1024.0, "summary": summary}

    def variant(self, case, edits, name):
        """A copy of a case file with some keys changed: edits maps dotted key paths to values."""
        with open(os.path.join(REPOSITORY, case)) as file:
            data = toml.load(file)
        for dotted, value in edits.items():
            table = data
            *parents, key = dotted.split(".")
            for parent in parents:
                table = table.setdefault(parent, {})
            table[key] = value
        path = os.path.join(self.scratch, name + ".toml")
        with open(path, "w") as file:
            toml.dump(data, file)
        return path


# The bundled examples: (command line, case, what it computes). The cases
# under benchmarks/verification stand in for commands without an example.
EXAMPLES = [
    (["check"], "examples/acads-1a.toml", "validate and describe", True),
    (["lem"], "examples/acads-1a.toml", "Bishop and Spencer, 20 x 20 x 20 circles + refinement", True),
    (["lem"], "examples/acads-3a-block-search.toml", "non-circular block search along a weak layer", True),
    (["srm", "--solver", "fem"], "benchmarks/verification/acads-1a-fem/case.toml", "FE strength reduction", False),
    (["srm", "--solver", "sph"], "benchmarks/verification/acads-1a-sph/case.toml", "SPH strength reduction", False),
    (["footing", "--solver", "fem"], "benchmarks/verification/footing-prandtl-undrained/case.toml",
     "FE strip footing, undrained clay, to 0.1 m", False),
    (["footing", "--solver", "sph"], "benchmarks/verification/footing-prandtl-undrained-sph-quick/case.toml",
     "SPH rigid footing, undrained clay (quick variant)", False),
    (["seepage"], "benchmarks/perf/seepage-slope-steady.toml", "steady seepage, 1e5 DOFs", False),
    (["seismic", "--solver", "lem"], "benchmarks/verification/newmark-slammer-tcu068/case.toml",
     "yield acceleration and Newmark displacement, one record", True),
    (["seismic", "--solver", "sph"], "benchmarks/verification/sph-shaking-below-yield/case.toml",
     "SPH shaking table", False),
    (["runout"], "benchmarks/verification/sph-column-collapse-a1/case.toml",
     "granular column collapse, a = 1, to rest", False),
    (["study"], "examples/rain-slope-quick.toml", "rain -> seepage -> FOS(t) -> runout, coarse", True),
    (["study"], "examples/rain-slope.toml", "the README's main command", False),
    (["lem"], "examples/seed003-rising-water.toml", "Bishop under a rising water table", True),
    (["runout"], "examples/seed003-rising-water-sph.toml", "SPH failure while the water table rises", False),
    (["compare"], "examples/compare-slope.toml", "LEM, FE and SPH on one slope", False),
]


def measure_examples(runner, quick):
    rows = []
    for arguments, case, what, short in EXAMPLES:
        if quick and not short:
            continue
        result = runner.run(arguments, case)
        print(f"  {' '.join(arguments):24s} {case:70s} {result['wall_s']:8.2f} s"
              f" {result['max_rss_mb']:7.0f} MB", flush=True)
        rows.append({"command": " ".join(arguments), "case": case, "what": what,
                     "wall_s": result["wall_s"], "max_rss_mb": result["max_rss_mb"]})
    return rows


def size_study(runner, quick, study):
    """One size study: the case with one key varied over study["values"]
    (the first two of them with --quick), whole-process wall time and peak
    memory per value, the size read from the summary."""
    values = study["values"][:2] if quick else study["values"]
    points = []
    for value in values:
        case = runner.variant(study["case"], study["edits"](value), f"{study['slug']}-{value}")
        result = runner.run(study["arguments"], case, figures=False)
        summary = result["summary"].get(study["arguments"][0], {})
        point = {"size": study["size"](summary, value), "wall_s": result["wall_s"],
                 "max_rss_mb": result["max_rss_mb"]}
        point.update(study["details"](summary, value, result["wall_s"]))
        points.append(point)
    return {"name": study["name"], "size_label": study["size_label"],
            "command": " ".join(study["arguments"]) + " " + study["case"], "varied": study["varied"],
            "points": points}


def particle_details(summary, dx, wall):
    return {"dx": dx, "steps": summary["steps"],
            "particle_steps_per_s": summary["particles"] * summary["steps"] / wall}


# The size studies: what grows, on which committed case.
SIZE_STUDIES = [
    {"name": "LEM circles", "slug": "lem-grid", "arguments": ["lem"],
     "case": "benchmarks/perf/acads-1c-grid40.toml", "values": [10, 20, 40, 80],
     "edits": lambda n: {"lem.search.grid.nx": n, "lem.search.grid.ny": n},
     "size": lambda summary, n: n * n * 50, "details": lambda summary, n, wall: {},
     "size_label": "grid circles (Bishop, 50 slices, + refinement)", "varied": "lem.search.grid nx = ny"},
    {"name": "LEM slices", "slug": "lem-slices", "arguments": ["lem"],
     "case": "benchmarks/perf/acads-1c-grid40.toml", "values": [10, 25, 50, 100, 200, 400],
     "edits": lambda n: {"lem.slices": n, "lem.search.grid.nx": 20, "lem.search.grid.ny": 20},
     "size": lambda summary, n: n, "details": lambda summary, n, wall: {},
     "size_label": "slices per circle (20 x 20 x 50 grid + refinement)", "varied": "lem.slices (nx = ny = 20)"},
    {"name": "seepage DOFs", "slug": "seepage-h", "arguments": ["seepage"],
     "case": "benchmarks/perf/seepage-slope-steady.toml", "values": [2.0, 1.0, 0.56, 0.4, 0.28, 0.2],
     "edits": lambda h: {"seepage.mesh_size": h},
     "size": lambda summary, h: summary["n_dofs"], "details": lambda summary, h, wall: {"mesh_size": h},
     "size_label": "DOFs (steady, Picard + CG/AMG)", "varied": "seepage.mesh_size"},
    {"name": "FE footing DOFs", "slug": "footing-h", "arguments": ["footing", "--solver", "fem"],
     "case": "benchmarks/verification/footing-prandtl-undrained/case.toml", "values": [3.0, 2.0, 1.5, 1.0],
     "edits": lambda h: {"footing.fem.mesh_size": h},
     "size": lambda summary, h: summary["n_dofs"], "details": lambda summary, h, wall: {"mesh_size": h},
     "size_label": "DOFs (elasto-plastic, 40 settlement steps)", "varied": "footing.fem.mesh_size"},
    {"name": "FE strength reduction DOFs", "slug": "srm-h", "arguments": ["srm", "--solver", "fem"],
     "case": "benchmarks/verification/griffiths-lane-1/case.toml", "values": [3.0, 2.0, 1.5, 1.0],
     "edits": lambda h: {"srm.fem.mesh_size": h},
     "size": lambda summary, h: summary["n_dofs"],
     "details": lambda summary, h, wall: {"mesh_size": h, "fos": summary.get("fos")},
     "size_label": "DOFs (whole FOS search)", "varied": "srm.fem.mesh_size"},
    # The case file sets a simulated time, not a step count: 5 ms of the
    # collapse, no snapshot but the last, the at-rest stop disabled.
    {"name": "SPH particles (2D)", "slug": "sph-dx", "arguments": ["runout"],
     "case": "benchmarks/perf/sphinxsys-column-collapse.toml", "values": [0.004, 0.002, 0.001, 0.0007, 0.00045],
     "edits": lambda dx: {"sph.dx": dx, "sph.end_time": 0.005, "sph.output_interval": 0.005,
                          "sph.kinetic_energy_tolerance": 1e-12},
     "size": lambda summary, dx: summary["particles"], "details": particle_details,
     "size_label": "soil particles (5 ms of a column collapse)", "varied": "sph.dx (sph.end_time = 0.005)"},
]


def power_law_exponent(points):
    """Least-squares slope of log(wall) against log(size) over the larger half of the points."""
    used = points[len(points) // 2 - 1:] if len(points) >= 4 else points
    if len(used) < 2:
        return float("nan")
    xs = [math.log(p["size"]) for p in used]
    ys = [math.log(p["wall_s"]) for p in used]
    mean_x = sum(xs) / len(xs)
    mean_y = sum(ys) / len(ys)
    numerator = sum((x - mean_x) * (y - mean_y) for x, y in zip(xs, ys))
    denominator = sum((x - mean_x) ** 2 for x in xs)
    return numerator / denominator


def number(value):
    return f"{value:,.0f}".replace(",", " ") if value >= 1000 else f"{value:g}"


def examples_table(rows):
    lines = ["| command | case | what | wall | max RSS |", "|---|---|---|---|---|"]
    for row in rows:
        lines.append(f"| `{row['command']}` | `{row['case']}` | {row['what']} | "
                     f"{row['wall_s']:.2f} s | {row['max_rss_mb']:.0f} MB |")
    return "\n".join(lines)


def scaling_table(studies):
    lines = ["| study | size | wall | max RSS | note |", "|---|---|---|---|---|"]
    for study in studies:
        exponent = power_law_exponent(study["points"])
        for index, point in enumerate(study["points"]):
            note = ""
            if "particle_steps_per_s" in point:
                note = f"dx {point['dx'] * 1000:g} mm, {point['steps']} steps, {point['particle_steps_per_s']:.3g} particle-steps/s".replace("e+0", "e")
            elif "fos" in point and point["fos"] is not None:
                note = f"FOS {point['fos']:.3f}"
            elif "mesh_size" in point:
                note = f"mesh {point['mesh_size']:g} m"
            label = ""
            if index == 0:
                label = study["name"] + (f" (wall ∝ size^{exponent:.2f})" if math.isfinite(exponent) else "")
            lines.append(f"| {label} | {number(point['size'])} | {point['wall_s']:.2f} s | "
                         f"{point['max_rss_mb']:.0f} MB | {note} |")
    lines.append("")
    lines.append("The exponent is the least-squares slope of log(wall) against log(size) over the "
                 "larger sizes (start-up and fixed costs flatten the smallest). Commands:")
    lines.append("")
    for study in studies:
        lines.append(f"- {study['name']}: `slopelab {study['command']}` with {study['varied']} varied")
    return "\n".join(lines)


def scaling_figure(studies, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import NullFormatter

    columns = 3
    rows = math.ceil(len(studies) / columns)
    figure, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.6 * rows), squeeze=False)
    for axis, study in zip(axes.flat, studies):
        sizes = [p["size"] for p in study["points"]]
        walls = [p["wall_s"] for p in study["points"]]
        exponent = power_law_exponent(study["points"])
        axis.loglog(sizes, walls, "o-", color="tab:blue")
        if math.isfinite(exponent):
            reference = [walls[-1] * (s / sizes[-1]) ** exponent for s in sizes]
            axis.loglog(sizes, reference, "--", color="tab:gray", linewidth=1,
                        label=f"∝ size^{exponent:.2f}")
            axis.legend(loc="upper left", fontsize=8)
        axis.set_title(study["name"], fontsize=10)
        axis.set_xlabel(study["size_label"], fontsize=8)
        axis.set_ylabel("wall time, whole process [s]", fontsize=8)
        axis.grid(True, which="both", alpha=0.3)
        axis.xaxis.set_minor_formatter(NullFormatter())
    for axis in list(axes.flat)[len(studies):]:
        axis.axis("off")
    figure.suptitle("slopelab: whole-command wall time against problem size (2 threads)", fontsize=11)
    figure.tight_layout()
    temporary = path + ".tmp.png"
    figure.savefig(temporary, dpi=110)
    os.replace(temporary, path)


def replace_block(text, name, content):
    pattern = re.compile(r"(<!-- performance-page " + re.escape(name) + r" -->\n)(.*?)(<!-- /performance-page -->)",
                         re.S)
    if not pattern.search(text):
        sys.exit(f"performance_page: docs/performance.md has no block `<!-- performance-page {name} -->`")
    return pattern.sub(lambda match: match.group(1) + content + "\n" + match.group(3), text)


def machine_line(threads):
    with open("/proc/cpuinfo") as file:
        model = next((line.split(":", 1)[1].strip() for line in file if line.startswith("model name")), "?")
    load = os.getloadavg()[0]
    return (f"Measured {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())} by "
            f"`scripts/performance_page.py` on {os.cpu_count()} cores ({model}), "
            f"OMP_NUM_THREADS={threads}, load average {load:.1f} at the start.")


def atomic_write(path, text):
    temporary = path + ".tmp"
    with open(temporary, "w") as file:
        file.write(text)
    os.replace(temporary, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(REPOSITORY, "build"))
    parser.add_argument("--docs", default=os.path.join(REPOSITORY, "docs"))
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--only", choices=["examples", "scaling"])
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--from-data", action="store_true")
    arguments = parser.parse_args()

    page_path = os.path.join(arguments.docs, "performance.md")
    figures = os.path.join(arguments.docs, "figures")
    os.makedirs(figures, exist_ok=True)
    data_path = os.path.join(figures, "performance-data.json")
    data = {}
    if os.path.exists(data_path):
        with open(data_path) as file:
            data = json.load(file)

    if arguments.from_data and not data:
        sys.exit(f"performance_page: --from-data: no {data_path}")
    parts = [] if arguments.from_data else ["examples", "scaling"] if arguments.only is None else [arguments.only]
    with tempfile.TemporaryDirectory(prefix="slopelab-performance-") as scratch:
        runner = Runner(os.path.abspath(arguments.build), scratch, arguments.threads)
        if "examples" in parts:
            data["examples_measured"] = machine_line(arguments.threads)
            print("bundled examples:", flush=True)
            data["examples"] = measure_examples(runner, arguments.quick)
        if "scaling" in parts:
            data["scaling_measured"] = machine_line(arguments.threads)
            data["scaling"] = []
            for study in SIZE_STUDIES:
                result = size_study(runner, arguments.quick, study)
                print(f"{result['name']}: " + ", ".join(
                    f"{number(p['size'])} -> {p['wall_s']:.2f} s" for p in result["points"]), flush=True)
                data["scaling"].append(result)

    atomic_write(data_path, json.dumps(data, indent=1) + "\n")
    with open(page_path) as file:
        page = file.read()
    if "examples" in data:
        page = replace_block(page, "examples", data["examples_measured"] + "\n\n" + examples_table(data["examples"]))
    if "scaling" in data:
        page = replace_block(page, "scaling", data["scaling_measured"] + "\n\n" + scaling_table(data["scaling"]))
        scaling_figure(data["scaling"], os.path.join(figures, "performance-scaling.png"))
    atomic_write(page_path, page)
    print(f"wrote {page_path}, {figures}/performance-scaling.png and {data_path}")


if __name__ == "__main__":
    main()
