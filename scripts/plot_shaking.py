#!/usr/bin/env python3
"""Figure of a `slopelab seismic --solver sph` result folder (the SPH
shaking table): the table's acceleration and displacement, the sensors'
displacements, crest settlement and toe advance over time, the successive
failure surfaces (the particles of each interval's plastic-strain band, at
their initial positions, coloured by the interval) and the final particles
coloured by accumulated plastic shear strain. Writes DIR/shaking.png.

Usage: /usr/bin/python3 scripts/plot_shaking.py RESULT_DIR
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_table(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [[float(v) for v in row] for row in reader if row]
    return header, np.array(rows).reshape(-1, len(header))


def main(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    shaking = summary["shaking_table"]
    history_header, history = read_table(os.path.join(folder, "history.csv"))
    column = {name: history[:, k] for k, name in enumerate(history_header)}
    sensor_header, sensors = read_table(os.path.join(folder, "sensors.csv"))
    band_header, band_strain = read_table(os.path.join(folder, "band_strain.csv"))
    particle_header, particles = read_table(os.path.join(folder, "particles.csv"))
    particle = {name: particles[:, k] for k, name in enumerate(particle_header)}
    g = 9.81
    t = column["time_s"]

    fig = plt.figure(figsize=(12, 10))
    grid = fig.add_gridspec(3, 2, height_ratios=[1, 1, 1.3])
    ax = fig.add_subplot(grid[0, 0])
    ax.plot(t, column["table_acceleration_m_per_s2"] / g, lw=0.7)
    ax.set_ylabel("table acceleration (g)")
    ax2 = ax.twinx()
    ax2.plot(t, column["table_displacement_m"] * 100.0, color="tab:orange", lw=0.7)
    ax2.set_ylabel("table displacement (cm)", color="tab:orange")
    ax.set_title(shaking["motion"]["description"], fontsize=9)

    ax = fig.add_subplot(grid[0, 1])
    ax.plot(t, column["crest_settlement_m"] * 100.0, label="crest settlement")
    ax.plot(t, column["toe_advance_m"] * 100.0, label="toe advance")
    ax.plot(t, column["max_displacement_m"] * 100.0, "k:", lw=0.8, label="largest displacement")
    ax.set_ylabel("cm (relative to the table)")
    ax.legend(fontsize=8)

    ax = fig.add_subplot(grid[1, 0])
    for k, name in enumerate(sensor_header[1:], start=1):
        ax.plot(sensors[:, 0], sensors[:, k] * 100.0, lw=0.8, label=name)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("sensor displacement (cm)")
    if len(sensor_header) > 1:
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "no [[seismic.sensors]]", ha="center", transform=ax.transAxes)

    ax = fig.add_subplot(grid[1, 1])
    bands = shaking["failure_bands"]["bands"]
    ax.bar([0.5 * (b["start"] + b["end"]) for b in bands], [b["particles"] for b in bands],
           width=[0.9 * (b["end"] - b["start"]) for b in bands])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("particles in the failure band")

    size = max(1.0, 3000.0 / max(1, len(particle["x0_m"])))
    ax = fig.add_subplot(grid[2, 0])
    ax.scatter(band_strain[:, 0], band_strain[:, 1], s=size, color="0.85", linewidths=0)
    threshold = shaking["failure_bands"]["strain"]
    colours = plt.cm.plasma(np.linspace(0.0, 0.9, max(1, len(bands))))
    # Latest first, so that the earlier (usually smaller) bands stay visible on top.
    for k in reversed(range(len(bands))):
        band = bands[k]
        inside = band_strain[:, 2 + k] >= threshold
        if inside.any():
            ax.scatter(band_strain[inside, 0], band_strain[inside, 1], s=size, color=colours[k], linewidths=0,
                       label=f"{band['start']:.3g}-{band['end']:.3g} s")
    ax.set_aspect("equal")
    ax.set_title(f"failure bands (plastic strain gained >= {threshold:g} per interval), initial positions", fontsize=9)
    if bands:
        ax.legend(fontsize=7, markerscale=3, loc="lower left")

    ax = fig.add_subplot(grid[2, 1])
    points = ax.scatter(particle["x_m"], particle["y_m"], c=particle["plastic_shear_strain"], s=size,
                        cmap="viridis", linewidths=0)
    fig.colorbar(points, ax=ax, label="accumulated plastic shear strain")
    ax.set_aspect("equal")
    ax.set_title("final (relative to the table)", fontsize=9)
    fig.suptitle(f"{summary.get('title', '')}: crest settlement {shaking['crest_settlement'] * 100:.3g} cm, "
                 f"toe advance {shaking['toe_advance'] * 100:.3g} cm")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "shaking.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])
