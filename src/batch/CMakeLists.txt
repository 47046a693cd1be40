formsim_module(batch SOURCES experiment.cpp metric_values.cpp run_table.cpp journal.cpp sweep.cpp merge.cpp DEPS
                   formsim::scenario formsim::sim formsim::io Threads::Threads)
