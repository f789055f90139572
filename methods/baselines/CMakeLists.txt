# Baseline methods, one folder each.
foreach(sub vfh_nn)
  add_subdirectory(${sub})
endforeach()
