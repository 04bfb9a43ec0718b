# The closed-loop servo: the tasks (eq. 6, 16, 18, 7) and constraints (velocity bounds, field of view,
# λ_min ≥ ε), one file each; the laws that solve their stack (eq. 19, strict priorities, classical); the
# active-set QP; the simulator (measurement, events, summary) and the scenario's servo section.
# Eigen + the io library; no heavy headers.
vsing_add_library(servo
  SOURCES visual_task.cpp active_vision_task.cpp position_task.cpp regularization_task.cpp
          velocity_bounds.cpp fov_constraint.cpp lambda_min_constraint.cpp qp.cpp solver.cpp controller.cpp
          measurement.cpp events.cpp summary.cpp simulate.cpp config.cpp plan_check.cpp output.cpp output_json.cpp
  DEPS vsing::config vsing::export vsing::singular)
install(TARGETS vsing_servo EXPORT vsingTargets)
