# Validation campaigns: many starts × many controllers (servo), block-persisted parallel engine, aggregate
# statistics with bootstrap intervals, Monte Carlo pose estimation against the Cramér–Rao bound; MPI ranks
# as shards when VSING_WITH_MPI (runtime/mpi_world.h, whose source alone sees mpi.h).
vsing_add_library(validate
  SOURCES campaign.cpp grid.cpp engine.cpp aggregate.cpp crb_ratio.cpp pose_check.cpp probe.cpp bisect_frontier.cpp
          search.cpp outputs.cpp outputs_json.cpp
  DEPS vsing::servo vsing::export vsing::config vsing::singular TBB::tbb
  PRIVATE_DEPS NLopt::nlopt)
# Boost.Math (header-only, found with PCL's dependencies) for the χ² quantile of crb_ratio.cpp.
target_link_libraries(vsing_validate PRIVATE Boost::headers)
install(TARGETS vsing_validate EXPORT vsingTargets)
