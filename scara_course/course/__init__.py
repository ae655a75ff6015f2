"""The course machinery: checks, the guard, grading, carrying answers forward."""
