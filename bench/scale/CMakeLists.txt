formsim_bench(scale_bench SOURCES scale_bench.cpp DEPS formsim_cli)
