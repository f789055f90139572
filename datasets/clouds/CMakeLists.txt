# Point-cloud I/O (PCD/PLY, hardened) and the finite-data boundary. cloud_io.cpp and cloud_check.cpp
# are the only PCL translation units here (they compile slowly).
target_sources(pb_datasets PRIVATE
  cloud_header_scan.cpp
  cloud_io.cpp
  cloud_check.cpp
)
