"""The course machinery: checks, grading, carrying answers forward."""
