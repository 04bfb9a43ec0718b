foreach(t input_error csv pose_csv pose_io atomic_file eval_csv manifest input_file memory_budget checksum)
  vsing_add_test(test_${t} SOURCES test_${t}.cpp LIBS vsing::io)
endforeach()
add_dependencies(test_pose_io vsing)  # its end-to-end case runs vsing eval and sweep
add_dependencies(test_input_error vsing)  # its last case checks the line the command prints
