formsim_module(metrics SOURCES tracking_metrics.cpp formation_metrics.cpp
  DEPS formsim::core formsim::path)
