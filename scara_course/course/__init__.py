"""The course machinery: checks, the library guard, carried answers, grading and links."""
