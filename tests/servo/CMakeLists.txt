# Servo tests: one file per task and constraint (each through the generic finite-difference tester of
# tests/support/check_servo_rows.h), the controller, events and summary, the QP against NLopt and CGAL
# (CGAL in test_qp.cpp only), the simulator and the paper's experiments, the command line.
vsing_add_test(test_servo_tasks
  SOURCES test_visual_task.cpp test_active_vision_task.cpp test_position_task.cpp test_regularization_task.cpp
          test_velocity_bounds.cpp test_fov_constraint.cpp test_lambda_min_constraint.cpp
          test_controller.cpp test_events.cpp test_summary.cpp
          test_solver.cpp test_eq19_controller.cpp test_measurement.cpp test_config.cpp
  LIBS vsing::servo)
vsing_add_test(test_servo_qp SOURCES test_qp.cpp LIBS vsing::servo NLopt::nlopt CGAL::CGAL)
vsing_add_test(test_servo_simulate SOURCES test_simulate.cpp LIBS vsing::servo)
vsing_add_test(test_servo_plan_check SOURCES test_plan_check.cpp LIBS vsing::servo)
vsing_add_test(test_servo_cmd SOURCES test_cmd_servo.cpp LIBS vsing::servo nlohmann_json::nlohmann_json)
add_dependencies(test_servo_cmd vsing)
# Its own binary: it replaces the global operator new to count allocations.
vsing_add_test(test_servo_step_allocation SOURCES test_step_allocation.cpp LIBS vsing::servo)
vsing_add_test(test_servo_output SOURCES test_output.cpp LIBS vsing::servo)
vsing_add_test(test_servo_output_json SOURCES test_output_json.cpp LIBS vsing::servo nlohmann_json::nlohmann_json)
# Against the independent numpy reference's goldens (tests/reference/, data/golden/servo_*; gzip via zlib).
find_package(ZLIB REQUIRED)
vsing_add_test(test_servo_reference SOURCES test_reference_servo.cpp LIBS vsing::servo ZLIB::ZLIB)
