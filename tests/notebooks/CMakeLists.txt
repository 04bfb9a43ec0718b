# The notebooks of examples/notebooks/: committed without outputs, and each executed with nbclient against
# this build's Python package (PYTHONPATH), its analysis scripts and its data, in a kernel of VSING_PYTHON.
# A failing cell fails the test. The second argument of run_notebook.py is the least number of inline
# figures the executed notebook must show (counted in each notebook's plotting cells).
set(VSING_NOTEBOOKS ${PROJECT_SOURCE_DIR}/examples/notebooks)
add_test(NAME Notebooks.StoredWithoutOutputs
  COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_notebooks_clean.py ${VSING_NOTEBOOKS})
add_test(NAME Notebooks.CleanCheckSelfTest
  COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_notebooks_clean.py --self-test)
if(NOT VSING_BUILD_PYTHON)
  return()
endif()
execute_process(COMMAND ${VSING_PYTHON} -c "import nbclient, nbformat, ipykernel, matplotlib_inline"
  RESULT_VARIABLE vsing_no_nbclient OUTPUT_QUIET ERROR_QUIET)
if(vsing_no_nbclient)
  message(STATUS "vsing: nbclient/ipykernel not found for ${VSING_PYTHON}: the notebooks are not executed by ctest")
  return()
endif()
foreach(nb_figures singularity_map:4 paper_servo:16 parameter_study:3 four_points:3)
  string(REPLACE ":" ";" nb_figures ${nb_figures})
  list(GET nb_figures 0 nb)
  list(GET nb_figures 1 figures)
  add_test(NAME Notebooks.Execute.${nb}
    COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.py ${VSING_NOTEBOOKS}/${nb}.ipynb ${figures}
            --save ${CMAKE_CURRENT_BINARY_DIR}/${nb}.executed.ipynb)
  set_tests_properties(Notebooks.Execute.${nb} PROPERTIES TIMEOUT 240
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")  # data/ and analysis/: the build tree's _layout.py
endforeach()
