# glref: core Scene -> OpenGL 1.x fixed function. Links no GL library itself: whoever
# links it brings one (OSMesa for rs_glref_osmesa, libGL for the window app).
find_package(OpenGL REQUIRED)
add_library(rs_glref STATIC glref.cpp)
target_link_libraries(rs_glref PUBLIC rs_core PRIVATE rs_warnings)

# glref in an OSMesa context. OSMesa comes first and alone: it carries its own gl*
# entry points, and a libGL linked before it would take those calls away.
add_library(rs_glref_osmesa STATIC osmesa_context.cpp)
target_link_libraries(rs_glref_osmesa PUBLIC rs_glref PkgConfig::OSMESA PRIVATE rs_warnings)
