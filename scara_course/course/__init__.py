"""The course machinery: the exercise checks, the library guard, carried answers, grading and launch links."""
