"""Reproduction machinery shared by every study: paths, config, results I/O, claims,
figure style and provenance."""
