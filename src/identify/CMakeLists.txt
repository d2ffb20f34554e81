# identify (rotkit/identify.hpp): compiled into the library with the batch engine it runs on.
target_sources(rotkit_batch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/identify.cpp)
