"""Views: plots, configuration-space maps and the matplotlib explorer (they draw; no maths of their own)."""
