foreach(t point_cloud cloud_stream)
  vsing_add_test(test_${t} SOURCES test_${t}.cpp LIBS vsing::export)
endforeach()
