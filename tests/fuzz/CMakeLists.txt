# Fuzz targets, one per parser of user input. With VSING_BUILD_FUZZ (the `fuzz` preset: clang, libFuzzer,
# ASan + UBSan) they are libFuzzer programs fuzz_<name>; in every other build they are replay programs that
# ctest runs over the committed seed corpus (corpus/<name>/) and the inputs that once crashed
# (regressions/<name>/), so those stay tests wherever the suite runs.
# In the fuzz build a target compiles the few source files of its parser instead of linking their libraries
# where that is enough (CSV, PLY, PCD, trajectories need neither the metrics nor the sweep engine), so the
# fuzz build is small; the scenario targets need the core model and link vsing::config. Every other build has
# the libraries anyway: there the replay programs link them (_replay_<name>) instead of compiling the same
# sources a second time.
set(VSING_FUZZ_TARGETS csv pose_csv scenario ply pcd trajectory report map_chunk)
set(_io ${PROJECT_SOURCE_DIR}/src/vsing/io)
set(_base ${_io}/csv.cpp ${_io}/input_error.cpp ${_io}/input_file.cpp)
set(_srcs_csv ${_base})
set(_libs_csv Eigen3::Eigen)
set(_libs_pose_csv vsing::config)
set(_srcs_scenario ${PROJECT_SOURCE_DIR}/src/vsing/map/map_spec.cpp ${PROJECT_SOURCE_DIR}/src/vsing/map/map_spec_json.cpp
                   ${PROJECT_SOURCE_DIR}/src/vsing/map/sample.cpp)
set(_libs_scenario vsing::config)
set(_srcs_ply ${_base} ${_io}/atomic_file.cpp ${PROJECT_SOURCE_DIR}/src/vsing/export/point_cloud.cpp)
set(_libs_ply Eigen3::Eigen)
set(_srcs_pcd ${_srcs_ply} ${PROJECT_SOURCE_DIR}/src/vsing/export/pcd.cpp)
set(_libs_pcd Eigen3::Eigen vsing_pcl::io)
set(_srcs_trajectory ${PROJECT_SOURCE_DIR}/src/vsing/temporal/trajectory.cpp)  # pose lists: vsing::io's pose_io
set(_libs_trajectory vsing::io)

# report: the JSON readers of `vsing report` (manifest_outputs in vsing::io, run_report.cpp of the command);
# map_chunk: the shard chunk reader of merge and resume (map/sweep_chunk_json.cpp).
set(_srcs_report ${PROJECT_SOURCE_DIR}/apps/vsing/run_report.cpp)
set(_libs_report vsing::io)
set(_srcs_map_chunk ${PROJECT_SOURCE_DIR}/src/vsing/map/sweep_chunk_json.cpp)
set(_libs_map_chunk vsing::io)
set(_replay_srcs_report ${PROJECT_SOURCE_DIR}/apps/vsing/run_report.cpp)  # apps/ is no library

set(_replay_csv vsing::io)
set(_replay_pose_csv vsing::config)
set(_replay_scenario vsing::map)
set(_replay_ply vsing::export)
set(_replay_pcd vsing::export vsing_pcl::io)  # fuzz_pcd.cpp quiets PCL
set(_replay_trajectory vsing::temporal)
set(_replay_report vsing::io)
set(_replay_map_chunk vsing::map)

foreach(t ${VSING_FUZZ_TARGETS})
  if(VSING_BUILD_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp ${_srcs_${t}})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${t} PRIVATE ${_libs_${t}})
    if(VSING_BUILD_TESTS)
      # The `sanitize` tree (fuzz targets and the tests in one clang ASan + UBSan build, what CI runs): the
      # libFuzzer program itself replays the seed corpus and the regressions, once each, as a ctest test.
      add_test(NAME fuzz_replay_${t}
               COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${t}> -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t}
                       -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t} -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_inputs.cmake)
      set_tests_properties(fuzz_replay_${t} PROPERTIES ENVIRONMENT "VSING_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
    endif()
  else()
    add_executable(fuzz_${t} fuzz_${t}.cpp replay_main.cpp ${_replay_srcs_${t}})
    target_link_libraries(fuzz_${t} PRIVATE ${_replay_${t}})
    add_test(NAME fuzz_replay_${t}
             COMMAND fuzz_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
    set_tests_properties(fuzz_replay_${t} PROPERTIES ENVIRONMENT "VSING_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
  endif()
  target_include_directories(fuzz_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/apps/vsing)
endforeach()
