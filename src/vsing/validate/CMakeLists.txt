# Validation campaigns: many starts × many controllers (servo), block-persisted parallel engine, aggregate
# statistics with bootstrap intervals, Monte Carlo pose estimation against the Cramér–Rao bound.
vsing_add_library(validate
  SOURCES campaign.cpp engine.cpp aggregate.cpp pose_check.cpp outputs.cpp
  DEPS vsing::servo vsing::export vsing::io TBB::tbb)
install(TARGETS vsing_validate EXPORT vsingTargets)
