# Exporters: point clouds as PCD (through PCL), PLY with scalar_ properties (CloudCompare) and CSV, whole or
# streamed (cloud_stream.cpp: a cloud larger than memory, block by block).
# PCL stays in pcd.cpp alone.
vsing_add_library(export
  SOURCES point_cloud.cpp pcd.cpp cloud_stream.cpp
  DEPS vsing::io
  PRIVATE_DEPS vsing_pcl::io)
install(TARGETS vsing_export EXPORT vsingTargets)
