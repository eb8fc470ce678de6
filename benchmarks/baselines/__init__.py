"""Code the tests and benchmarks use and the installed package does not: the DLS IK baseline, the reader fuzzer."""
