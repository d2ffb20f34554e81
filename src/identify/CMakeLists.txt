# identify (rotkit/identify.hpp): compiled into the library with the batch engine it runs on.
# internal.hpp: what the four files share.
target_sources(rotkit_batch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/hypotheses.cpp ${CMAKE_CURRENT_SOURCE_DIR}/tolerance.cpp
                                    ${CMAKE_CURRENT_SOURCE_DIR}/readings.cpp ${CMAKE_CURRENT_SOURCE_DIR}/identify.cpp)
