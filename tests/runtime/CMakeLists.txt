foreach(t progress thread_count output_lock install_dir)
  vsing_add_test(test_${t} SOURCES test_${t}.cpp LIBS vsing::runtime)
endforeach()
