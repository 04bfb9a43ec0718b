# Temporal Fisher information along trajectories: SE(3) motion priors, the sparse batch information
# matrix (CHOLMOD), selected inversion for the per-step marginals, causal variants, a Gauss–Newton smoother.
vsing_add_library(temporal
  SOURCES se3_jacobians.cpp trajectory.cpp batch_information.cpp selected_inverse.cpp causal.cpp smoother.cpp report.cpp report_json.cpp
          options.cpp
  DEPS vsing::config Eigen3::Eigen SuiteSparse::cholmod
  PRIVATE_DEPS TBB::tbb)
install(TARGETS vsing_temporal EXPORT vsingTargets)
