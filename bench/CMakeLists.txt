# Benchmarks and the accuracy report. Each tool lives in its own folder; the speed benchmarks
# (Google Benchmark) can be added beside accuracy/ without touching it.
add_subdirectory(accuracy)
