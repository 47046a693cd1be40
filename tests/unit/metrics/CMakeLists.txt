formsim_test(metrics_test
  SOURCES localization_metrics_test.cpp separation_metrics_test.cpp formation_metrics_test.cpp
          run_metrics_test.cpp tracking_metrics_test.cpp
  DEPS formsim::metrics)
