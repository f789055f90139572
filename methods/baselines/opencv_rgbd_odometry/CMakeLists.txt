# OpenCV contrib's dense RGB-D odometry (p10's FOVIS substitute): the rgbd module, found here only.
find_package(OpenCV 4 REQUIRED COMPONENTS rgbd)
target_sources(pb_methods PRIVATE opencv_rgbd_odometry.cpp)
target_link_libraries(pb_methods PRIVATE opencv_rgbd)
