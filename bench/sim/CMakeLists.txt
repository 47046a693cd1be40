formsim_bench(sim_bench SOURCES sim_bench.cpp DEPS formsim::scenario formsim::sim)
