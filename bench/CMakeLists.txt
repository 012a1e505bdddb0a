# Google Benchmark microbenchmarks and report drivers.
