# Tests of the temporal area: SE(3) Jacobians, batch information, selected inversion, causal variants,
# trajectories, the smoother and the `vsing temporal` command.
foreach(t se3_jacobians batch_information selected_inverse causal trajectory smoother options report report_json)
  vsing_add_test(test_temporal_${t} SOURCES test_${t}.cpp LIBS vsing::temporal)
endforeach()
target_link_libraries(test_temporal_smoother PRIVATE TBB::tbb)
vsing_add_test(test_temporal_cmd SOURCES test_cmd_temporal.cpp LIBS vsing::temporal nlohmann_json::nlohmann_json)
add_dependencies(test_temporal_cmd vsing)
