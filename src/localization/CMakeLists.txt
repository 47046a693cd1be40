# AMCL: motion and sensor models, KLD sampling, the particle filter and the localizer.
formsim_module(localization
  SOURCES kld.cpp motion_model.cpp sensor_model.cpp particle_filter.cpp amcl.cpp
  DEPS formsim::core formsim::maps formsim::sensors)
