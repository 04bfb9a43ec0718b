foreach(t csv pose_csv pose_io yaml_section scenario atomic_file eval_csv progress manifest)
  vsing_add_test(test_${t} SOURCES test_${t}.cpp LIBS vsing::io)
endforeach()
