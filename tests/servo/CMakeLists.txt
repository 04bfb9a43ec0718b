# Servo tests: tasks (generic finite differences), the QP against NLopt and CGAL (CGAL in test_qp.cpp only),
# the simulator and the paper's experiments, the command line.
vsing_add_test(test_servo_task SOURCES test_task.cpp LIBS vsing::servo)
vsing_add_test(test_servo_qp SOURCES test_qp.cpp LIBS vsing::servo NLopt::nlopt CGAL::CGAL)
vsing_add_test(test_servo_simulate SOURCES test_simulate.cpp LIBS vsing::servo)
vsing_add_test(test_servo_cmd SOURCES test_cmd_servo.cpp LIBS vsing::servo nlohmann_json::nlohmann_json)
add_dependencies(test_servo_cmd vsing)
