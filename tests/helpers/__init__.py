"""Test helpers shared across the suite: shared data, external programs, the app factory."""
