vsing_add_test(test_point_cloud SOURCES test_point_cloud.cpp LIBS vsing::export)
