# A project that uses Reef as an installed library, as any other would: ctest's
# consumer.find_package builds it against a fresh `cmake --install` of the build tree.
cmake_minimum_required(VERSION 3.25)
project(ReefConsumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Reef 0.1 REQUIRED)

add_executable(reef_consumer main.cpp)
target_link_libraries(reef_consumer PRIVATE Reef::compiler Reef::runtime)

# run_consumer.cmake's one source per installed header: each compiles by itself.
if(REEF_HEADER_SOURCES_DIR)
  file(GLOB header_sources ${REEF_HEADER_SOURCES_DIR}/*.cpp)
  add_library(reef_headers OBJECT ${header_sources})
  target_link_libraries(reef_headers PRIVATE Reef::compiler Reef::runtime)
endif()
