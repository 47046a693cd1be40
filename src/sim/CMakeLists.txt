formsim_module(sim
  SOURCES simulation.cpp result.cpp recorder.cpp series_catalog.cpp
  DEPS formsim::core formsim::spatial formsim::maps formsim::path formsim::physics formsim::robot formsim::network
       formsim::control formsim::metrics formsim::sensors formsim::localization formsim::safety)
