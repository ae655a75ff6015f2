"""The course machinery: checks for the exercises, carrying answers forward, grading, links."""
