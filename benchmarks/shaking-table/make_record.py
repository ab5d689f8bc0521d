#!/usr/bin/env python3
"""The synthetic table record of the GEOMATE shaking-table benchmark
(geomate-masa-slope-psi*.toml): the paper prints its record only as a
figure, so this one is of comparable kind and strength, documented here.

A 5 Hz sine whose amplitude grows in steps over 14 s, as a shaking-table
test raises its input until the model slope collapses: 2 s at 0.05 g, then
0.10, 0.15, 0.20, 0.25, 0.30 and 0.35 g for 2 s each, each step ramped up
and down over half a second (so no step is a jump), sampled every 2 ms.
The table displacement it implies stays within +/- 3.5 mm (A / omega^2 at
0.35 g), well inside a table's 5 cm stroke; the case applies the linear
baseline correction so that the table ends where it started.

Usage: /usr/bin/python3 make_record.py > masa_slope_record.csv
"""
import math

FREQUENCY = 5.0     # Hz
STEP = 2.0          # s per amplitude level
LEVELS = [0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35]  # g
RAMP = 0.5          # s
DT = 0.002          # s


def envelope(t):
    level = min(int(t // STEP), len(LEVELS) - 1)
    local = t - level * STEP
    rise = min(1.0, local / RAMP, (STEP - local) / RAMP)
    return LEVELS[level] * max(0.0, rise)


def main():
    print("# synthetic shaking-table record (make_record.py): time (s), horizontal acceleration (g)")
    print("time_s,acceleration_g")
    n = int(round(STEP * len(LEVELS) / DT))
    for k in range(n + 1):
        t = k * DT
        print(f"{t:.3f},{envelope(t) * math.sin(2.0 * math.pi * FREQUENCY * t):.6f}")


if __name__ == "__main__":
    main()
