foreach(t signed_field singular_samples refine cylinder_fit reconstruct)
  vsing_add_test(test_rec_${t} SOURCES test_${t}.cpp LIBS vsing::reconstruct vsing::io TBB::tbb)
endforeach()
