# Google Benchmark programs (see docs/performance.md).
