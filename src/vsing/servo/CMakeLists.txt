# The closed-loop servo: tasks (eq. 6, 16, 18), solvers (weighted LS, active-set QP, strict priorities),
# the simulator and the scenario's servo section. Eigen + the io library; no heavy headers.
vsing_add_library(servo
  SOURCES task.cpp qp.cpp solver.cpp controller.cpp p3p.cpp simulate.cpp config.cpp output.cpp
  DEPS vsing::io vsing::export)
install(TARGETS vsing_servo EXPORT vsingTargets)
