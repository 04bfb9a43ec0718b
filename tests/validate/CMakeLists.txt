# Validation campaign tests: the spec and its starts, the engine (outcomes, determinism, resume, shards),
# the aggregate statistics, the pose-estimation check (Jacobian through check_jacobian), the command line.
vsing_add_test(test_validate_campaign SOURCES test_campaign.cpp LIBS vsing::validate)
vsing_add_test(test_validate_engine SOURCES test_engine.cpp LIBS vsing::validate)
vsing_add_test(test_validate_aggregate SOURCES test_aggregate.cpp LIBS vsing::validate)
vsing_add_test(test_validate_pose_check SOURCES test_pose_check.cpp LIBS vsing::validate)
vsing_add_test(test_validate_cli SOURCES test_cli.cpp LIBS vsing::validate)
add_dependencies(test_validate_cli vsing)
vsing_add_test(test_validate_grid SOURCES test_grid.cpp LIBS vsing::validate)
vsing_add_test(test_validate_outputs_json SOURCES test_outputs_json.cpp LIBS vsing::validate)
