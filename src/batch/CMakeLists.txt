formsim_module(batch SOURCES experiment.cpp resume_plan.cpp sweep_output.cpp sweep.cpp
                   process_pool.cpp merge.cpp regress.cpp DEPS
                   formsim::config formsim::scenario formsim::sim formsim::io Threads::Threads)
