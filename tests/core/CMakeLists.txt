foreach(t schema pose projection interaction fisher metrics metric_gradient cylinder singular_locus evaluate golden eigen6 p3p exact_poly camera cancel format_number noise_range)
  vsing_add_test(test_${t} SOURCES test_${t}.cpp LIBS vsing::core vsing::io)
endforeach()
