# Every dependency of the chosen stack is found here, once; each is linked only by the targets using it.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(NLopt REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(Threads REQUIRED)

if(VSING_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(STATUS "vsing: MPI not found, building without mpirun support")
    set(VSING_WITH_MPI OFF)
  endif()
endif()

include(VsingImportedTargets)

if(VSING_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(VSING_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# An interpreter that imports matplotlib (the python3 first on PATH may not have it).
find_program(VSING_PYTHON NAMES python3 HINTS /usr/bin NO_DEFAULT_PATH)
if(NOT VSING_PYTHON)
  find_program(VSING_PYTHON python3)
endif()

# The Python package uses the same interpreter (numpy, pytest): FindPython3 would otherwise take the first
# python3 on PATH, which may be another installation without them.
if(VSING_BUILD_PYTHON)
  if(NOT Python3_EXECUTABLE AND VSING_PYTHON)
    set(Python3_EXECUTABLE ${VSING_PYTHON} CACHE FILEPATH "Interpreter of the vsing Python package")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG)
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(STATUS "vsing: Python 3 development files or pybind11 not found, building without the Python package")
    set(VSING_BUILD_PYTHON OFF)
  endif()
endif()
