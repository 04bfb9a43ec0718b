// Where the tests find the source tree, the vsing binary and the Python interpreter. The paths are compiled
// into test_paths.cpp alone, so that every other test object is the same whatever the checkout's location
// (a compiler cache then shares them between checkouts; docs/performance.md, "Build time").
#pragma once

namespace vsing::test {
const char* source_data_dir();  ///< <source>/data
const char* tests_dir();        ///< <source>/tests
const char* vsing_binary();     ///< the vsing executable of this build
const char* test_python();      ///< the interpreter CMake found as VSING_PYTHON ("" when none)
}  // namespace vsing::test

// The names the tests use.
#define VSING_TEST_DATA_DIR (::vsing::test::source_data_dir())
#define VSING_TESTS_DIR (::vsing::test::tests_dir())
#define VSING_BINARY (::vsing::test::vsing_binary())
#define VSING_TEST_PYTHON (::vsing::test::test_python())
