formsim_bench(localization_bench SOURCES localization_bench.cpp
  DEPS formsim::localization formsim::sensors formsim::maps)
