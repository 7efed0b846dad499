# Reusable SystemC models: bus/, memory/, pe/.
file(GLOB model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bus/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/memory/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/pe/*.cpp)
add_library(edflow_models STATIC ${model_sources})
target_link_libraries(edflow_models PUBLIC edflow_sim PRIVATE edflow_warnings)
if(TARGET edflow_reference)
  target_link_libraries(edflow_models PUBLIC edflow_reference)
endif()
