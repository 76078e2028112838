# C++ programs using the installed libraries, as a user's project would: the VTK-free core,
# and the VTK filters (which bring in ParaView's VTK).
cmake_minimum_required(VERSION 3.16)
project(HarmonicTransferConsumer LANGUAGES CXX)
find_package(HarmonicTransfer 0.1 REQUIRED COMPONENTS Filters)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE HarmonicTransfer::Core)
add_executable(consumer_filters consumer_filters.cxx)
target_link_libraries(consumer_filters PRIVATE HarmonicTransfer::Filters VTK::CommonDataModel)
