# Map tests: per-sample fields, pose sets and their validation, the sweep engine (determinism, resume,
# shards, formats), map comparison, MPI ranks, and the command line (quick form, bad inputs, golden map).
vsing_add_test(test_map_sample SOURCES test_sample.cpp LIBS vsing::map)
vsing_add_test(test_map_spec SOURCES test_map_spec.cpp LIBS vsing::map)
vsing_add_test(test_map_sweep SOURCES test_sweep.cpp LIBS vsing::map)
vsing_add_test(test_map_sweep_chunk_json SOURCES test_sweep_chunk_json.cpp LIBS vsing::map)
vsing_add_test(test_map_quick_map SOURCES test_quick_map.cpp LIBS vsing::map nlohmann_json::nlohmann_json)
vsing_add_test(test_map_spec_json SOURCES test_map_spec_json.cpp LIBS vsing::map)
vsing_add_test(test_map_sweep_json SOURCES test_sweep_json.cpp LIBS vsing::map)
vsing_add_test(test_map_cli SOURCES test_cli.cpp LIBS vsing::map)
add_dependencies(test_map_cli vsing)
vsing_add_test(test_map_compare SOURCES test_compare.cpp LIBS vsing::map)
add_dependencies(test_map_compare vsing)  # its last case runs vsing eval and compare
vsing_add_test(test_map_mpi_sweep SOURCES test_mpi_sweep.cpp LIBS vsing::map)
add_dependencies(test_map_mpi_sweep vsing)  # runs vsing sweep (and mpirun)
if(VSING_WITH_MPI AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(test_map_mpi_sweep PRIVATE VSING_TEST_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
