# The documentation's checks: README's C++ example built against the library targets and checked against
# numpy, and README's links, length, quick-start commands and example text (check_readme.py).
add_subdirectory(${PROJECT_SOURCE_DIR}/examples/cpp ${CMAKE_CURRENT_BINARY_DIR}/examples-cpp)
add_test(NAME Docs.CppExampleMatchesNumpy
  COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_example.py $<TARGET_FILE:vsing_example_minimal>)
# Files the README links to that are written on other branches of the same change; checked once they exist.
set(VSING_DOCS_PENDING)  # every linked file exists
add_test(NAME Docs.ReadmeLinksLengthAndExample
  COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_readme.py ${PROJECT_SOURCE_DIR} ${VSING_DOCS_PENDING})
# README's Python example, run as written against the package in the build tree.
if(TARGET vsing_python)
  add_test(NAME Docs.ReadmePythonExampleRuns
    COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_readme_python.py ${PROJECT_SOURCE_DIR}/README.md)
  set_tests_properties(Docs.ReadmePythonExampleRuns PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()
# Every source path, test file, test name and header symbol the docs cite exists (check_doc_references.py).
add_test(NAME Docs.ReferencesNameCodeThatExists
  COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_references.py ${PROJECT_SOURCE_DIR})
# The check itself fails (exit 1) on a fixture with one stale reference of each kind.
add_test(NAME Docs.ReferenceCheckFailsOnStaleReferences
  COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_references.py ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/stale_refs)
set_tests_properties(Docs.ReferenceCheckFailsOnStaleReferences PROPERTIES WILL_FAIL TRUE)
# docs/scenario.md's key tables are the options' schemas (config/schema.h) as `vsing schema --docs` writes them;
# the check fails on a document with a stale table, and names it.
add_test(NAME Docs.ScenarioKeyTablesAreGeneratedFromTheSchemas
  COMMAND $<TARGET_FILE:vsing> schema --check ${PROJECT_SOURCE_DIR}/docs/scenario.md)
add_test(NAME Docs.SchemaCheckFailsOnAStaleKeyTable
  COMMAND $<TARGET_FILE:vsing> schema --check ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/stale_keys/scenario.md)
set_tests_properties(Docs.SchemaCheckFailsOnAStaleKeyTable PROPERTIES
  PASS_REGULAR_EXPRESSION "key tables differ from the options' schemas: controller \\(stale\\)")
