"""From path to motion: timing a planned path, tracking it with computed torque or PD, simulating it."""
