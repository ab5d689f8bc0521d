#!/usr/bin/env python3
"""Figure of a `slopelab seepage` result folder: pore pressure (kPa) and
degree of saturation over the section at up to four output times, with the
phreatic line (u = 0) and the ground. Reads seepage_grid.json (the fields
sampled on a regular grid by the seepage command) and summary.json; writes
DIR/seepage.png.

Usage: /usr/bin/python3 scripts/plot_seepage.py RESULT_DIR
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def as_array(rows):
    return np.array([[np.nan if v is None else v for v in row] for row in rows], dtype=float)


def label_time(seconds):
    if seconds >= 3600.0:
        return "t = %.4g h" % (seconds / 3600.0)
    return "t = %.4g s" % seconds


def main(folder):
    with open(os.path.join(folder, "seepage_grid.json")) as f:
        grid = json.load(f)
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    x, y = np.array(grid["x"]), np.array(grid["y"])
    times = grid["times_s"]
    pressures = [as_array(p) for p in grid["pore_pressure_kPa"]]
    saturations = [as_array(s) for s in grid["saturation"]]
    finite = np.concatenate([p[np.isfinite(p)] for p in pressures])
    limit = max(abs(finite.min()), abs(finite.max()), 1e-9)
    ground = np.array(summary["section"]["interfaces"][0])
    aspect = (y.max() - y.min()) / max(x.max() - x.min(), 1e-12)
    height = max(1.6, min(4.0, 6.5 * aspect + 0.8))
    fig, axes = plt.subplots(len(times), 2, figsize=(13, height * len(times)), squeeze=False)
    for row, time in enumerate(times):
        for column, (field, cmap, vmin, vmax, name) in enumerate(
                [(pressures[row], "RdBu_r", -limit, limit, "pore pressure (kPa)"),
                 (saturations[row], "Blues", 0.0, 1.0, "degree of saturation")]):
            ax = axes[row][column]
            image = ax.pcolormesh(x, y, field, cmap=cmap, vmin=vmin, vmax=vmax, shading="auto")
            fig.colorbar(image, ax=ax, shrink=0.9, label=name)
            if np.nanmin(pressures[row]) < 0.0 < np.nanmax(pressures[row]):
                ax.contour(x, y, np.nan_to_num(pressures[row], nan=-1e9), levels=[0.0], colors="k",
                           linewidths=1.5)
            ax.plot(ground[:, 0], ground[:, 1], color="saddlebrown", lw=1.5)
            # Equal scales for sections; a column (1D test) is stretched.
            ax.set_aspect("equal" if aspect < 3.0 else "auto")
            ax.set_title("%s, %s (black: phreatic line u = 0)" % (name, label_time(time)), fontsize=9)
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
    fig.suptitle(summary.get("title") or "FE seepage")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "seepage.png"), dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
