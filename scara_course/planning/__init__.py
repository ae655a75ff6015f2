"""Planning: settings, potential fields, the descent loop, planners, scenarios and comparisons."""
