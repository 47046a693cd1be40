formsim_module(batch SOURCES experiment.cpp sweep.cpp merge.cpp DEPS
                   formsim::scenario formsim::sim formsim::io Threads::Threads)
