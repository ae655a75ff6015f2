"""Motion: timing a planned path."""
