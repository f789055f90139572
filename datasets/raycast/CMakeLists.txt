# CPU BVH ray caster (analytic reference depth, LIDAR scene queries, GL-free ground truth).
target_sources(pb_datasets PRIVATE
  ray_caster.cpp
)
target_link_libraries(pb_datasets PRIVATE TBB::tbb)
