# The core model: Eigen only, fixed-size in the hot paths.
vsing_add_library(core
  SOURCES pose.cpp projection.cpp interaction.cpp fisher.cpp metrics.cpp metric_gradient.cpp cylinder.cpp evaluate.cpp eigen6.cpp
  DEPS Eigen3::Eigen)
install(TARGETS vsing_core EXPORT vsingTargets)
