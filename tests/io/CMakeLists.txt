foreach(t csv pose_csv yaml_section scenario atomic_file eval_csv progress manifest input_file thread_count output_lock)
  vsing_add_test(test_${t} SOURCES test_${t}.cpp LIBS vsing::io)
endforeach()
