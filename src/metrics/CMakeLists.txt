formsim_module(metrics
  SOURCES tracking_metrics.cpp formation_metrics.cpp localization_metrics.cpp
          separation_metrics.cpp percentile.cpp run_metrics.cpp
  DEPS formsim::core formsim::path formsim::spatial)
