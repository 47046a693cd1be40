formsim_bench(safety_bench SOURCES safety_bench.cpp DEPS formsim::safety formsim::scenario formsim::sim)
