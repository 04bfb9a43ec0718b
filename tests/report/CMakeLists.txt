# report.html in a real browser and the map PLY in a real point-cloud client, on one `vsing run` of the
# default scenario (a ctest fixture: run once, checked by every test below).
set(VSING_REPORT_RUN ${CMAKE_CURRENT_BINARY_DIR}/default-run)
add_test(NAME Report.DefaultRun
  COMMAND ${CMAKE_COMMAND} -E env CI=1 sh -c "rm -rf '${VSING_REPORT_RUN}' && '$<TARGET_FILE:vsing>' run -o '${VSING_REPORT_RUN}' >/dev/null")
set_tests_properties(Report.DefaultRun PROPERTIES FIXTURES_SETUP vsing_report_run TIMEOUT 300)

# 15 plots on the default scenario's page: the 3-D scene, 2 planar maps (horizontal, vertical), the servo
# paths + 6 experiments' time plots, 3 validation plots (outcomes, distributions, pose check), 2 temporal
# trajectories (crossing, around) -- data/scenarios/default.yaml.
add_test(NAME Report.HtmlRendersInChromium
  COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_report_html.py ${VSING_REPORT_RUN} 15)
add_test(NAME Report.MapPlyLoadsInCloudCompare
  COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_cloudcompare.py
          ${VSING_REPORT_RUN}/maps/horizontal.ply ${VSING_REPORT_RUN}/maps/horizontal.csv)
add_test(NAME Report.FigureScriptsAreImportable
  COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_analysis_scripts.py ${PROJECT_SOURCE_DIR}/analysis ${VSING_REPORT_RUN})
set_tests_properties(Report.HtmlRendersInChromium Report.MapPlyLoadsInCloudCompare Report.FigureScriptsAreImportable
  PROPERTIES FIXTURES_REQUIRED vsing_report_run SKIP_RETURN_CODE 77 TIMEOUT 600)
set_tests_properties(Report.HtmlRendersInChromium PROPERTIES RUN_SERIAL TRUE)
