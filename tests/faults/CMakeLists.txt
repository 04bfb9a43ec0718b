# End-to-end fault tests: the inputs that once crashed vsing, kills mid-run and resumes (byte-identical to an
# uninterrupted run), a file-size limit and a full filesystem, and two runs into one output directory.
vsing_add_test(test_faults SOURCES test_faults.cpp LIBS vsing::io nlohmann_json::nlohmann_json)
add_dependencies(test_faults vsing)
