# The independent reference implementation (numpy, imports nothing of vsing) and the golden policy of
# data/golden/README.md: the reference's own checks (closed forms, finite differences, scipy), and
# check_goldens.py (every golden names a reference script that imports nothing of vsing and reproduces it).
add_test(NAME Reference.SelfTest
  COMMAND ${VSING_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME Reference.GoldensHaveProvenanceAndAreReproducedByTheirScripts
  COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_goldens.py ${PROJECT_SOURCE_DIR})
set_tests_properties(Reference.GoldensHaveProvenanceAndAreReproducedByTheirScripts PROPERTIES TIMEOUT 600)
add_test(NAME Reference.GoldenCheckCatchesMissingProvenanceAndVsingImports
  COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_goldens.py --self-test)
