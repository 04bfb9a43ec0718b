# Validation campaign tests: the spec and its starts, the engine (outcomes, determinism, resume, shards),
# the aggregate statistics, the pose-estimation check (Jacobian through check_jacobian), MPI ranks as shards, the command line.
vsing_add_test(test_validate_campaign SOURCES test_campaign.cpp LIBS vsing::validate)
vsing_add_test(test_validate_engine SOURCES test_engine.cpp LIBS vsing::validate)
vsing_add_test(test_validate_aggregate SOURCES test_aggregate.cpp LIBS vsing::validate)
vsing_add_test(test_validate_crb_ratio SOURCES test_crb_ratio.cpp LIBS vsing::validate)
vsing_add_test(test_validate_pose_check SOURCES test_pose_check.cpp LIBS vsing::validate)
vsing_add_test(test_validate_cli SOURCES test_cli.cpp LIBS vsing::validate)
add_dependencies(test_validate_cli vsing)
vsing_add_test(test_validate_mpi_shard SOURCES test_mpi_shard.cpp LIBS vsing::validate)
add_dependencies(test_validate_mpi_shard vsing)  # the command-line cases run vsing validate (and mpirun)
if(VSING_WITH_MPI AND TARGET MPI::MPI_CXX)
  target_compile_definitions(test_validate_mpi_shard PRIVATE VSING_TEST_WITH_MPI=1)
endif()
vsing_add_test(test_validate_grid SOURCES test_grid.cpp LIBS vsing::validate)
vsing_add_test(test_validate_outputs_json SOURCES test_outputs_json.cpp LIBS vsing::validate)
vsing_add_test(test_validate_outputs SOURCES test_outputs.cpp LIBS vsing::validate)
# Against the independent reference's per-run outcomes (data/golden/campaign_outcomes.csv, tests/reference/).
vsing_add_test(test_validate_reference_campaign SOURCES test_reference_campaign.cpp LIBS vsing::validate)
