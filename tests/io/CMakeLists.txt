foreach(t csv pose_csv pose_io yaml_section scenario atomic_file eval_csv progress manifest input_file thread_count output_lock)
  vsing_add_test(test_${t} SOURCES test_${t}.cpp LIBS vsing::io)
endforeach()
add_dependencies(test_pose_io vsing)  # its end-to-end case runs vsing eval and sweep
