# edflow_reference: the untimed, bit-exact EDFLOW algorithm (SFAST + ABMOF)
# in plain C++, one file pair per hardware PE. The timed PE models in
# models/pe/ call these stages, so the function lives in one place only.
file(GLOB reference_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(edflow_reference STATIC ${reference_sources})
target_include_directories(edflow_reference PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(edflow_reference PUBLIC edflow_common PRIVATE fmt::fmt edflow_warnings)
# The per-event loops are the hot path of long sweeps: let the compiler
# vectorise the SAD loops even in RelWithDebInfo builds.
target_compile_options(edflow_reference PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>)
