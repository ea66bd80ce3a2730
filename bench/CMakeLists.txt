# Benchmarks: heavy runs that print ratios against a baseline, never run by ctest.
