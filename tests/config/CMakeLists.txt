foreach(t yaml_section scenario schema schema_csv)
  vsing_add_test(test_${t} SOURCES test_${t}.cpp LIBS vsing::config)
endforeach()
