# A C++ program using the installed library, as a user's project would.
cmake_minimum_required(VERSION 3.16)
project(HarmonicTransferConsumer LANGUAGES CXX)
find_package(HarmonicTransfer 0.1 REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE HarmonicTransfer::Core)
