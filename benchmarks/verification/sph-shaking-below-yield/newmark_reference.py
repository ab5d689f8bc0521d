#!/usr/bin/env python3
"""The reference of sph-shaking-below-yield and sph-shaking-above-yield:
Newmark's (1965) rigid block, one-way downslope, under the sine of these
cases at twice the below-yield level (0.310 g = 1.60 k_y), integrated here
from the sine's definition, apart from slopelab's own integration.

k_y = 0.1937 is the Bishop yield coefficient of the section (slopelab
seismic with a [lem] table, 20 x 20 x 20 grid). Prints the displacement of
both polarities and the governing one, in m: 0.01381 (slopelab: 0.013806).
"""
import math

G = 9.80665
YIELD_COEFFICIENT = 0.19369657
AMPLITUDE = 1.6 * YIELD_COEFFICIENT  # g
FREQUENCY, CYCLES, RAMP_CYCLES = 5.0, 10, 2


def table_acceleration(t):
    """The sine with linear ramps of RAMP_CYCLES at both ends, in g."""
    duration = CYCLES / FREQUENCY
    ramp = RAMP_CYCLES / FREQUENCY
    if t < 0.0 or t > duration:
        return 0.0
    envelope = min(1.0, t / ramp, (duration - t) / ramp)
    return AMPLITUDE * envelope * math.sin(2.0 * math.pi * FREQUENCY * t)


def sliding_displacement(sign, dt=1e-6, end=2.5):
    """The block slides while the acceleration exceeds k_y or it still moves."""
    velocity = displacement = 0.0
    for n in range(int(end / dt)):
        a = sign * table_acceleration(n * dt)
        if velocity > 0.0 or a > YIELD_COEFFICIENT:
            new_velocity = max(0.0, velocity + (a - YIELD_COEFFICIENT) * G * dt)
            displacement += 0.5 * (velocity + new_velocity) * dt
            velocity = new_velocity
    return displacement


if __name__ == "__main__":
    recorded, reversed_ = sliding_displacement(+1), sliding_displacement(-1)
    print(f"as recorded {recorded:.6f} m, reversed {reversed_:.6f} m, governing {max(recorded, reversed_):.6f} m")
