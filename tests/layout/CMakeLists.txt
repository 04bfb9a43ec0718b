# The layout rule of CONTRIBUTING.md: every src/vsing/<area>/<concept>.h has tests/<area>/test_<concept>.cpp
# (allowlist with reasons in check_test_layout.py), and a self-test that the check catches a missing file.
add_test(NAME Layout.EveryHeaderHasItsTestFile
  COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_test_layout.py ${PROJECT_SOURCE_DIR})
add_test(NAME Layout.CheckNamesAMissingTestFile
  COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_test_layout.py --self-test)
