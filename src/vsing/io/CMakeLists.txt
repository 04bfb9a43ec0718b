# File formats and file plumbing: input errors, CSV, point and pose files, JSON manifests, checksums, atomic
# files, the memory budget (its errors are InputErrors, so it lives here rather than in runtime/).
vsing_add_library(io
  SOURCES input_error.cpp atomic_file.cpp csv.cpp pose_csv.cpp pose_io.cpp manifest.cpp eval_csv.cpp input_file.cpp memory_budget.cpp checksum.cpp
  DEPS vsing::runtime nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp)  # manifest.cpp: build_versions() records yaml-cpp's version
install(TARGETS vsing_io EXPORT vsingTargets)
