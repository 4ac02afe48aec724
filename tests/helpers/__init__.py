"""Helper code shared by several test files (see tests/conftest.py)."""
