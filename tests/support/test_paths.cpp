// The build's paths, given by tests/CMakeLists.txt to this file only (see test_paths.h).
#include "support/test_paths.h"

namespace vsing::test {
const char* source_data_dir() { return VSING_PATH_DATA_DIR; }
const char* tests_dir() { return VSING_PATH_TESTS_DIR; }
const char* vsing_binary() { return VSING_PATH_BINARY; }
const char* test_python() { return VSING_PATH_PYTHON; }
}  // namespace vsing::test
