foreach(t yaml_section scenario schema)
  vsing_add_test(test_${t} SOURCES test_${t}.cpp LIBS vsing::config)
endforeach()
