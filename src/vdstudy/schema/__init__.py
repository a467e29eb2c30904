"""Pydantic models of the files users write (vehicle and study YAML), their error messages, shared checks."""
