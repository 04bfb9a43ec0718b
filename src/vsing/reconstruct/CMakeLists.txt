# Cylinder reconstruction from sampled poses: singular samples, CGAL / PCL fits, NLopt polish, comparison.
# CGAL lives in cgal_fit.cpp alone and PCL in pcl_fit.cpp alone (their headers are the costly part).
vsing_add_library(reconstruct
  SOURCES signed_field.cpp singular_samples.cpp cgal_fit.cpp pcl_fit.cpp refine.cpp mesh.cpp compare.cpp
          isolated.cpp reconstruct.cpp options.cpp reconstruct_json.cpp
  DEPS vsing::core vsing::config vsing::export vsing::singular
  PRIVATE_DEPS TBB::tbb NLopt::nlopt CGAL::CGAL vsing_pcl::segmentation vsing_pcl::features vsing_pcl::search
               vsing_pcl::kdtree vsing_pcl::sample_consensus vsing_pcl::common)
install(TARGETS vsing_reconstruct EXPORT vsingTargets)
